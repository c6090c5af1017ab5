#include "render/scene_shaders.hpp"

namespace postfx::demo {
namespace shaders {
std::span<const uint32_t> sceneVertex();
std::span<const uint32_t> sceneVertexNoVelocity();
// Generated: sceneFragment0 .. sceneFragment15, bit 0 depth, 1 normals, 2 velocity, 3 masks.
#define POSTFX_SCENE_VARIANT(n) std::span<const uint32_t> sceneFragment##n();
POSTFX_SCENE_VARIANT(0) POSTFX_SCENE_VARIANT(1) POSTFX_SCENE_VARIANT(2) POSTFX_SCENE_VARIANT(3)
POSTFX_SCENE_VARIANT(4) POSTFX_SCENE_VARIANT(5) POSTFX_SCENE_VARIANT(6) POSTFX_SCENE_VARIANT(7)
POSTFX_SCENE_VARIANT(8) POSTFX_SCENE_VARIANT(9) POSTFX_SCENE_VARIANT(10) POSTFX_SCENE_VARIANT(11)
POSTFX_SCENE_VARIANT(12) POSTFX_SCENE_VARIANT(13) POSTFX_SCENE_VARIANT(14) POSTFX_SCENE_VARIANT(15)
#undef POSTFX_SCENE_VARIANT
}  // namespace shaders

std::span<const uint32_t> sceneVertexShader() { return shaders::sceneVertex(); }

std::span<const uint32_t> sceneVertexShader(const BufferSet& buffers) {
  return buffers.velocity ? shaders::sceneVertex() : shaders::sceneVertexNoVelocity();
}

std::span<const uint32_t> sceneFragmentShader(const BufferSet& b) {
  using Fn = std::span<const uint32_t> (*)();
  static constexpr Fn kVariants[16] = {
      shaders::sceneFragment0,  shaders::sceneFragment1,  shaders::sceneFragment2,  shaders::sceneFragment3,
      shaders::sceneFragment4,  shaders::sceneFragment5,  shaders::sceneFragment6,  shaders::sceneFragment7,
      shaders::sceneFragment8,  shaders::sceneFragment9,  shaders::sceneFragment10, shaders::sceneFragment11,
      shaders::sceneFragment12, shaders::sceneFragment13, shaders::sceneFragment14, shaders::sceneFragment15};
  const unsigned index = (b.depth ? 1u : 0u) | (b.normals ? 2u : 0u) | (b.velocity ? 4u : 0u) | (b.masks ? 8u : 0u);
  return kVariants[index]();
}

AttachmentSlots attachmentSlots(const BufferSet& b) {
  AttachmentSlots s;
  int next = 1;
  if (b.depth) s.depth = next++;
  if (b.normals) s.normals = next++;
  if (b.velocity) s.velocity = next++;
  if (b.masks) s.masks = next++;
  s.colorCount = uint32_t(next);
  return s;
}

}  // namespace postfx::demo
