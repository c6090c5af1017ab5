// Host integration, Vulkan: postfx inside an application that owns the
// instance (with its own validation layer and debug messenger), device, queue
// and images, recording into the host's command buffers.
#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include <cstring>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "postfx/chain.hpp"
#include "postfx/support/test_images.hpp"
#include "postfx/vulkan/vulkan_device.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "gpu/host_integration_common.hpp"


namespace postfx::testing {
namespace {

using namespace host;

// ---------------------------------------------------------------- Vulkan host

// What the host's messenger saw (WARNING and ERROR only).
struct HostMessages {
  std::vector<std::string> lines;
};

VKAPI_ATTR VkBool32 VKAPI_CALL recordHostMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                 VkDebugUtilsMessageTypeFlagsEXT,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    static_cast<HostMessages*>(user)->lines.emplace_back(data && data->pMessage ? data->pMessage : "(null)");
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

uint32_t findMemoryType(VkPhysicalDevice physical, uint32_t typeBits, VkMemoryPropertyFlags wanted) {
  VkPhysicalDeviceMemoryProperties props;
  vkGetPhysicalDeviceMemoryProperties(physical, &props);
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  return UINT32_MAX;
}

// The host application: instance + messenger, device, queue, a command pool
// for its own one-off work. Destroyed in reverse order.
class VulkanHost {
 public:
  HostMessages messages;
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t family = 0;
  VkCommandPool pool = VK_NULL_HANDLE;

  // Returns an empty string on success, else what failed.
  std::string create() {
    const char* layer = "VK_LAYER_KHRONOS_validation";
    if (!hasLayer(layer)) return "VK_LAYER_KHRONOS_validation is not installed";
    VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    mi.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    mi.pfnUserCallback = recordHostMessage;
    mi.pUserData = &messages;
    const char* ext = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "postfx host integration test";
    app.apiVersion = VK_API_VERSION_1_1;
    VkInstanceCreateInfo ii{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ii.pNext = &mi;  // also covers instance creation and destruction
    ii.pApplicationInfo = &app;
    ii.enabledLayerCount = 1;
    ii.ppEnabledLayerNames = &layer;
    ii.enabledExtensionCount = 1;
    ii.ppEnabledExtensionNames = &ext;
    if (VkResult r = vkCreateInstance(&ii, nullptr, &instance); r != VK_SUCCESS) {
      instance = VK_NULL_HANDLE;
      return "vkCreateInstance failed: " + std::to_string(r);
    }
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!createMessenger || createMessenger(instance, &mi, nullptr, &messenger) != VK_SUCCESS)
      return "vkCreateDebugUtilsMessengerEXT failed";

    uint32_t n = 0;
    vkEnumeratePhysicalDevices(instance, &n, nullptr);
    std::vector<VkPhysicalDevice> physicals(n);
    vkEnumeratePhysicalDevices(instance, &n, physicals.data());
    for (VkPhysicalDevice p : physicals) {
      VkPhysicalDeviceProperties props;
      vkGetPhysicalDeviceProperties(p, &props);
      if (props.apiVersion < VK_API_VERSION_1_1) continue;
      uint32_t qn = 0;
      vkGetPhysicalDeviceQueueFamilyProperties(p, &qn, nullptr);
      std::vector<VkQueueFamilyProperties> families(qn);
      vkGetPhysicalDeviceQueueFamilyProperties(p, &qn, families.data());
      for (uint32_t i = 0; i < qn; ++i) {
        if (families[i].queueCount > 0 && (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) {
          physical = p;
          family = i;
          break;
        }
      }
      if (physical) {
        std::cout << "  host physical device: " << props.deviceName << ", queue family " << family << "\n";
        break;
      }
    }
    if (!physical) return "no Vulkan 1.1 physical device with a graphics queue";

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qi.queueFamilyIndex = family;
    qi.queueCount = 1;
    qi.pQueuePriorities = &priority;
    VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    di.queueCreateInfoCount = 1;
    di.pQueueCreateInfos = &qi;
    if (VkResult r = vkCreateDevice(physical, &di, nullptr, &device); r != VK_SUCCESS) {
      device = VK_NULL_HANDLE;
      return "vkCreateDevice failed: " + std::to_string(r);
    }
    vkGetDeviceQueue(device, family, 0, &queue);
    VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pi.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pi.queueFamilyIndex = family;
    if (vkCreateCommandPool(device, &pi, nullptr, &pool) != VK_SUCCESS) return "vkCreateCommandPool failed";
    return {};
  }

  ~VulkanHost() {
    if (device) {
      vkDeviceWaitIdle(device);
      if (pool) vkDestroyCommandPool(device, pool, nullptr);
      vkDestroyDevice(device, nullptr);
    }
    if (messenger) {
      auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
      if (destroyMessenger) destroyMessenger(instance, messenger, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
  }

  // Records `body` into a one-off command buffer, submits it and waits.
  template <class Body>
  bool oneShot(Body&& body) {
    VkCommandBufferAllocateInfo ca{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ca.commandPool = pool;
    ca.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ca.commandBufferCount = 1;
    VkCommandBuffer cb = VK_NULL_HANDLE;
    if (vkAllocateCommandBuffers(device, &ca, &cb) != VK_SUCCESS) return false;
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vkBeginCommandBuffer(cb, &bi);
    body(cb);
    vkEndCommandBuffer(cb);
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cb;
    const bool ok = vkQueueSubmit(queue, 1, &si, VK_NULL_HANDLE) == VK_SUCCESS && vkQueueWaitIdle(queue) == VK_SUCCESS;
    vkFreeCommandBuffers(device, pool, 1, &cb);
    return ok;
  }
};

void barrier(VkCommandBuffer cb, VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags srcAccess,
             VkAccessFlags dstAccess, VkPipelineStageFlags srcStage, VkPipelineStageFlags dstStage) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = srcAccess;
  b.dstAccessMask = dstAccess;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cb, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

// A host-owned RGBA8 image with its own memory.
struct HostImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
};

bool createHostImage(VulkanHost& host, uint32_t w, uint32_t h, HostImage& out) {
  VkImageCreateInfo ic{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ic.imageType = VK_IMAGE_TYPE_2D;
  ic.format = VK_FORMAT_R8G8B8A8_UNORM;
  ic.extent = {w, h, 1};
  ic.mipLevels = 1;
  ic.arrayLayers = 1;
  ic.samples = VK_SAMPLE_COUNT_1_BIT;
  ic.tiling = VK_IMAGE_TILING_OPTIMAL;
  ic.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
             VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ic.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ic.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  if (vkCreateImage(host.device, &ic, nullptr, &out.image) != VK_SUCCESS) return false;
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(host.device, out.image, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = findMemoryType(host.physical, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (ai.memoryTypeIndex == UINT32_MAX) ai.memoryTypeIndex = findMemoryType(host.physical, req.memoryTypeBits, 0);
  if (vkAllocateMemory(host.device, &ai, nullptr, &out.memory) != VK_SUCCESS) return false;
  if (vkBindImageMemory(host.device, out.image, out.memory, 0) != VK_SUCCESS) return false;
  // UNDEFINED -> SHADER_READ_ONLY_OPTIMAL, the layout postfx expects.
  return host.oneShot([&](VkCommandBuffer cb) {
    barrier(cb, out.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 0,
            VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  });
}

void destroyHostImage(VulkanHost& host, HostImage& img) {
  if (img.image) vkDestroyImage(host.device, img.image, nullptr);
  if (img.memory) vkFreeMemory(host.device, img.memory, nullptr);
  img = {};
}

// The host reads its image back itself (expects SHADER_READ_ONLY_OPTIMAL, as
// postfx must have left it, and puts it back in that layout).
bool hostReadback(VulkanHost& host, VkImage image, uint32_t w, uint32_t h, std::vector<uint8_t>& bytes) {
  const VkDeviceSize size = VkDeviceSize{w} * h * 4;
  VkBufferCreateInfo bc{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bc.size = size;
  bc.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  bc.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  if (vkCreateBuffer(host.device, &bc, nullptr, &buffer) != VK_SUCCESS) return false;
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(host.device, buffer, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = findMemoryType(host.physical, req.memoryTypeBits,
                                      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  bool ok = ai.memoryTypeIndex != UINT32_MAX && vkAllocateMemory(host.device, &ai, nullptr, &memory) == VK_SUCCESS &&
            vkBindBufferMemory(host.device, buffer, memory, 0) == VK_SUCCESS;
  if (ok) {
    ok = host.oneShot([&](VkCommandBuffer cb) {
      barrier(cb, image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
              VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
              VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
              VK_PIPELINE_STAGE_TRANSFER_BIT);
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageExtent = {w, h, 1};
      vkCmdCopyImageToBuffer(cb, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
      barrier(cb, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 0,
              VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
      VkBufferMemoryBarrier bb{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
      bb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      bb.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
      bb.srcQueueFamilyIndex = bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      bb.buffer = buffer;
      bb.size = VK_WHOLE_SIZE;
      vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &bb, 0,
                           nullptr);
    });
  }
  if (ok) {
    void* mapped = nullptr;
    ok = vkMapMemory(host.device, memory, 0, size, 0, &mapped) == VK_SUCCESS;
    if (ok) {
      bytes.assign(static_cast<const uint8_t*>(mapped), static_cast<const uint8_t*>(mapped) + size);
      vkUnmapMemory(host.device, memory);
    }
  }
  vkDestroyBuffer(host.device, buffer, nullptr);
  if (memory) vkFreeMemory(host.device, memory, nullptr);
  return ok;
}

std::string listMessages(const std::vector<std::string>& lines) {
  std::ostringstream s;
  s << lines.size() << " host validation message(s):";
  for (const auto& l : lines) s << "\n  " << l;
  return s.str();
}

TEST(HostIntegration, vulkan_hostDeviceAndImportedImages) {
  VulkanHost host;
  const std::string hostError = host.create();
  ASSERT_TRUE(hostError.empty()) << hostError;

  HostImage images[2];
  for (auto& img : images) ASSERT_TRUE(createHostImage(host, kWidth, kHeight, img)) << "host image";

  const Image input = encode(support::photoLike(kWidth, kHeight), Format::RGBA8_UNORM);
  Image viaImport, viaOwn, viaSecondImport;
  {
    auto created = vulkan::createDevice({host.instance, host.physical, host.device, host.queue, host.family});
    ASSERT_TRUE(created.ok()) << created.error().describe();
    vulkan::VulkanDevice& device = **created;

    auto a = device.importImage({images[0].image, VK_FORMAT_R8G8B8A8_UNORM, kWidth, kHeight});
    ASSERT_TRUE(a.ok()) << a.error().describe();
    auto b = device.importImage({images[1].image, VK_FORMAT_R8G8B8A8_UNORM, kWidth, kHeight});
    ASSERT_TRUE(b.ok()) << b.error().describe();
    auto desc = device.describe(*a);
    ASSERT_TRUE(desc.ok()) << desc.error().describe();
    EXPECT_EQ(desc->width, kWidth);
    EXPECT_EQ(desc->height, kHeight);
    EXPECT_EQ(desc->format, Format::RGBA8_UNORM);

    // The imported image as a chain input, uploaded through postfx.
    ASSERT_TRUE(device.upload(*a, input.bytes).ok());
    {
      auto chain = makeChain(device, kSteps);
      viaImport = applyAndRead(device, *chain, *a);
    }
    // The same chain on a texture postfx created itself.
    {
      auto own = device.createTexture({kWidth, kHeight, Format::RGBA8_UNORM});
      ASSERT_TRUE(own.ok()) << own.error().describe();
      ASSERT_TRUE(device.upload(*own, input.bytes).ok());
      auto chain = makeChain(device, kSteps);
      viaOwn = applyAndRead(device, *chain, *own);
      device.destroyTexture(*own);
    }
    ASSERT_FALSE(viaImport.bytes.empty());
    expectIdentical(viaImport, viaOwn, "imported input vs postfx texture");
    EXPECT_FALSE(viaImport.bytes == input.bytes) << "the chain changed nothing";

    // The second imported image: holds the first result, read by a chain.
    ASSERT_TRUE(device.upload(*b, viaImport.bytes).ok());
    {
      auto chain = makeChain(device, {"copy"});
      viaSecondImport = applyAndRead(device, *chain, *b);
    }
    expectIdentical(viaSecondImport, viaImport, "copy of second imported image");
    // The imported input was only read: still the uploaded bytes.
    Image stillInput(kWidth, kHeight, Format::RGBA8_UNORM);
    ASSERT_TRUE(device.download(*a, stillInput.bytes).ok());
    EXPECT_TRUE(stillInput.bytes == input.bytes) << "imported input modified";

    device.destroyTexture(*a);
    device.destroyTexture(*b);
    {
      auto stale = device.describe(*a);
      ASSERT_FALSE(stale.ok()) << "destroyed handle still described";
      EXPECT_EQ(stale.error().code, ErrorCode::InvalidHandle);
    }
    EXPECT_TRUE(device.debugMessages().empty()) << "host mode records only forwarded messages";
  }  // the postfx device goes first

  // The images outlived postfx, in SHADER_READ_ONLY_OPTIMAL with their
  // contents: the host reads them back itself (the layer checks the layout).
  std::vector<uint8_t> bytes;
  ASSERT_TRUE(hostReadback(host, images[0].image, kWidth, kHeight, bytes));
  EXPECT_TRUE(bytes == input.bytes) << "host readback of image 0";
  ASSERT_TRUE(hostReadback(host, images[1].image, kWidth, kHeight, bytes));
  EXPECT_TRUE(bytes == viaImport.bytes) << "host readback of image 1";

  for (auto& img : images) destroyHostImage(host, img);
  EXPECT_TRUE(host.messages.lines.empty()) << listMessages(host.messages.lines);
}

// Host-recorded frames: the host's frames-in-flight loop (two command
// buffers, two fences), postfx recording into the host's command buffer
// between beginFrame and endFrame. Checked against the same chain run on
// postfx's own submissions: bit-identical outputs; canny's hysteresis runs
// its bound unchecked inside frames (and still reaches the same fixed
// point); a texture destroyed inside a frame outlives the frame's work (the
// validation layer would report a destroyed image in use); a parameter that
// regenerates a lookup uploads inside a frame; download inside a frame is
// refused; no host validation message anywhere.
TEST(HostIntegration, vulkan_hostRecordedFrames) {
  VulkanHost host;
  const std::string hostError = host.create();
  ASSERT_TRUE(hostError.empty()) << hostError;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pi.queueFamilyIndex = host.family;
  ASSERT_EQ(vkCreateCommandPool(host.device, &pi, nullptr, &pool), VK_SUCCESS);
  VkCommandBuffer cbs[2] = {};
  VkCommandBufferAllocateInfo ca{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ca.commandPool = pool;
  ca.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ca.commandBufferCount = 2;
  ASSERT_EQ(vkAllocateCommandBuffers(host.device, &ca, cbs), VK_SUCCESS);
  VkFence fences[2] = {};
  for (VkFence& f : fences) {
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    ASSERT_EQ(vkCreateFence(host.device, &fi, nullptr, &f), VK_SUCCESS);
  }

  const Image input = encode(support::photoLike(64, 40), Format::RGBA8_UNORM);
  const std::vector<EffectStep> steps = {{"sepia", {}}, {"gaussian_blur", {{"sigma", 1.5}}}, {"canny", {{"max_iterations", int64_t(64)}}}};
  {
    vulkan::HostContext context{host.instance, host.physical, host.device, host.queue, host.family};
    context.framesInFlight = 2;
    auto created = vulkan::createDevice(context);
    ASSERT_TRUE(created.ok()) << created.error().describe();
    vulkan::VulkanDevice& device = **created;
    auto in = device.createTexture({input.width, input.height, input.format});
    ASSERT_TRUE(in.ok());
    ASSERT_TRUE(device.upload(*in, input.bytes).ok());
    Chain chain(device, testRegistry());
    std::vector<EffectHandle> handles;
    for (const auto& st : steps) {
      auto h = chain.insert(st.name, st.params);
      ASSERT_TRUE(h.ok()) << h.error().describe();
      handles.push_back(*h);
    }
    // The expectation: postfx's own submissions (canny checks and converges).
    auto expectedFor = [&](const char* method) {
      EXPECT_TRUE(chain.setParam(handles[0], "method", std::string(method)).ok());
      Image img = applyAndRead(device, chain, *in);
      EXPECT_EQ(chain.lastIterations()[0].checkEvery, 8u);
      EXPECT_TRUE(chain.lastIterations()[0].converged);
      std::cout << "  own submission, sepia " << method << ": canny " << chain.lastIterations()[0].iterations
                << " runs, converged\n";
      return img;
    };
    const Image expectedYiq = expectedFor("yiq");
    const Image expectedLut = expectedFor("lut");
    ASSERT_TRUE(chain.setParam(handles[0], "method", std::string("yiq")).ok());

    uint64_t submitted = 0;
    for (int frame = 0; frame < 6; ++frame) {
      const int k = frame % 2;
      ASSERT_EQ(vkWaitForFences(host.device, 1, &fences[k], VK_TRUE, UINT64_MAX), VK_SUCCESS);
      ASSERT_EQ(vkResetFences(host.device, 1, &fences[k]), VK_SUCCESS);
      ASSERT_EQ(vkResetCommandBuffer(cbs[k], 0), VK_SUCCESS);
      VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
      bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
      ASSERT_EQ(vkBeginCommandBuffer(cbs[k], &bi), VK_SUCCESS);
      ASSERT_TRUE(device.beginFrame(cbs[k]).ok());
      EXPECT_FALSE(device.beginFrame(cbs[k]).ok()) << "frames do not nest";
      EXPECT_FALSE(device.readsBackWithinFrame());
      if (frame == 3) ASSERT_TRUE(chain.setParam(handles[0], "method", std::string("lut")).ok());  // uploads a lookup
      // Frame 2 reads a texture that is destroyed before the host submits.
      TextureHandle source = *in;
      TextureHandle temporary;
      if (frame == 2) {
        auto t = device.createTexture({input.width, input.height, input.format});
        ASSERT_TRUE(t.ok());
        ASSERT_TRUE(device.upload(*t, input.bytes).ok());
        temporary = source = *t;
      }
      auto out = chain.apply({source});
      ASSERT_TRUE(out.ok()) << out.error().describe();
      const IterationReport r = chain.lastIterations()[0];
      EXPECT_EQ(r.checkEvery, 0u) << "no readback inside a host frame";
      EXPECT_EQ(r.iterations, 64u) << "so the bound runs";
      EXPECT_FALSE(r.converged);
      Image refused(input.width, input.height, input.format);
      auto d = device.download(*out, refused.bytes);
      EXPECT_FALSE(d.ok()) << "download inside a host frame";
      if (!d.ok() && frame == 0) std::cout << "  refused as expected: " << d.error().describe() << "\n";
      if (temporary) device.destroyTexture(temporary);
      ASSERT_TRUE(device.endFrame().ok());
      EXPECT_TRUE(device.readsBackWithinFrame());
      ASSERT_EQ(vkEndCommandBuffer(cbs[k]), VK_SUCCESS);
      VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
      si.commandBufferCount = 1;
      si.pCommandBuffers = &cbs[k];
      ASSERT_EQ(vkQueueSubmit(host.queue, 1, &si, fences[k]), VK_SUCCESS);
      ++submitted;
      if (frame == 2 || frame == 5) {  // the host waits, then reads the result outside a frame
        ASSERT_EQ(vkWaitForFences(host.device, 1, &fences[k], VK_TRUE, UINT64_MAX), VK_SUCCESS);
        Image got(input.width, input.height, input.format);
        ASSERT_TRUE(device.download(*out, got.bytes).ok());
        expectIdentical(got, frame == 2 ? expectedYiq : expectedLut,
                        frame == 2 ? "host frame 2 vs own submission" : "host frame 5 (lut) vs own submission");
      }
    }
    EXPECT_FALSE(device.endFrame().ok()) << "endFrame without beginFrame";
    EXPECT_FALSE(device.beginFrame(VK_NULL_HANDLE).ok());
    std::cout << "  " << submitted << " host frames submitted\n";
    vkWaitForFences(host.device, 2, fences, VK_TRUE, UINT64_MAX);
    device.destroyTexture(*in);
  }
  for (VkFence f : fences) vkDestroyFence(host.device, f, nullptr);
  vkDestroyCommandPool(host.device, pool, nullptr);
  EXPECT_TRUE(host.messages.lines.empty()) << listMessages(host.messages.lines);
}

// nativeImage: the VkImage behind a chain's output, read by the host in its
// own command buffer right after endFrame (a barrier from the chain's
// colour-attachment writes, a copy, the layout put back), equals download().
TEST(HostIntegration, vulkan_nativeImageReadInHostCommandBuffer) {
  VulkanHost host;
  const std::string hostError = host.create();
  ASSERT_TRUE(hostError.empty()) << hostError;
  const Image input = encode(support::photoLike(kWidth, kHeight), Format::RGBA8_UNORM);
  std::vector<uint8_t> copied;
  Image downloaded(kWidth, kHeight, Format::RGBA8_UNORM);
  {
    vulkan::HostContext context{host.instance, host.physical, host.device, host.queue, host.family};
    context.framesInFlight = 1;
    auto created = vulkan::createDevice(context);
    ASSERT_TRUE(created.ok()) << created.error().describe();
    vulkan::VulkanDevice& device = **created;
    {
      auto bad = device.nativeImage(TextureHandle{12345});
      ASSERT_FALSE(bad.ok());
      EXPECT_EQ(bad.error().code, ErrorCode::InvalidHandle);
      std::cout << "  refused as expected: " << bad.error().describe() << "\n";
    }
    auto in = device.createTexture({kWidth, kHeight, Format::RGBA8_UNORM});
    ASSERT_TRUE(in.ok());
    ASSERT_TRUE(device.upload(*in, input.bytes).ok());
    auto chain = makeChain(device, {"sepia", "monochrome"});

    // The host's readback buffer.
    const VkDeviceSize size = VkDeviceSize{kWidth} * kHeight * 4;
    VkBufferCreateInfo bc{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bc.size = size;
    bc.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateBuffer(host.device, &bc, nullptr, &buffer), VK_SUCCESS);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(host.device, buffer, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = findMemoryType(host.physical, req.memoryTypeBits,
                                        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    ASSERT_EQ(vkAllocateMemory(host.device, &ai, nullptr, &memory), VK_SUCCESS);
    ASSERT_EQ(vkBindBufferMemory(host.device, buffer, memory, 0), VK_SUCCESS);

    TextureHandle output;
    bool recorded = false;
    ASSERT_TRUE(host.oneShot([&](VkCommandBuffer cb) {
      if (!device.beginFrame(cb).ok()) return;
      auto out = chain->apply({*in});
      if (!device.endFrame().ok() || !out.ok()) return;
      auto image = device.nativeImage(*out);
      if (!image.ok()) return;
      output = *out;
      barrier(cb, *image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
              VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
              VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageExtent = {kWidth, kHeight, 1};
      vkCmdCopyImageToBuffer(cb, *image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
      barrier(cb, *image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 0,
              VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
      VkBufferMemoryBarrier bb{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
      bb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      bb.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
      bb.srcQueueFamilyIndex = bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      bb.buffer = buffer;
      bb.size = VK_WHOLE_SIZE;
      vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &bb, 0,
                           nullptr);
      recorded = true;
    }));
    ASSERT_TRUE(recorded) << "host frame, apply or nativeImage failed";
    void* mapped = nullptr;
    ASSERT_EQ(vkMapMemory(host.device, memory, 0, size, 0, &mapped), VK_SUCCESS);
    copied.assign(static_cast<const uint8_t*>(mapped), static_cast<const uint8_t*>(mapped) + size);
    vkUnmapMemory(host.device, memory);
    // Outside the frame postfx submits its own copy: the image is back in
    // SHADER_READ_ONLY_OPTIMAL (the layer would report a wrong layout).
    ASSERT_TRUE(device.download(output, downloaded.bytes).ok());
    vkDestroyBuffer(host.device, buffer, nullptr);
    vkFreeMemory(host.device, memory, nullptr);
    device.destroyTexture(*in);
  }
  Image viaNative(kWidth, kHeight, Format::RGBA8_UNORM);
  viaNative.bytes = copied;
  expectIdentical(viaNative, downloaded, "host copy of nativeImage vs download");
  EXPECT_FALSE(downloaded.bytes == input.bytes) << "the chain changed nothing";
  EXPECT_TRUE(host.messages.lines.empty()) << listMessages(host.messages.lines);
}

}  // namespace
}  // namespace postfx::testing
