// What the scene pass draws with: mesh buffers (static meshes uploaded once
// into device-local buffers; dynamic meshes in host-visible buffers rewritten
// each frame), material textures (R8G8B8A8_SRGB, linear, REPEAT, no mips; a
// 1x1 white one where a material has none), the cel lookup
// (render/cel_lookup.hpp: R8G8B8A8_UNORM, nearest, clamp; rewritten in the
// frame's command buffer when celSteps changes), the per-draw uniform ring
// (host-visible) and one descriptor set per draw slot. Slots grow with the
// largest draw count seen (warm-up only); a steady-state frame writes
// memory and updates descriptors but creates no Vulkan object and does not
// touch the host heap.
//
// One frame in flight: the caller waits for each frame before the next
// prepare(), so rewriting the ring, the vertices and the descriptor sets is safe.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "postfx/error.hpp"
#include "render/render_types.hpp"
#include "render/vulkan/vk_context.hpp"
#include "render/scene_uniforms.hpp"
#include "render/vulkan/vk_resources.hpp"

namespace postfx::demo::vk {

class ScenePass;

class SceneData {
 public:
  static Result<std::unique_ptr<SceneData>> create(Context& ctx, VkDescriptorSetLayout setLayout);
  ~SceneData();
  SceneData(const SceneData&) = delete;
  SceneData& operator=(const SceneData&) = delete;

  // Validates and uploads `scene` (replacing the previous one; waits for the device first).
  Status setScene(const RenderScene& scene);
  // Checks `frame` against the scene, writes this frame's uniforms and
  // dynamic vertices, updates the descriptor sets, and records the cel
  // lookup's update into `cmd` when needed (outside any render pass).
  Status prepare(VkCommandBuffer cmd, const FrameDesc& frame, uint32_t width, uint32_t height);
  // Records the draws into the current render pass; returns their number.
  Result<uint32_t> record(VkCommandBuffer cmd, const FrameDesc& frame, ScenePass& pass);

 private:
  SceneData(Context& ctx, VkDescriptorSetLayout layout) : ctx_(ctx), setLayout_(layout) {}
  Status createFixed();
  Status ensureSlots(size_t draws);
  Status validate(const RenderScene& scene) const;
  Status validate(const FrameDesc& frame) const;
  void writeCelLookup(VkCommandBuffer cmd, uint32_t steps);

  struct Mesh {
    Buffer vertices;
    Buffer indices;
    uint32_t indexCount = 0;
    uint32_t vertexCount = 0;
    uint32_t material = 0;
    bool dynamic = false;
  };

  Context& ctx_;
  VkDescriptorSetLayout setLayout_;
  std::vector<Mesh> meshes_;
  std::vector<RenderMaterial> materials_;
  std::vector<Image> textures_;
  Image white_;
  Image cel_;
  Buffer celStaging_;
  uint32_t celSteps_ = 0;  // 0: never written
  VkSampler materialSampler_ = VK_NULL_HANDLE;
  VkSampler celSampler_ = VK_NULL_HANDLE;

  // Per draw slot: uniforms at slot * stride_, descriptor set sets_[slot].
  Buffer ring_;
  VkDeviceSize stride_ = 0;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> sets_;
  std::vector<VkDescriptorBufferInfo> bufferInfos_;  // scratch, sized with the slots
  std::vector<VkDescriptorImageInfo> imageInfos_;    // 3 per slot
  std::vector<VkWriteDescriptorSet> writes_;         // 4 per slot
};

}  // namespace postfx::demo::vk
