// The demo's two modes. Both return the process exit code (0 ok, 1 a failure
// named on stderr).
#pragma once

#include "app/demo_args.hpp"

namespace postfx::demo {

// --headless: frames N as DIR/frame_NNNN.png, DIR/contact_sheet.png and, with
// --dump-buffers, DIR/frame_NNNN_<buffer>.pfm for every buffer rendered.
int runHeadless(const DemoArgs& args);

// A GLFW window (GL 4.5 core context, or a Vulkan surface + swapchain)
// showing the chain's output live; --frames N closes it after N frames.
int runWindowed(const DemoArgs& args);

}  // namespace postfx::demo
