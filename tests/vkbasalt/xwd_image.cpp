#include "vkbasalt/xwd_image.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

namespace postfx::vkbasalt {

namespace {

// XWDFileHeader: 25 big-endian CARD32 fields, then the window name.
enum Field : size_t {
  kHeaderSize, kVersion, kPixmapFormat, kDepth, kWidth, kHeight, kXOffset, kByteOrder, kBitmapUnit,
  kBitOrder, kBitmapPad, kBitsPerPixel, kBytesPerLine, kVisualClass, kRedMask, kGreenMask, kBlueMask,
  kBitsPerRgb, kColormapEntries, kColorCount, kFieldCount = 25
};
constexpr size_t kColorEntryBytes = 12;  // XWDColor: pixel, r, g, b (CARD32 + 3 CARD16), flags, pad

Error bad(const std::string& path, const std::string& what) {
  return makeError(ErrorCode::ParseError, "'" + path + "': not a readable Xvfb screen dump: " + what);
}

uint8_t channel(uint32_t pixel, uint32_t mask) {
  if (mask == 0) return 0;
  const int shift = std::countr_zero(mask);
  const uint32_t max = mask >> shift;
  return uint8_t(((pixel & mask) >> shift) * 255u / max);
}

}  // namespace

Result<Image> loadXwd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(ErrorCode::FileNotFound, "'" + path + "': cannot be opened");
  const std::vector<uint8_t> d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (d.size() < kFieldCount * 4) return bad(path, "shorter than the XWD header");
  std::array<uint32_t, kFieldCount> f{};
  for (size_t i = 0; i < kFieldCount; ++i)
    f[i] = uint32_t(d[i * 4]) << 24 | uint32_t(d[i * 4 + 1]) << 16 | uint32_t(d[i * 4 + 2]) << 8 | d[i * 4 + 3];
  if (f[kVersion] != 7) return bad(path, "file_version " + std::to_string(f[kVersion]) + ", expected 7");
  if (f[kVisualClass] != 4 && f[kVisualClass] != 5)
    return bad(path, "visual_class " + std::to_string(f[kVisualClass]) + ", expected TrueColor (4) or DirectColor (5)");
  const uint32_t bpp = f[kBitsPerPixel];
  if (bpp != 24 && bpp != 32) return bad(path, "bits_per_pixel " + std::to_string(bpp) + ", expected 24 or 32");
  const uint32_t w = f[kWidth], h = f[kHeight], stride = f[kBytesPerLine];
  if (w == 0 || h == 0 || w > 16384 || h > 16384 || stride < w * (bpp / 8))
    return bad(path, "size " + std::to_string(w) + "x" + std::to_string(h) + ", bytes_per_line " + std::to_string(stride));
  const size_t offset = size_t(f[kHeaderSize]) + size_t(f[kColorCount]) * kColorEntryBytes;
  if (d.size() < offset + size_t(stride) * h)
    return bad(path, "truncated: " + std::to_string(d.size()) + " bytes, the pixels end at " +
                         std::to_string(offset + size_t(stride) * h));
  const bool msbFirst = f[kByteOrder] != 0;
  Image img(w, h, Format::RGBA8_SRGB);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const uint8_t* p = &d[offset + size_t(y) * stride + size_t(x) * (bpp / 8)];
      uint32_t v = 0;
      for (uint32_t b = 0; b < bpp / 8; ++b) v |= uint32_t(p[msbFirst ? bpp / 8 - 1 - b : b]) << (8 * b);
      uint8_t* o = &img.bytes[(size_t(y) * w + x) * 4];
      o[0] = channel(v, f[kRedMask]);
      o[1] = channel(v, f[kGreenMask]);
      o[2] = channel(v, f[kBlueMask]);
      o[3] = 255;
    }
  return img;
}

}  // namespace postfx::vkbasalt
