#include "reference/reference_tonemap.hpp"

#include <algorithm>
#include <cmath>

namespace postfx::reference {
namespace {

double exposed(double c, const TonemapParams& p) {
  if (std::isnan(c)) return 0.0;
  return std::clamp(c * std::pow(2.0, p.exposure), 0.0, kTonemapMaxExposed);
}

double saturate(double v) { return std::clamp(v, 0.0, 1.0); }

}  // namespace

double tonemapChannel(double c, const TonemapParams& p) {
  const double x = exposed(c, p);
  if (p.curve == "reinhard") return x / (1.0 + x);
  if (p.curve == "aces") {
    const double a = 2.51, b = 0.03, cc = 2.43, d = 0.59, e = 0.14;
    return saturate((x * (a * x + b)) / (x * (cc * x + d) + e));
  }
  return saturate(x);  // clamp
}

PixelsD tonemap(const PixelsD& in, const TonemapParams& p) {
  PixelsD out = in;
  for (size_t i = 0; i < in.rgba.size(); i += 4) {
    if (p.curve == "reinhard_white") {
      double x[3];
      for (int k = 0; k < 3; ++k) x[k] = exposed(in.rgba[i + k], p);
      const double l = 0.2126 * x[0] + 0.7152 * x[1] + 0.0722 * x[2];
      const double ld = l * (1.0 + l / (p.white * p.white)) / (1.0 + l);
      for (int k = 0; k < 3; ++k) out.rgba[i + k] = l > 0 ? std::min(x[k] * (ld / l), kTonemapMaxOutput) : 0.0;
    } else {
      for (int k = 0; k < 3; ++k) out.rgba[i + k] = tonemapChannel(in.rgba[i + k], p);
    }
    if (std::isnan(in.rgba[i + 3])) out.rgba[i + 3] = 0.0;
  }
  return out;
}

}  // namespace postfx::reference
