// CPU reference of the Gaussian blur. Computes its weights from the formula
// itself (never through the library's generator), so a wrong generator shows.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "reference/reference_effects.hpp"

namespace postfx::reference {

std::vector<double> gaussianWeights(const GaussianBlurParams& p) {
  if (p.sigma < 1e-3) return {1.0};
  const double k = p.quality == "4sigma" ? 4.0 : 3.0;
  const int radius = int(std::ceil(k * p.sigma));
  std::vector<double> w(size_t(2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) {
    const double g = std::exp(-double(i) * i / (2 * p.sigma * p.sigma)) / (std::sqrt(2 * std::numbers::pi) * p.sigma);
    w[size_t(i + radius)] = g;
    sum += g;
  }
  for (double& v : w) v /= sum;
  return w;
}

namespace {

// One 1D pass along x (dx = 1) or y (dy = 1), clamp-to-edge.
PixelsD convolve(const PixelsD& in, const std::vector<double>& w, bool vertical) {
  PixelsD out = in;
  const int radius = int(w.size() / 2);
  const int wdt = int(in.width), hgt = int(in.height);
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < wdt; ++x) {
      double acc[4] = {0, 0, 0, 0};
      for (int i = -radius; i <= radius; ++i) {
        const int sx = vertical ? x : std::clamp(x + i, 0, wdt - 1);
        const int sy = vertical ? std::clamp(y + i, 0, hgt - 1) : y;
        const double* c = in.at(uint32_t(sx), uint32_t(sy));
        for (int ch = 0; ch < 4; ++ch) acc[ch] += w[size_t(i + radius)] * c[ch];
      }
      double* o = out.at(uint32_t(x), uint32_t(y));
      for (int ch = 0; ch < 4; ++ch) o[ch] = acc[ch];
    }
  return out;
}

}  // namespace

PixelsD gaussianBlur(const PixelsD& in, const GaussianBlurParams& p) {
  const std::vector<double> w = gaussianWeights(p);
  return convolve(convolve(in, w, false), w, true);
}

}  // namespace postfx::reference
