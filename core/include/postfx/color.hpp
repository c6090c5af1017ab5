// Scalar colour conversions shared by CPU code (image conversion, references).
// The shaders implement the same formulas in shaders_src/include/postfx/color.hlsli.
#pragma once

#include <cstdint>

#include "postfx/export.hpp"

namespace postfx {

// IEC 61966-2-1 transfer functions, exact piecewise definitions.
POSTFX_CORE_API double srgbToLinear(double encoded);
POSTFX_CORE_API double linearToSrgb(double linear);

// IEEE 754 binary16 <-> binary32, round-to-nearest-even on the way down,
// overflow to +-Inf, NaN preserved.
POSTFX_CORE_API uint16_t floatToHalf(float value);
POSTFX_CORE_API float halfToFloat(uint16_t bits);

}  // namespace postfx
