// CPU reference of the `bloom` built-in (catalogue §5), double precision,
// written from the definition (bloom.hlsl's header), not from the shader:
//   sanitise (NaN -> 0, negatives -> 0, above 65504 and +Inf -> 65504);
//   bright: half size (ceil), exact block partition, bright-pass b = c * w on
//     Rec.709 luminance L by variant (soft_knee: max(knee curve, L - t) /
//     max(L, 1e-5); tonemap: e / (max(L, 1e-5) (1 + e)), e = max(L - t, 0);
//     alpha_mask: clamp(alpha, 0, 1)), Karis average with weights 1/(1 + L),
//     the texels a short block lacks (odd sizes) counted black with weight 1;
//   levels - 1 box downsamples over exact partitions, each halving with ceil,
//     never below 1 (1/4 .. 1/2^levels), area-weighted: sums divided by the
//     nominal block area ceil(in/out) per axis;
//   reference::gaussianBlur at that level (clamp-to-edge);
//   combine: min(input + intensity * bilinear(level, texel centre), 65504),
//     bilinear with clamp-to-edge; alpha = sanitised input alpha.
#pragma once

#include <string>

#include "postfx/image.hpp"

namespace postfx::reference {

struct BloomParams {
  double threshold = 1.0;
  double knee = 0.5;
  double intensity = 0.1;
  double sigma = 2.0;
  std::string quality = "3sigma";
  int levels = 3;                         // the blur runs at 1/2^levels (3..6)
  std::string brightPass = "soft_knee";   // soft_knee, tonemap, alpha_mask
};

inline constexpr double kBloomMaxValue = 65504;

double bloomSanitise(double v);
// The size of level `level` (1 = the bright pass) of an input n pixels wide:
// n halved `level` times, each time ceil and at least 1.
uint32_t bloomLevelSize(uint32_t n, int level);
// The blurred deepest level (rgb; alpha 0) the combine pass adds.
PixelsD bloomLevel(const PixelsD& in, const BloomParams& p);
PixelsD bloom(const PixelsD& in, const BloomParams& p);

}  // namespace postfx::reference
