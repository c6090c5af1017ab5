#include "vulkan_instance.hpp"

#include <cstring>
#include <string>
#include <vector>

#include "vulkan_result.hpp"
#include "vulkan_state.hpp"

namespace postfx::vulkan::detail {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// Appends WARNING and ERROR messages to the owning device's list. The user
// data is the State, which outlives the instance (and so the messenger).
VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT types,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
  if ((severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                   VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) == 0 ||
      user == nullptr) {
    return VK_FALSE;
  }
  std::string line =
      (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0 ? "error" : "warning";
  if ((types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT) != 0) line += " [validation]";
  if ((types & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) != 0) line += " [performance]";
  line += ": ";
  line += (data != nullptr && data->pMessage != nullptr) ? data->pMessage : "(no message)";
  static_cast<State*>(user)->messages.push_back(std::move(line));
  return VK_FALSE;
}

bool hasLayer(const char* name) {
  uint32_t n = 0;
  if (vkEnumerateInstanceLayerProperties(&n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(n);
  if (vkEnumerateInstanceLayerProperties(&n, layers.data()) != VK_SUCCESS) return false;
  for (const auto& l : layers) {
    if (std::strcmp(l.layerName, name) == 0) return true;
  }
  return false;
}

bool hasInstanceExtension(const char* layer, const char* name) {
  uint32_t n = 0;
  if (vkEnumerateInstanceExtensionProperties(layer, &n, nullptr) != VK_SUCCESS) return false;
  std::vector<VkExtensionProperties> exts(n);
  if (vkEnumerateInstanceExtensionProperties(layer, &n, exts.data()) != VK_SUCCESS) return false;
  for (const auto& e : exts) {
    if (std::strcmp(e.extensionName, name) == 0) return true;
  }
  return false;
}

int typeRank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

// Index of a queue family with graphics, or -1.
int graphicsFamily(VkPhysicalDevice pd) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
  std::vector<VkQueueFamilyProperties> fams(n);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, fams.data());
  for (uint32_t i = 0; i < n; ++i) {
    if ((fams[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0 && fams[i].queueCount > 0) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

Status pickPhysicalDevice(State& s, const HeadlessOptions& options) {
  uint32_t n = 0;
  if (VkResult r = vkEnumeratePhysicalDevices(s.instance, &n, nullptr); r != VK_SUCCESS) {
    return vkFailure("vkEnumeratePhysicalDevices", "headless device", r);
  }
  std::vector<VkPhysicalDevice> devices(n);
  if (VkResult r = vkEnumeratePhysicalDevices(s.instance, &n, devices.data());
      r != VK_SUCCESS && r != VK_INCOMPLETE) {
    return vkFailure("vkEnumeratePhysicalDevices", "headless device", r);
  }
  int bestRank = 1 << 30;
  std::string seen;
  for (VkPhysicalDevice pd : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(pd, &p);
    if (!seen.empty()) seen += ", ";
    seen += '\'';
    seen += p.deviceName;
    seen += '\'';
    const int family = graphicsFamily(pd);
    if (family < 0 || p.apiVersion < VK_API_VERSION_1_1) {
      seen += " (unusable: ";
      seen += family < 0 ? "no graphics queue)" : "Vulkan < 1.1)";
      continue;
    }
    if (!options.deviceNameSubstring.empty()) {
      if (std::string_view(p.deviceName).find(options.deviceNameSubstring) == std::string_view::npos) {
        continue;
      }
      s.physicalDevice = pd;
      s.queueFamily = static_cast<uint32_t>(family);
      return okStatus();
    }
    if (typeRank(p.deviceType) < bestRank) {
      bestRank = typeRank(p.deviceType);
      s.physicalDevice = pd;
      s.queueFamily = static_cast<uint32_t>(family);
    }
  }
  if (s.physicalDevice != VK_NULL_HANDLE) return okStatus();
  std::string msg = options.deviceNameSubstring.empty()
                        ? std::string("no Vulkan 1.1 physical device with a graphics queue")
                        : "no usable Vulkan physical device name contains '" +
                              options.deviceNameSubstring + "'";
  msg += "; devices found: " + (seen.empty() ? std::string("none") : seen);
  return makeError(ErrorCode::Unsupported, std::move(msg));
}

}  // namespace

Status createHeadlessObjects(State& s, const HeadlessOptions& options) {
  s.ownsDevice = true;
  uint32_t loaderVersion = VK_API_VERSION_1_0;
  if (vkEnumerateInstanceVersion(&loaderVersion) != VK_SUCCESS || loaderVersion < VK_API_VERSION_1_1) {
    return makeError(ErrorCode::Unsupported,
                     "the Vulkan loader supports only Vulkan 1.0; postfx::vulkan needs 1.1");
  }
  std::vector<const char*> layers;
  if (options.validation) {
    if (!hasLayer(kValidationLayer)) {
      return makeError(ErrorCode::Unsupported,
                       "HeadlessOptions::validation is set but the Vulkan layer "
                       "VK_LAYER_KHRONOS_validation is not installed (Debian: vulkan-validationlayers); "
                       "install it or set validation = false");
    }
    layers.push_back(kValidationLayer);
  }
  const bool debugUtils =
      hasInstanceExtension(nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) ||
      (options.validation && hasInstanceExtension(kValidationLayer, VK_EXT_DEBUG_UTILS_EXTENSION_NAME));
  std::vector<const char*> extensions;
  if (debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mi.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                   VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                   VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  mi.pfnUserCallback = onDebugMessage;
  mi.pUserData = &s;

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "postfx";
  app.pEngineName = "postfx";
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo ii{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ii.pNext = debugUtils ? &mi : nullptr;  // covers vkCreateInstance / vkDestroyInstance too
  ii.pApplicationInfo = &app;
  ii.enabledLayerCount = static_cast<uint32_t>(layers.size());
  ii.ppEnabledLayerNames = layers.data();
  ii.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  ii.ppEnabledExtensionNames = extensions.data();
  if (VkResult r = vkCreateInstance(&ii, nullptr, &s.instance); r != VK_SUCCESS) {
    s.instance = VK_NULL_HANDLE;
    return vkFailure("vkCreateInstance", "headless instance", r);
  }

  if (debugUtils) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(s.instance, "vkCreateDebugUtilsMessengerEXT"));
    s.destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(s.instance, "vkDestroyDebugUtilsMessengerEXT"));
    s.setObjectName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
        vkGetInstanceProcAddr(s.instance, "vkSetDebugUtilsObjectNameEXT"));
    if (create == nullptr || s.destroyMessenger == nullptr) {
      return makeError(ErrorCode::BackendError,
                       "vkGetInstanceProcAddr found no vkCreate/DestroyDebugUtilsMessengerEXT "
                       "although VK_EXT_debug_utils is enabled");
    }
    if (VkResult r = create(s.instance, &mi, nullptr, &s.messenger); r != VK_SUCCESS) {
      s.messenger = VK_NULL_HANDLE;
      return vkFailure("vkCreateDebugUtilsMessengerEXT", "headless instance", r);
    }
  }

  POSTFX_TRY(pickPhysicalDevice(s, options));

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qi.queueFamilyIndex = s.queueFamily;
  qi.queueCount = 1;
  qi.pQueuePriorities = &priority;
  VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  di.queueCreateInfoCount = 1;
  di.pQueueCreateInfos = &qi;
  if (VkResult r = vkCreateDevice(s.physicalDevice, &di, nullptr, &s.device); r != VK_SUCCESS) {
    s.device = VK_NULL_HANDLE;
    return vkFailure("vkCreateDevice", "headless device", r);
  }
  vkGetDeviceQueue(s.device, s.queueFamily, 0, &s.queue);
  return okStatus();
}

}  // namespace postfx::vulkan::detail
