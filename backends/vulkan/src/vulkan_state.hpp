// The private state of one VulkanDevice: every Vulkan object it holds, the
// handle tables, and the per-submission resources (command buffer, uniform
// ring, descriptor pools, deferred releases). Each src/vulkan_*.cpp implements
// one part of it; nothing here is global.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <functional>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "postfx/device.hpp"
#include "postfx/device_checks.hpp"
#include "postfx/vulkan/vulkan_device.hpp"
#include "vulkan_formats.hpp"
#include "vulkan_memory.hpp"

namespace postfx::vulkan::detail {

// A Vulkan handle as the uint64_t debug-utils wants (pointer or integer handles).
template <typename T>
uint64_t handleBits(T h) {
  if constexpr (std::is_pointer_v<T>) {
    return reinterpret_cast<uintptr_t>(h);
  } else {
    return static_cast<uint64_t>(h);
  }
}

// Bindings 1..kMaxPassTextures (device_checks.hpp) stay below the sampler shift (17) of the
// project's glslang flags.
using postfx::kMaxPassTextures;

struct TextureRec {
  TextureDesc desc;
  VkFormat vkFormat = VK_FORMAT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;  // null for imported images
  VkImageView view = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;   // cached for framebufferPass
  VkRenderPass framebufferPass = VK_NULL_HANDLE;
  bool imported = false;
};

struct PipelineRec {
  uint32_t textureCount = 0;
  uint32_t uniformBytes = 0;
  Format targetFormat = Format::RGBA8_UNORM;
  std::string debugName;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkRenderPass renderPass = VK_NULL_HANDLE;  // shared, owned by State::renderPasses
};

// Objects whose release waits for the submission that may still use them.
struct Garbage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  HostBuffer buffer;
};

struct DescriptorPoolRec {
  VkDescriptorPool pool = VK_NULL_HANDLE;
  uint32_t setsLeft = 0;
  uint32_t uniformsLeft = 0;
  uint32_t samplersLeft = 0;
};

// What draws consume per submission: uniform ring space and descriptor sets.
// Slot 0 serves postfx's own submissions (reset after each wait); slots
// 1..framesInFlight serve host-recorded frames in turn (reset when the slot
// comes round again, by which time the host guarantees its frame completed).
struct FrameSlot {
  HostBuffer uniforms;   // persistently mapped ring
  VkDeviceSize uniformOffset = 0;
  std::vector<DescriptorPoolRec> descriptorPools;
  size_t descriptorPoolIndex = 0;
};

// A retired object and what must finish before it is released: postfx's own
// pending submission, and/or the host frames up to `hostFrame`.
struct Retired {
  Garbage g;
  bool ownWork = false;
  uint64_t hostFrame = 0;  // 0: no host frame involved
};
inline constexpr uint32_t kPoolSets = 256;
inline constexpr uint32_t kPoolUniforms = 256;
inline constexpr uint32_t kPoolSamplers = 1024;

struct State {
  State() = default;
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  ~State();

  // --- API objects (owned only when ownsDevice) ---
  bool ownsDevice = false;
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  PFN_vkDestroyDebugUtilsMessengerEXT destroyMessenger = nullptr;
  PFN_vkSetDebugUtilsObjectNameEXT setObjectName = nullptr;  // headless only
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  // The host's allocation callbacks (null: the driver's): passed to every
  // create/allocate/free/destroy call postfx makes.
  const VkAllocationCallbacks* allocator = nullptr;
  uint64_t fenceTimeoutNs = kDefaultFenceTimeoutNs;
  // Non-empty once a call returned VK_ERROR_DEVICE_LOST: which call. Every
  // later call that would use the device is refused (usable()).
  std::string lost;
  // Test-only (VulkanDevice::setResultHookForTesting): consulted before the
  // submission and fence calls; a result other than VK_SUCCESS is taken as
  // the call's own, without making it.
  std::function<VkResult(std::string_view call)> resultHook;

  VkPhysicalDeviceProperties props{};
  VkPhysicalDeviceMemoryProperties memProps{};
  std::array<VkFormatFeatureFlags, kFormatCount> formatFeatures{};
  DeviceInfo info;
  std::vector<std::string> messages;

  // --- per-device objects postfx always owns ---
  VkCommandPool commandPool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  bool recording = false;   // cmd is in the recording state
  bool inFlight = false;    // submitted and not yet waited for (only after a failed wait)
  std::array<VkSampler, 2> samplers{};  // indexed by Filter
  std::array<VkRenderPass, kFormatCount> renderPasses{};  // one per target format, lazily

  std::unordered_map<uint32_t, TextureRec> textures;
  std::unordered_map<uint32_t, PipelineRec> pipelines;
  uint32_t nextTextureId = 1;
  uint32_t nextPipelineId = 1;

  HostBuffer staging;    // upload source, grows only when too small
  HostBuffer readback;   // download destination, grows only when too small
  std::vector<FrameSlot> slots;  // [0] own submissions, [1..framesInFlight] host frames
  size_t activeSlot = 0;         // the slot draws use now
  std::vector<Retired> garbage;  // released once what may use them has completed

  // --- host-recorded frames (VulkanDevice::beginFrame/endFrame) ---
  uint32_t framesInFlight = 2;
  VkCommandBuffer hostCmd = VK_NULL_HANDLE;  // non-null inside a host frame
  uint64_t hostFrame = 0;                    // host frames begun so far (serial of the latest)

  // The command buffer draws record into: the host's inside a host frame,
  // else postfx's own (begun on demand).
  Result<VkCommandBuffer> recordingBuffer();
  FrameSlot& slot() { return slots[activeSlot]; }

  // --- vulkan_device.cpp ---
  Status initCommon();            // properties, features, command pool, fence, samplers
  Status beginRecording();        // begins the command buffer unless already recording
  Status submitAndWait(const char* caller);  // no-op when nothing is recorded
  // Waits (bounded by fenceTimeoutNs) for a submission whose wait failed or
  // timed out earlier, then releases what it used; no-op when none is.
  Status finishInFlight(const char* caller);
  void discardRecording();  // the command buffer's work completed or never ran: reset for reuse
  Status usable(std::string_view caller) const;  // DeviceLost once lost
  // vkFailure, noting a VK_ERROR_DEVICE_LOST in `lost` first.
  Error failure(std::string_view call, std::string_view subject, VkResult r);
  VkResult hooked(std::string_view call) const { return resultHook ? resultHook(call) : VK_SUCCESS; }
  void retire(Garbage g);         // releases now, or once the work that may use it completed
  void releaseCompleted();        // releases what nothing pending can still use
  void release(Garbage& g);
  void nameObject(VkObjectType type, uint64_t handle, const std::string& name) const;

  // --- vulkan_textures.cpp ---
  const TextureRec* findTexture(TextureHandle h) const;
  Status ensureFramebuffer(TextureRec& tex, VkRenderPass pass);

  // --- vulkan_pipelines.cpp ---
  Result<VkRenderPass> renderPassFor(Format f);

  // --- vulkan_passes.cpp ---
  Result<VkDescriptorSet> allocateDescriptorSet(const PipelineRec& p);
  Result<VkDeviceSize> allocateUniforms(std::span<const uint8_t> bytes);
  void resetSlot(FrameSlot& slot);  // its work completed: rewind ring, reset pools
};

}  // namespace postfx::vulkan::detail
