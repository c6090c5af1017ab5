// CPU reference of the `bloom` built-in (EFFECTS.md §5), double precision,
// written from the definition (bloom.hlsl's header), not from the shader:
//   sanitise (NaN -> 0, negatives -> 0, above 65504 and +Inf -> 65504);
//   bright: half size (ceil), exact block partition, soft-knee bright-pass on
//     Rec.709 luminance, Karis average with weights 1/(1 + L);
//   two box downsamples over exact partitions (1/4, 1/8);
//   reference::gaussianBlur at 1/8 (clamp-to-edge);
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
};

inline constexpr double kBloomMaxValue = 65504;

double bloomSanitise(double v);
// The blurred 1/8-resolution level (rgb; alpha 0) the combine pass adds.
PixelsD bloomLevel(const PixelsD& in, const BloomParams& p);
PixelsD bloom(const PixelsD& in, const BloomParams& p);

}  // namespace postfx::reference
