// CPU reference of bloom; see reference_bloom.hpp.
#include "reference/reference_bloom.hpp"

#include <algorithm>
#include <cmath>

#include "reference/reference_effects.hpp"
#include "reference/reference_resample.hpp"

namespace postfx::reference {

double bloomSanitise(double v) {
  if (std::isnan(v)) return 0.0;
  return std::clamp(v, 0.0, kBloomMaxValue);
}

namespace {

uint32_t half(uint32_t n) { return std::max(1u, (n + 1) / 2); }

}  // namespace

uint32_t bloomLevelSize(uint32_t n, int level) {
  for (int i = 0; i < level; ++i) n = half(n);
  return n;
}

namespace {

double luminance(const double* c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

// The bright-pass weight w (b = c * w) of a texel of luminance l, alpha a.
double brightWeight(double l, double a, const BloomParams& p) {
  if (p.brightPass == "tonemap") {
    const double e = std::max(l - p.threshold, 0.0);
    return e / (std::max(l, 1e-5) * (1.0 + e));
  }
  if (p.brightPass == "alpha_mask") return std::clamp(a, 0.0, 1.0);
  const double kc = std::clamp(l - p.threshold + p.knee, 0.0, 2 * p.knee);
  const double curve = kc * kc / (4 * p.knee + 1e-5);
  return std::max(curve, l - p.threshold) / std::max(l, 1e-5);
}

PixelsD bright(const PixelsD& in, const BloomParams& p) {
  PixelsD out{half(in.width), half(in.height), {}};
  out.rgba.assign(size_t(out.width) * out.height * 4, 0.0);
  for (uint32_t y = 0; y < out.height; ++y)
    for (uint32_t x = 0; x < out.width; ++x) {
      uint32_t x0, x1, y0, y1;
      resampleBlock(x, in.width, out.width, x0, x1);
      resampleBlock(y, in.height, out.height, y0, y1);
      double sum[3] = {0, 0, 0}, weights = 0;
      for (uint32_t sy = y0; sy < y1; ++sy)
        for (uint32_t sx = x0; sx < x1; ++sx) {
          double c[3];
          for (int k = 0; k < 3; ++k) c[k] = bloomSanitise(in.at(sx, sy)[k]);
          const double l = luminance(c);
          const double w = brightWeight(l, bloomSanitise(in.at(sx, sy)[3]), p);
          const double karis = 1.0 / (1.0 + l);
          for (int k = 0; k < 3; ++k) sum[k] += c[k] * w * karis;
          weights += karis;
        }
      // Missing texels of a short block: black, Karis weight 1.
      const uint32_t nominal = nominalBlock(in.width, out.width) * nominalBlock(in.height, out.height);
      weights += double(nominal - (x1 - x0) * (y1 - y0));
      double* o = out.at(x, y);
      for (int k = 0; k < 3; ++k) o[k] = sum[k] / weights;
    }
  return out;
}

}  // namespace

PixelsD bloomLevel(const PixelsD& in, const BloomParams& p) {
  GaussianBlurParams g;
  g.sigma = p.sigma;
  g.quality = p.quality;
  PixelsD level = bright(in, p);
  for (int i = 1; i < p.levels; ++i) level = boxDown(level, half(level.width), half(level.height), true);
  return gaussianBlur(level, g);
}

PixelsD bloom(const PixelsD& in, const BloomParams& p) {
  const PixelsD level = bloomLevel(in, p);
  PixelsD out = in;
  const int lw = int(level.width), lh = int(level.height);
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      // Texel centre of the full-size pixel in the level's texel coordinates.
      const double u = (x + 0.5) / in.width * lw - 0.5, v = (y + 0.5) / in.height * lh - 0.5;
      const double fu = std::floor(u), fv = std::floor(v);
      const double au = u - fu, av = v - fv;
      const int x0 = std::clamp(int(fu), 0, lw - 1), x1 = std::clamp(int(fu) + 1, 0, lw - 1);
      const int y0 = std::clamp(int(fv), 0, lh - 1), y1 = std::clamp(int(fv) + 1, 0, lh - 1);
      double* o = out.at(x, y);
      for (int k = 0; k < 4; ++k) o[k] = bloomSanitise(o[k]);
      for (int k = 0; k < 3; ++k) {
        const double top = (1 - au) * level.at(uint32_t(x0), uint32_t(y0))[k] + au * level.at(uint32_t(x1), uint32_t(y0))[k];
        const double bot = (1 - au) * level.at(uint32_t(x0), uint32_t(y1))[k] + au * level.at(uint32_t(x1), uint32_t(y1))[k];
        o[k] = std::min(o[k] + p.intensity * ((1 - av) * top + av * bot), kBloomMaxValue);
      }
    }
  return out;
}

}  // namespace postfx::reference
