// Scalar colour conversions shared by CPU code (image conversion, references).
// The shaders implement the same formulas in shaders_src/include/postfx/color.hlsli.
#pragma once

#include <cstdint>

namespace postfx {

// IEC 61966-2-1 transfer functions, exact piecewise definitions.
double srgbToLinear(double encoded);
double linearToSrgb(double linear);

// IEEE 754 binary16 <-> binary32, round-to-nearest-even on the way down,
// overflow to +-Inf, NaN preserved.
uint16_t floatToHalf(float value);
float halfToFloat(uint16_t bits);

}  // namespace postfx
