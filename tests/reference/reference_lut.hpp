// Double-precision reference of the lut effect (docs/effects.md, "lut"),
// written from its definition and independent of core: the table is given
// as the test generated it, not as core parsed or packed it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "postfx/image.hpp"

namespace postfx::reference {

struct LutTable {
  int dimensions = 3;  // 3: size^3 entries, (r, g, b) at r + size·(g + size·b); 1: three curves
  int size = 2;
  std::array<double, 3> domainMin{0, 0, 0}, domainMax{1, 1, 1};
  std::vector<double> rgb;  // 3 per entry
};

struct LutOptions {
  bool tetrahedral = false;
  bool display = true;  // apply to sRGB-encoded values (exact curve), decode the result
  double amount = 1.0;
};

// Per pixel, alpha unchanged: e = srgbEncode(c) (display) or c; t =
// clamp((e - min) / (max - min), 0, 1) with NaN to 0; g = t (size - 1);
// i = min(floor(g), size - 2), f = g - i; trilinear (red, then green, then
// blue), tetrahedral ((1 - f1) c(i) + (f1 - f2) c(i + a1) + (f2 - f3)
// c(i + a1 + a2) + f3 c(i + 1) with f1 >= f2 >= f3 the sorted fractions) or,
// 1D, per channel linear; mixed = e + (lut - e)·amount (lut itself at 1);
// display: srgbDecode(mixed).
PixelsD colorLut(const PixelsD& in, const LutTable& lut, const LutOptions& options);

// One colour through the table (no domain transfer, no amount): the
// interpolated table value at display (or linear) value e.
std::array<double, 3> lookUp(const LutTable& lut, const std::array<double, 3>& e, bool tetrahedral);

}  // namespace postfx::reference
