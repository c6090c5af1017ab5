// The scene shader's cbuffer `Draw` (demo/shaders/scene.hlsl) as both hosts
// fill it (one function, so GL and Vulkan get the same bits): five column_major float4x4 (glm's column-major memory order is
// HLSL column_major's), eight float4, one float2 — the SPIR-V block's offsets
// (std140-compatible: every member starts at a multiple of 16 except the
// trailing float2). One per draw call.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>

#include "render/render_types.hpp"

namespace postfx::demo {

struct DrawUniforms {
  glm::mat4 model;
  glm::mat4 prevModel;
  glm::mat4 view;
  glm::mat4 viewProj;       // proj * view, computed in float
  glm::mat4 prevViewProj;
  glm::vec4 baseColor;
  glm::vec4 emissive;       // .rgb, .a 0
  glm::vec4 masks;
  glm::vec4 lightDirView;   // .xyz toward the light, .w ambient
  glm::vec4 lightColor;     // .rgb, .a 0
  glm::vec4 shading;        // 0 lit / 1 cel, specular power, specular strength, cel specular threshold
  glm::vec4 shading2;       // silhouette, cel lookup width, 0, 0
  glm::vec4 textureFlags;   // base texture bound, emissive texture bound, 0, 0
  glm::vec2 targetSize;     // pixels
  glm::vec2 pad{0.0f};
};
static_assert(offsetof(DrawUniforms, prevModel) == 64);
static_assert(offsetof(DrawUniforms, baseColor) == 320);
static_assert(offsetof(DrawUniforms, targetSize) == 448);
static_assert(sizeof(DrawUniforms) == 464);

// The uniforms of one draw of `frame` at width x height.
DrawUniforms drawUniforms(const FrameDesc& frame, const DrawCall& draw, const RenderMaterial& material,
                          uint32_t width, uint32_t height);

}  // namespace postfx::demo
