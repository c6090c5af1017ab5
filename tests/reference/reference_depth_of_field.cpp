// CPU reference of depth_of_field and the resampling steps (see the header).
#include "reference/reference_depth_of_field.hpp"

#include <algorithm>
#include <cmath>

#include "reference/reference_effects.hpp"
#include "reference/reference_resample.hpp"

namespace postfx::reference {

std::vector<double> depthOfFieldCoc(const PixelsD& depth, const DepthOfFieldParams& p) {
  std::vector<double> c(size_t(depth.width) * depth.height);
  for (size_t i = 0; i < c.size(); ++i) {
    const double z = depth.rgba[i * 4];
    c[i] = !(z > 0) || !std::isfinite(z) ? 1.0 : std::clamp((std::fabs(z - p.focus) - 0.5 * p.range) / p.transition, 0.0, 1.0);
  }
  return c;
}

PixelsD depthOfField(const PixelsD& in, const PixelsD& depth, const DepthOfFieldParams& p) {
  const int f = p.downsample;
  PixelsD blurred;
  if (f == 1) {
    blurred = gaussianBlur(in, {p.sigma, p.quality});
  } else {
    const uint32_t w = (in.width + uint32_t(f) - 1) / uint32_t(f), h = (in.height + uint32_t(f) - 1) / uint32_t(f);
    blurred = bilinearUp(gaussianBlur(boxDown(in, w, h), {p.sigma / f, p.quality}), in.width, in.height);
  }
  const std::vector<double> c = depthOfFieldCoc(depth, p);
  PixelsD out = in;
  for (size_t i = 0; i < c.size(); ++i)
    for (int ch = 0; ch < 4; ++ch) out.rgba[i * 4 + ch] += c[i] * (blurred.rgba[i * 4 + ch] - in.rgba[i * 4 + ch]);
  return out;
}

}  // namespace postfx::reference
