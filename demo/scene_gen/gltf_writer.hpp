// A small glTF 2.0 document builder: one binary buffer, one bufferView per
// accessor, the JSON as an insertion-ordered nlohmann document. It writes the
// same document two ways: a .gltf (JSON text whose buffer points at an
// external .bin) and a .glb (JSON chunk + BIN chunk, buffer without a uri).
//
// Determinism: nothing depends on time, addresses or locale. JSON numbers are
// printed by nlohmann's shortest round-trip formatting of doubles (the same
// digits on every run); the binary buffer holds the floats as given, each
// bufferView starting on a 4-byte boundary, padding bytes zero.
#pragma once

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace postfx::demo::scene_gen {

using Json = nlohmann::ordered_json;

// bufferView.target: vertex attributes, indices, or none (animation data,
// inverse bind matrices, images).
enum class BufferTarget : uint32_t { None = 0, ArrayBuffer = 34962, ElementArrayBuffer = 34963 };

class GltfWriter {
 public:
  GltfWriter();

  // Float accessors. `components` is 1 (SCALAR), 2 (VEC2), 3 (VEC3), 4 (VEC4)
  // or 16 (MAT4); data.size() must be a multiple of it. withMinMax writes the
  // per-component min/max (required for POSITION and animation inputs).
  int addFloatAccessor(std::span<const float> data, int components, BufferTarget target, bool withMinMax);
  int addVec2(const std::vector<glm::vec2>& data, BufferTarget target);
  int addVec3(const std::vector<glm::vec3>& data, BufferTarget target, bool withMinMax);
  int addVec4(const std::vector<glm::vec4>& data, BufferTarget target);
  int addMat4(const std::vector<glm::mat4>& data);
  // Triangle indices as UNSIGNED_SHORT (every mesh here has < 65536 vertices;
  // a larger index is a programming error and throws std::invalid_argument).
  int addIndices(const std::vector<uint32_t>& indices);
  // JOINTS_0 as UNSIGNED_SHORT VEC4.
  int addJoints(const std::vector<glm::u16vec4>& joints);
  // An image stored in the buffer (bufferView + mimeType); returns the image index.
  int addImage(const std::vector<uint8_t>& bytes, const std::string& mimeType, const std::string& name);

  // Appends `value` to the top-level array `key` (created when missing) and
  // returns its index there.
  int append(const char* key, Json value);
  Json& document() { return doc_; }
  const std::vector<uint8_t>& binary() const { return bin_; }

  // The .gltf text: the document with buffers[0] = {uri: binUri, byteLength}.
  std::string gltfText(const std::string& binUri) const;
  // The .glb container: the document with buffers[0] = {byteLength} and the
  // binary buffer as its BIN chunk.
  std::vector<uint8_t> glb() const;

 private:
  int addBufferView(const void* bytes, size_t size, BufferTarget target);
  Json withBuffer(const char* uri) const;

  Json doc_;
  std::vector<uint8_t> bin_;
};

}  // namespace postfx::demo::scene_gen
