// Pixel formats every backend supports, and the colour conventions attached to
// them. Memory layout is always RGBA, rows top-first, tightly packed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "postfx/export.hpp"

namespace postfx {

enum class Format : uint8_t {
  RGBA8_UNORM,  // 8-bit, values read/written as-is in [0,1]
  RGBA8_SRGB,   // 8-bit, sRGB-decoded on read, sRGB-encoded on write (RGB; A linear)
  RGBA16F,      // IEEE half per channel, linear
  RGBA32F,      // IEEE float per channel, linear
};

constexpr size_t bytesPerPixel(Format f) {
  switch (f) {
    case Format::RGBA8_UNORM:
    case Format::RGBA8_SRGB: return 4;
    case Format::RGBA16F: return 8;
    case Format::RGBA32F: return 16;
  }
  return 0;
}
constexpr bool isFloat(Format f) { return f == Format::RGBA16F || f == Format::RGBA32F; }
constexpr bool isSrgb(Format f) { return f == Format::RGBA8_SRGB; }

POSTFX_CORE_API std::string_view toString(Format f);  // "rgba8", "rgba8_srgb", "rgba16f", "rgba32f"
POSTFX_CORE_API std::optional<Format> parseFormat(std::string_view name);

}  // namespace postfx
