#include "vulkan_memory.hpp"

#include <cstdio>
#include <string>

#include "vulkan_result.hpp"

namespace postfx::vulkan::detail {

Result<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits,
                                VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                std::string_view what) {
  const VkMemoryPropertyFlags wanted[2] = {required | preferred, required};
  for (VkMemoryPropertyFlags flags : wanted) {
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
      if ((typeBits & (1u << i)) != 0 && (props.memoryTypes[i].propertyFlags & flags) == flags) {
        return i;
      }
    }
  }
  char detail[80];
  std::snprintf(detail, sizeof detail, " (memory type bits 0x%x, required property flags 0x%x)",
                typeBits, required);
  return makeError(ErrorCode::Unsupported,
                   "no Vulkan memory type suits " + std::string(what) + detail);
}

Result<HostBuffer> createHostBuffer(VkDevice device, const VkAllocationCallbacks* allocator,
                                    const VkPhysicalDeviceMemoryProperties& props, VkDeviceSize size,
                                    VkBufferUsageFlags usage, bool allowNonCoherent, std::string_view what) {
  HostBuffer b;
  b.size = size;
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = size;
  bi.usage = usage;
  bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  if (VkResult r = vkCreateBuffer(device, &bi, allocator, &b.buffer); r != VK_SUCCESS) {
    b.buffer = VK_NULL_HANDLE;
    return vkFailure("vkCreateBuffer", what, r);
  }
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device, b.buffer, &req);
  const VkMemoryPropertyFlags required =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
      (allowNonCoherent ? 0u : static_cast<VkMemoryPropertyFlags>(VK_MEMORY_PROPERTY_HOST_COHERENT_BIT));
  const VkMemoryPropertyFlags preferred =
      allowNonCoherent ? static_cast<VkMemoryPropertyFlags>(VK_MEMORY_PROPERTY_HOST_CACHED_BIT) : 0u;
  auto type = findMemoryType(props, req.memoryTypeBits, required, preferred, what);
  if (!type) {
    destroyHostBuffer(device, allocator, b);
    return type.error();
  }
  b.coherent = (props.memoryTypes[*type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = *type;
  if (VkResult r = vkAllocateMemory(device, &ai, allocator, &b.memory); r != VK_SUCCESS) {
    b.memory = VK_NULL_HANDLE;
    destroyHostBuffer(device, allocator, b);
    return vkFailure("vkAllocateMemory", what, r);
  }
  if (VkResult r = vkBindBufferMemory(device, b.buffer, b.memory, 0); r != VK_SUCCESS) {
    destroyHostBuffer(device, allocator, b);
    return vkFailure("vkBindBufferMemory", what, r);
  }
  if (VkResult r = vkMapMemory(device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped); r != VK_SUCCESS) {
    destroyHostBuffer(device, allocator, b);
    return vkFailure("vkMapMemory", what, r);
  }
  return b;
}

void destroyHostBuffer(VkDevice device, const VkAllocationCallbacks* allocator, HostBuffer& b) {
  if (b.buffer != VK_NULL_HANDLE) vkDestroyBuffer(device, b.buffer, allocator);
  if (b.memory != VK_NULL_HANDLE) vkFreeMemory(device, b.memory, allocator);  // unmaps implicitly
  b = HostBuffer{};
}

}  // namespace postfx::vulkan::detail
