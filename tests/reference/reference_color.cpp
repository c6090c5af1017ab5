#include "reference/reference_color.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace postfx::reference {

double srgbDecode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double srgbEncode(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }

double roundToHalf(double v) {
  if (!std::isfinite(v) || v == 0) return v;
  const double a = std::fabs(v);
  int e = 0;
  std::frexp(a, &e);                                   // a = m·2^e, m in [0.5, 1)
  const double ulp = std::ldexp(1.0, std::max(e, -13) - 11);  // 11 significant bits; subnormals below 2^-14
  const double r = std::nearbyint(a / ulp) * ulp;       // the default rounding mode: to nearest even
  return std::copysign(r > 65504.0 ? std::numeric_limits<double>::infinity() : r, v);
}

void sepiaTone(double y, double i, double q, double rgb[3]) {
  rgb[0] = std::clamp(y + 0.956 * i + 0.620 * q, 0.0, 1.0);
  rgb[1] = std::clamp(y - 0.272 * i - 0.647 * q, 0.0, 1.0);
  rgb[2] = std::clamp(y - 1.108 * i + 1.705 * q, 0.0, 1.0);
}

double celStep(size_t k, size_t width, int levels) {
  const int n = levels < 2 ? 2 : levels;
  const double centre = (double(k) + 0.5) / double(width);
  const int index = std::min(int(std::floor(centre * n)), n - 1);
  return srgbDecode(double(index) / double(n - 1));
}

}  // namespace postfx::reference
