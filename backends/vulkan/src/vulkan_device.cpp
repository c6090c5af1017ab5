// VulkanDevice itself: the two ways to create one, the objects every device
// needs (command pool/buffer, fence, samplers), command-buffer recording and
// submission, deferred release, and destruction in dependency order.
#include <algorithm>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "postfx/vulkan/vulkan_device.hpp"
#include "vulkan_instance.hpp"
#include "vulkan_result.hpp"
#include "vulkan_state.hpp"

namespace postfx::vulkan {
namespace detail {

State::~State() {
  if (device != VK_NULL_HANDLE) {
    // submitAndWait() always waits, so nothing of postfx's is in flight unless
    // a wait failed; wait once more (device idle only when postfx owns it).
    // Host frames: the host promises they completed before it destroys the
    // device; waiting for the shared queue covers a host that did not wait.
    // (A lost device returns at once from these waits.)
    if (ownsDevice) {
      vkDeviceWaitIdle(device);
    } else {
      if (inFlight) vkWaitForFences(device, 1, &fence, VK_TRUE, fenceTimeoutNs);
      if (hostFrame > 0) vkQueueWaitIdle(queue);
    }
    for (Retired& r : garbage) release(r.g);
    garbage.clear();
    for (auto& [id, t] : textures) {
      (void)id;
      Garbage g;
      g.framebuffer = t.framebuffer;
      g.view = t.view;
      if (!t.imported) {
        g.image = t.image;
        g.memory = t.memory;
      }
      release(g);
    }
    textures.clear();
    for (auto& [id, p] : pipelines) {
      (void)id;
      Garbage g;
      g.pipeline = p.pipeline;
      g.layout = p.layout;
      g.setLayout = p.setLayout;
      release(g);
    }
    pipelines.clear();
    for (VkRenderPass rp : renderPasses) {
      if (rp != VK_NULL_HANDLE) vkDestroyRenderPass(device, rp, allocator);
    }
    for (VkSampler smp : samplers) {
      if (smp != VK_NULL_HANDLE) vkDestroySampler(device, smp, allocator);
    }
    for (FrameSlot& slot : slots) {
      for (const DescriptorPoolRec& p : slot.descriptorPools) vkDestroyDescriptorPool(device, p.pool, allocator);
      destroyHostBuffer(device, allocator, slot.uniforms);
    }
    destroyHostBuffer(device, allocator, staging);
    destroyHostBuffer(device, allocator, readback);
    if (fence != VK_NULL_HANDLE) vkDestroyFence(device, fence, allocator);
    if (commandPool != VK_NULL_HANDLE) vkDestroyCommandPool(device, commandPool, nullptr);  // frees cmd
    if (ownsDevice) vkDestroyDevice(device, nullptr);
  }
  if (ownsDevice) {
    if (messenger != VK_NULL_HANDLE && destroyMessenger != nullptr) {
      destroyMessenger(instance, messenger, nullptr);
    }
    if (instance != VK_NULL_HANDLE) vkDestroyInstance(instance, nullptr);
  }
}

Status State::initCommon() {
  vkGetPhysicalDeviceProperties(physicalDevice, &props);
  vkGetPhysicalDeviceMemoryProperties(physicalDevice, &memProps);
  if (props.apiVersion < VK_API_VERSION_1_1) {
    return makeError(ErrorCode::Unsupported, std::string("Vulkan device '") + props.deviceName +
                                                 "' supports only Vulkan 1.0; postfx::vulkan needs 1.1");
  }
  for (size_t i = 0; i < kFormatCount; ++i) {
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(physicalDevice, toVkFormat(static_cast<Format>(i)), &fp);
    formatFeatures[i] = fp.optimalTilingFeatures;
  }
  info.backend = "vulkan";
  info.deviceName = props.deviceName;
  info.maxTextureSize = std::min({props.limits.maxImageDimension2D, props.limits.maxFramebufferWidth,
                                  props.limits.maxFramebufferHeight});

  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;  // reset as a whole after each submission
  pi.queueFamilyIndex = queueFamily;
  // The driver's allocator, not the host's: a pool's allocator also serves
  // the recording of commands, inside vkCmd* calls that cannot return an
  // error, and lavapipe 22 crashes instead of reporting it at
  // vkEndCommandBuffer.
  if (VkResult r = vkCreateCommandPool(device, &pi, nullptr, &commandPool); r != VK_SUCCESS) {
    commandPool = VK_NULL_HANDLE;
    return vkFailure("vkCreateCommandPool", "postfx command pool", r);
  }
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = commandPool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  if (VkResult r = vkAllocateCommandBuffers(device, &ai, &cmd); r != VK_SUCCESS) {
    cmd = VK_NULL_HANDLE;
    return vkFailure("vkAllocateCommandBuffers", "postfx command buffer", r);
  }
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (VkResult r = vkCreateFence(device, &fi, allocator, &fence); r != VK_SUCCESS) {
    fence = VK_NULL_HANDLE;
    return vkFailure("vkCreateFence", "postfx submission fence", r);
  }
  for (Filter f : {Filter::Nearest, Filter::Linear}) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = si.minFilter = f == Filter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST;
    si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    si.minLod = si.maxLod = 0.0f;
    si.unnormalizedCoordinates = VK_FALSE;
    VkSampler& out = samplers[static_cast<size_t>(f)];
    if (VkResult r = vkCreateSampler(device, &si, allocator, &out); r != VK_SUCCESS) {
      out = VK_NULL_HANDLE;
      return vkFailure("vkCreateSampler", f == Filter::Linear ? "linear sampler" : "nearest sampler", r);
    }
  }
  // Slot 0 (postfx's own submissions) gets its ring now; host-frame slots
  // on their first draw.
  slots.resize(1 + size_t(framesInFlight));
  for (FrameSlot& slot : slots) slot.descriptorPools.reserve(16);
  auto ring = createHostBuffer(device, allocator, memProps, 64 * 1024, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                               false, "uniform ring buffer");
  if (!ring) return ring.error();
  slots[0].uniforms = *ring;
  garbage.reserve(64);
  return okStatus();
}

Status State::usable(std::string_view caller) const {
  if (lost.empty()) return okStatus();
  return makeError(ErrorCode::DeviceLost, std::string(caller) + ": the Vulkan device was lost (" + lost +
                                              " returned VK_ERROR_DEVICE_LOST); it refuses all work: destroy "
                                              "the chains and the device, then create new ones");
}

Error State::failure(std::string_view call, std::string_view subject, VkResult r) {
  if (r == VK_ERROR_DEVICE_LOST && lost.empty()) lost = std::string(call) + " in " + std::string(subject);
  return vkFailure(call, subject, r);
}

Status State::beginRecording() {
  if (recording) return okStatus();
  POSTFX_TRY(usable("record"));
  POSTFX_TRY(finishInFlight("record"));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (VkResult r = vkBeginCommandBuffer(cmd, &bi); r != VK_SUCCESS) {
    return failure("vkBeginCommandBuffer", "postfx command buffer", r);
  }
  recording = true;
  return okStatus();
}

void State::discardRecording() {
  vkResetCommandPool(device, commandPool, 0);
  resetSlot(slots[0]);
  for (Retired& r : garbage) r.ownWork = false;
  releaseCompleted();
}

Status State::finishInFlight(const char* caller) {
  if (!inFlight) return okStatus();
  VkResult r = hooked("vkWaitForFences");
  if (r == VK_SUCCESS) r = vkWaitForFences(device, 1, &fence, VK_TRUE, fenceTimeoutNs);
  if (r == VK_TIMEOUT) {
    // The work may still be running: everything it uses stays alive, and the
    // next call (or ~State) waits for it again.
    return makeError(ErrorCode::BackendError,
                     std::string(caller) + ": postfx's submission did not complete within " +
                         std::to_string(fenceTimeoutNs / 1000000) +
                         " ms (vkWaitForFences: VK_TIMEOUT); a later call waits for it again");
  }
  if (r != VK_SUCCESS) return failure("vkWaitForFences", caller, r);
  inFlight = false;
  Status result = okStatus();
  if (VkResult r2 = vkResetFences(device, 1, &fence); r2 != VK_SUCCESS) result = failure("vkResetFences", caller, r2);
  discardRecording();
  return result;
}

Status State::submitAndWait(const char* caller) {
  POSTFX_TRY(usable(caller));
  if (!recording) return finishInFlight(caller);
  recording = false;
  if (VkResult r = vkEndCommandBuffer(cmd); r != VK_SUCCESS) {
    discardRecording();  // never ran
    return failure("vkEndCommandBuffer", caller, r);
  }
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  VkResult r = hooked("vkQueueSubmit");
  if (r == VK_SUCCESS) r = vkQueueSubmit(queue, 1, &si, fence);
  if (r != VK_SUCCESS) {
    discardRecording();  // never ran: its draws, uploads and clears are lost
    return failure("vkQueueSubmit", caller, r);
  }
  inFlight = true;
  return finishInFlight(caller);
}

Result<VkCommandBuffer> State::recordingBuffer() {
  if (hostCmd != VK_NULL_HANDLE) return hostCmd;
  POSTFX_TRY(beginRecording());
  return cmd;
}

void State::retire(Garbage g) {
  Retired r{g, recording || inFlight, hostFrame};
  if (!r.ownWork && r.hostFrame == 0) {
    release(r.g);
  } else {
    garbage.push_back(r);
  }
}

void State::releaseCompleted() {
  // Host frame F has completed once frame F + framesInFlight has begun (the
  // host's promise at beginFrame); frames complete in order of their slots.
  size_t kept = 0;
  for (Retired& r : garbage) {
    const bool hostDone = r.hostFrame == 0 || r.hostFrame + framesInFlight <= hostFrame;
    if (!r.ownWork && hostDone) {
      release(r.g);
    } else {
      garbage[kept++] = r;
    }
  }
  garbage.resize(kept);  // keeps its capacity
}

void State::release(Garbage& g) {
  if (g.framebuffer != VK_NULL_HANDLE) vkDestroyFramebuffer(device, g.framebuffer, allocator);
  if (g.view != VK_NULL_HANDLE) vkDestroyImageView(device, g.view, allocator);
  if (g.image != VK_NULL_HANDLE) vkDestroyImage(device, g.image, allocator);
  if (g.memory != VK_NULL_HANDLE) vkFreeMemory(device, g.memory, allocator);
  if (g.pipeline != VK_NULL_HANDLE) vkDestroyPipeline(device, g.pipeline, allocator);
  if (g.layout != VK_NULL_HANDLE) vkDestroyPipelineLayout(device, g.layout, allocator);
  if (g.setLayout != VK_NULL_HANDLE) vkDestroyDescriptorSetLayout(device, g.setLayout, allocator);
  destroyHostBuffer(device, allocator, g.buffer);
  g = Garbage{};
}

void State::nameObject(VkObjectType type, uint64_t handle, const std::string& name) const {
  if (setObjectName == nullptr || name.empty() || handle == 0) return;
  VkDebugUtilsObjectNameInfoEXT ni{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  ni.objectType = type;
  ni.objectHandle = handle;
  ni.pObjectName = name.c_str();
  setObjectName(device, &ni);
}

}  // namespace detail

VulkanDevice::VulkanDevice(std::unique_ptr<detail::State> state) : s_(std::move(state)) {}
VulkanDevice::~VulkanDevice() = default;

const DeviceInfo& VulkanDevice::info() const { return s_->info; }
const std::vector<std::string>& VulkanDevice::debugMessages() const { return s_->messages; }
void VulkanDevice::recordDebugMessage(std::string message) { s_->messages.push_back(std::move(message)); }
void VulkanDevice::setFenceTimeout(uint64_t nanoseconds) { s_->fenceTimeoutNs = nanoseconds; }
void VulkanDevice::setResultHookForTesting(std::function<VkResult(std::string_view)> hook) {
  s_->resultHook = std::move(hook);
}
Status VulkanDevice::submit() {
  POSTFX_TRY(s_->usable("submit"));
  // Inside a host frame the draws are in the host's command buffer: the
  // host submits it. (Uploads inside a frame were submitted already.)
  if (s_->hostCmd != VK_NULL_HANDLE) return okStatus();
  return s_->submitAndWait("submit");
}

Status VulkanDevice::beginFrame(VkCommandBuffer commandBuffer) {
  detail::State& s = *s_;
  if (commandBuffer == VK_NULL_HANDLE) return makeError(ErrorCode::InvalidArgument, "beginFrame: null command buffer");
  if (s.hostCmd != VK_NULL_HANDLE)
    return makeError(ErrorCode::InvalidArgument, "beginFrame: already inside a host frame (call endFrame first)");
  POSTFX_TRY(s.usable("beginFrame"));
  // postfx's own pending work goes to the queue first, so it precedes the frame.
  POSTFX_TRY(s.submitAndWait("beginFrame"));
  s.hostFrame += 1;
  s.activeSlot = 1 + size_t(s.hostFrame % s.framesInFlight);
  s.resetSlot(s.slots[s.activeSlot]);  // its previous frame has completed (the host's promise)
  s.releaseCompleted();
  s.hostCmd = commandBuffer;
  return okStatus();
}

Status VulkanDevice::endFrame() {
  detail::State& s = *s_;
  if (s.hostCmd == VK_NULL_HANDLE) return makeError(ErrorCode::InvalidArgument, "endFrame: no host frame was begun");
  s.hostCmd = VK_NULL_HANDLE;
  s.activeSlot = 0;
  return okStatus();
}

bool VulkanDevice::readsBackWithinFrame() const { return s_->hostCmd == VK_NULL_HANDLE; }

Result<std::unique_ptr<VulkanDevice>> createHeadlessDevice(const HeadlessOptions& options) {
  auto state = std::make_unique<detail::State>();  // address is the messenger's user data
  state->allocator = options.allocator;
  state->fenceTimeoutNs = options.fenceTimeoutNs;
  POSTFX_TRY(detail::createHeadlessObjects(*state, options));
  POSTFX_TRY(state->initCommon());
  return std::unique_ptr<VulkanDevice>(new VulkanDevice(std::move(state)));
}

Result<std::unique_ptr<VulkanDevice>> createDevice(const HostContext& host) {
  if (host.instance == VK_NULL_HANDLE || host.physicalDevice == VK_NULL_HANDLE ||
      host.device == VK_NULL_HANDLE || host.queue == VK_NULL_HANDLE) {
    return makeError(ErrorCode::InvalidArgument,
                     "createDevice: HostContext needs a non-null instance, physicalDevice, device and queue");
  }
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &n, nullptr);
  std::vector<VkQueueFamilyProperties> fams(n);
  vkGetPhysicalDeviceQueueFamilyProperties(host.physicalDevice, &n, fams.data());
  if (host.queueFamilyIndex >= n || (fams[host.queueFamilyIndex].queueFlags & VK_QUEUE_GRAPHICS_BIT) == 0) {
    return makeError(ErrorCode::InvalidArgument,
                     "createDevice: HostContext::queueFamilyIndex " + std::to_string(host.queueFamilyIndex) +
                         " is not a graphics queue family of the physical device");
  }
  auto state = std::make_unique<detail::State>();
  state->ownsDevice = false;
  state->instance = host.instance;
  state->physicalDevice = host.physicalDevice;
  state->device = host.device;
  state->queue = host.queue;
  state->queueFamily = host.queueFamilyIndex;
  if (host.framesInFlight < 1 || host.framesInFlight > 16) {
    return makeError(ErrorCode::InvalidArgument, "createDevice: HostContext::framesInFlight must be in [1, 16], not " +
                                                     std::to_string(host.framesInFlight));
  }
  state->framesInFlight = host.framesInFlight;
  state->allocator = host.allocator;
  state->fenceTimeoutNs = host.fenceTimeoutNs;
  POSTFX_TRY(state->initCommon());
  return std::unique_ptr<VulkanDevice>(new VulkanDevice(std::move(state)));
}

}  // namespace postfx::vulkan
