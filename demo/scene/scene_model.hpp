// The demo's scene, as loaded from glTF 2.0 and validated: plain data, every
// attribute decoded to float (normalized integers already mapped to [0,1] or
// [-1,1]), every index checked against its vertex count. Nothing here knows a
// graphics API; the renderers get a RenderScene (render/render_types.hpp)
// built from this by the frame builder.
//
// Conventions: glTF's (right-handed, +Y up, metres, column vectors,
// quaternions x,y,z,w). Colours: factors are linear; images are the file's
// RGBA8 pixels, sRGB-encoded for base colour and emissive as glTF says.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace postfx::demo {

struct MorphTarget {
  std::vector<glm::vec3> positions;  // displacements, one per vertex (zeros if absent)
  std::vector<glm::vec3> normals;    // displacements, one per vertex (zeros if absent)
};

struct Primitive {
  std::vector<glm::vec3> positions;  // required
  std::vector<glm::vec3> normals;    // one per vertex; computed flat-ish (area-weighted) when absent
  std::vector<glm::vec2> uv0;        // one per vertex; zeros when absent
  std::vector<uint32_t> indices;     // triangle list, always present (0..n-1 for non-indexed)
  std::vector<glm::u16vec4> joints;  // JOINTS_0, empty when not skinned
  std::vector<glm::vec4> weights;    // WEIGHTS_0, normalised to sum 1; empty when not skinned
  std::vector<MorphTarget> targets;  // morph targets (positions and normals)
  int material = -1;                 // index into Scene::materials, -1 = default material
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<float> weights;  // default morph weights (size = target count, zeros if absent)
};

struct ImageRgba8 {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;  // width*height*4, row 0 = the image's top row
};

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  int baseColorTexture = -1;        // index into Scene::images
  glm::vec3 emissiveFactor{0.0f};
  int emissiveTexture = -1;         // index into Scene::images
  float emissiveStrength = 1.0f;    // KHR_materials_emissive_strength
  bool doubleSided = false;
  // The demo's scene masks, from the material's extras {"postfx": {...}}:
  // heat distortion amount, plasma-glass coverage, fire emitter, each 0..1.
  float heat = 0.0f, glass = 0.0f, fire = 0.0f;
};

struct Node {
  std::string name;
  int parent = -1;
  std::vector<int> children;
  // Local transform: either TRS (animatable) or a fixed matrix.
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // glm order: w, x, y, z
  glm::vec3 scale{1.0f};
  bool hasMatrix = false;
  glm::mat4 matrix{1.0f};
  int mesh = -1, skin = -1, camera = -1;
  std::vector<float> weights;  // node-level morph weights (overrides the mesh's), may be empty
};

struct Skin {
  std::string name;
  std::vector<int> joints;               // node indices
  std::vector<glm::mat4> inverseBind;    // one per joint (identity when absent)
  int skeleton = -1;
};

enum class Interpolation : uint8_t { Linear, Step, CubicSpline };
enum class AnimPath : uint8_t { Translation, Rotation, Scale, Weights };

struct AnimationSampler {
  std::vector<float> input;    // key times, seconds, strictly increasing
  std::vector<float> output;   // flattened values: per key `components` floats (x3 for CubicSpline:
                               // in-tangent, value, out-tangent)
  Interpolation interpolation = Interpolation::Linear;
  uint32_t components = 0;     // 3 (T, S), 4 (R), or the morph-target count (weights)
};

struct AnimationChannel {
  int node = -1;
  AnimPath path = AnimPath::Translation;
  int sampler = -1;
};

struct Animation {
  std::string name;
  std::vector<AnimationSampler> samplers;
  std::vector<AnimationChannel> channels;
  float duration = 0.0f;  // the last key time over all samplers
};

struct Camera {
  std::string name;
  bool perspective = true;
  float yfov = 0.8f;        // radians (perspective)
  float aspectRatio = 0.0f; // 0: use the viewport's
  float znear = 0.1f;
  float zfar = 0.0f;        // 0: infinite (perspective only)
  float xmag = 1.0f, ymag = 1.0f;  // orthographic half extents
};

struct Scene {
  std::string path;  // the file it came from (for messages)
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<ImageRgba8> images;
  std::vector<Node> nodes;
  std::vector<Skin> skins;
  std::vector<Animation> animations;
  std::vector<Camera> cameras;
  std::vector<int> roots;  // the default scene's root nodes
};

}  // namespace postfx::demo
