#include "reference/reference_lut.hpp"

#include <algorithm>
#include <cmath>

#include "reference/reference_color.hpp"

namespace postfx::reference {
namespace {

using Vec = std::array<double, 3>;

Vec entry(const LutTable& lut, int r, int g, int b) {
  const size_t k = size_t(r + lut.size * (g + lut.size * b)) * 3;
  return {lut.rgb[k], lut.rgb[k + 1], lut.rgb[k + 2]};
}

Vec mix(const Vec& a, const Vec& b, double f) {
  return {a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f};
}

}  // namespace

std::array<double, 3> lookUp(const LutTable& lut, const std::array<double, 3>& e, bool tetrahedral) {
  int i[3];
  double f[3];
  for (int c = 0; c < 3; ++c) {
    const double u = (e[c] - lut.domainMin[c]) / (lut.domainMax[c] - lut.domainMin[c]);
    const double t = u > 0 ? std::min(u, 1.0) : 0.0;  // NaN: 0
    const double g = t * (lut.size - 1);
    i[c] = std::min(int(std::floor(g)), lut.size - 2);
    f[c] = g - i[c];
  }
  if (lut.dimensions == 1) {
    Vec out;
    for (int c = 0; c < 3; ++c)
      out[c] = lut.rgb[size_t(i[c]) * 3 + c] + (lut.rgb[size_t(i[c] + 1) * 3 + c] - lut.rgb[size_t(i[c]) * 3 + c]) * f[c];
    return out;
  }
  auto at = [&](int dr, int dg, int db) { return entry(lut, i[0] + dr, i[1] + dg, i[2] + db); };
  if (!tetrahedral) {
    const Vec c00 = mix(at(0, 0, 0), at(1, 0, 0), f[0]), c10 = mix(at(0, 1, 0), at(1, 1, 0), f[0]);
    const Vec c01 = mix(at(0, 0, 1), at(1, 0, 1), f[0]), c11 = mix(at(0, 1, 1), at(1, 1, 1), f[0]);
    return mix(mix(c00, c10, f[1]), mix(c01, c11, f[1]), f[2]);
  }
  // Axes by decreasing fraction; the walk from i to i + 1 along them.
  int order[3] = {0, 1, 2};
  std::stable_sort(order, order + 3, [&](int a, int b) { return f[a] > f[b]; });
  int step[3] = {0, 0, 0};
  const Vec base = at(0, 0, 0);
  Vec sum;
  for (int c = 0; c < 3; ++c) sum[c] = (1.0 - f[order[0]]) * base[c];
  for (int k = 0; k < 3; ++k) {
    step[order[k]] = 1;
    const double w = k < 2 ? f[order[k]] - f[order[k + 1]] : f[order[2]];
    const Vec v = at(step[0], step[1], step[2]);
    for (int c = 0; c < 3; ++c) sum[c] += w * v[c];
  }
  return sum;
}

PixelsD colorLut(const PixelsD& in, const LutTable& lut, const LutOptions& o) {
  PixelsD out = in;
  for (size_t p = 0; p < in.rgba.size() / 4; ++p) {
    const double* c = &in.rgba[p * 4];
    Vec e;
    for (int k = 0; k < 3; ++k) e[k] = o.display ? srgbEncode(c[k]) : c[k];
    const Vec graded = lookUp(lut, e, o.tetrahedral);
    for (int k = 0; k < 3; ++k) {
      const double mixed = o.amount < 1.0 ? e[k] + (graded[k] - e[k]) * o.amount : graded[k];
      out.rgba[p * 4 + k] = o.display ? srgbDecode(mixed) : mixed;
    }
  }
  return out;
}

}  // namespace postfx::reference
