#include "reference/reference_auto_exposure.hpp"

#include <algorithm>
#include <cmath>

namespace postfx::reference {

double autoExposureLogAverage(const PixelsD& in) {
  const uint64_t B = kAutoExposureBlocks, W = in.width, H = in.height;
  double weighted = 0.0, total = 0.0;
  for (uint64_t j = 0; j < B; ++j)
    for (uint64_t i = 0; i < B; ++i) {
      double sum = 0.0, count = 0.0;
      for (uint64_t y = j * H / B; y < (j + 1) * H / B; ++y)
        for (uint64_t x = i * W / B; x < (i + 1) * W / B; ++x) {
          const double* c = in.at(uint32_t(x), uint32_t(y));
          const double l = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
          if (!std::isfinite(l)) continue;
          sum += std::log2(std::max(l, kAutoExposureEpsilon));
          count += 1.0;
        }
      if (count > 0) weighted += (sum / count) * count, total += count;
    }
  return total > 0 ? weighted / total : std::log2(kAutoExposureEpsilon);
}

double autoExposureAdapt(const double* previous, double logAverage, double dt, const AutoExposureParams& p) {
  const double target = std::log2(p.key) - logAverage;
  double adapted = target;
  if (previous) adapted = *previous + (target - *previous) * (dt > 0 ? -std::expm1(-dt * p.speed) : 0.0);
  return std::clamp(adapted, p.minEv, p.maxEv);
}

std::vector<double> autoExposureSequence(const std::vector<PixelsD>& frames, const std::vector<double>& dts,
                                         const AutoExposureParams& p) {
  std::vector<double> ev;
  for (size_t k = 0; k < frames.size(); ++k)
    ev.push_back(autoExposureAdapt(k ? &ev.back() : nullptr, autoExposureLogAverage(frames[k]), dts[k], p));
  return ev;
}

PixelsD applyExposure(const PixelsD& in, double ev) {
  PixelsD out = in;
  const double scale = std::exp2(ev);
  for (size_t i = 0; i < out.rgba.size(); i += 4)
    for (int k = 0; k < 3; ++k) out.rgba[i + k] *= scale;
  return out;
}

}  // namespace postfx::reference
