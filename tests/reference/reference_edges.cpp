// CPU references of edges_color_difference and sobel. Straightforward double
// loops over clamped neighbourhoods; nothing shared with the shaders.
#include "reference/reference_edges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace postfx::reference {

namespace {

struct Clamped {
  const PixelsD& img;
  const double* at(int x, int y) const {
    return img.at(uint32_t(std::clamp(x, 0, int(img.width) - 1)), uint32_t(std::clamp(y, 0, int(img.height) - 1)));
  }
};

}  // namespace

double relativeLuminance(const double* rgb) { return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]; }

PixelsD edgesColorDifference(const PixelsD& in, const ColorDifferenceParams& p) {
  PixelsD out{in.width, in.height, std::vector<double>(in.rgba.size())};
  const Clamped src{in};
  static constexpr int kNeighbours[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (int y = 0; y < int(in.height); ++y)
    for (int x = 0; x < int(in.width); ++x) {
      const double* c = src.at(x, y);
      double sum = 0.0;
      for (const auto& n : kNeighbours) {
        const double* v = src.at(x + n[0], y + n[1]);
        for (int ch = 0; ch < 3; ++ch) sum += std::fabs(c[ch] - v[ch]);
      }
      double* o = out.at(uint32_t(x), uint32_t(y));
      o[0] = o[1] = o[2] = p.gain * sum;
      o[3] = 1.0;
    }
  return out;
}

SobelGradients sobelGradients(const PixelsD& in) {
  SobelGradients g{in.width, in.height, {}, {}, {}, {}};
  const size_t n = size_t(in.width) * in.height;
  g.gx.resize(n), g.gy.resize(n), g.sx.resize(n), g.sy.resize(n);
  const Clamped src{in};
  // Each gradient is (positive column/row) - (negative column/row), each side
  // summed on its own with weights 1, 2, 1: where the two sides see the same
  // values (a constant region, a 1x1 image) the difference is exactly 0, as
  // it is in real arithmetic. (Accumulating the nine signed taps in one sum
  // would round -Y - 2Y and leave 1e-17 residues with arbitrary angles.)
  static constexpr double kSmooth[3] = {1, 2, 1};
  for (int y = 0; y < int(in.height); ++y)
    for (int x = 0; x < int(in.width); ++x) {
      double right = 0, left = 0, down = 0, up = 0;
      for (int t = -1; t <= 1; ++t) {
        const double w = kSmooth[t + 1];
        right += w * relativeLuminance(src.at(x + 1, y + t));
        left += w * relativeLuminance(src.at(x - 1, y + t));
        down += w * relativeLuminance(src.at(x + t, y + 1));
        up += w * relativeLuminance(src.at(x + t, y - 1));
      }
      // Luminance is >= 0 for the non-negative images the tests use; the
      // fabs keeps sx/sy a sum of magnitudes regardless.
      const double gx = right - left, gy = down - up;
      const double sx = std::fabs(right) + std::fabs(left), sy = std::fabs(down) + std::fabs(up);
      const size_t k = size_t(y) * in.width + size_t(x);
      g.gx[k] = gx, g.gy[k] = gy, g.sx[k] = sx, g.sy[k] = sy;
    }
  return g;
}

PixelsD sobel(const PixelsD& in, const SobelParams& p) {
  const SobelGradients g = sobelGradients(in);
  PixelsD out{in.width, in.height, std::vector<double>(in.rgba.size())};
  for (size_t k = 0; k < g.gx.size(); ++k) {
    const double gx = g.gx[k], gy = g.gy[k];
    const double squared = gx * gx + gy * gy;
    const double m = p.gain * (p.norm == "l1" ? std::fabs(gx) + std::fabs(gy) : std::sqrt(squared));
    double* o = &out.rgba[k * 4];
    if (p.output == "direction") {
      o[0] = squared > 0.0 ? (std::atan2(gy, gx) + std::numbers::pi) / (2.0 * std::numbers::pi) : 0.0;
      o[1] = m;
      o[2] = 0.0;
    } else if (p.output == "gradient") {
      o[0] = p.gain * gx;
      o[1] = p.gain * gy;
      o[2] = m;
    } else {
      o[0] = o[1] = o[2] = m;
    }
    o[3] = 1.0;
  }
  return out;
}

}  // namespace postfx::reference

namespace postfx::reference {

DepthNormalEdges edgesDepthNormal(const PixelsD& depth, const PixelsD& normals, double depthThreshold,
                                  double normalThreshold) {
  const int w = int(depth.width), h = int(depth.height);
  DepthNormalEdges out{std::vector<uint8_t>(size_t(w) * size_t(h), 0),
                       std::vector<double>(size_t(w) * size_t(h), std::numeric_limits<double>::infinity())};
  auto z = [&](int x, int y) { return depth.at(uint32_t(std::clamp(x, 0, w - 1)), uint32_t(std::clamp(y, 0, h - 1)))[0]; };
  auto n = [&](int x, int y) { return normals.at(uint32_t(std::clamp(x, 0, w - 1)), uint32_t(std::clamp(y, 0, h - 1))); };
  auto background = [](double v) { return !(v > 0) || !std::isfinite(v); };
  static constexpr int kNeighbours[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      const double zp = z(x, y);
      if (background(zp)) continue;
      bool nearBackground = false;
      double crease = -2;
      const double* np = n(x, y);
      for (const auto& k : kNeighbours) {
        const double zq = z(x + k[0], y + k[1]);
        nearBackground = nearBackground || background(zq);
        const double* nq = n(x + k[0], y + k[1]);
        crease = std::max(crease, 1.0 - (np[0] * nq[0] + np[1] * nq[1] + np[2] * nq[2]));
      }
      if (nearBackground) {
        out.edge[i] = 1;
        continue;
      }
      // Per-axis second differences, 0 along an axis at the image border.
      const double wp = 1.0 / zp;
      const double ddx = x > 0 && x < w - 1 ? 2 * wp - 1.0 / z(x - 1, y) - 1.0 / z(x + 1, y) : 0.0;
      const double ddy = y > 0 && y < h - 1 ? 2 * wp - 1.0 / z(x, y - 1) - 1.0 / z(x, y + 1) : 0.0;
      const double relative = std::fabs(ddx + ddy) * zp;
      out.margin[i] = std::min(std::fabs(relative - depthThreshold), std::fabs(crease - normalThreshold));
      out.edge[i] = relative > depthThreshold || crease > normalThreshold;
    }
  return out;
}

}  // namespace postfx::reference
