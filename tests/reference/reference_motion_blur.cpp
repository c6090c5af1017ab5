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

namespace postfx::reference {

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[size_t(4 * i + j)] += a[size_t(4 * i + k)] * b[size_t(4 * k + j)];
  return r;
}

Vec4 transform(const Mat4& m, const Vec4& v) {
  Vec4 r{};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) r[size_t(i)] += m[size_t(4 * i + k)] * v[size_t(k)];
  return r;
}

Mat4 inverse(const Mat4& m) {
  double a[4][8];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 8; ++j) a[i][j] = j < 4 ? m[size_t(4 * i + j)] : (j - 4 == i ? 1.0 : 0.0);
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    for (int j = 0; j < 8; ++j) std::swap(a[c][j], a[pivot][j]);
    const double d = a[c][c];
    for (int j = 0; j < 8; ++j) a[c][j] /= d;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (int j = 0; j < 8; ++j) a[r][j] -= f * a[c][j];
    }
  }
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r[size_t(4 * i + j)] = a[i][j + 4];
  return r;
}

PixelsD cameraVelocityFromDepth(const PixelsD& depth, const Mat4& inv, const Mat4& prev) {
  PixelsD out{depth.width, depth.height, std::vector<double>(depth.rgba.size(), 0.0)};
  for (uint32_t y = 0; y < depth.height; ++y)
    for (uint32_t x = 0; x < depth.width; ++x) {
      const double d = depth.at(x, y)[0];
      const double ndcX = 2.0 * (x + 0.5) / depth.width - 1.0, ndcY = 2.0 * (y + 0.5) / depth.height - 1.0;
      const double invD = (d > 0 && std::isfinite(d)) ? 1.0 / d : 0.0;
      const Vec4 h0 = transform(inv, {ndcX, ndcY, 0.0, 1.0});
      const Vec4 h1 = transform(inv, {0.0, 0.0, 1.0, 0.0});
      const double z = (invD - h0[3]) / h1[3];
      Vec4 h{};
      for (size_t k = 0; k < 4; ++k) h[k] = h0[k] + z * h1[k];
      h[3] = invD;
      const Vec4 p = transform(prev, h);
      double* o = out.at(x, y);
      if (p[3] > 0) {
        o[0] = (ndcX - p[0] / p[3]) * 0.5 * depth.width;
        o[1] = (ndcY - p[1] / p[3]) * 0.5 * depth.height;
      }
      o[3] = 1.0;
    }
  return out;
}

PixelsD velocityDepthAndBuffer(const PixelsD& fromDepth, const PixelsD& buffer) {
  PixelsD out = fromDepth;
  for (size_t i = 0; i < out.rgba.size(); i += 4) {
    const bool drawn = buffer.rgba[i + 2] > 0;
    out.rgba[i] = drawn ? buffer.rgba[i] : fromDepth.rgba[i];
    out.rgba[i + 1] = drawn ? buffer.rgba[i + 1] : fromDepth.rgba[i + 1];
    out.rgba[i + 2] = drawn ? 1.0 : 0.0;
    out.rgba[i + 3] = 1.0;
  }
  return out;
}

}  // namespace postfx::reference
