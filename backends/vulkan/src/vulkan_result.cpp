#include "vulkan_result.hpp"

#include <string>

namespace postfx::vulkan::detail {

const char* vkResultName(VkResult r) {
  switch (r) {
#define POSTFX_VK_CASE(x) \
  case x: return #x;
    POSTFX_VK_CASE(VK_SUCCESS)
    POSTFX_VK_CASE(VK_NOT_READY)
    POSTFX_VK_CASE(VK_TIMEOUT)
    POSTFX_VK_CASE(VK_EVENT_SET)
    POSTFX_VK_CASE(VK_EVENT_RESET)
    POSTFX_VK_CASE(VK_INCOMPLETE)
    POSTFX_VK_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    POSTFX_VK_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    POSTFX_VK_CASE(VK_ERROR_INITIALIZATION_FAILED)
    POSTFX_VK_CASE(VK_ERROR_DEVICE_LOST)
    POSTFX_VK_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    POSTFX_VK_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    POSTFX_VK_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    POSTFX_VK_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    POSTFX_VK_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    POSTFX_VK_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    POSTFX_VK_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    POSTFX_VK_CASE(VK_ERROR_FRAGMENTED_POOL)
    POSTFX_VK_CASE(VK_ERROR_UNKNOWN)
    POSTFX_VK_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    POSTFX_VK_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    POSTFX_VK_CASE(VK_ERROR_FRAGMENTATION)
    POSTFX_VK_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    POSTFX_VK_CASE(VK_ERROR_INVALID_SHADER_NV)
#undef POSTFX_VK_CASE
    default: return "VkResult (unnamed)";
  }
}

Error vkFailure(std::string_view call, std::string_view subject, VkResult r) {
  std::string msg(call);
  msg += " failed for '";
  msg += subject;
  msg += "': ";
  msg += vkResultName(r);
  if (std::string_view(vkResultName(r)) == "VkResult (unnamed)") {
    msg += " " + std::to_string(static_cast<int>(r));
  }
  return makeError(r == VK_ERROR_DEVICE_LOST ? ErrorCode::DeviceLost : ErrorCode::BackendError, std::move(msg));
}

}  // namespace postfx::vulkan::detail
