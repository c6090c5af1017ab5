// CPU references of the perturbation effects (see the header).
#include "reference/reference_perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "postfx/generators.hpp"
#include "reference/reference_motion_blur.hpp"

namespace postfx::reference {
namespace {

ResourceDesc mapDesc(const char* generator, uint32_t size, uint32_t period, uint32_t octaves, uint32_t seed) {
  ResourceDesc r;
  r.generator = generator, r.width = r.height = size, r.period = period, r.octaves = octaves, r.seed = seed;
  r.format = Format::RGBA32F;
  return r;
}

// The maps of the .pfx files (keep in step with them).
const PixelsD& fireNoise() { static const PixelsD m = generatedMap(mapDesc("noise", 64, 4, 3, 1)); return m; }
const PixelsD& fireFlame() { static const PixelsD m = generatedMap(mapDesc("fire_base", 64, 0, 0, 0)); return m; }
const PixelsD& cloudNoise() { static const PixelsD m = generatedMap(mapDesc("noise", 128, 4, 4, 7)); return m; }
const PixelsD& plasmaFlow() { static const PixelsD m = generatedMap(mapDesc("perturbation", 64, 4, 2, 3)); return m; }
const PixelsD& plasmaEnv() { static const PixelsD m = generatedMap(mapDesc("sphere_env", 128, 0, 0, 0)); return m; }

double sat(double v) { return std::clamp(v, 0.0, 1.0); }
double lerp(double a, double b, double t) { return a + (b - a) * t; }

// Fire's light at pixel centre (px, py) with fire-local (u, v) and emitter weight e.
void burn(const FireParams& p, double time, double px, double py, double u, double v, double e, double* o) {
  static constexpr double rates[3] = {1.0, 1.6, 2.3};
  double n = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double s = p.noiseScale * (j + 1);
    double t[4];
    sampleWrapped(fireNoise(), s * px, s * (py + rates[j] * p.speed * time), t);
    n += 2.0 * t[0] - 1.0;
  }
  const double off = p.distortion * (n / 3.0) * v;
  const PixelsD& f = fireFlame();
  double c[4];
  bilinear(f, (u + off) * f.width, (1.0 - (v + off)) * f.height, c);
  for (int ch = 0; ch < 3; ++ch) o[ch] += p.intensity * e * c[ch];
}

}  // namespace

PixelsD generatedMap(const ResourceDesc& r) {
  EffectDescription none;
  std::vector<float> texels(size_t(r.width) * r.height * 4);
  findGenerator(r.generator)->generate(none, r, {}, texels);
  PixelsD m{r.width, r.height, std::vector<double>(texels.begin(), texels.end())};
  return m;
}

void sampleWrapped(const PixelsD& map, double x, double y, double out[4]) {
  const double u = x - 0.5, v = y - 0.5;
  const double fx = std::floor(u), fy = std::floor(v);
  const double ax = u - fx, ay = v - fy;
  auto wrap = [](double i, uint32_t n) { return uint32_t(i - n * std::floor(i / n)); };
  auto at = [&](double px, double py) { return map.at(wrap(px, map.width), wrap(py, map.height)); };
  const double *a = at(fx, fy), *b = at(fx + 1, fy), *c = at(fx, fy + 1), *d = at(fx + 1, fy + 1);
  for (int ch = 0; ch < 4; ++ch)
    out[ch] = (a[ch] * (1 - ax) + b[ch] * ax) * (1 - ay) + (c[ch] * (1 - ax) + d[ch] * ax) * ay;
}

PixelsD heatShimmer(const PixelsD& in, const HeatShimmerParams& p, double time, const PixelsD* masks) {
  PixelsD out = in;
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const double* c = in.at(x, y);
      const double m = p.mask == "alpha" ? std::clamp(c[3], 0.0, 1.0)
                       : p.mask == "scene" ? std::clamp(masks->at(x, y)[0], 0.0, 1.0)
                                           : 1.0;
      const double px = x + 0.5, py = y + 0.5, phase = p.speed * time;
      const double ox = p.amount * m * std::sin(p.frequency * py + phase);
      const double oy = p.amount * m * std::cos(0.7 * p.frequency * px + 1.3 * phase);
      if (ox == 0 && oy == 0) continue;
      double s[4];
      bilinear(in, std::clamp(px + ox, 0.5, in.width - 0.5), std::clamp(py + oy, 0.5, in.height - 0.5), s);
      double* o = out.at(x, y);
      for (int ch = 0; ch < 3; ++ch) o[ch] = s[ch];
    }
  return out;
}

PixelsD fire(const PixelsD& in, const FireParams& p, double time, const PixelsD* masks) {
  PixelsD out = in;
  const auto [l, t, r, b] = p.region;
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      if (p.mask == "region") {
        const double qx = px / in.width, qy = py / in.height;
        if (!(r > l && b > t) || qx < l || qx > r || qy < t || qy > b) continue;
        burn(p, time, px, py, (qx - l) / (r - l), (b - qy) / (b - t), 1.0, out.at(x, y));
        continue;
      }
      for (int k = 0; k < p.height && y + uint32_t(k) < in.height; ++k) {
        const double e = masks->at(x, y + uint32_t(k))[2];
        if (e > 0) {
          burn(p, time, px, py, 0.5, double(k) / p.height, sat(e), out.at(x, y));
          break;
        }
      }
    }
  return out;
}

PixelsD clouds(const PixelsD& in, const CloudsParams& p, double time, const PixelsD* depth) {
  PixelsD out = in;
  const PixelsD& n = cloudNoise();
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const double m = p.where == "everywhere" || !(depth->at(x, y)[0] > 0) ? 1.0 : 0.0;
      const double k = p.opacity * m;
      if (k == 0) continue;
      const double px = x + 0.5, py = y + 0.5;
      double a[4], bb[4];
      sampleWrapped(n, p.scale * (px + time * p.wind[0]), p.scale * (py + time * p.wind[1]), a);
      const double wx = p.warp * (2 * a[0] - 1), wy = p.warp * (2 * a[1] - 1), s2 = 1.9 * p.scale;
      sampleWrapped(n, s2 * (px + wx - time * p.wind[0]), s2 * (py + wy - time * p.wind[1]), bb);
      const double d = sat((0.5 * (a[3] + bb[3]) - p.cover) / (1 - p.cover));
      double* o = out.at(x, y);
      for (int ch = 0; ch < 3; ++ch) {
        const double g = lerp(p.horizon[size_t(ch)], p.zenith[size_t(ch)], 1 - py / in.height);
        o[ch] = lerp(o[ch], lerp(g, p.cloud[size_t(ch)], d), k);
      }
    }
  return out;
}

PixelsD plasmaGlass(const PixelsD& in, const PixelsD& masks, const PixelsD& normals, const PlasmaGlassParams& p,
                    double time) {
  PixelsD out = in;
  const PixelsD& flow = plasmaFlow();
  const PixelsD& env = plasmaEnv();
  const double tau = std::tan(p.fovY * std::numbers::pi / 180.0 * 0.5), t = time * p.speed;
  const double w = in.width, h = in.height;
  for (uint32_t y = 0; y < in.height; ++y)
    for (uint32_t x = 0; x < in.width; ++x) {
      const double g = sat(masks.at(x, y)[1]);
      if (g == 0) continue;
      const double px = x + 0.5, py = y + 0.5;
      double s1[4], s2[4], s3[4];
      const double q1x = p.scale * px + 3.0 * t, q1y = p.scale * py + 1.3 * t;
      sampleWrapped(flow, q1x, q1y, s1);
      sampleWrapped(flow, 1.3 * p.scale * px - 1.1 * t + p.warp * s1[0], 1.3 * p.scale * py - 2.7 * t + p.warp * s1[1], s2);
      const double o2x = s2[2], o2y = s2[3];
      sampleWrapped(flow, q1x + p.warp * o2x, q1y + p.warp * o2y, s3);
      const double k = 0.5 + 0.25 * (s3[0] + s3[1]);
      double d[3] = {(2 * px / w - 1) * (w / h) * tau, (1 - 2 * py / h) * tau, -1.0};
      const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (double& v : d) v /= dl;
      const double* nn = normals.at(x, y);
      double n[3] = {nn[0], nn[1], nn[2]};
      const double n2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      if (n2 > 1e-8) for (double& v : n) v /= std::sqrt(n2);
      else n[0] = n[1] = 0, n[2] = 1;
      n[0] += p.bend * o2x, n[1] += p.bend * o2y;
      const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double& v : n) v /= nl;
      const double dn = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
      const double r[3] = {d[0] - 2 * dn * n[0], d[1] - 2 * dn * n[1], d[2] - 2 * dn * n[2]};
      const double m = 2 * std::sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1) * (r[2] + 1));
      const double su = m > 0 ? r[0] / m + 0.5 : 0.5, sv = m > 0 ? 0.5 - r[1] / m : 0.5;
      double e[4];
      bilinear(env, su * env.width, sv * env.height, e);
      const double xf = 1 - sat(-dn), x2 = xf * xf;
      const double f = p.f0 + (1 - p.f0) * (x2 * x2 * xf);
      double* o = out.at(x, y);
      for (int ch = 0; ch < 3; ++ch) {
        const double plasma = lerp(p.colorA[size_t(ch)], p.colorB[size_t(ch)], k);
        o[ch] = lerp(o[ch], (1 - f) * plasma + f * e[ch], g);
      }
    }
  return out;
}

}  // namespace postfx::reference
