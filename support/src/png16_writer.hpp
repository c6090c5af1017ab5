// A minimal 16-bit RGBA PNG encoder (stb_image_write only writes 8 bits):
// signature, IHDR (bit depth 16, colour type 6), one IDAT (rows with filter
// type 0, zlib-compressed by stb), IEND.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace postfx::support::detail {

// `rgba`: width*height*4 codes, top row first. Empty on an encoder failure.
std::optional<std::vector<uint8_t>> encodePng16(uint32_t width, uint32_t height, const std::vector<uint16_t>& rgba);

}  // namespace postfx::support::detail
