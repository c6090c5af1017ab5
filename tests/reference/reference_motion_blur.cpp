// CPU references of the motion blurs (see the header). Plain loops in double.
#include "reference/reference_motion_blur.hpp"

#include <algorithm>
#include <cmath>

namespace postfx::reference {

std::vector<PixelsD> motionBlurFeedback(const std::vector<PixelsD>& frames, double persistence, double snap) {
  std::vector<PixelsD> out;
  for (size_t t = 0; t < frames.size(); ++t) {
    PixelsD o = frames[t];
    if (t > 0) {
      const PixelsD& h = out.back();
      for (size_t i = 0; i < o.rgba.size(); ++i) {
        const double c = frames[t].rgba[i];
        const double hh = std::isfinite(h.rgba[i]) ? h.rgba[i] : c;
        const double m = c + persistence * (hh - c);
        o.rgba[i] = std::fabs(m - c) <= snap ? c : m;
      }
    }
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<PixelsD> motionBlurAccumulate(const std::vector<PixelsD>& frames, double decay) {
  std::vector<PixelsD> out;
  for (size_t t = 0; t < frames.size(); ++t) {
    PixelsD o = frames[t];
    const size_t n = std::min<size_t>(t, 3);
    for (size_t i = 0; i < o.rgba.size(); ++i) {
      double sum = 0, total = 0, w = 1;
      for (size_t k = 0; k <= n; ++k, w *= decay) {
        sum += w * frames[t - k].rgba[i];
        total += w;
      }
      o.rgba[i] = sum / total;
    }
    out.push_back(std::move(o));
  }
  return out;
}

void bilinear(const PixelsD& in, double x, double y, double out[4]) {
  const double u = x - 0.5, v = y - 0.5;
  const double fx = std::floor(u), fy = std::floor(v);
  const double ax = u - fx, ay = v - fy;
  auto at = [&](double px, double py) {
    const uint32_t cx = uint32_t(std::clamp(px, 0.0, double(in.width - 1)));
    const uint32_t cy = uint32_t(std::clamp(py, 0.0, double(in.height - 1)));
    return in.at(cx, cy);
  };
  const double *a = at(fx, fy), *b = at(fx + 1, fy), *c = at(fx, fy + 1), *d = at(fx + 1, fy + 1);
  for (int ch = 0; ch < 4; ++ch)
    out[ch] = (a[ch] * (1 - ax) + b[ch] * ax) * (1 - ay) + (c[ch] * (1 - ax) + d[ch] * ax) * ay;
}

PixelsD motionBlurVelocity(const PixelsD& in, const PixelsD& velocity, int samples, double shutter, double maxLength) {
  PixelsD out = in;
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const double* v = velocity.at(x, y);
      double mx = std::isfinite(v[0]) && std::isfinite(v[1]) ? shutter * v[0] : 0.0;
      double my = std::isfinite(v[0]) && std::isfinite(v[1]) ? shutter * v[1] : 0.0;
      const double len = std::hypot(mx, my);
      if (len == 0) continue;  // the identity
      if (len > maxLength) mx *= maxLength / len, my *= maxLength / len;
      double sum[4] = {0, 0, 0, 0};
      for (int i = 0; i < samples; ++i) {
        const double t = samples > 1 ? double(i) / (samples - 1) - 0.5 : 0.0;
        double s[4];
        bilinear(in, x + 0.5 + mx * t, y + 0.5 + my * t, s);
        for (int ch = 0; ch < 4; ++ch) sum[ch] += s[ch];
      }
      double* o = out.at(x, y);
      for (int ch = 0; ch < 4; ++ch) o[ch] = sum[ch] / samples;
    }
  return out;
}

}  // namespace postfx::reference
