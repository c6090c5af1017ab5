// Reads the screen Xvfb keeps in `-fbdir DIR` (DIR/Xvfb_screen0): an X Window
// Dump (XWD, version 7) of a TrueColor screen. The pixels are exactly what the
// X server holds, i.e. what reached the window system after every Vulkan layer
// (vkBasalt applies its effects inside vkQueuePresentKHR, where the
// application cannot read them back).
#pragma once

#include <string>

#include "postfx/error.hpp"
#include "postfx/image.hpp"

namespace postfx::vkbasalt {

// The dump as RGBA8_SRGB (the bytes as the server stores them: the swapchain
// is sRGB, so they are display-encoded), alpha 255. Refused, naming the file
// and the field: a truncated file, a version other than 7, a visual that is
// not TrueColor/DirectColor, bits per pixel other than 24 or 32.
Result<Image> loadXwd(const std::string& path);

}  // namespace postfx::vkbasalt
