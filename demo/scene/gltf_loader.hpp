// glTF 2.0 loading for the demo: .gltf (external or data-URI buffers) and
// .glb, parsed by tinygltf, then validated beyond what tinygltf checks and
// decoded into the demo's Scene (scene_model.hpp).
//
// Errors (never a crash, never an exception): every message starts with the
// file as given, then the object and its index, e.g.
//   "scene.gltf: accessor 3: sparse indices are not strictly increasing ..."
//   "scene.gltf: mesh 1 primitive 0: index 7 (accessor 2) is 12, not below ..."
// Codes: FileNotFound (the file, a buffer file or an image file is missing),
// WrongExtension (not .gltf/.glb), Unsupported (a required extension this
// loader lacks; primitive modes other than triangles/strips/fans; textures on
// TEXCOORD_1+), ParseError (everything else, tinygltf's own errors included).
//
// Supported extensions: KHR_materials_emissive_strength, KHR_mesh_quantization.
// Read and ignored: samplers, TANGENT, COLOR_0, TEXCOORD_1+, JOINTS_1/WEIGHTS_1,
// metallic-roughness/normal/occlusion textures (their indices are checked).
#pragma once

#include "scene/scene_model.hpp"

#include <postfx/error.hpp>

#include <string>

namespace postfx::demo {

Result<Scene> loadGltf(const std::string& path);

}  // namespace postfx::demo
