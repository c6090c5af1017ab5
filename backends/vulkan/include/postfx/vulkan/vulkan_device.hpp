// postfx::vulkan — the Vulkan implementation of postfx::Device.
//
// What this backend supports and promises (checklist):
// [x] Vulkan 1.1 core only: classic VkRenderPass + VkFramebuffer (no dynamic
//     rendering), no push constants, no device extensions, no device features.
// [x] Two modes. Headless (createHeadlessDevice): postfx creates and destroys
//     the instance, debug messenger, device and queue. Host (createDevice): the
//     host's instance/physical device/device/queue are borrowed and never
//     destroyed; postfx creates and destroys only its own command pool, command
//     buffer, fence, samplers, render passes, pipelines, descriptor pools,
//     buffers, textures, image views and framebuffers.
// [x] Formats: RGBA8_UNORM -> R8G8B8A8_UNORM, RGBA8_SRGB -> R8G8B8A8_SRGB
//     (decoded on sample, encoded on write by the hardware), RGBA16F ->
//     R16G16B16A16_SFLOAT, RGBA32F -> R32G32B32A32_SFLOAT. Formats without
//     optimal-tiling SAMPLED + COLOR_ATTACHMENT + TRANSFER_SRC/DST (and
//     SAMPLED_IMAGE_FILTER_LINEAR when a Linear input is bound) -> Unsupported.
// [x] Textures: 2D, one mip, optimal tiling, device-local memory (one
//     allocation per texture), usage SAMPLED | COLOR_ATTACHMENT | TRANSFER_SRC
//     | TRANSFER_DST. Contents are undefined until uploaded or drawn.
// [x] Layout contract: between postfx calls EVERY texture, created or imported,
//     is in VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL. postfx expects imported
//     images in that layout whenever the host calls into postfx and leaves them
//     in it. After submit() returns, postfx's work has completed (fence waited).
// [x] Memory rows: top row first = Vulkan's natural order (row 0 = y 0); no
//     flipping anywhere (upload, download, draw).
// [x] Binding convention: set 0, binding 0 = uniform buffer (only if
//     uniformBytes > 0), bindings 1..textureCount = combined image samplers
//     (textureCount <= 16), fragment stage. Samplers: nearest / linear,
//     CLAMP_TO_EDGE, no mips.
// [x] draw(): a render pass with loadOp DONT_CARE (the pass covers the whole
//     target), storeOp STORE, 3 vertices, no vertex input, no blending, no
//     depth; viewport/scissor dynamic = the full target.
// [x] submit(): outside a host frame postfx ends its own command buffer,
//     submits it to the queue with a fence and waits. In host mode the queue
//     is shared: the host must not use it from another thread during a
//     postfx call (Vulkan's external synchronization rule).
// [x] Host frames (host mode): between beginFrame(cmd) and endFrame(),
//     draw() records into the host's command buffer and submit() records
//     nothing more; the host submits `cmd` with its own semaphores/fences.
//     Contract: `cmd` is recording, outside a render pass; imported images
//     are in SHADER_READ_ONLY_OPTIMAL at that point of `cmd` with the host's
//     writes made visible (a barrier the host records); and when the host
//     calls beginFrame, the frame it began HostContext::framesInFlight frames
//     earlier has completed on the GPU (the usual frames-in-flight loop,
//     which waits on that frame's fence). Per-frame resources (uniform ring,
//     descriptor sets) rotate through framesInFlight slots; objects destroyed
//     while a frame may use them are released framesInFlight frames later.
//     Inside a frame upload() submits at once through postfx's own command
//     buffer (it runs before the frame's work), download() is refused (the
//     frame's draws have not run), and readsBackWithinFrame() is false, so a
//     chain's repeated passes run their bound without checking.
// [x] upload()/download() record into the same command buffer as pending
//     draws (so they are ordered with them) and then submit and wait.
// [x] Destroying a texture or pipeline that recorded-but-unsubmitted work uses
//     is safe: its Vulkan objects are DEFERRED and released after the next
//     submission completes (submit(), upload(), download() or destruction).
// [x] Steady state: once textures/pipelines exist and one frame has run,
//     draw()+submit() do not allocate on the host heap (the uniform ring,
//     descriptor pools and release lists only grow during warm-up).
// [x] Errors: every fallible call returns Result/Status naming what failed
//     (e.g. "vkCreateGraphicsPipelines failed for 'sepia.main':
//     VK_ERROR_OUT_OF_HOST_MEMORY"); nothing throws or aborts. A failed call
//     leaves nothing behind: the objects it had created are destroyed (or,
//     while submitted work may still use them, released once it completed),
//     and the device stays usable.
// [x] Host memory: HeadlessOptions/HostContext::allocator (the host's
//     VkAllocationCallbacks) is passed to every vkCreate*/vkAllocateMemory/
//     vkFree*/vkDestroy* call postfx makes for its objects (fence, samplers, render passes, pipelines and their layouts, shader
//     modules, descriptor pools, buffers, images, views, framebuffers, memory).
//     The command pool (whose allocator also serves command recording, in
//     vkCmd* calls that cannot return an error) and, in headless mode, the
//     instance and device use the driver's own allocator: a device allocator that fails reaches the driver's internal
//     allocations, whose failure not every driver survives (lavapipe 22
//     dereferences a failed pipeline-layout allocation). What the driver
//     allocates through the callbacks is up to it. An allocation they refuse
//     surfaces as an error value naming VK_ERROR_OUT_OF_HOST_MEMORY; once
//     every chain is destroyed and the device has submitted, only the
//     device's own objects remain allocated, and none once it is destroyed.
// [x] Bounded waits: every fence wait gives up after fenceTimeoutNs
//     (kDefaultFenceTimeoutNs, 20 s, unless set) with a BackendError naming
//     VK_TIMEOUT. The work may still be running: its objects stay alive and
//     the next call waits for it again (recovering when it completed).
// [x] Device loss: a VK_ERROR_DEVICE_LOST from any call returns a DeviceLost
//     error, and from then on every call that would use the device (create,
//     upload, download, draw, submit, beginFrame) returns DeviceLost naming
//     the call that lost it; destroy*, describe and destruction still work.
//     There is no recovery: the host destroys the chains and the device.
// [ ] Not done: multiple queues, async compute, MSAA, mip maps, semaphores
//     owned by postfx, thread safety (one device = one thread at a time),
//     memory sub-allocation.
// No global or static mutable state: several devices may coexist.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "postfx/device.hpp"
#include "postfx/export.hpp"

namespace postfx::vulkan {

// How long postfx waits for its own submission before it returns VK_TIMEOUT.
inline constexpr uint64_t kDefaultFenceTimeoutNs = 20'000'000'000ull;

struct HeadlessOptions {
  // Require VK_LAYER_KHRONOS_validation; creation fails with an Unsupported
  // error naming the layer when it is not installed.
  bool validation = true;
  // Optional: pick the first physical device whose name contains this.
  std::string deviceNameSubstring;
  // Optional host allocation callbacks (must outlive the device).
  const VkAllocationCallbacks* allocator = nullptr;
  uint64_t fenceTimeoutNs = kDefaultFenceTimeoutNs;
};

// Objects the host already created; postfx never destroys them. The device
// must support Vulkan 1.1; queueFamilyIndex must name a graphics family and
// queue must come from it.
struct HostContext {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamilyIndex = 0;
  // Host frames (beginFrame) the host may have in flight at once, 1..16.
  uint32_t framesInFlight = 2;
  // Optional: the callbacks postfx passes to the Vulkan objects it creates
  // (usually the host's own; must outlive the device).
  const VkAllocationCallbacks* allocator = nullptr;
  uint64_t fenceTimeoutNs = kDefaultFenceTimeoutNs;
};

// An image the host owns. Contract: it is in
// VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL whenever the host hands control to
// postfx (draw/upload/download/submit) and postfx leaves it in that layout; it
// is 2D, one mip, one layer, single-sampled, with usage including SAMPLED |
// COLOR_ATTACHMENT | TRANSFER_SRC | TRANSFER_DST, and its format is one of the
// four above. Host writes to it must be complete and visible to fragment
// shaders before the host calls into postfx (as for any sampled image).
struct ImportedImage {
  VkImage image = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0;
  uint32_t height = 0;
};

namespace detail {
struct State;
}

class VulkanDevice;
POSTFX_VULKAN_API Result<std::unique_ptr<VulkanDevice>> createHeadlessDevice(const HeadlessOptions& options = {});
POSTFX_VULKAN_API Result<std::unique_ptr<VulkanDevice>> createDevice(const HostContext& host);

class POSTFX_VULKAN_API VulkanDevice final : public postfx::Device {
 public:
  // Waits for postfx's own work, then destroys what postfx created (and, in
  // headless mode, the device and instance). Unsubmitted work is discarded.
  ~VulkanDevice() override;

  const DeviceInfo& info() const override;

  Result<TextureHandle> createTexture(const TextureDesc& desc) override;
  void destroyTexture(TextureHandle texture) override;
  Result<TextureDesc> describe(TextureHandle texture) const override;
  Status upload(TextureHandle texture, std::span<const uint8_t> bytes) override;
  Status download(TextureHandle texture, std::span<uint8_t> bytes) override;

  Result<PipelineHandle> createPipeline(const PipelineDesc& desc) override;
  void destroyPipeline(PipelineHandle pipeline) override;

  Status draw(const PassDesc& pass) override;
  Status submit() override;
  bool readsBackWithinFrame() const override;

  // Host frames (see the checklist above): record into the host's command
  // buffer until endFrame(). Errors: a null buffer, nesting, endFrame
  // without beginFrame.
  Status beginFrame(VkCommandBuffer commandBuffer);
  Status endFrame();

  // Wraps a host image as a texture (see ImportedImage for its contract). Not
  // owned: destroyTexture forgets it and destroys only postfx's view and
  // framebuffer of it, never the VkImage.
  Result<TextureHandle> importImage(const ImportedImage& image);

  // The VkImage behind a live texture (created by postfx or imported), so the
  // host can read it in its own command buffer, e.g. blit a chain's output to
  // a swapchain image. Contract: postfx owns it (the host never destroys it,
  // nor changes its layout for good); it is valid until destroyTexture(), and
  // for a chain's output until the chain's next apply/insert/remove; between
  // postfx calls it is in SHADER_READ_ONLY_OPTIMAL. The host may read it in a
  // command buffer after endFrame() (or after postfx's own submission), with
  // a barrier from SHADER_READ_ONLY_OPTIMAL / COLOR_ATTACHMENT_OUTPUT writes
  // to its own use, and must return it to SHADER_READ_ONLY_OPTIMAL in that
  // same command buffer. Errors: InvalidHandle for a handle that is not live.
  Result<VkImage> nativeImage(TextureHandle texture) const;

  // Validation-layer / debug-utils messages of severity WARNING or ERROR
  // captured so far, one line each (headless mode; empty in host mode unless
  // the host forwards its messages through recordDebugMessage).
  const std::vector<std::string>& debugMessages() const;
  void recordDebugMessage(std::string message);

  // The bound on every fence wait from now on (see "Bounded waits").
  void setFenceTimeout(uint64_t nanoseconds);
  // Test-only: `hook(call)` is consulted before each vkQueueSubmit and
  // vkWaitForFences postfx makes; a result other than VK_SUCCESS is taken as
  // that call's result without making it (e.g. VK_ERROR_DEVICE_LOST,
  // VK_TIMEOUT). Empty: none.
  void setResultHookForTesting(std::function<VkResult(std::string_view call)> hook);

 private:
  POSTFX_INTERNAL explicit VulkanDevice(std::unique_ptr<detail::State> state);
  friend Result<std::unique_ptr<VulkanDevice>> createHeadlessDevice(const HeadlessOptions&);
  friend Result<std::unique_ptr<VulkanDevice>> createDevice(const HostContext&);

  std::unique_ptr<detail::State> s_;
};

}  // namespace postfx::vulkan
