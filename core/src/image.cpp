#include "postfx/image.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "postfx/color.hpp"

namespace postfx {

Image::Image(uint32_t w, uint32_t h, Format f)
    : width(w), height(h), format(f), bytes(size_t(w) * h * bytesPerPixel(f), 0) {}

PixelsD decode(const Image& image) {
  PixelsD out;
  out.width = image.width;
  out.height = image.height;
  const size_t n = image.pixelCount() * 4;
  out.rgba.resize(n);
  const uint8_t* src = image.bytes.data();
  for (size_t i = 0; i < n; ++i) {
    switch (image.format) {
      case Format::RGBA8_UNORM: out.rgba[i] = src[i] / 255.0; break;
      case Format::RGBA8_SRGB:
        out.rgba[i] = (i % 4 == 3) ? src[i] / 255.0 : srgbToLinear(src[i] / 255.0);
        break;
      case Format::RGBA16F: {
        uint16_t h;
        std::memcpy(&h, src + i * 2, 2);
        out.rgba[i] = halfToFloat(h);
        break;
      }
      case Format::RGBA32F: {
        float f;
        std::memcpy(&f, src + i * 4, 4);
        out.rgba[i] = f;
        break;
      }
    }
  }
  return out;
}

static uint8_t toUnorm8(double v) {
  if (!(v > 0.0)) return 0;  // also maps NaN to 0
  if (v >= 1.0) return 255;
  return uint8_t(std::lround(v * 255.0));
}

Image encode(const PixelsD& pixels, Format format) {
  Image out(pixels.width, pixels.height, format);
  const size_t n = pixels.rgba.size();
  uint8_t* dst = out.bytes.data();
  for (size_t i = 0; i < n; ++i) {
    const double v = pixels.rgba[i];
    switch (format) {
      case Format::RGBA8_UNORM: dst[i] = toUnorm8(v); break;
      case Format::RGBA8_SRGB:
        dst[i] = (i % 4 == 3) ? toUnorm8(v) : toUnorm8(linearToSrgb(std::clamp(v, 0.0, 1.0)));
        break;
      case Format::RGBA16F: {
        const uint16_t h = floatToHalf(float(v));
        std::memcpy(dst + i * 2, &h, 2);
        break;
      }
      case Format::RGBA32F: {
        const float f = float(v);
        std::memcpy(dst + i * 4, &f, 4);
        break;
      }
    }
  }
  return out;
}

}  // namespace postfx
