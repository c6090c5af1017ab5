// Headless mode: the instance (with validation layer and debug-utils
// messenger on request), the physical-device choice, and the logical device.
#pragma once

#include "postfx/error.hpp"
#include "postfx/vulkan/vulkan_device.hpp"

namespace postfx::vulkan::detail {

struct State;

// Fills state.instance, messenger, physicalDevice, device, queue, queueFamily
// and sets ownsDevice. On failure whatever was created is left in `state` for
// ~State to destroy.
Status createHeadlessObjects(State& state, const HeadlessOptions& options);

}  // namespace postfx::vulkan::detail
