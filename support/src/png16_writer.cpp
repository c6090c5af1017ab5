#include "png16_writer.hpp"

#include <cstdlib>
#include <cstring>
#include <string>

// Exported by Debian's libstb (stb_image_write.h defines it only in the
// implementation section, so it has no declaration to include).
extern "C" unsigned char* stbi_zlib_compress(unsigned char* data, int data_len, int* out_len, int quality);

namespace postfx::support::detail {
namespace {

uint32_t crc32(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(uint8_t(v >> s));
}

void chunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t n) {
  put32(out, uint32_t(n));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  if (n) out.insert(out.end(), data, data + n);
  put32(out, crc32(out.data() + start, n + 4));
}

}  // namespace

std::optional<std::vector<uint8_t>> encodePng16(uint32_t width, uint32_t height, const std::vector<uint16_t>& rgba) {
  const size_t rowBytes = size_t(width) * 8 + 1;
  std::vector<uint8_t> raw(rowBytes * height);
  for (uint32_t y = 0; y < height; ++y) {
    uint8_t* row = raw.data() + y * rowBytes;
    row[0] = 0;  // filter: none
    for (size_t i = 0; i < size_t(width) * 4; ++i) {
      const uint16_t v = rgba[size_t(y) * width * 4 + i];
      row[1 + i * 2] = uint8_t(v >> 8);
      row[2 + i * 2] = uint8_t(v & 0xFF);
    }
  }
  int zlen = 0;
  unsigned char* z = stbi_zlib_compress(raw.data(), int(raw.size()), &zlen, 8);
  if (!z) return std::nullopt;
  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> ihdr;
  put32(ihdr, width);
  put32(ihdr, height);
  ihdr.insert(ihdr.end(), {16, 6, 0, 0, 0});  // depth 16, RGBA, deflate, filter 0, no interlace
  chunk(out, "IHDR", ihdr.data(), ihdr.size());
  chunk(out, "IDAT", z, size_t(zlen));
  std::free(z);
  chunk(out, "IEND", nullptr, 0);
  return out;
}

}  // namespace postfx::support::detail
