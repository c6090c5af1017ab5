// Passes: draw() validation and recording (into postfx's command buffer or,
// inside a host frame, the host's), the per-slot uniform rings and
// descriptor pools, and their reset. Nothing on the success path
// of draw() allocates on the host heap once warm-up has sized the ring and
// the pools (fixed-size arrays on the stack, map look-ups only).
#include <algorithm>
#include <cstring>
#include <string>

#include "postfx/device_checks.hpp"
#include "postfx/vulkan/vulkan_device.hpp"
#include "vulkan_result.hpp"
#include "vulkan_state.hpp"

namespace postfx::vulkan {
namespace detail {
namespace {

VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return a <= 1 ? v : (v + a - 1) / a * a; }


}  // namespace

Result<VkDeviceSize> State::allocateUniforms(std::span<const uint8_t> bytes) {
  FrameSlot& f = slot();
  const VkDeviceSize align = std::max<VkDeviceSize>(props.limits.minUniformBufferOffsetAlignment, 16);
  VkDeviceSize offset = alignUp(f.uniformOffset, align);
  if (offset + bytes.size() > f.uniforms.size) {
    // Warm-up only: the old ring may be referenced by recorded work, so it is
    // retired until that work completes; the new one is twice as large.
    VkDeviceSize size = std::max<VkDeviceSize>(f.uniforms.size * 2, 64 * 1024);
    while (size < alignUp(bytes.size(), align)) size *= 2;
    auto nb = createHostBuffer(device, allocator, memProps, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, false,
                               "uniform ring buffer");
    if (!nb) return nb.error();
    if (f.uniforms.buffer != VK_NULL_HANDLE) {
      Garbage g;
      g.buffer = f.uniforms;
      retire(g);
    }
    f.uniforms = *nb;
    offset = 0;
  }
  std::memcpy(static_cast<uint8_t*>(f.uniforms.mapped) + offset, bytes.data(), bytes.size());
  f.uniformOffset = offset + bytes.size();
  return offset;
}

Result<VkDescriptorSet> State::allocateDescriptorSet(const PipelineRec& p) {
  std::vector<DescriptorPoolRec>& descriptorPools = slot().descriptorPools;
  size_t& descriptorPoolIndex = slot().descriptorPoolIndex;
  const uint32_t ubos = p.uniformBytes > 0 ? 1u : 0u;
  while (descriptorPoolIndex < descriptorPools.size()) {
    const DescriptorPoolRec& d = descriptorPools[descriptorPoolIndex];
    if (d.setsLeft >= 1 && d.uniformsLeft >= ubos && d.samplersLeft >= p.textureCount) break;
    ++descriptorPoolIndex;
  }
  if (descriptorPoolIndex == descriptorPools.size()) {  // warm-up only
    const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kPoolUniforms},
                                           {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kPoolSamplers}};
    VkDescriptorPoolCreateInfo ci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    ci.maxSets = kPoolSets;
    ci.poolSizeCount = 2;
    ci.pPoolSizes = sizes;
    DescriptorPoolRec d{VK_NULL_HANDLE, kPoolSets, kPoolUniforms, kPoolSamplers};
    if (VkResult r = vkCreateDescriptorPool(device, &ci, allocator, &d.pool); r != VK_SUCCESS) {
      return vkFailure("vkCreateDescriptorPool", p.debugName, r);
    }
    descriptorPools.push_back(d);
  }
  DescriptorPoolRec& d = descriptorPools[descriptorPoolIndex];
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = d.pool;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &p.setLayout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  if (VkResult r = vkAllocateDescriptorSets(device, &ai, &set); r != VK_SUCCESS) {
    return vkFailure("vkAllocateDescriptorSets", p.debugName, r);
  }
  d.setsLeft -= 1;
  d.uniformsLeft -= ubos;
  d.samplersLeft -= p.textureCount;
  return set;
}

void State::resetSlot(FrameSlot& f) {
  for (DescriptorPoolRec& d : f.descriptorPools) {
    if (d.setsLeft == kPoolSets) continue;
    vkResetDescriptorPool(device, d.pool, 0);
    d.setsLeft = kPoolSets;
    d.uniformsLeft = kPoolUniforms;
    d.samplersLeft = kPoolSamplers;
  }
  f.descriptorPoolIndex = 0;
  f.uniformOffset = 0;
}

}  // namespace detail

using detail::PipelineRec;
using detail::TextureRec;

Status VulkanDevice::draw(const PassDesc& pass) {
  detail::State& s = *s_;
  POSTFX_TRY(s.usable("draw"));
  auto pit = s.pipelines.find(pass.pipeline.id);
  if (pit == s.pipelines.end()) return checkDrawPipeline(pass, nullptr);
  const PipelineRec& p = pit->second;
  const PipelineShape shape{p.debugName, p.textureCount, p.uniformBytes, p.targetFormat};
  auto tit = s.textures.find(pass.target.id);
  POSTFX_TRY(checkDrawTarget(pass, shape, tit == s.textures.end() ? nullptr : &tit->second.desc));
  TextureRec& target = tit->second;
  VkDescriptorImageInfo images[kMaxPassTextures];
  for (size_t i = 0; i < pass.inputs.size(); ++i) {
    const PassInput& in = pass.inputs[i];
    const TextureRec* t = s.findTexture(in.texture);
    POSTFX_TRY(checkDrawInput(pass, shape, i, t != nullptr));
    constexpr VkFormatFeatureFlags kLinear = VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    const VkFormatFeatureFlags have = s.formatFeatures[detail::formatIndex(t->desc.format)];
    if (in.filter == Filter::Linear && (have & kLinear) == 0) {  // build the message only on failure
      return detail::checkFeatures(have, kLinear, t->desc.format,
                                   "draw '" + p.debugName + "' input " + std::to_string(i) + " (Linear)")
          .error();
    }
    images[i] = {s.samplers[static_cast<size_t>(in.filter)], t->view,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  }

  auto recorded = s.recordingBuffer();
  if (!recorded) return recorded.error();
  const VkCommandBuffer cb = *recorded;
  POSTFX_TRY(s.ensureFramebuffer(target, p.renderPass));
  VkDescriptorSet set = VK_NULL_HANDLE;
  if (p.uniformBytes > 0 || p.textureCount > 0) {
    VkDeviceSize uniformOffset = 0;
    if (p.uniformBytes > 0) {
      auto off = s.allocateUniforms(pass.uniforms);
      if (!off) return off.error();
      uniformOffset = *off;
    }
    auto allocated = s.allocateDescriptorSet(p);
    if (!allocated) return allocated.error();
    set = *allocated;
    const VkDescriptorBufferInfo ubo{s.slot().uniforms.buffer, uniformOffset, p.uniformBytes};
    VkWriteDescriptorSet writes[detail::kMaxPassTextures + 1];
    uint32_t n = 0;
    auto write = [&](uint32_t binding, VkDescriptorType type) -> VkWriteDescriptorSet& {
      VkWriteDescriptorSet& w = writes[n++];
      w = VkWriteDescriptorSet{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      w.dstSet = set;
      w.dstBinding = binding;
      w.descriptorCount = 1;
      w.descriptorType = type;
      return w;
    };
    if (p.uniformBytes > 0) write(0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER).pBufferInfo = &ubo;
    for (uint32_t i = 0; i < p.textureCount; ++i) {
      write(1 + i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER).pImageInfo = &images[i];
    }
    vkUpdateDescriptorSets(s.device, n, writes, 0, nullptr);
  }

  VkRenderPassBeginInfo rb{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  rb.renderPass = p.renderPass;
  rb.framebuffer = target.framebuffer;
  rb.renderArea = {{0, 0}, {target.desc.width, target.desc.height}};
  vkCmdBeginRenderPass(cb, &rb, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
  const VkViewport vp{0.0f, 0.0f, static_cast<float>(target.desc.width),
                      static_cast<float>(target.desc.height), 0.0f, 1.0f};
  vkCmdSetViewport(cb, 0, 1, &vp);
  vkCmdSetScissor(cb, 0, 1, &rb.renderArea);
  if (set != VK_NULL_HANDLE) {
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout, 0, 1, &set, 0, nullptr);
  }
  vkCmdDraw(cb, 3, 1, 0, 0);
  vkCmdEndRenderPass(cb);
  return okStatus();
}

}  // namespace postfx::vulkan
