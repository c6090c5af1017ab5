// Image files: PNG (8-bit, read as RGBA8_SRGB: PNGs hold display-encoded
// colour) and Radiance .hdr (read as RGBA32F linear). Errors name the file.
#pragma once

#include <string>

#include "postfx/error.hpp"
#include "postfx/image.hpp"

namespace postfx::support {

// .png → RGBA8_SRGB (or RGBA8_UNORM when `srgb` is false); .hdr → RGBA32F.
// Any other extension is refused with WrongExtension.
Result<Image> loadImage(const std::string& path, bool srgb = true);

// Writes an 8-bit RGBA PNG. RGBA8 formats are written as stored; float
// formats are clamped to [0,1] and sRGB-encoded (they hold linear light).
Status savePng(const std::string& path, const Image& image);

// Writes a Radiance .hdr (RGB, linear; alpha dropped) from a float image or
// from 8-bit values decoded to linear.
Status saveHdr(const std::string& path, const Image& image);

}  // namespace postfx::support
