// Colour curves and tables of the references, written from their definitions
// in double precision and independent of core: a wrong core generator or
// conversion cannot pass both the product and its reference.
#pragma once

#include <cstddef>

namespace postfx::reference {

// IEC 61966-2-1: decode V ≤ 0.04045 → V/12.92, else ((V + 0.055)/1.055)^2.4;
// encode L ≤ 0.0031308 → 12.92·L, else 1.055·L^(1/2.4) − 0.055.
double srgbDecode(double encoded);
double srgbEncode(double linear);

// The nearest binary16 value (round to nearest even; overflow → ±Inf), as a double.
double roundToHalf(double v);

// The sepia tone of display luma Y with chroma (I, Q): inverse YIQ
// R = Y + 0.956 I + 0.620 Q, G = Y − 0.272 I − 0.647 Q, B = Y − 1.108 I + 1.705 Q,
// each clamped to [0, 1] (the sepia_tone lookup's definition, generators.hpp).
void sepiaTone(double y, double i, double q, double rgb[3]);

// Cel step k of a table `width` entries wide for L = max(levels, 2) levels:
// the level index of the entry's centre Y' = (k + ½)/width is
// min(⌊Y'·L⌋, L − 1), its display value index/(L − 1), and the entry holds
// that value's linear luminance (sRGB-decoded) (the cel_steps lookup's
// definition, generators.hpp).
double celStep(size_t k, size_t width, int levels);

}  // namespace postfx::reference
