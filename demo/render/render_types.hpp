// What the demo's scene renderers draw: API-neutral data built on the CPU by
// the frame builder (scene/frame_builder.hpp) and consumed unchanged by the
// Vulkan and GL renderers, so both draw the same triangles with the same
// matrices and the same uniforms.
//
// Conventions (both backends):
// - World: glTF's right-handed, +Y up. View space: camera at the origin
//   looking down -Z (glTF camera convention); linear depth d = -z_view > 0.
// - Clip space is Vulkan's: NDC y = -1 is memory row 0 (the top row), z in
//   [0, 1]. `proj` already contains the y flip; the GL renderer uses
//   glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and renders into FBOs with no
//   flip, so the same clip coordinates land on the same memory rows.
// - Skinning and morphing run on the CPU (scene/deform.hpp): a dynamic mesh's
//   vertices are rewritten every frame with this frame's and the previous
//   frame's object-space positions, so velocity includes them exactly and
//   both backends get identical vertex data.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "postfx/format.hpp"

namespace postfx::demo {

// One vertex as the scene shader reads it (demo/shaders/scene.hlsl):
// locations 0..3, tightly packed, 44 bytes.
struct SceneVertex {
  glm::vec3 position;      // location 0: object space, this frame
  glm::vec3 prevPosition;  // location 1: object space, previous frame (== position when static)
  glm::vec3 normal;        // location 2: object space, unit
  glm::vec2 uv;            // location 3: TEXCOORD_0
};
static_assert(sizeof(SceneVertex) == 44);

struct RenderMesh {            // one glTF primitive, ready to draw
  std::vector<SceneVertex> vertices;  // initial (bind-pose) vertices
  std::vector<uint32_t> indices;      // triangle list
  uint32_t material = 0;              // index into RenderScene::materials
  bool dynamic = false;               // vertices replaced every frame (FrameDesc::dynamicVertices)
};

struct RenderMaterial {
  glm::vec4 baseColor{1.0f};   // linear
  glm::vec3 emissive{0.0f};    // linear, strength applied
  int baseTexture = -1;        // index into RenderScene::images, -1 none
  int emissiveTexture = -1;
  bool doubleSided = false;    // false: back faces culled (counter-clockwise front, glTF)
  glm::vec4 masks{0.0f};       // r heat, g plasma glass, b fire, a 0 (scene:masks)
};

struct RenderImage {           // sRGB-encoded RGBA8, row 0 on top; sampled linear, repeat
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> pixels;
};

struct RenderScene {
  std::vector<RenderMesh> meshes;
  std::vector<RenderMaterial> materials;  // at least one (the default material)
  std::vector<RenderImage> images;
};

struct DrawCall {
  uint32_t mesh = 0;
  glm::mat4 model{1.0f};      // object -> world, this frame
  glm::mat4 prevModel{1.0f};  // object -> world, previous frame
};

enum class Shading : uint8_t { Lit, Cel };

struct ShadingParams {
  Shading mode = Shading::Lit;
  float ambient = 0.15f;
  float specularPower = 32.0f;      // Blinn-Phong exponent n in (N.H)^n
  float specularStrength = 0.25f;   // Lit: scale; Cel: the on/off specular's brightness
  float celSpecularThreshold = 0.5f;  // Cel: specular on where (N.H)^n > this
  float silhouette = 0.12f;         // Cel: black where N.V < this (large planes seen at grazing
                                    // angles darken too: the known limit of N.V outlines)
  uint32_t celSteps = 3;            // Cel: diffuse levels of the 1D lookup (2..8)
};

struct FrameDesc {
  glm::mat4 view{1.0f};          // world -> view, this frame
  glm::mat4 proj{1.0f};          // view -> clip (Vulkan clip conventions, see above)
  glm::mat4 prevViewProj{1.0f};  // world -> clip, previous frame
  float znear = 0.1f, zfar = 0.0f;  // the projection's planes (zfar 0 = infinite)
  std::vector<DrawCall> draws;
  // Per mesh: this frame's vertices for dynamic meshes (same count and order as
  // RenderMesh::vertices), empty for static ones. Size == RenderScene::meshes.
  std::vector<std::vector<SceneVertex>> dynamicVertices;
  glm::vec3 lightDirView{0.0f, 0.0f, 1.0f};  // unit, toward the light, view space
  glm::vec3 lightColor{1.0f};
  glm::vec4 sky{0.35f, 0.5f, 0.8f, 0.0f};     // colour where nothing is drawn (linear; alpha = glow 0)
  ShadingParams shading;
};

// Which scene buffers to render besides colour (always drawn). From the plan:
// buffersFor(chain.plan(desc).inputs).
struct BufferSet {
  bool depth = false;
  bool normals = false;
  bool velocity = false;
  bool masks = false;
  bool operator==(const BufferSet&) const = default;
};

// Formats and contents of every buffer (docs/architecture.md, scene buffers):
constexpr Format kColorFormat = Format::RGBA16F;     // HDR linear colour; alpha = glow mask (emissive)
constexpr Format kDepthFormat = Format::RGBA32F;     // .r linear view depth, 0 where nothing is drawn
constexpr Format kNormalsFormat = Format::RGBA16F;   // .xyz unit view-space normal facing the camera, 0 = none
constexpr Format kVelocityFormat = Format::RGBA16F;  // .xy px/frame (x right, y down), .z 1 where drawn
constexpr Format kMasksFormat = Format::RGBA8_UNORM; // r heat, g glass, b fire, a 0

// What a renderer created and drew, for the "only what the chain asks for"
// tests and the demo's console line.
struct RenderStats {
  uint32_t attachmentsCreated = 0;  // render-target images created since the renderer was made
  uint32_t attachmentsLive = 0;     // render-target images alive now (depth/stencil included)
  uint32_t scenePasses = 0;         // scene render passes drawn in the last frame
  uint32_t drawCalls = 0;           // draw calls in the last frame
  // The attachments of the last frame's scene pass, in attachment order:
  // "color", then those of "depth", "normals", "velocity", "masks" it had, then "zbuffer".
  std::vector<std::string> attachments;
};

}  // namespace postfx::demo
