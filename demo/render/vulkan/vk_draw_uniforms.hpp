// The scene shader's `cbuffer Draw` (demo/shaders/scene.hlsl) as the CPU
// writes it: std140 offsets, 5 float4x4 then float4s then a float2. The
// matrices are declared column_major in HLSL, so glm's column-major storage
// is copied unchanged (the host test checks rendered depth and velocity
// against matrices with translations and a perspective row, which a
// transposed layout would break).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>

#include "render/render_types.hpp"

namespace postfx::demo::vk {

struct DrawUniforms {
  glm::mat4 model;         // offset 0
  glm::mat4 prevModel;     // 64
  glm::mat4 view;          // 128
  glm::mat4 viewProj;      // 192
  glm::mat4 prevViewProj;  // 256
  glm::vec4 baseColor;     // 320
  glm::vec4 emissive;      // 336
  glm::vec4 masks;         // 352
  glm::vec4 lightDirView;  // 368: .w ambient
  glm::vec4 lightColor;    // 384
  glm::vec4 shading;       // 400: lit/cel, specular power, specular strength, cel specular threshold
  glm::vec4 shading2;      // 416: silhouette, cel lookup width
  glm::vec4 textureFlags;  // 432: base texture bound, emissive texture bound
  glm::vec2 targetSize;    // 448
  glm::vec2 padding;       // 456: to the block's 16-byte multiple
};
static_assert(sizeof(DrawUniforms) == 464);
static_assert(offsetof(DrawUniforms, baseColor) == 320);
static_assert(offsetof(DrawUniforms, targetSize) == 448);

DrawUniforms makeDrawUniforms(const FrameDesc& frame, const DrawCall& draw, const RenderMaterial& material,
                              uint32_t width, uint32_t height);

}  // namespace postfx::demo::vk
