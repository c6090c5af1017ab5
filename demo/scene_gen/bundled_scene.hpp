// The demo's bundled scene, built from bundled_scene_spec.hpp: every object,
// material and animation channel the spec names. The same bytes on every run.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace postfx::demo::scene_gen {

struct BundledSceneFiles {
  std::string gltf;          // postfx_demo.gltf: JSON, buffer uri "postfx_demo.bin"
  std::vector<uint8_t> bin;  // postfx_demo.bin
  std::vector<uint8_t> glb;  // postfx_demo.glb: the same document and buffer in one container
  size_t triangleCount = 0;  // over every mesh (for the generator's report)
};

// Builds the scene in memory. Throws std::exception only on a programming
// error in the generator (a malformed mesh or accessor).
BundledSceneFiles buildBundledScene();

// Writes bundled_scene_spec.hpp's kGltfFile, kBinFile and kGlbFile into
// `outDir` (created when missing). Returns an empty string on success, else a
// message naming the path that failed and why.
std::string writeBundledScene(const BundledSceneFiles& files, const std::filesystem::path& outDir);

}  // namespace postfx::demo::scene_gen
