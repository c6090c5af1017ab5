#include "scene_gen/gltf_writer.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace postfx::demo::scene_gen {
namespace {

constexpr uint32_t kComponentUnsignedShort = 5123;
constexpr uint32_t kComponentFloat = 5126;

const char* typeName(int components) {
  switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
    case 4: return "VEC4";
    case 16: return "MAT4";
    default: throw std::invalid_argument("gltf_writer: no accessor type has " + std::to_string(components) +
                                         " components");
  }
}

void padTo4(std::vector<uint8_t>& bytes, uint8_t fill) {
  while (bytes.size() % 4 != 0) bytes.push_back(fill);
}

void appendU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));  // little-endian, as GLB says
}

}  // namespace

GltfWriter::GltfWriter() {
  doc_["asset"] = Json{{"version", "2.0"}, {"generator", "postfx-demo-scene-gen"}};
}

int GltfWriter::append(const char* key, Json value) {
  Json& array = doc_[key];
  if (array.is_null()) array = Json::array();
  array.push_back(std::move(value));
  return int(array.size() - 1);
}

int GltfWriter::addBufferView(const void* bytes, size_t size, BufferTarget target) {
  padTo4(bin_, 0);
  const size_t offset = bin_.size();
  bin_.resize(offset + size);
  if (size > 0) std::memcpy(bin_.data() + offset, bytes, size);
  Json view{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
  if (target != BufferTarget::None) view["target"] = uint32_t(target);
  return append("bufferViews", std::move(view));
}

int GltfWriter::addFloatAccessor(std::span<const float> data, int components, BufferTarget target,
                                 bool withMinMax) {
  const char* type = typeName(components);
  if (data.empty() || data.size() % size_t(components) != 0)
    throw std::invalid_argument(std::string("gltf_writer: ") + std::to_string(data.size()) +
                                " floats do not make whole " + type + " elements");
  const size_t count = data.size() / size_t(components);
  const int view = addBufferView(data.data(), data.size_bytes(), target);
  Json accessor{{"bufferView", view}, {"componentType", kComponentFloat}, {"count", count}, {"type", type}};
  if (withMinMax) {
    std::vector<float> lo(size_t(components), std::numeric_limits<float>::max());
    std::vector<float> hi(size_t(components), std::numeric_limits<float>::lowest());
    for (size_t i = 0; i < data.size(); ++i) {
      const size_t c = i % size_t(components);
      lo[c] = std::min(lo[c], data[i]);
      hi[c] = std::max(hi[c], data[i]);
    }
    Json jmin = Json::array(), jmax = Json::array();
    for (size_t c = 0; c < lo.size(); ++c) {
      jmin.push_back(double(lo[c]));
      jmax.push_back(double(hi[c]));
    }
    accessor["min"] = std::move(jmin);
    accessor["max"] = std::move(jmax);
  }
  return append("accessors", std::move(accessor));
}

int GltfWriter::addVec2(const std::vector<glm::vec2>& data, BufferTarget target) {
  return addFloatAccessor({&data[0].x, data.size() * 2}, 2, target, false);
}

int GltfWriter::addVec3(const std::vector<glm::vec3>& data, BufferTarget target, bool withMinMax) {
  return addFloatAccessor({&data[0].x, data.size() * 3}, 3, target, withMinMax);
}

int GltfWriter::addVec4(const std::vector<glm::vec4>& data, BufferTarget target) {
  return addFloatAccessor({&data[0].x, data.size() * 4}, 4, target, false);
}

int GltfWriter::addMat4(const std::vector<glm::mat4>& data) {
  // glm stores column-major, as glTF does.
  return addFloatAccessor({&data[0][0].x, data.size() * 16}, 16, BufferTarget::None, false);
}

int GltfWriter::addIndices(const std::vector<uint32_t>& indices) {
  std::vector<uint16_t> narrow(indices.size());
  uint32_t lo = std::numeric_limits<uint32_t>::max(), hi = 0;
  for (size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] > 0xFFFFu)
      throw std::invalid_argument("gltf_writer: index " + std::to_string(indices[i]) + " does not fit 16 bits");
    narrow[i] = uint16_t(indices[i]);
    lo = std::min(lo, indices[i]);
    hi = std::max(hi, indices[i]);
  }
  const int view = addBufferView(narrow.data(), narrow.size() * sizeof(uint16_t), BufferTarget::ElementArrayBuffer);
  return append("accessors", Json{{"bufferView", view},
                                  {"componentType", kComponentUnsignedShort},
                                  {"count", narrow.size()},
                                  {"type", "SCALAR"},
                                  {"min", Json::array({lo})},
                                  {"max", Json::array({hi})}});
}

int GltfWriter::addJoints(const std::vector<glm::u16vec4>& joints) {
  const int view = addBufferView(joints.data(), joints.size() * sizeof(glm::u16vec4), BufferTarget::ArrayBuffer);
  return append("accessors", Json{{"bufferView", view},
                                  {"componentType", kComponentUnsignedShort},
                                  {"count", joints.size()},
                                  {"type", "VEC4"}});
}

int GltfWriter::addImage(const std::vector<uint8_t>& bytes, const std::string& mimeType, const std::string& name) {
  const int view = addBufferView(bytes.data(), bytes.size(), BufferTarget::None);
  return append("images", Json{{"name", name}, {"bufferView", view}, {"mimeType", mimeType}});
}

Json GltfWriter::withBuffer(const char* uri) const {
  Json doc = doc_;
  Json buffer = Json::object();
  if (uri) buffer["uri"] = uri;
  buffer["byteLength"] = bin_.size();
  doc["buffers"] = Json::array({std::move(buffer)});
  return doc;
}

std::string GltfWriter::gltfText(const std::string& binUri) const {
  return withBuffer(binUri.c_str()).dump(2) + "\n";
}

std::vector<uint8_t> GltfWriter::glb() const {
  const std::string json = withBuffer(nullptr).dump();
  std::vector<uint8_t> jsonChunk(json.begin(), json.end());
  padTo4(jsonChunk, ' ');  // the JSON chunk pads with spaces
  std::vector<uint8_t> binChunk = bin_;
  padTo4(binChunk, 0);     // the BIN chunk pads with zeros

  std::vector<uint8_t> out;
  const size_t total = 12 + 8 + jsonChunk.size() + 8 + binChunk.size();
  out.reserve(total);
  appendU32(out, 0x46546C67u);  // "glTF"
  appendU32(out, 2);
  appendU32(out, uint32_t(total));
  appendU32(out, uint32_t(jsonChunk.size()));
  appendU32(out, 0x4E4F534Au);  // "JSON"
  out.insert(out.end(), jsonChunk.begin(), jsonChunk.end());
  appendU32(out, uint32_t(binChunk.size()));
  appendU32(out, 0x004E4942u);  // "BIN\0"
  out.insert(out.end(), binChunk.begin(), binChunk.end());
  return out;
}

}  // namespace postfx::demo::scene_gen
