#include "render/scene_uniforms.hpp"

#include "render/cel_lookup.hpp"
#include "scene/frame_builder.hpp"

namespace postfx::demo {

DrawUniforms drawUniforms(const FrameDesc& frame, const DrawCall& draw, const RenderMaterial& material,
                          uint32_t width, uint32_t height) {
  const ShadingParams& s = frame.shading;
  DrawUniforms u;
  u.model = draw.model;
  u.prevModel = draw.prevModel;
  u.view = frame.view;
  u.viewProj = viewProjOf(frame.proj, frame.view);  // the frame builder's prevViewProj is made the same way
  u.prevViewProj = frame.prevViewProj;
  u.baseColor = material.baseColor;
  u.emissive = glm::vec4(material.emissive, 0.0f);
  u.masks = material.masks;
  u.lightDirView = glm::vec4(frame.lightDirView, s.ambient);
  u.lightColor = glm::vec4(frame.lightColor, 0.0f);
  u.shading = glm::vec4(s.mode == Shading::Cel ? 1.0f : 0.0f, s.specularPower, s.specularStrength,
                        s.celSpecularThreshold);
  u.shading2 = glm::vec4(s.silhouette, static_cast<float>(kCelLookupWidth), 0.0f, 0.0f);
  u.textureFlags = glm::vec4(material.baseTexture >= 0 ? 1.0f : 0.0f, material.emissiveTexture >= 0 ? 1.0f : 0.0f,
                             0.0f, 0.0f);
  u.targetSize = glm::vec2(static_cast<float>(width), static_cast<float>(height));
  return u;
}

}  // namespace postfx::demo
