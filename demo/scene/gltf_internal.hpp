// Shared between the glTF loader's translation units (not part of the demo's
// API): the parsed tinygltf document with the file name used in messages, the
// accessor decoders, the document validation and the per-section converters.
//
// Order of work (gltf_loader.cpp): tinygltf parses -> validateDocument checks
// every index, the node graph, byte ranges and numbers that are not accessor
// data -> the converters decode accessors (checking the data as they go) into
// the Scene. Converters may therefore assume every index they follow is valid.
#pragma once

#include "scene/scene_model.hpp"

#include <postfx/error.hpp>
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace postfx::demo::gltf {

struct Context {
  const tinygltf::Model& model;
  std::string file;        // as the caller named it; every message starts with it
  bool quantized = false;  // KHR_mesh_quantization is used (widens allowed encodings)
};

// "FILE: WHERE: MESSAGE" with the given code (ParseError unless told).
Error fail(const Context& ctx, const std::string& where, const std::string& message,
           ErrorCode code = ErrorCode::ParseError);

// "accessor 3", "mesh 1 primitive 0", ... (the index naming used in messages).
std::string named(const char* kind, size_t index);

// --- accessors (gltf_accessors.cpp) -------------------------------------------

// The encodings a use of an accessor allows: component type + normalized flag.
enum Encoding : uint32_t {
  kF32 = 1u << 0,
  kU8 = 1u << 1,
  kU8N = 1u << 2,
  kS8 = 1u << 3,
  kS8N = 1u << 4,
  kU16 = 1u << 5,
  kU16N = 1u << 6,
  kS16 = 1u << 7,
  kS16N = 1u << 8,
  kU32 = 1u << 9,
};

// How something uses an accessor: who (for messages), which attribute, the
// required element type (TINYGLTF_TYPE_*) and the allowed encodings.
struct AccessorUse {
  std::string user;      // "mesh 1 primitive 0", "skin 0", "animation 2 sampler 1"
  const char* semantic;  // "POSITION", "indices", "inverseBindMatrices", ...
  int type;              // TINYGLTF_TYPE_SCALAR, _VEC2, ...
  uint32_t encodings;    // Encoding bits
};

// Byte ranges of accessor `index` (and its sparse parts) inside its buffer
// views, and the views inside their buffers; structural sparse checks.
Status checkAccessorLayout(const Context& ctx, size_t index);

// Decodes accessor `index` to count * components floats (normalized integers
// mapped per the glTF spec: unsigned c/max, signed max(c/max, -1); plain
// integers as their value), sparse substitution applied over the base view or
// zeros. Checks the use's type and encodings and the sparse indices
// (in range, strictly increasing).
Result<std::vector<float>> readFloats(const Context& ctx, int index, const AccessorUse& use);
// The same for integer data (indices, joints): only non-normalized integer
// encodings may be allowed by `use`.
Result<std::vector<uint32_t>> readUints(const Context& ctx, int index, const AccessorUse& use);

// Element count of accessor `index` (validated index).
size_t accessorCount(const Context& ctx, int index);

// Error naming the accessor and element when any value is NaN or infinite.
Status requireFinite(const Context& ctx, int index, const std::vector<float>& values,
                     uint32_t components, const char* semantic);

// Encodings allowed for POSITION/NORMAL/TEXCOORD (widened by quantization).
uint32_t positionEncodings(const Context& ctx, bool morphTarget);
uint32_t normalEncodings(const Context& ctx);
uint32_t texcoordEncodings(const Context& ctx);

// --- validation (gltf_validate.cpp, gltf_validate_graph.cpp) -------------------

// The loader's supported extensions (for extensionsRequired).
const std::vector<std::string>& supportedExtensions();

// Everything that can be checked before decoding accessor data.
Status validateDocument(const Context& ctx);
// Node hierarchy: children in range, one parent at most, no cycles; scene
// roots valid and parentless. Fills parents (one per node, -1 = root).
Status validateNodeGraph(const Context& ctx, std::vector<int>& parents);
// The scene to render (default, else 0) or an error "nothing to render".
Result<int> chooseScene(const Context& ctx);

// --- conversion (gltf_mesh.cpp, gltf_convert.cpp, gltf_animations.cpp) -----------
Result<Mesh> convertMesh(const Context& ctx, size_t meshIndex);
Result<ImageRgba8> convertImage(const Context& ctx, size_t imageIndex);
Result<Material> convertMaterial(const Context& ctx, size_t materialIndex);
Node convertNode(const Context& ctx, size_t nodeIndex);  // numbers already validated
Camera convertCamera(const Context& ctx, size_t cameraIndex);
Result<Skin> convertSkin(const Context& ctx, size_t skinIndex);
Result<Animation> convertAnimation(const Context& ctx, size_t animationIndex, const Scene& scene);
// JOINTS_0 of every skinned node's mesh against that node's skin.
Status checkSkinnedJoints(const Context& ctx, const Scene& scene);

}  // namespace postfx::demo::gltf
