#include "render/vulkan/vk_context.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstring>

namespace postfx::demo::vk {
namespace {

const char* resultName(VkResult r) {
  switch (r) {
    case VK_SUCCESS: return "VK_SUCCESS";
    case VK_NOT_READY: return "VK_NOT_READY";
    case VK_TIMEOUT: return "VK_TIMEOUT";
    case VK_SUBOPTIMAL_KHR: return "VK_SUBOPTIMAL_KHR";
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    case VK_ERROR_SURFACE_LOST_KHR: return "VK_ERROR_SURFACE_LOST_KHR";
    case VK_ERROR_NATIVE_WINDOW_IN_USE_KHR: return "VK_ERROR_NATIVE_WINDOW_IN_USE_KHR";
    case VK_ERROR_OUT_OF_DATE_KHR: return "VK_ERROR_OUT_OF_DATE_KHR";
    default: return "VkResult";
  }
}

VKAPI_ATTR VkBool32 VKAPI_CALL recordMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    std::string line = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "vulkan error: " : "vulkan warning: ";
    line += data && data->pMessage ? data->pMessage : "(no message)";
    static_cast<std::vector<std::string>*>(user)->push_back(std::move(line));
  }
  return VK_FALSE;
}

bool hasLayer(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

// Higher is better; lavapipe (a CPU device) only when nothing else qualifies.
int rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 0;
    default: return 1;
  }
}

}  // namespace

Error vkFailure(std::string_view call, std::string_view what, VkResult r) {
  std::string m(call.substr(0, call.find('(')));
  m += " failed for ";
  m += what;
  m += ": ";
  m += resultName(r);
  m += " (" + std::to_string(static_cast<int>(r)) + ")";
  return makeError(ErrorCode::BackendError, std::move(m));
}

Context::Context() : messages_(std::make_unique<std::vector<std::string>>()) {}

Context::~Context() {
  if (device) {
    vkDeviceWaitIdle(device);
    if (pool) vkDestroyCommandPool(device, pool, nullptr);
    vkDestroyDevice(device, nullptr);
  }
  if (surface) vkDestroySurfaceKHR(instance, surface, nullptr);
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance, messenger_, nullptr);
  }
  if (instance) vkDestroyInstance(instance, nullptr);
}

Result<std::unique_ptr<Context>> Context::create(const ContextOptions& options) {
  std::unique_ptr<Context> c(new Context());
  POSTFX_TRY(c->createInstance(options));
  if (options.window) {
    DEMO_VK_CHECK(glfwCreateWindowSurface(c->instance, options.window, nullptr, &c->surface), "the window surface");
  }
  POSTFX_TRY(c->pickPhysicalDevice());
  POSTFX_TRY(c->createDevice());
  return c;
}

Status Context::createInstance(const ContextOptions& options) {
  std::vector<const char*> extensions;
  if (options.window) {
    if (glfwVulkanSupported() != GLFW_TRUE) {
      return makeError(ErrorCode::Unsupported, "vulkan backend: GLFW found no Vulkan loader for the window");
    }
    uint32_t n = 0;
    const char** required = glfwGetRequiredInstanceExtensions(&n);
    if (required == nullptr) {
      return makeError(ErrorCode::Unsupported,
                       "vulkan backend: glfwGetRequiredInstanceExtensions gave nothing (no Vulkan surface support)");
    }
    extensions.assign(required, required + n);
  }
  const char* layer = "VK_LAYER_KHRONOS_validation";
  VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                   VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  mi.pfnUserCallback = recordMessage;
  mi.pUserData = messages_.get();
  if (options.validation) {
    if (!hasLayer(layer)) {
      return makeError(ErrorCode::Unsupported,
                       "vulkan backend: validation requested but VK_LAYER_KHRONOS_validation is not installed "
                       "(Debian package vulkan-validationlayers)");
    }
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "postfx-demo";
  app.pEngineName = "postfx demo host";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo ii{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ii.pApplicationInfo = &app;
  if (options.validation) {
    ii.pNext = &mi;  // also covers instance creation and destruction
    ii.enabledLayerCount = 1;
    ii.ppEnabledLayerNames = &layer;
  }
  ii.enabledExtensionCount = uint32_t(extensions.size());
  ii.ppEnabledExtensionNames = extensions.data();
  if (VkResult r = vkCreateInstance(&ii, nullptr, &instance); r != VK_SUCCESS) {
    instance = VK_NULL_HANDLE;
    return vkFailure("vkCreateInstance", "the demo's instance (Vulkan 1.1)", r);
  }
  if (options.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) return makeError(ErrorCode::Unsupported, "vulkan backend: vkCreateDebugUtilsMessengerEXT not found");
    DEMO_VK_CHECK(create(instance, &mi, nullptr, &messenger_), "the debug messenger");
  }
  return okStatus();
}

Status Context::pickPhysicalDevice() {
  uint32_t n = 0;
  DEMO_VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr), "the physical devices");
  std::vector<VkPhysicalDevice> all(n);
  DEMO_VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, all.data()), "the physical devices");
  int best = -1;
  std::string rejected;
  for (VkPhysicalDevice p : all) {
    VkPhysicalDeviceProperties pp;
    vkGetPhysicalDeviceProperties(p, &pp);
    if (pp.apiVersion < VK_API_VERSION_1_1) {
      rejected += std::string(" ") + pp.deviceName + " (not Vulkan 1.1);";
      continue;
    }
    uint32_t qn = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(p, &qn, nullptr);
    std::vector<VkQueueFamilyProperties> families(qn);
    vkGetPhysicalDeviceQueueFamilyProperties(p, &qn, families.data());
    int family = -1;
    for (uint32_t i = 0; i < qn && family < 0; ++i) {
      if (families[i].queueCount == 0 || !(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
      if (surface) {
        VkBool32 present = VK_FALSE;
        if (vkGetPhysicalDeviceSurfaceSupportKHR(p, i, surface, &present) != VK_SUCCESS || !present) continue;
      }
      family = int(i);
    }
    if (family < 0) {
      rejected += std::string(" ") + pp.deviceName + (surface ? " (no graphics queue presenting to the window);"
                                                              : " (no graphics queue);");
      continue;
    }
    if (rank(pp.deviceType) > best) {
      best = rank(pp.deviceType);
      physical = p;
      queueFamily = uint32_t(family);
      props = pp;
    }
  }
  if (!physical) {
    return makeError(ErrorCode::Unsupported,
                     "vulkan backend: no usable physical device among " + std::to_string(n) + ":" + rejected);
  }
  deviceName = props.deviceName;
  vkGetPhysicalDeviceMemoryProperties(physical, &memory);
  return okStatus();
}

Status Context::createDevice() {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qi.queueFamilyIndex = queueFamily;
  qi.queueCount = 1;
  qi.pQueuePriorities = &priority;
  const char* swapchainExt = VK_KHR_SWAPCHAIN_EXTENSION_NAME;
  VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  di.queueCreateInfoCount = 1;
  di.pQueueCreateInfos = &qi;
  if (surface) {
    di.enabledExtensionCount = 1;
    di.ppEnabledExtensionNames = &swapchainExt;
  }
  if (VkResult r = vkCreateDevice(physical, &di, nullptr, &device); r != VK_SUCCESS) {
    device = VK_NULL_HANDLE;
    return vkFailure("vkCreateDevice", deviceName, r);
  }
  vkGetDeviceQueue(device, queueFamily, 0, &queue);
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pi.queueFamilyIndex = queueFamily;
  DEMO_VK_CHECK(vkCreateCommandPool(device, &pi, nullptr, &pool), "the demo's command pool");
  return okStatus();
}

uint32_t Context::memoryType(uint32_t typeBits, VkMemoryPropertyFlags wanted) const {
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  return UINT32_MAX;
}

Status Context::beginOneShot(const char* what, VkCommandBuffer& cmd) {
  VkCommandBufferAllocateInfo ca{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ca.commandPool = pool;
  ca.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ca.commandBufferCount = 1;
  DEMO_VK_CHECK(vkAllocateCommandBuffers(device, &ca, &cmd), what);
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  if (VkResult r = vkBeginCommandBuffer(cmd, &bi); r != VK_SUCCESS) {
    vkFreeCommandBuffers(device, pool, 1, &cmd);
    return vkFailure("vkBeginCommandBuffer", what, r);
  }
  return okStatus();
}

Status Context::endOneShot(const char* what, VkCommandBuffer cmd) {
  VkFence fence = VK_NULL_HANDLE;
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkResult r = vkEndCommandBuffer(cmd);
  if (r == VK_SUCCESS) r = vkCreateFence(device, &fi, nullptr, &fence);
  if (r == VK_SUCCESS) {
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    r = vkQueueSubmit(queue, 1, &si, fence);
    if (r == VK_SUCCESS) r = vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
  }
  if (fence) vkDestroyFence(device, fence, nullptr);
  vkFreeCommandBuffers(device, pool, 1, &cmd);
  if (r != VK_SUCCESS) return vkFailure("one-shot submission", what, r);
  return okStatus();
}

}  // namespace postfx::demo::vk
