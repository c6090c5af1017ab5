// CPU reference of depth_of_field and the resampling steps (see the header).
#include "reference/reference_depth_of_field.hpp"

#include <algorithm>
#include <cmath>

#include "reference/reference_effects.hpp"
#include "reference/reference_motion_blur.hpp"

namespace postfx::reference {

PixelsD boxDown(const PixelsD& in, uint32_t ow, uint32_t oh) {
  PixelsD out{ow, oh, std::vector<double>(size_t(ow) * oh * 4, 0.0)};
  for (uint32_t y = 0; y < oh; ++y)
    for (uint32_t x = 0; x < ow; ++x) {
      const uint32_t x0 = uint32_t(uint64_t(x) * in.width / ow), y0 = uint32_t(uint64_t(y) * in.height / oh);
      const uint32_t x1 = std::max(x0 + 1, std::min(uint32_t(uint64_t(x + 1) * in.width / ow), in.width));
      const uint32_t y1 = std::max(y0 + 1, std::min(uint32_t(uint64_t(y + 1) * in.height / oh), in.height));
      double* o = out.at(x, y);
      for (uint32_t v = y0; v < y1; ++v)
        for (uint32_t u = x0; u < x1; ++u)
          for (int c = 0; c < 4; ++c) o[c] += in.at(u, v)[c];
      for (int c = 0; c < 4; ++c) o[c] /= double((x1 - x0) * (y1 - y0));
    }
  return out;
}

PixelsD bilinearUp(const PixelsD& in, uint32_t ow, uint32_t oh) {
  PixelsD out{ow, oh, std::vector<double>(size_t(ow) * oh * 4, 0.0)};
  for (uint32_t y = 0; y < oh; ++y)
    for (uint32_t x = 0; x < ow; ++x)
      bilinear(in, (x + 0.5) * in.width / ow, (y + 0.5) * in.height / oh, out.at(x, y));
  return out;
}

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
