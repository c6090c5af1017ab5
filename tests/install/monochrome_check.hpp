// What both install consumers check, with nothing of postfx: an 8x8 RGBA8
// image and what the built-in `monochrome` (defaults: Rec. 709 weights on
// the stored values, dark tint 0, light tint 1) must make of it.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace consumer {

inline constexpr uint32_t kSize = 8;

// Distinct, saturated colours; alpha varies so a lost alpha shows.
inline std::vector<uint8_t> inputImage() {
  std::vector<uint8_t> rgba(kSize * kSize * 4);
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      uint8_t* p = &rgba[(y * kSize + x) * 4];
      p[0] = uint8_t((x * 37 + y * 11) % 256);
      p[1] = uint8_t((x * 5 + y * 29 + 60) % 256);
      p[2] = uint8_t(255 - x * 31);
      p[3] = uint8_t(255 - y * 16);
    }
  }
  return rgba;
}

// Compares `out` with Y = 0.2126 R + 0.7152 G + 0.0722 B (RGBA8_UNORM: the
// shader sees the stored values, no transfer function) in R, G and B, alpha
// unchanged. Tolerance: 1 LSB, as the project's tests allow on 8-bit
// targets (the GPU computes Y in float and rounds once when it stores it).
// Prints the largest error it measured; true when within tolerance.
inline bool checkMonochrome(const char* who, const std::vector<uint8_t>& in, const std::vector<uint8_t>& out) {
  if (out.size() != in.size()) {
    std::fprintf(stderr, "%s: output has %zu bytes, expected %zu\n", who, out.size(), in.size());
    return false;
  }
  double worst = 0.0;
  uint32_t worstPixel = 0;
  for (uint32_t i = 0; i < kSize * kSize; ++i) {
    const uint8_t* a = &in[i * 4];
    const uint8_t* b = &out[i * 4];
    const double y = 0.2126 * a[0] + 0.7152 * a[1] + 0.0722 * a[2];
    for (int c = 0; c < 3; ++c) {
      if (std::fabs(b[c] - y) > worst) {
        worst = std::fabs(b[c] - y);
        worstPixel = i;
      }
    }
    if (b[3] != a[3]) {
      std::fprintf(stderr, "%s: pixel %u alpha %u, expected %u\n", who, i, b[3], a[3]);
      return false;
    }
  }
  const uint8_t* p = &out[worstPixel * 4];
  std::printf("%s: monochrome on %ux%u RGBA8: largest error %.3f LSB (pixel %u = %u %u %u), tolerance 1\n", who,
              kSize, kSize, worst, worstPixel, p[0], p[1], p[2]);
  return worst <= 1.0;
}

}  // namespace consumer
