#include "postfx/color.hpp"

#include <cmath>
#include <cstring>

namespace postfx {

double srgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double l) {
  return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

uint16_t floatToHalf(float value) {
  uint32_t f;
  std::memcpy(&f, &value, 4);
  const uint32_t sign = (f >> 16) & 0x8000u;
  const uint32_t absf = f & 0x7fffffffu;
  if (absf >= 0x7f800000u) {  // Inf or NaN
    const uint32_t nan = absf > 0x7f800000u ? 0x0200u | ((absf >> 13) & 0x3ffu) : 0u;
    return uint16_t(sign | 0x7c00u | nan);
  }
  if (absf >= 0x477ff000u) return uint16_t(sign | 0x7c00u);  // rounds to >= 65520: Inf
  if (absf < 0x38800000u) {  // subnormal half or zero
    if (absf < 0x33000000u) return uint16_t(sign);  // below half the smallest subnormal
    const uint32_t mant = (absf & 0x7fffffu) | 0x800000u;
    const int shift = 126 - int(absf >> 23);  // 14..24
    const uint32_t half = mant >> (shift);
    const uint32_t rem = mant & ((1u << shift) - 1u);
    const uint32_t mid = 1u << (shift - 1);
    uint32_t r = half;
    if (rem > mid || (rem == mid && (half & 1u))) ++r;
    return uint16_t(sign | r);
  }
  uint32_t h = ((absf - 0x38000000u) >> 13);
  const uint32_t rem = absf & 0x1fffu;
  if (rem > 0x1000u || (rem == 0x1000u && (h & 1u))) ++h;
  return uint16_t(sign | h);
}

float halfToFloat(uint16_t bits) {
  const uint32_t sign = uint32_t(bits & 0x8000u) << 16;
  const uint32_t exp = (bits >> 10) & 0x1fu;
  const uint32_t mant = bits & 0x3ffu;
  uint32_t f;
  if (exp == 0) {
    if (mant == 0) {
      f = sign;
    } else {  // subnormal: normalise
      int e = -1;
      uint32_t m = mant;
      do { m <<= 1; ++e; } while ((m & 0x400u) == 0);
      f = sign | uint32_t(127 - 15 - e) << 23 | (m & 0x3ffu) << 13;
    }
  } else if (exp == 31) {
    f = sign | 0x7f800000u | mant << 13;
  } else {
    f = sign | (exp + 112) << 23 | mant << 13;
  }
  float out;
  std::memcpy(&out, &f, 4);
  return out;
}

}  // namespace postfx
