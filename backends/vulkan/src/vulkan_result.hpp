// VkResult names and the one way this backend turns a failed call into an Error.
#pragma once

#include <vulkan/vulkan.h>

#include <string_view>

#include "postfx/error.hpp"

namespace postfx::vulkan::detail {

const char* vkResultName(VkResult r);

// BackendError "<call> failed for '<subject>': VK_ERROR_..." (out-of-memory
// results map to BackendError too; the message says which, e.g.
// VK_ERROR_OUT_OF_HOST_MEMORY); VK_ERROR_DEVICE_LOST maps to DeviceLost.
Error vkFailure(std::string_view call, std::string_view subject, VkResult r);

}  // namespace postfx::vulkan::detail
