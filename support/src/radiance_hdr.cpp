#include "radiance_hdr.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace postfx::support::detail {
namespace {

constexpr uint32_t kMaxSide = 16384;
constexpr size_t kMaxHeaderBytes = 64 * 1024;

bool startsWith(std::span<const uint8_t> bytes, const char* text) {
  const size_t n = std::strlen(text);
  return bytes.size() >= n && std::memcmp(bytes.data(), text, n) == 0;
}

class Reader {
 public:
  Reader(std::span<const uint8_t> bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  size_t offset() const { return pos_; }
  size_t remaining() const { return bytes_.size() - pos_; }

  // One header line without its '\n'; false at the end of the data.
  bool line(std::string& out) {
    out.clear();
    while (pos_ < bytes_.size() && pos_ < kMaxHeaderBytes) {
      const char c = char(bytes_[pos_++]);
      if (c == '\n') return true;
      out.push_back(c);
    }
    return false;
  }
  bool take(size_t n, const uint8_t*& out) {
    if (remaining() < n) return false;
    out = bytes_.data() + pos_;
    pos_ += n;
    return true;
  }

  Error fail(const std::string& what) const {
    return makeError(ErrorCode::ParseError, "'" + name_ + "': " + what);
  }
  Error failAt(uint32_t row, size_t byte, const std::string& what) const {
    return fail("row " + std::to_string(row) + " (byte " + std::to_string(byte) + "): " + what);
  }

 private:
  std::span<const uint8_t> bytes_;
  const std::string& name_;
  size_t pos_ = 0;
};

// The conversion stb_image uses (mantissa × 2^(e-136), no half-step offset),
// so files read here decode to the values they always did.
void toFloat(const uint8_t rgbe[4], float* out) {
  if (rgbe[3] == 0) {
    out[0] = out[1] = out[2] = 0.0f;
  } else {
    const float scale = std::ldexp(1.0f, int(rgbe[3]) - (128 + 8));
    for (int c = 0; c < 3; ++c) out[c] = float(rgbe[c]) * scale;
  }
  out[3] = 1.0f;
}

// Decodes one new-style RLE scanline (the 4-byte marker already read).
Status readRleRow(Reader& r, uint32_t row, uint32_t width, std::vector<uint8_t>& planes) {
  for (int c = 0; c < 4; ++c) {
    uint8_t* plane = planes.data() + size_t(c) * width;
    uint32_t x = 0;
    while (x < width) {
      const size_t at = r.offset();
      const uint8_t* count = nullptr;
      if (!r.take(1, count)) return r.failAt(row, at, "file ends inside the scanline (truncated)");
      if (*count > 128) {
        const uint32_t run = *count - 128u;
        const uint8_t* value = nullptr;
        if (run > width - x) return r.failAt(row, at, "a run of " + std::to_string(run) + " passes the width " + std::to_string(width));
        if (!r.take(1, value)) return r.failAt(row, at, "file ends inside the scanline (truncated)");
        std::memset(plane + x, *value, run);
        x += run;
      } else {
        const uint32_t n = *count;
        if (n == 0 || n > width - x)
          return r.failAt(row, at, "a literal of " + std::to_string(n) + " does not fit the width " + std::to_string(width));
        const uint8_t* values = nullptr;
        if (!r.take(n, values)) return r.failAt(row, at, "file ends inside the scanline (truncated)");
        std::memcpy(plane + x, values, n);
        x += n;
      }
    }
  }
  return okStatus();
}

}  // namespace

bool looksLikeRadiance(std::span<const uint8_t> bytes) {
  return startsWith(bytes, "#?RADIANCE") || startsWith(bytes, "#?RGBE");
}

Result<Image> decodeRadiance(std::span<const uint8_t> bytes, const std::string& name) {
  Reader r(bytes, name);
  if (!looksLikeRadiance(bytes)) return r.fail("not a Radiance file (no #?RADIANCE signature)");
  std::string text;
  r.line(text);
  for (;;) {
    if (!r.line(text)) return r.fail("header has no end (no empty line within the first 64 KiB)");
    if (text.empty()) break;
    if (text.rfind("FORMAT=", 0) == 0 && text != "FORMAT=32-bit_rle_rgbe")
      return makeError(ErrorCode::Unsupported, "'" + name + "': " + text + " (only 32-bit_rle_rgbe is read)");
  }
  if (!r.line(text)) return r.fail("no resolution line after the header");
  unsigned h = 0, w = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "-Y %u +X %u%c", &h, &w, &extra) != 2)
    return makeError(ErrorCode::Unsupported,
                     "'" + name + "': resolution line '" + text.substr(0, 40) + "' (only '-Y H +X W' is read)");
  if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide)
    return r.fail(std::to_string(w) + "x" + std::to_string(h) + " is outside 1..16384 per side");
  const bool rleWidth = w >= 8 && w <= 32767;
  // The cheapest possible scanline: a marker and one run per 127 pixels and plane.
  const size_t minRow = rleWidth ? 4 + 4 * 2 * ((size_t(w) + 126) / 127) : size_t(w) * 4;
  if (r.remaining() / minRow < h)
    return r.fail(std::to_string(w) + "x" + std::to_string(h) + " needs at least " + std::to_string(minRow * h) +
                  " bytes of pixels, the file has " + std::to_string(r.remaining()) + " (truncated)");

  Image img(w, h, Format::RGBA32F);
  float* out = reinterpret_cast<float*>(img.bytes.data());
  std::vector<uint8_t> planes(size_t(w) * 4);
  for (uint32_t y = 0; y < h; ++y) {
    const size_t at = r.offset();
    if (rleWidth) {
      const uint8_t* head = nullptr;
      if (!r.take(4, head)) return r.failAt(y, at, "file ends before the scanline (truncated)");
      if (head[0] != 2 || head[1] != 2 || (head[2] & 0x80))
        return r.failAt(y, at, "scanline does not start with the run-length marker 2 2 (corrupt data)");
      if ((uint32_t(head[2]) << 8 | head[3]) != w)
        return r.failAt(y, at, "scanline width " + std::to_string(uint32_t(head[2]) << 8 | head[3]) +
                                   " is not the image width " + std::to_string(w));
      if (auto s = readRleRow(r, y, w, planes); !s) return s.error();
      for (uint32_t x = 0; x < w; ++x) {
        const uint8_t rgbe[4] = {planes[x], planes[w + x], planes[2 * w + x], planes[3 * w + x]};
        toFloat(rgbe, out + (size_t(y) * w + x) * 4);
      }
    } else {
      const uint8_t* pixels = nullptr;
      if (!r.take(size_t(w) * 4, pixels)) return r.failAt(y, at, "file ends inside the scanline (truncated)");
      for (uint32_t x = 0; x < w; ++x) toFloat(pixels + size_t(x) * 4, out + (size_t(y) * w + x) * 4);
    }
  }
  if (r.remaining() != 0)
    return r.failAt(h, r.offset(), std::to_string(r.remaining()) + " byte(s) after the last scanline (corrupt or not one image)");
  return img;
}

}  // namespace postfx::support::detail
