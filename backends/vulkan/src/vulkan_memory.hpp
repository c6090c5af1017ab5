// Memory-type selection and the host-visible buffers of the backend (upload
// staging, download readback, uniform ring): persistently mapped, one
// allocation each.
#pragma once

#include <vulkan/vulkan.h>

#include <string_view>

#include "postfx/error.hpp"

namespace postfx::vulkan::detail {

struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
  bool coherent = true;
};

// The first memory type allowed by `typeBits` that has all of `required`,
// preferring one that also has `preferred`; Unsupported naming `what` if none.
Result<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& props, uint32_t typeBits,
                                VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                std::string_view what);

// A mapped HOST_VISIBLE buffer; HOST_COHERENT is required unless
// `allowNonCoherent` (then HOST_CACHED is preferred and callers invalidate).
// `allocator` (may be null) goes to every create/allocate/free/destroy call.
// On failure nothing is left behind.
Result<HostBuffer> createHostBuffer(VkDevice device, const VkAllocationCallbacks* allocator,
                                    const VkPhysicalDeviceMemoryProperties& props, VkDeviceSize size,
                                    VkBufferUsageFlags usage, bool allowNonCoherent, std::string_view what);
void destroyHostBuffer(VkDevice device, const VkAllocationCallbacks* allocator, HostBuffer& b);

}  // namespace postfx::vulkan::detail
