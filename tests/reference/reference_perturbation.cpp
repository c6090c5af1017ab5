// CPU references of the perturbation effects (see the header).
#include "reference/reference_perturbation.hpp"

#include <algorithm>
#include <cmath>

#include "reference/reference_motion_blur.hpp"

namespace postfx::reference {

PixelsD heatShimmer(const PixelsD& in, const HeatShimmerParams& p, double time) {
  PixelsD out = in;
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const double* c = in.at(x, y);
      const double m = p.mask == "alpha" ? std::clamp(c[3], 0.0, 1.0) : 1.0;
      const double px = x + 0.5, py = y + 0.5, phase = p.speed * time;
      const double ox = p.amount * m * std::sin(p.frequency * py + phase);
      const double oy = p.amount * m * std::cos(0.7 * p.frequency * px + 1.3 * phase);
      if (ox == 0 && oy == 0) continue;
      double s[4];
      bilinear(in, std::clamp(px + ox, 0.5, in.width - 0.5), std::clamp(py + oy, 0.5, in.height - 0.5), s);
      double* o = out.at(x, y);
      for (int ch = 0; ch < 3; ++ch) o[ch] = s[ch];
    }
  return out;
}

}  // namespace postfx::reference
