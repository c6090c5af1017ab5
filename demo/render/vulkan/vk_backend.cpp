// The Vulkan DemoBackend: the demo as a postfx host. Per frame (one frame in
// flight, HostContext::framesInFlight = 1, the demo waits for each frame):
//   1. (re)create the scene attachments when the size or the buffer set
//      changed (the old postfx imports are destroyed first, the new images
//      imported), never otherwise;
//   2. record into the demo's command buffer: the cel lookup update (when
//      its step count changed), the scene pass, then postfx's host frame
//      (beginFrame(cmd); chain.apply(...); endFrame()), then, windowed, the
//      blit of the chain's output into the acquired swapchain image;
//   3. submit with a fence and wait (windowed: wait on the acquire semaphore,
//      signal the present semaphore, present).
// readOutput/readBuffer use postfx's download() outside the frame (postfx
// submits and waits for its own copy).
#include <vulkan/vulkan.h>

#include <array>
#include <cmath>
#include <cstring>

#include "postfx/color.hpp"
#include "postfx/vulkan/vulkan_device.hpp"
#include "render/demo_backend.hpp"
#include "render/vulkan/vk_context.hpp"
#include "render/vulkan/vk_scene_data.hpp"
#include "render/vulkan/vk_scene_pass.hpp"
#include "render/vulkan/vk_swapchain.hpp"

namespace postfx::demo {
namespace {

using vk::vkFailure;

// One value clamped to [0, 1] (NaN -> 0) to 8 bits, round to nearest.
uint8_t toByte(double v) {
  if (!(v > 0.0)) return 0;
  if (v >= 1.0) return 255;
  return uint8_t(std::floor(v * 255.0 + 0.5));
}

// Texel `i` of `bytes` in `format` as 4 floats (fp16 widened, UNORM / 255).
void texel(const uint8_t* bytes, size_t i, Format format, float out[4]) {
  switch (format) {
    case Format::RGBA32F: std::memcpy(out, bytes + i * 16, 16); return;
    case Format::RGBA16F:
      for (int c = 0; c < 4; ++c) {
        uint16_t h;
        std::memcpy(&h, bytes + i * 8 + c * 2, 2);
        out[c] = halfToFloat(h);
      }
      return;
    case Format::RGBA8_UNORM:
    case Format::RGBA8_SRGB:
      for (int c = 0; c < 4; ++c) out[c] = float(bytes[i * 4 + c]) / 255.0f;
      return;
  }
}

class VulkanBackend final : public DemoBackend {
 public:
  ~VulkanBackend() override {
    if (ctx_ && ctx_->device) vkDeviceWaitIdle(ctx_->device);
    if (device_) {
      for (TextureHandle& t : imports_)
        if (t) device_->destroyTexture(t);
    }
    device_.reset();  // postfx's objects (and its views of the imports) first
    swapchain_.reset();
    data_.reset();
    pass_.reset();
    if (fence_) vkDestroyFence(ctx_->device, fence_, nullptr);
    if (cmd_) vkFreeCommandBuffers(ctx_->device, ctx_->pool, 1, &cmd_);
  }

  Status init(const BackendOptions& options) {
    auto ctx = vk::Context::create({options.validation, options.window});
    if (!ctx) return ctx.error();
    ctx_ = std::move(*ctx);
    vulkan::HostContext host{ctx_->instance, ctx_->physical, ctx_->device, ctx_->queue, ctx_->queueFamily};
    host.framesInFlight = 1;  // the demo waits for every frame
    auto device = vulkan::createDevice(host);
    if (!device) return device.error();
    device_ = std::move(*device);
    auto pass = vk::ScenePass::create(*ctx_);
    if (!pass) return pass.error();
    pass_ = std::move(*pass);
    auto data = vk::SceneData::create(*ctx_, pass_->setLayout());
    if (!data) return data.error();
    data_ = std::move(*data);
    if (options.window) {
      auto swapchain = vk::Swapchain::create(*ctx_, options.window);
      if (!swapchain) return swapchain.error();
      swapchain_ = std::move(*swapchain);
    }
    VkCommandBufferAllocateInfo ca{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ca.commandPool = ctx_->pool;
    ca.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ca.commandBufferCount = 1;
    DEMO_VK_CHECK(vkAllocateCommandBuffers(ctx_->device, &ca, &cmd_), "the frame command buffer");
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    DEMO_VK_CHECK(vkCreateFence(ctx_->device, &fi, nullptr, &fence_), "the frame fence");
    return okStatus();
  }

  const char* name() const override { return "vulkan"; }
  postfx::Device& device() override { return *device_; }
  Status setScene(const RenderScene& scene) override { return data_->setScene(scene); }
  const RenderStats& stats() const override { return stats_; }
  bool windowed() const override { return swapchain_ != nullptr; }

  std::vector<std::string> debugMessages() const override {
    std::vector<std::string> all = ctx_->messages();
    const auto& own = device_->debugMessages();
    all.insert(all.end(), own.begin(), own.end());
    return all;
  }

  Result<FrameResult> frame(const FrameDesc& frame, const BufferSet& buffers, uint32_t width, uint32_t height,
                            Chain& chain, double time, double dt) override {
    if (width == 0 || height == 0) {
      return makeError(ErrorCode::InvalidArgument, "vulkan backend: frame: size " + std::to_string(width) + "x" +
                                                       std::to_string(height) + " is empty");
    }
    rendered_ = false;
    POSTFX_TRY(ensureTargets(width, height, buffers));
    DEMO_VK_CHECK(vkResetCommandBuffer(cmd_, 0), "the frame command buffer");
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    DEMO_VK_CHECK(vkBeginCommandBuffer(cmd_, &bi), "the frame command buffer");
    POSTFX_TRY(data_->prepare(cmd_, frame, width, height));
    pass_->begin(cmd_, frame.sky);
    auto drawn = data_->record(cmd_, frame, *pass_);
    pass_->end(cmd_);
    if (!drawn) return drawn.error();

    POSTFX_TRY(device_->beginFrame(cmd_));
    pass_->releaseRetired();  // postfx has released its views of replaced imports
    using B = SceneBuffer;
    auto out = chain.apply(FrameInputs{imports_[size_t(B::Color)], time, dt, imports_[size_t(B::Depth)],
                                       imports_[size_t(B::Normals)], imports_[size_t(B::Velocity)],
                                       imports_[size_t(B::Masks)]});
    POSTFX_TRY(device_->endFrame());
    if (!out) return out.error();
    auto desc = device_->describe(*out);
    if (!desc) return desc.error();

    bool present = false;
    if (swapchain_) {
      auto acquired = swapchain_->acquire();
      if (!acquired) return acquired.error();
      present = *acquired;
      if (present) {
        auto image = device_->nativeImage(*out);
        if (!image) return image.error();
        swapchain_->recordBlit(cmd_, *image, desc->width, desc->height);
      }
    }
    DEMO_VK_CHECK(vkEndCommandBuffer(cmd_), "the frame command buffer");
    POSTFX_TRY(submitAndWait(present));
    if (present) POSTFX_TRY(swapchain_->present());

    stats_.scenePasses = 1;
    stats_.drawCalls = *drawn;
    rendered_ = true;
    return FrameResult{*out, desc->format};
  }

  Status readOutput(const FrameResult& result, std::vector<uint8_t>& rgba8) override {
    auto desc = device_->describe(result.output);
    if (!desc) return desc.error();
    POSTFX_TRY(download(result.output, *desc));
    const size_t n = size_t(desc->width) * desc->height;
    rgba8.resize(n * 4);
    if (desc->format == Format::RGBA8_SRGB) {  // stored sRGB-encoded already
      std::memcpy(rgba8.data(), scratch_.data(), n * 4);
      return okStatus();
    }
    // Linear values (float, or UNORM holding linear values): the exact sRGB
    // curve on r, g, b; alpha stays linear (as an sRGB format stores it).
    for (size_t i = 0; i < n; ++i) {
      float v[4];
      texel(scratch_.data(), i, desc->format, v);
      for (int c = 0; c < 3; ++c) {
        const double x = v[c] > 0.0f ? std::fmin(double(v[c]), 1.0) : 0.0;
        rgba8[i * 4 + c] = toByte(linearToSrgb(x));
      }
      rgba8[i * 4 + 3] = toByte(double(v[3]));
    }
    return okStatus();
  }

  Status readBuffer(SceneBuffer which, std::vector<float>& rgba) override {
    const TextureHandle t = imports_[size_t(which)];
    if (!rendered_ || !t) {
      return makeError(ErrorCode::InvalidArgument, std::string("vulkan backend: readBuffer: the last frame did not "
                                                               "render the '") + toString(which) + "' buffer");
    }
    auto desc = device_->describe(t);
    if (!desc) return desc.error();
    POSTFX_TRY(download(t, *desc));
    const size_t n = size_t(desc->width) * desc->height;
    rgba.resize(n * 4);
    for (size_t i = 0; i < n; ++i) texel(scratch_.data(), i, desc->format, &rgba[i * 4]);
    return okStatus();
  }

 private:
  Status ensureTargets(uint32_t width, uint32_t height, const BufferSet& buffers) {
    if (!pass_->needsTargets(width, height, buffers)) return okStatus();
    for (TextureHandle& t : imports_) {  // postfx forgets the old images first
      if (t) device_->destroyTexture(t);
      t = {};
    }
    auto created = pass_->ensureTargets(width, height, buffers, stats_);
    if (!created) return created.error();
    for (uint32_t b = 0; b < vk::kSceneBufferCount; ++b) {
      const vk::Image* img = pass_->image(SceneBuffer(b));
      if (!img) continue;
      auto imported = device_->importImage({img->handle(), img->format(), width, height});
      if (!imported) return imported.error();
      imports_[b] = *imported;
    }
    stats_.attachments = pass_->attachmentNames();
    return okStatus();
  }

  Status submitAndWait(bool present) {
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd_;
    const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    VkSemaphore wait = VK_NULL_HANDLE, signal = VK_NULL_HANDLE;
    if (present) {
      wait = swapchain_->acquiredSemaphore();
      signal = swapchain_->renderedSemaphore();
      si.waitSemaphoreCount = 1;
      si.pWaitSemaphores = &wait;
      si.pWaitDstStageMask = &waitStage;
      si.signalSemaphoreCount = 1;
      si.pSignalSemaphores = &signal;
    }
    DEMO_VK_CHECK(vkQueueSubmit(ctx_->queue, 1, &si, fence_), "the frame");
    DEMO_VK_CHECK(vkWaitForFences(ctx_->device, 1, &fence_, VK_TRUE, UINT64_MAX), "the frame");
    DEMO_VK_CHECK(vkResetFences(ctx_->device, 1, &fence_), "the frame fence");
    return okStatus();
  }

  Status download(TextureHandle t, const TextureDesc& desc) {
    scratch_.resize(size_t(desc.width) * desc.height * bytesPerPixel(desc.format));
    return device_->download(t, scratch_);
  }

  std::unique_ptr<vk::Context> ctx_;
  std::unique_ptr<vulkan::VulkanDevice> device_;
  std::unique_ptr<vk::ScenePass> pass_;
  std::unique_ptr<vk::SceneData> data_;
  std::unique_ptr<vk::Swapchain> swapchain_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  std::array<TextureHandle, vk::kSceneBufferCount> imports_{};  // by SceneBuffer
  RenderStats stats_;
  bool rendered_ = false;
  std::vector<uint8_t> scratch_;  // download bytes, grows only
};

}  // namespace

Result<std::unique_ptr<DemoBackend>> createVulkanBackend(const BackendOptions& options) {
  auto backend = std::make_unique<VulkanBackend>();
  POSTFX_TRY(backend->init(options));
  return std::unique_ptr<DemoBackend>(std::move(backend));
}

}  // namespace postfx::demo
