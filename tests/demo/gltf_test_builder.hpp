// Builds small glTF documents for the loader tests: a binary blob with buffer
// views and accessors, JSON edited freely by the test (nlohmann::json), then
// written as .gltf (data-URI or external .bin buffer) or .glb.
#pragma once

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace postfx::demo::test {

constexpr int kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125, kFloat = 5126;

inline std::string base64(const std::vector<uint8_t>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < data.size(); i += 3) {
    uint32_t v = uint32_t(data[i]) << 16;
    if (i + 1 < data.size()) v |= uint32_t(data[i + 1]) << 8;
    if (i + 2 < data.size()) v |= data[i + 2];
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < data.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < data.size() ? table[v & 63] : '=';
  }
  return out;
}

// A fresh directory per test under the system temp dir.
inline std::filesystem::path testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() / "postfx_gltf_tests" /
             (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

struct GltfBuilder {
  nlohmann::json doc = nlohmann::json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "scene": 0})");
  std::vector<uint8_t> bin;

  // Appends bytes (the blob stays 4-aligned) as a new buffer view.
  int view(const void* data, size_t size, size_t stride = 0) {
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
    if (stride) v["byteStride"] = stride;
    bin.insert(bin.end(), static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + size);
    while (bin.size() % 4) bin.push_back(0);
    doc["bufferViews"].push_back(v);
    return int(doc["bufferViews"].size()) - 1;
  }
  template <typename T>
  int view(const std::vector<T>& values, size_t stride = 0) {
    return view(values.data(), values.size() * sizeof(T), stride);
  }
  int accessor(int bufferView, int componentType, const char* type, size_t count, bool normalized = false,
               size_t byteOffset = 0) {
    nlohmann::json a = {{"componentType", componentType}, {"type", type}, {"count", count}};
    if (bufferView >= 0) a["bufferView"] = bufferView;
    if (normalized) a["normalized"] = true;
    if (byteOffset) a["byteOffset"] = byteOffset;
    doc["accessors"].push_back(a);
    return int(doc["accessors"].size()) - 1;
  }
  template <typename T>
  int data(const std::vector<T>& values, int componentType, const char* type, size_t count, bool normalized = false) {
    return accessor(view(values), componentType, type, count, normalized);
  }
  // A mesh of one primitive with these attributes, a node showing it, and
  // that node as scene 0's root when it is the first node. Returns the mesh.
  int mesh(const nlohmann::json& attributes, int indices = -1) {
    nlohmann::json prim = {{"attributes", attributes}};
    if (indices >= 0) prim["indices"] = indices;
    doc["meshes"].push_back({{"primitives", nlohmann::json::array({prim})}});
    const int m = int(doc["meshes"].size()) - 1;
    doc["nodes"].push_back({{"mesh", m}});
    return m;
  }
  // One triangle (0,0,0) (1,0,0) (0,1,0); returns its POSITION accessor.
  int trianglePositions() {
    return data(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, kFloat, "VEC3", 3);
  }

  enum class Form { DataUri, ExternalBin, Glb };
  std::string write(const std::filesystem::path& dir, const std::string& stem, Form form) const {
    nlohmann::json out = doc;
    if (!bin.empty()) {
      nlohmann::json buffer = {{"byteLength", bin.size()}};
      if (form == Form::DataUri) buffer["uri"] = "data:application/octet-stream;base64," + base64(bin);
      if (form == Form::ExternalBin) {
        buffer["uri"] = stem + ".bin";
        std::ofstream(dir / (stem + ".bin"), std::ios::binary)
            .write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
      }
      out["buffers"] = nlohmann::json::array({buffer});
    }
    std::string json = out.dump();
    const auto path = dir / (stem + (form == Form::Glb ? ".glb" : ".gltf"));
    std::ofstream file(path, std::ios::binary);
    if (form != Form::Glb) {
      file << json;
      return path.string();
    }
    while (json.size() % 4) json += ' ';
    auto u32 = [&](uint32_t v) { file.write(reinterpret_cast<const char*>(&v), 4); };
    const uint32_t binChunk = bin.empty() ? 0 : uint32_t(8 + bin.size());
    file.write("glTF", 4);
    u32(2);
    u32(uint32_t(12 + 8 + json.size()) + binChunk);
    u32(uint32_t(json.size()));
    u32(0x4E4F534A);
    file << json;
    if (!bin.empty()) {
      u32(uint32_t(bin.size()));
      u32(0x004E4942);
      file.write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
    }
    return path.string();
  }
};

}  // namespace postfx::demo::test
