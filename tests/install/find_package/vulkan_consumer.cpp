// A host of the installed postfx, built with find_package(postfx): it creates
// its own Vulkan instance (validation layer on, any warning or error fails)
// and device, hands them to postfx::vulkan::createDevice, runs the built-in
// monochrome on an 8x8 image and checks the pixels. Exit 0 only if all holds.
#include <vulkan/vulkan.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "../monochrome_check.hpp"
#include "postfx/chain.hpp"
#include "postfx/registry.hpp"
#include "postfx/vulkan/vulkan_device.hpp"

namespace {

const char* const kValidation = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  static_cast<std::vector<std::string>*>(user)->push_back(data->pMessage);
  return VK_FALSE;
}

// The host's own Vulkan objects, destroyed in reverse order.
struct Host {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  uint32_t family = 0;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::vector<std::string> messages;
  ~Host() {
    if (device) vkDestroyDevice(device, nullptr);
    if (messenger) {
      auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
      destroy(instance, messenger, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
  }
};

bool hasValidationLayer() {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (const auto& l : layers) {
    if (std::strcmp(l.layerName, kValidation) == 0) return true;
  }
  return false;
}

std::string createHost(Host& h) {
  if (!hasValidationLayer()) return std::string(kValidation) + " is not installed (vulkan-validationlayers)";
  VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                   VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  mi.pfnUserCallback = onMessage;
  mi.pUserData = &h.messages;
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "postfx install consumer";
  app.apiVersion = VK_API_VERSION_1_1;
  const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkInstanceCreateInfo ii{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ii.pNext = &mi;
  ii.pApplicationInfo = &app;
  ii.enabledLayerCount = 1;
  ii.ppEnabledLayerNames = &kValidation;
  ii.enabledExtensionCount = 1;
  ii.ppEnabledExtensionNames = &extension;
  if (VkResult r = vkCreateInstance(&ii, nullptr, &h.instance); r != VK_SUCCESS) {
    return "vkCreateInstance failed: " + std::to_string(r);
  }
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(h.instance, "vkCreateDebugUtilsMessengerEXT"));
  if (!create || create(h.instance, &mi, nullptr, &h.messenger) != VK_SUCCESS) return "no debug messenger";

  uint32_t n = 0;
  vkEnumeratePhysicalDevices(h.instance, &n, nullptr);
  std::vector<VkPhysicalDevice> devices(n);
  vkEnumeratePhysicalDevices(h.instance, &n, devices.data());
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(d, &p);
    uint32_t nf = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d, &nf, nullptr);
    std::vector<VkQueueFamilyProperties> families(nf);
    vkGetPhysicalDeviceQueueFamilyProperties(d, &nf, families.data());
    for (uint32_t f = 0; f < nf && !h.physical; ++f) {
      if (p.apiVersion >= VK_API_VERSION_1_1 && (families[f].queueFlags & VK_QUEUE_GRAPHICS_BIT)) {
        h.physical = d;
        h.family = f;
      }
    }
  }
  if (!h.physical) return "no Vulkan 1.1 device with a graphics queue";
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qi.queueFamilyIndex = h.family;
  qi.queueCount = 1;
  qi.pQueuePriorities = &priority;
  VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  di.queueCreateInfoCount = 1;
  di.pQueueCreateInfos = &qi;
  if (VkResult r = vkCreateDevice(h.physical, &di, nullptr, &h.device); r != VK_SUCCESS) {
    return "vkCreateDevice failed: " + std::to_string(r);
  }
  vkGetDeviceQueue(h.device, h.family, 0, &h.queue);
  return "";
}

int fail(const std::string& what) {
  std::fprintf(stderr, "vulkan consumer: %s\n", what.c_str());
  return 1;
}

}  // namespace

int main() {
  Host host;
  if (std::string e = createHost(host); !e.empty()) return fail(e);
  const std::vector<uint8_t> in = consumer::inputImage();
  std::vector<uint8_t> out(in.size());
  {
    auto device = postfx::vulkan::createDevice({host.instance, host.physical, host.device, host.queue, host.family});
    if (!device) return fail(device.error().describe());
    postfx::Registry registry = postfx::Registry::withBuiltins();
    postfx::Chain chain(**device, registry);
    auto effect = chain.insert("monochrome");
    if (!effect) return fail(effect.error().describe());
    auto input = (*device)->createTexture({consumer::kSize, consumer::kSize, postfx::Format::RGBA8_UNORM});
    if (!input) return fail(input.error().describe());
    if (auto s = (*device)->upload(*input, in); !s) return fail(s.error().describe());
    postfx::FrameInputs frame;
    frame.color = *input;
    auto output = chain.apply(frame);
    if (!output) return fail(output.error().describe());
    if (auto s = (*device)->download(*output, out); !s) return fail(s.error().describe());
    (*device)->destroyTexture(*input);
  }  // the chain, then postfx's device, before the host's device goes
  for (const std::string& m : host.messages) std::fprintf(stderr, "vulkan consumer: validation: %s\n", m.c_str());
  if (!host.messages.empty()) return fail(std::to_string(host.messages.size()) + " validation message(s)");
  return consumer::checkMonochrome("vulkan consumer", in, out) ? 0 : 1;
}
