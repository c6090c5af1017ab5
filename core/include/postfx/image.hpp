// A CPU-side image: the unit of upload/download and of file I/O.
// Rows are stored top row first; pixels are RGBA; no padding between rows.
#pragma once

#include <cstdint>
#include <vector>

#include "postfx/export.hpp"
#include "postfx/format.hpp"

namespace postfx {

struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  Format format = Format::RGBA8_UNORM;
  std::vector<uint8_t> bytes;  // width * height * bytesPerPixel(format)

  Image() = default;
  POSTFX_CORE_API Image(uint32_t w, uint32_t h, Format f);
  size_t pixelCount() const { return size_t(width) * height; }
  size_t byteSize() const { return pixelCount() * bytesPerPixel(format); }
};

// Pixels as doubles in the shader's view: what a shader reads from a texture of
// this format (sRGB formats decoded to linear, halves widened).
struct PixelsD {
  uint32_t width = 0, height = 0;
  std::vector<double> rgba;  // 4 per pixel, top row first
  double* at(uint32_t x, uint32_t y) { return &rgba[(size_t(y) * width + x) * 4]; }
  const double* at(uint32_t x, uint32_t y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

// Decode to the values a shader would read.
POSTFX_CORE_API PixelsD decode(const Image& image);
// Encode shader-view values the way a render target of `format` stores them:
// UNORM clamps to [0,1] and rounds to nearest; sRGB encodes first; half rounds
// to nearest even.
POSTFX_CORE_API Image encode(const PixelsD& pixels, Format format);

}  // namespace postfx
