// Square-strip LUT images (the layout vkBasalt and ReShade read): decoding a
// PNG strip and reading the table out of its pixels (color_lut.hpp).
#include <cstring>
#include <memory>

#include <stb_image.h>

#include "postfx/color_lut.hpp"

namespace postfx {
namespace {

Error stripError(const std::string& path, const std::string& message) {
  return makeError(ErrorCode::ParseError, message, {path, 0, 0});
}

uint32_t bigEndian32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

// N with width = N·N, height = N, N in [2, 64]; 0 when there is none.
uint32_t stripSize(uint32_t width, uint32_t height) {
  if (height < kMinLutSize || height > kMaxLut3DSize || width != height * height) return 0;
  return height;
}

Error badSize(const std::string& path, uint32_t width, uint32_t height) {
  return stripError(path, "a strip LUT is N*N x N pixels (N tiles of N x N, N in [" + std::to_string(kMinLutSize) +
                              ", " + std::to_string(kMaxLut3DSize) + "]), this image is " + std::to_string(width) +
                              "x" + std::to_string(height));
}

}  // namespace

Result<ColorLut> lutFromStrip(const std::string& path, uint32_t width, uint32_t height, std::span<const double> rgba) {
  const uint32_t n = stripSize(width, height);
  if (!n) return badSize(path, width, height);
  if (rgba.size() != size_t(width) * height * 4)
    return stripError(path, "strip pixels: " + std::to_string(rgba.size()) + " values for " + std::to_string(width) +
                                "x" + std::to_string(height) + " RGBA pixels");
  ColorLut lut;
  lut.dimensions = 3;
  lut.size = n;
  lut.rgb.resize(size_t(n) * n * n * 3);
  for (uint32_t b = 0; b < n; ++b)
    for (uint32_t g = 0; g < n; ++g)
      for (uint32_t r = 0; r < n; ++r) {
        const double* px = &rgba[(size_t(g) * width + r + size_t(n) * b) * 4];
        double* e = &lut.rgb[(r + size_t(n) * (g + size_t(n) * b)) * 3];
        e[0] = px[0], e[1] = px[1], e[2] = px[2];
      }
  return lut;
}

Result<ColorLut> decodePngStrip(const std::string& path, std::span<const uint8_t> bytes) {
  static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), signature, 8) != 0) return stripError(path, "not a PNG file");
  // IHDR is the first chunk: check the size before anything is decoded.
  if (bytes.size() < 33 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0)
    return stripError(path, "PNG has no IHDR chunk at byte 8 (truncated or corrupt)");
  const uint32_t w = bigEndian32(bytes.data() + 16), h = bigEndian32(bytes.data() + 20);
  if (!stripSize(w, h)) return badSize(path, w, h);
  const int len = int(std::min<size_t>(bytes.size(), size_t(INT32_MAX)));
  int sw = 0, sh = 0, channels = 0;
  std::vector<double> rgba(size_t(w) * h * 4);
  if (stbi_is_16_bit_from_memory(bytes.data(), len)) {
    std::unique_ptr<stbi_us, void (*)(void*)> data(stbi_load_16_from_memory(bytes.data(), len, &sw, &sh, &channels, 4),
                                                   stbi_image_free);
    if (!data) return stripError(path, std::string("PNG: ") + stbi_failure_reason());
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = data.get()[i] / 65535.0;
  } else {
    std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load_from_memory(bytes.data(), len, &sw, &sh, &channels, 4),
                                                   stbi_image_free);
    if (!data) return stripError(path, std::string("PNG: ") + stbi_failure_reason());
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = data.get()[i] / 255.0;
  }
  if (uint32_t(sw) != w || uint32_t(sh) != h) return badSize(path, uint32_t(sw), uint32_t(sh));
  return lutFromStrip(path, w, h, rgba);
}

}  // namespace postfx
