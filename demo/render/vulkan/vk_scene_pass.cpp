#include "render/vulkan/vk_scene_pass.hpp"

#include "render/scene_shaders.hpp"

namespace postfx::demo::vk {
namespace {

unsigned variantOf(const BufferSet& b) {
  return (b.depth ? 1u : 0u) | (b.normals ? 2u : 0u) | (b.velocity ? 4u : 0u) | (b.masks ? 8u : 0u);
}

// The set's buffers in attachment order (colour first).
std::vector<SceneBuffer> colourAttachments(const BufferSet& b) {
  std::vector<SceneBuffer> out{SceneBuffer::Color};
  if (b.depth) out.push_back(SceneBuffer::Depth);
  if (b.normals) out.push_back(SceneBuffer::Normals);
  if (b.velocity) out.push_back(SceneBuffer::Velocity);
  if (b.masks) out.push_back(SceneBuffer::Masks);
  return out;
}

Format formatOf(SceneBuffer b) {
  switch (b) {
    case SceneBuffer::Color: return kColorFormat;
    case SceneBuffer::Depth: return kDepthFormat;
    case SceneBuffer::Normals: return kNormalsFormat;
    case SceneBuffer::Velocity: return kVelocityFormat;
    case SceneBuffer::Masks: return kMasksFormat;
  }
  return kColorFormat;
}

}  // namespace

VkFormat vkFormatOf(Format f) {
  switch (f) {
    case Format::RGBA8_UNORM: return VK_FORMAT_R8G8B8A8_UNORM;
    case Format::RGBA8_SRGB: return VK_FORMAT_R8G8B8A8_SRGB;
    case Format::RGBA16F: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case Format::RGBA32F: return VK_FORMAT_R32G32B32A32_SFLOAT;
  }
  return VK_FORMAT_UNDEFINED;
}

Result<std::unique_ptr<ScenePass>> ScenePass::create(Context& ctx) {
  std::unique_ptr<ScenePass> p(new ScenePass(ctx));
  VkDescriptorSetLayoutBinding bindings[4] = {};
  bindings[0] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                 nullptr};
  for (uint32_t i = 1; i < 4; ++i)
    bindings[i] = {i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = 4;
  li.pBindings = bindings;
  DEMO_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &li, nullptr, &p->setLayout_), "the scene set layout");
  VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pl.setLayoutCount = 1;
  pl.pSetLayouts = &p->setLayout_;
  DEMO_VK_CHECK(vkCreatePipelineLayout(ctx.device, &pl, nullptr, &p->layout_), "the scene pipeline layout");
  return p;
}

ScenePass::~ScenePass() {
  VkDevice d = ctx_.device;
  destroyTargets();
  retired_.clear();
  for (auto& variant : pipelines_)
    for (VkPipeline pipe : variant)
      if (pipe) vkDestroyPipeline(d, pipe, nullptr);
  for (VkRenderPass rp : passes_)
    if (rp) vkDestroyRenderPass(d, rp, nullptr);
  if (layout_) vkDestroyPipelineLayout(d, layout_, nullptr);
  if (setLayout_) vkDestroyDescriptorSetLayout(d, setLayout_, nullptr);
}

Result<VkShaderModule> ScenePass::module(std::span<const uint32_t> spirv, const char* what) {
  VkShaderModuleCreateInfo mi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  mi.codeSize = spirv.size_bytes();
  mi.pCode = spirv.data();
  VkShaderModule m = VK_NULL_HANDLE;
  DEMO_VK_CHECK(vkCreateShaderModule(ctx_.device, &mi, nullptr, &m), what);
  return m;
}

Result<VkRenderPass> ScenePass::renderPass(const BufferSet& set) {
  VkRenderPass& rp = passes_[variantOf(set)];
  if (rp) return rp;
  const std::vector<SceneBuffer> colours = colourAttachments(set);
  std::vector<VkAttachmentDescription> atts;
  std::vector<VkAttachmentReference> refs;
  for (SceneBuffer b : colours) {
    VkAttachmentDescription a{};
    a.format = vkFormatOf(formatOf(b));
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;  // where postfx left it
    a.finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;    // what postfx expects
    refs.push_back({uint32_t(atts.size()), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    atts.push_back(a);
  }
  VkAttachmentDescription z{};
  z.format = kZBufferFormat;
  z.samples = VK_SAMPLE_COUNT_1_BIT;
  z.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  z.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  z.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  z.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  z.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  z.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  const VkAttachmentReference zref{uint32_t(atts.size()), VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  atts.push_back(z);

  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = uint32_t(refs.size());
  sub.pColorAttachments = refs.data();
  sub.pDepthStencilAttachment = &zref;
  VkSubpassDependency deps[2] = {};
  // Before: the previous frame's reads of these images (postfx's passes and
  // transfers, the host's blit) and its z-buffer writes.
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                         VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT |
                         VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].dstAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                          VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  // After: postfx samples the buffers, downloads copy them.
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;

  VkRenderPassCreateInfo ri{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  ri.attachmentCount = uint32_t(atts.size());
  ri.pAttachments = atts.data();
  ri.subpassCount = 1;
  ri.pSubpasses = &sub;
  ri.dependencyCount = 2;
  ri.pDependencies = deps;
  DEMO_VK_CHECK(vkCreateRenderPass(ctx_.device, &ri, nullptr, &rp), "the scene render pass");
  return rp;
}

void ScenePass::destroyTargets() {
  if (framebuffer_) vkDestroyFramebuffer(ctx_.device, framebuffer_, nullptr);
  framebuffer_ = VK_NULL_HANDLE;
  for (Image& img : images_)
    if (img) retired_.push_back(std::move(img));
  zbuffer_.reset();  // postfx never saw it
  width_ = height_ = 0;
}

Result<bool> ScenePass::ensureTargets(uint32_t width, uint32_t height, const BufferSet& set, RenderStats& stats) {
  if (!needsTargets(width, height, set)) return false;
  destroyTargets();
  stats.attachmentsLive = 0;
  auto rp = renderPass(set);
  if (!rp) return rp.error();
  const VkImageUsageFlags imported = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                     VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  std::vector<VkImageView> views;
  for (SceneBuffer b : colourAttachments(set)) {
    const std::string what = std::string("the scene's '") + toString(b) + "' attachment";
    auto img = Image::create(ctx_, width, height, vkFormatOf(formatOf(b)), imported, VK_IMAGE_ASPECT_COLOR_BIT,
                             what.c_str());
    if (!img) return img.error();
    images_[size_t(b)] = std::move(*img);
    views.push_back(images_[size_t(b)].view());
    ++stats.attachmentsCreated;
    ++stats.attachmentsLive;
  }
  auto z = Image::create(ctx_, width, height, kZBufferFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                         VK_IMAGE_ASPECT_DEPTH_BIT, "the scene's z-buffer");
  if (!z) return z.error();
  zbuffer_ = std::move(*z);
  views.push_back(zbuffer_.view());
  ++stats.attachmentsCreated;
  ++stats.attachmentsLive;

  // The imported images start in SHADER_READ_ONLY_OPTIMAL, as postfx (and the
  // render pass's initial layout) expects, before any frame uses them.
  POSTFX_TRY(ctx_.oneShot("the scene attachments' initial layout", [&](VkCommandBuffer cmd) {
    for (const Image& img : images_) {
      if (!img) continue;
      imageBarrier(cmd, img.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 0, VK_ACCESS_SHADER_READ_BIT,
                   VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
    }
  }));

  VkFramebufferCreateInfo fi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fi.renderPass = *rp;
  fi.attachmentCount = uint32_t(views.size());
  fi.pAttachments = views.data();
  fi.width = width;
  fi.height = height;
  fi.layers = 1;
  DEMO_VK_CHECK(vkCreateFramebuffer(ctx_.device, &fi, nullptr, &framebuffer_), "the scene framebuffer");
  set_ = set;
  width_ = width;
  height_ = height;
  clears_.assign(views.size(), VkClearValue{});  // every buffer but colour clears to 0
  clears_.back().depthStencil = {1.0f, 0};
  return true;
}

const Image* ScenePass::image(SceneBuffer b) const {
  const Image& img = images_[size_t(b)];
  return img ? &img : nullptr;
}

std::vector<std::string> ScenePass::attachmentNames() const {
  std::vector<std::string> names;
  for (SceneBuffer b : colourAttachments(set_)) names.emplace_back(toString(b));
  names.emplace_back("zbuffer");
  return names;
}

Result<VkPipeline> ScenePass::pipeline(bool doubleSided) {
  VkPipeline& cached = pipelines_[variantOf(set_)][doubleSided ? 1 : 0];
  if (cached) return cached;
  auto rp = renderPass(set_);
  if (!rp) return rp.error();
  auto vs = module(sceneVertexShader(set_), "a scene vertex shader variant");
  if (!vs) return vs.error();
  auto fs = module(sceneFragmentShader(set_), "a scene fragment shader variant");
  if (!fs) {
    vkDestroyShaderModule(ctx_.device, *vs, nullptr);
    return fs.error();
  }
  VkPipelineShaderStageCreateInfo stages[2] = {};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, *vs,
               "VSMain", nullptr};
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, *fs,
               "PSMain", nullptr};
  const VkVertexInputBindingDescription binding{0, sizeof(SceneVertex), VK_VERTEX_INPUT_RATE_VERTEX};
  // Location 1 (the previous position) only feeds velocity: the vertex
  // variant without velocity does not read it, so it is not bound there.
  const VkVertexInputAttributeDescription all[4] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(SceneVertex, position))},
      {2, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(SceneVertex, normal))},
      {3, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(SceneVertex, uv))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(SceneVertex, prevPosition))}};
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = 1;
  vi.pVertexBindingDescriptions = &binding;
  vi.vertexAttributeDescriptionCount = set_.velocity ? 4 : 3;
  vi.pVertexAttributeDescriptions = all;
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;  // see the header: glTF's CCW with the y-flipped proj
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = VK_TRUE;
  ds.depthWriteEnable = VK_TRUE;
  ds.depthCompareOp = VK_COMPARE_OP_LESS;
  const uint32_t colourCount = attachmentSlots(set_).colorCount;
  std::vector<VkPipelineColorBlendAttachmentState> blends(colourCount);
  for (auto& b : blends) {
    b = {};
    b.blendEnable = VK_FALSE;
    b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                       VK_COLOR_COMPONENT_A_BIT;
  }
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = colourCount;
  cb.pAttachments = blends.data();
  const VkDynamicState dyn[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dy.dynamicStateCount = 2;
  dy.pDynamicStates = dyn;
  VkGraphicsPipelineCreateInfo gi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  gi.stageCount = 2;
  gi.pStages = stages;
  gi.pVertexInputState = &vi;
  gi.pInputAssemblyState = &ia;
  gi.pViewportState = &vp;
  gi.pRasterizationState = &rs;
  gi.pMultisampleState = &ms;
  gi.pDepthStencilState = &ds;
  gi.pColorBlendState = &cb;
  gi.pDynamicState = &dy;
  gi.layout = layout_;
  gi.renderPass = *rp;
  gi.subpass = 0;
  const VkResult r = vkCreateGraphicsPipelines(ctx_.device, VK_NULL_HANDLE, 1, &gi, nullptr, &cached);
  vkDestroyShaderModule(ctx_.device, *vs, nullptr);
  vkDestroyShaderModule(ctx_.device, *fs, nullptr);
  if (r != VK_SUCCESS) {
    cached = VK_NULL_HANDLE;
    return vkFailure("vkCreateGraphicsPipelines", "a scene pipeline variant", r);
  }
  return cached;
}

void ScenePass::begin(VkCommandBuffer cmd, const glm::vec4& sky) {
  clears_[0].color = {{sky.r, sky.g, sky.b, sky.a}};
  VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  bi.renderPass = passes_[variantOf(set_)];
  bi.framebuffer = framebuffer_;
  bi.renderArea = {{0, 0}, {width_, height_}};
  bi.clearValueCount = uint32_t(clears_.size());
  bi.pClearValues = clears_.data();
  vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
  const VkViewport viewport{0.0f, 0.0f, float(width_), float(height_), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, {width_, height_}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void ScenePass::end(VkCommandBuffer cmd) { vkCmdEndRenderPass(cmd); }

}  // namespace postfx::demo::vk
