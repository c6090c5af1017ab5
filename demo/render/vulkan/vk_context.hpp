// The demo's own Vulkan objects as a postfx host: instance (optionally with
// VK_LAYER_KHRONOS_validation and a debug-utils messenger that records every
// WARNING/ERROR message), an optional window surface, the physical device,
// the logical device, one graphics queue and a command pool. postfx borrows
// instance/device/queue through postfx::vulkan::createDevice(HostContext) and
// never destroys them; this class destroys them, after postfx's device.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "postfx/error.hpp"

struct GLFWwindow;

namespace postfx::demo::vk {

// BackendError "<call> failed for <what>: VK_ERROR_... (n)".
Error vkFailure(std::string_view call, std::string_view what, VkResult r);

#define DEMO_VK_CHECK(call, what)                                   \
  do {                                                              \
    const VkResult demo_vk_r_ = (call);                             \
    if (demo_vk_r_ != VK_SUCCESS) return ::postfx::demo::vk::vkFailure(#call, what, demo_vk_r_); \
  } while (0)

struct ContextOptions {
  bool validation = false;       // require the Khronos validation layer
  GLFWwindow* window = nullptr;  // non-null: create a surface, need a presenting queue
};

class Context {
 public:
  static Result<std::unique_ptr<Context>> create(const ContextOptions& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;  // graphics (and present, when windowed)
  uint32_t queueFamily = 0;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;  // RESET_COMMAND_BUFFER
  VkPhysicalDeviceProperties props{};
  VkPhysicalDeviceMemoryProperties memory{};
  std::string deviceName;

  // Validation messages (WARNING and ERROR) seen so far, one line each.
  const std::vector<std::string>& messages() const { return *messages_; }

  // A memory type in `typeBits` with all of `wanted`; UINT32_MAX if none.
  uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags wanted) const;

  // Records `body(cmd)` into a fresh command buffer, submits it with a fence
  // and waits (creation-time work only: uploads, initial transitions).
  template <class Body>
  Status oneShot(const char* what, Body&& body) {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    POSTFX_TRY(beginOneShot(what, cmd));
    body(cmd);
    return endOneShot(what, cmd);
  }

 private:
  Context();
  Status beginOneShot(const char* what, VkCommandBuffer& cmd);
  Status endOneShot(const char* what, VkCommandBuffer cmd);
  Status createInstance(const ContextOptions& options);
  Status pickPhysicalDevice();
  Status createDevice();

  std::unique_ptr<std::vector<std::string>> messages_;  // stable address for the callback
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
};

}  // namespace postfx::demo::vk
