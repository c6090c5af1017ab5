#include "reference/reference_lens.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace postfx::reference {

PixelsD vignette(const PixelsD& in, const VignetteParams& p) {
  PixelsD out = in;
  const double hx = in.width / 2.0, hy = in.height / 2.0;
  const double focal = hy / std::tan(p.fovY * std::numbers::pi / 180.0 / 2.0);
  const double halfDiagonal = std::sqrt(hx * hx + hy * hy);
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const double dx = x + 0.5 - hx, dy = y + 0.5 - hy;
      double f;
      if (p.mode == "natural") {
        const double s = 1.0 + (dx * dx + dy * dy) / (focal * focal);
        f = 1.0 / (s * s);
      } else {
        const double r = std::sqrt(dx * dx + dy * dy) / halfDiagonal;
        const double t = p.softness > 0 ? std::clamp((r - p.radius) / p.softness, 0.0, 1.0) : (r > p.radius ? 1.0 : 0.0);
        f = 1.0 - t * t * (3.0 - 2.0 * t);
      }
      const double k = 1.0 - p.strength * (1.0 - f);
      for (int c = 0; c < 3; ++c) out.at(x, y)[c] = in.at(x, y)[c] * k;
    }
  return out;
}

double sampleClamped(const PixelsD& in, double x, double y, int k) {
  const double px = std::clamp(x, 0.5, in.width - 0.5) - 0.5, py = std::clamp(y, 0.5, in.height - 0.5) - 0.5;
  const double cx = std::floor(px), cy = std::floor(py);
  const double fx = px - cx, fy = py - cy;
  const uint32_t x0 = uint32_t(cx), y0 = uint32_t(cy);
  const uint32_t x1 = std::min(x0 + 1, in.width - 1), y1 = std::min(y0 + 1, in.height - 1);
  const double a = in.at(x0, y0)[k], b = in.at(x1, y0)[k], c = in.at(x0, y1)[k], d = in.at(x1, y1)[k];
  const double top = a + (b - a) * fx, bottom = c + (d - c) * fx;
  return top + (bottom - top) * fy;
}

PixelsD chromaticAberration(const PixelsD& in, double amount) {
  PixelsD out = in;
  const double hx = in.width / 2.0, hy = in.height / 2.0;
  const double k = amount / std::sqrt(hx * hx + hy * hy);
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const double dx = x + 0.5 - hx, dy = y + 0.5 - hy;
      out.at(x, y)[0] = sampleClamped(in, hx + dx * (1 - k), hy + dy * (1 - k), 0);
      out.at(x, y)[2] = sampleClamped(in, hx + dx * (1 + k), hy + dy * (1 + k), 2);
    }
  return out;
}

uint32_t hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

PixelsD filmGrain(const PixelsD& in, const FilmGrainParams& p) {
  PixelsD out = in;
  // The shader computes floor(float(time) * rate) in fp32; the test times are
  // exact in fp32 and their products with the rates are exact too.
  const uint32_t frame = p.seed + uint32_t(std::floor(p.time * p.rate));
  const auto unit = [](uint32_t h) { return double(h >> 8) / 16777216.0; };
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const uint32_t h1 = hash32(x ^ hash32(y ^ hash32(frame)));
      const double n = unit(h1) + unit(hash32(h1)) - 1.0;
      const double* c = in.at(x, y);
      const auto sat = [](double v) { return std::clamp(v, 0.0, 1.0); };
      const double l = 0.2126 * sat(c[0]) + 0.7152 * sat(c[1]) + 0.0722 * sat(c[2]);
      const double w = 1.0 - p.response + p.response * 4.0 * l * (1.0 - l);
      for (int k = 0; k < 3; ++k) out.at(x, y)[k] = c[k] + p.amount * w * n;
    }
  return out;
}

PixelsD cas(const PixelsD& in, double sharpness) {
  PixelsD out = in;
  const double peak = -1.0 / (8.0 + (5.0 - 8.0) * sharpness);
  const auto load = [&](int x, int y, int k) {
    x = std::clamp(x, 0, int(in.width) - 1), y = std::clamp(y, 0, int(in.height) - 1);
    return std::clamp(in.at(uint32_t(x), uint32_t(y))[k], 0.0, 1.0);
  };
  for (int y = 0; y < int(in.height); ++y)
    for (int x = 0; x < int(in.width); ++x)
      for (int k = 0; k < 3; ++k) {
        const double b = load(x, y - 1, k), d = load(x - 1, y, k), e = load(x, y, k), f = load(x + 1, y, k),
                     h = load(x, y + 1, k);
        const double mn = std::min({b, d, e, f, h}), mx = std::max({b, d, e, f, h});
        const double amp = mx > 0 ? std::sqrt(std::clamp(std::min(mn, 1.0 - mx) / mx, 0.0, 1.0)) : 0.0;
        const double w = amp * peak;
        out.at(uint32_t(x), uint32_t(y))[k] = std::clamp((w * (b + d + f + h) + e) / (1.0 + 4.0 * w), 0.0, 1.0);
      }
  return out;
}

PixelsD casUpscale(const PixelsD& in, double sharpness, double upscale) {
  const auto size = [&](uint32_t n) { return std::max<uint32_t>(1, uint32_t(std::ceil(double(n) * upscale - 1e-9))); };
  PixelsD out{size(in.width), size(in.height), {}};
  out.rgba.assign(size_t(out.width) * out.height * 4, 0.0);
  const double peak = -1.0 / (8.0 + (5.0 - 8.0) * sharpness);
  const auto texel = [&](int x, int y) {
    x = std::clamp(x, 0, int(in.width) - 1), y = std::clamp(y, 0, int(in.height) - 1);
    return in.at(uint32_t(x), uint32_t(y));
  };
  const auto load = [&](int x, int y, int k) { return std::clamp(texel(x, y)[k], 0.0, 1.0); };
  struct Cross {
    double mn, mx, w;
  };
  // The scale-1 cross around (x, y), channel k: its range and weight w = amp · peak.
  const auto cross = [&](int x, int y, int k) {
    const double v[5] = {load(x, y - 1, k), load(x - 1, y, k), load(x, y, k), load(x + 1, y, k), load(x, y + 1, k)};
    const double mn = *std::min_element(v, v + 5), mx = *std::max_element(v, v + 5);
    const double amp = mx > 0 ? std::sqrt(std::clamp(std::min(mn, 1.0 - mx) / mx, 0.0, 1.0)) : 0.0;
    return Cross{mn, mx, amp * peak};
  };
  // The sample position is defined as the shader (and the published code)
  // computes it, in fp32: pp = (x + 0.5) · float(in / out) − 0.5, each step
  // rounded. Computed in double, pp at row 600 of a 517 → 647 upscale moves by
  // ~3e-5 px, which the edge-thinned weights turn into ~4e-5 of output.
  const float rx = float(in.width) / float(out.width), ry = float(in.height) / float(out.height);
  for (uint32_t oy = 0; oy < out.height; ++oy)
    for (uint32_t ox = 0; ox < out.width; ++ox) {
      const float fx = (float(ox) + 0.5f) * rx, fy = (float(oy) + 0.5f) * ry;
      const double px = double(fx - 0.5f), py = double(fy - 0.5f);
      const int x = int(std::floor(px)), y = int(std::floor(py));
      const double tx = px - x, ty = py - y;
      const double s0 = (1 - tx) * (1 - ty), t0 = tx * (1 - ty), u0 = (1 - tx) * ty, v0 = tx * ty;
      // The thinning uses green's range; the weights are per channel.
      const Cross gf = cross(x, y, 1), gg = cross(x + 1, y, 1), gj = cross(x, y + 1, 1), gk = cross(x + 1, y + 1, 1);
      const double thin = 1.0 / 32.0;
      const double s = s0 / (thin + gf.mx - gf.mn), t = t0 / (thin + gg.mx - gg.mn);
      const double u = u0 / (thin + gj.mx - gj.mn), v = v0 / (thin + gk.mx - gk.mn);
      double* o = out.at(ox, oy);
      for (int k = 0; k < 3; ++k) {
        const double wf = cross(x, y, k).w, wg = cross(x + 1, y, k).w, wj = cross(x, y + 1, k).w, wk = cross(x + 1, y + 1, k).w;
        // Each of f g j k contributes its cross filter (centre 1, four neighbours w) times its weight.
        struct Tap {
          int dx, dy;
          double q;
        };
        const Tap taps[12] = {{0, -1, wf * s},          {-1, 0, wf * s},          {1, -1, wg * t},
                              {2, 0, wg * t},           {-1, 1, wj * u},          {0, 2, wj * u},
                              {2, 1, wk * v},           {1, 2, wk * v},           {0, 0, s + wg * t + wj * u},
                              {1, 0, t + wf * s + wk * v}, {0, 1, u + wf * s + wk * v}, {1, 1, v + wg * t + wj * u}};
        double sum = 0, weight = 0;
        for (const Tap& tap : taps) sum += tap.q * load(x + tap.dx, y + tap.dy, k), weight += tap.q;
        o[k] = std::clamp(sum / weight, 0.0, 1.0);
      }
      o[3] = s0 * texel(x, y)[3] + t0 * texel(x + 1, y)[3] + u0 * texel(x, y + 1)[3] + v0 * texel(x + 1, y + 1)[3];
    }
  return out;
}

namespace {
double unit(uint32_t h) { return double(h >> 8) / 16777216.0; }
}  // namespace

PixelsD deband(const PixelsD& in, const DebandParams& p, std::vector<bool>* ambiguous, double margin) {
  PixelsD out = in;
  if (ambiguous) ambiguous->assign(in.rgba.size(), false);
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const uint32_t base = hash32(x ^ hash32(y ^ hash32(p.seed)));
      const double qx = x + 0.5, qy = y + 0.5;
      double col[3] = {in.at(x, y)[0], in.at(x, y)[1], in.at(x, y)[2]};
      for (int i = 1; i <= p.iterations; ++i) {
        const uint32_t hi = hash32(uint32_t(i) ^ base);
        const double r = p.range * i / p.iterations;
        const double ox = r * (2 * unit(hash32(0u ^ hi)) - 1), oy = r * (2 * unit(hash32(1u ^ hi)) - 1);
        const double limit = p.threshold / i;
        for (int k = 0; k < 3; ++k) {
          const double avg = (sampleClamped(in, qx + ox, qy + oy, k) + sampleClamped(in, qx - ox, qy - oy, k) +
                              sampleClamped(in, qx - oy, qy + ox, k) + sampleClamped(in, qx + oy, qy - ox, k)) /
                             4;
          const double diff = std::fabs(col[k] - avg);
          if (ambiguous && std::fabs(diff - limit) <= margin) (*ambiguous)[(size_t(y) * in.width + x) * 4 + k] = true;
          if (diff < limit) col[k] = avg;
        }
      }
      const uint32_t h0 = hash32(base);
      const double n = unit(hash32(2u ^ h0)) + unit(hash32(3u ^ h0)) - 1;
      for (int k = 0; k < 3; ++k) out.at(x, y)[k] = col[k] + p.dither * n;
    }
  return out;
}

double radialInverse(double rho, double k1, double k2, int steps) {
  double s = rho;
  for (int i = 0; i < steps; ++i) {
    const double s2 = s * s;
    const double f = s * (1 + k1 * s2 + k2 * s2 * s2) - rho;
    const double df = 1 + 3 * k1 * s2 + 5 * k2 * s2 * s2;
    if (!(df > 0)) break;
    s -= f / df;
  }
  return std::max(s, 0.0);
}

PixelsD lensDistortion(const PixelsD& in, const LensDistortionParams& p) {
  PixelsD out = in;
  const double cx = in.width / 2.0, cy = in.height / 2.0, n = std::sqrt(cx * cx + cy * cy);
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const double ux = (x + 0.5 - cx) / n, uy = (y + 0.5 - cy) / n, r2 = ux * ux + uy * uy;
      double scale;
      if (!p.invert) {
        scale = 1 + p.k1 * r2 + p.k2 * r2 * r2;
      } else {
        const double rho = std::sqrt(r2);
        scale = rho > 0 ? radialInverse(rho, p.k1, p.k2) / rho : 1.0;
      }
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      for (int k = 0; k < 4; ++k) out.at(x, y)[k] = sampleClamped(in, x + 0.5 + dx * (scale - 1), y + 0.5 + dy * (scale - 1), k);
    }
  return out;
}

}  // namespace postfx::reference
