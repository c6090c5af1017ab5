// Pipelines: the render pass per target format (shared by every pipeline of
// that format), descriptor-set layout following the binding convention,
// pipeline layout, shader modules and the graphics pipeline of a PipelineDesc.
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

Result<VkShaderModule> makeModule(VkDevice device, const VkAllocationCallbacks* allocator, std::span<const uint32_t> words,
                                  const std::string& what) {
  VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  ci.codeSize = words.size() * sizeof(uint32_t);
  ci.pCode = words.data();
  VkShaderModule m = VK_NULL_HANDLE;
  if (VkResult r = vkCreateShaderModule(device, &ci, allocator, &m); r != VK_SUCCESS) {
    return vkFailure("vkCreateShaderModule", what, r);
  }
  return m;
}

}  // namespace

Result<VkRenderPass> State::renderPassFor(Format f) {
  VkRenderPass& rp = renderPasses[formatIndex(f)];
  if (rp != VK_NULL_HANDLE) return rp;
  VkAttachmentDescription att{};
  att.format = toVkFormat(f);
  att.samples = VK_SAMPLE_COUNT_1_BIT;
  att.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // a pass covers the whole target
  att.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;  // old contents are discarded anyway
  att.finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &ref;
  // In: earlier reads (WAR) and writes (WAW) of the target by passes, uploads
  // and the host's work on the queue finish before this pass writes it; earlier
  // writes of the inputs become visible to this pass's fragment shader.
  // Out: this pass's writes become visible to later sampling, passes,
  // transfers (download/upload) and to the host's later work on the queue.
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                         VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                         VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                          VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  VkRenderPassCreateInfo ci{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  ci.attachmentCount = 1;
  ci.pAttachments = &att;
  ci.subpassCount = 1;
  ci.pSubpasses = &sub;
  ci.dependencyCount = 2;
  ci.pDependencies = deps;
  if (VkResult r = vkCreateRenderPass(device, &ci, allocator, &rp); r != VK_SUCCESS) {
    rp = VK_NULL_HANDLE;
    return vkFailure("vkCreateRenderPass", std::string("render pass for ") + std::string(toString(f)), r);
  }
  return rp;
}

}  // namespace detail

using detail::PipelineRec;

Result<PipelineHandle> VulkanDevice::createPipeline(const PipelineDesc& desc) {
  detail::State& s = *s_;
  POSTFX_TRY(s.usable("createPipeline"));
  const PipelineHandle handle{s.nextPipelineId};
  const std::string name =
      desc.debugName.empty() ? "pipeline #" + std::to_string(handle.id) : desc.debugName;
  POSTFX_TRY(checkPipelineDesc(
      desc, {std::min(kMaxPassTextures, s.props.limits.maxPerStageDescriptorSamplers), s.props.limits.maxUniformBufferRange},
      name));
  POSTFX_TRY(detail::checkFeatures(s.formatFeatures[detail::formatIndex(desc.targetFormat)],
                                   detail::kTextureFeatures, desc.targetFormat,
                                   "createPipeline '" + name + "'"));
  auto renderPass = s.renderPassFor(desc.targetFormat);
  if (!renderPass) return renderPass.error();

  PipelineRec p;
  p.textureCount = desc.textureCount;
  p.uniformBytes = desc.uniformBytes;
  p.targetFormat = desc.targetFormat;
  p.debugName = name;
  p.renderPass = *renderPass;
  detail::Garbage partial;  // what to destroy if a later step fails
  auto fail = [&](Error e) -> Result<PipelineHandle> {
    s.release(partial);
    return e;
  };

  VkDescriptorSetLayoutBinding bindings[detail::kMaxPassTextures + 1]{};
  uint32_t count = 0;
  if (desc.uniformBytes > 0) {
    bindings[count++] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  }
  for (uint32_t i = 0; i < desc.textureCount; ++i) {
    bindings[count++] = {1 + i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                         VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  }
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = count;
  li.pBindings = bindings;
  if (VkResult r = vkCreateDescriptorSetLayout(s.device, &li, s.allocator, &partial.setLayout); r != VK_SUCCESS) {
    partial.setLayout = VK_NULL_HANDLE;
    return fail(detail::vkFailure("vkCreateDescriptorSetLayout", name, r));
  }
  VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pli.setLayoutCount = 1;
  pli.pSetLayouts = &partial.setLayout;
  if (VkResult r = vkCreatePipelineLayout(s.device, &pli, s.allocator, &partial.layout); r != VK_SUCCESS) {
    partial.layout = VK_NULL_HANDLE;
    return fail(detail::vkFailure("vkCreatePipelineLayout", name, r));
  }

  auto vs = detail::makeModule(s.device, s.allocator, desc.vertexSpirv, name + " (vertex)");
  if (!vs) return fail(vs.error());
  auto fs = detail::makeModule(s.device, s.allocator, desc.fragmentSpirv, name + " (fragment)");
  if (!fs) {
    vkDestroyShaderModule(s.device, *vs, s.allocator);
    return fail(fs.error());
  }
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0].sType = stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = *vs;
  stages[0].pName = desc.vertexEntry.c_str();
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = *fs;
  stages[1].pName = desc.fragmentEntry.c_str();

  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineColorBlendAttachmentState blendAtt{};
  blendAtt.blendEnable = VK_FALSE;
  blendAtt.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                            VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &blendAtt;
  const VkDynamicState dynamicStates[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamicStates;

  VkGraphicsPipelineCreateInfo gi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  gi.stageCount = 2;
  gi.pStages = stages;
  gi.pVertexInputState = &vertexInput;
  gi.pInputAssemblyState = &assembly;
  gi.pViewportState = &viewport;
  gi.pRasterizationState = &raster;
  gi.pMultisampleState = &multisample;
  gi.pColorBlendState = &blend;
  gi.pDynamicState = &dynamic;
  gi.layout = partial.layout;
  gi.renderPass = p.renderPass;
  gi.subpass = 0;
  const VkResult r =
      vkCreateGraphicsPipelines(s.device, VK_NULL_HANDLE, 1, &gi, s.allocator, &partial.pipeline);
  vkDestroyShaderModule(s.device, *vs, s.allocator);
  vkDestroyShaderModule(s.device, *fs, s.allocator);
  if (r != VK_SUCCESS) {
    partial.pipeline = VK_NULL_HANDLE;
    return fail(detail::vkFailure("vkCreateGraphicsPipelines", name, r));
  }
  p.setLayout = partial.setLayout;
  p.layout = partial.layout;
  p.pipeline = partial.pipeline;
  s.nameObject(VK_OBJECT_TYPE_PIPELINE, detail::handleBits(p.pipeline), name);
  s.nameObject(VK_OBJECT_TYPE_PIPELINE_LAYOUT, detail::handleBits(p.layout), name);
  s.pipelines.emplace(handle.id, std::move(p));
  ++s.nextPipelineId;
  return handle;
}

void VulkanDevice::destroyPipeline(PipelineHandle pipeline) {
  detail::State& s = *s_;
  auto it = s.pipelines.find(pipeline.id);
  if (it == s.pipelines.end()) return;
  detail::Garbage g;
  g.pipeline = it->second.pipeline;
  g.layout = it->second.layout;
  g.setLayout = it->second.setLayout;
  s.pipelines.erase(it);
  s.retire(g);  // deferred while recorded work may use it
}

}  // namespace postfx::vulkan
