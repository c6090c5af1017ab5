// The 2D maps of generators.hpp: periodic value noise, the fire base shape
// and the sphere environment map. Integer hashing and + − × ÷ √ in IEEE
// double only, so the texels are the same on every platform.
#include <algorithm>
#include <cmath>

#include "postfx/generators.hpp"

namespace postfx {
namespace {

uint32_t mix(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

double smooth(double f) { return f * f * (3.0 - 2.0 * f); }
double saturate(double v) { return std::clamp(v, 0.0, 1.0); }
double lerp(double a, double b, double t) { return a + (b - a) * t; }

// Non-negative remainder: the map repeats for any integer coordinate.
int64_t wrap(int64_t v, int64_t n) { return ((v % n) + n) % n; }

double octave(int64_t x, int64_t y, uint32_t channel, uint32_t o, const ResourceDesc& r) {
  const int64_t cells = int64_t(r.period) << o;
  const int64_t cw = int64_t(r.width) / cells, ch = int64_t(r.height) / cells;
  const int64_t xs = wrap(x, r.width), ys = wrap(y, r.height);
  const int64_t i = xs / cw, j = ys / ch;
  const double sx = smooth(double(xs - i * cw) / double(cw)), sy = smooth(double(ys - j * ch) / double(ch));
  const auto at = [&](int64_t a, int64_t b) {
    return latticeValue(uint32_t(wrap(a, cells)), uint32_t(wrap(b, cells)), channel, o, r.seed);
  };
  return lerp(lerp(at(i, j), at(i + 1, j), sx), lerp(at(i, j + 1), at(i + 1, j + 1), sx), sy);
}

}  // namespace

double latticeValue(uint32_t i, uint32_t j, uint32_t channel, uint32_t o, uint32_t seed) {
  return double(mix(i + mix(j + mix(channel + 4 * o + mix(seed)))) >> 8) / 16777216.0;
}

double periodicNoise(int64_t x, int64_t y, uint32_t channel, const ResourceDesc& r) {
  double sum = 0.0, weights = 0.0, amplitude = 1.0;
  for (uint32_t o = 0; o < r.octaves; ++o, amplitude *= 0.5) {
    sum += amplitude * octave(x, y, channel, o, r);
    weights += amplitude;
  }
  return sum / weights;
}

void fireBaseTexel(uint32_t x, uint32_t y, uint32_t width, uint32_t height, double rgba[4]) {
  const double u = (x + 0.5) / width, h = 1.0 - (y + 0.5) / height;
  const double d = std::abs(2.0 * u - 1.0), w = 1.0 - 0.9 * h;
  const double q = d / w;
  const double i = std::max(0.0, 1.0 - q * q) * (1.0 - h);
  rgba[0] = saturate(3.0 * i), rgba[1] = saturate(3.0 * i - 1.0), rgba[2] = saturate(3.0 * i - 2.0), rgba[3] = i;
}

void sphereEnvDirection(double rx, double ry, double, double rgb[3]) {
  static constexpr double horizon[3] = {0.9, 0.9, 0.95}, zenith[3] = {0.2, 0.4, 0.9};
  static constexpr double groundNear[3] = {0.35, 0.3, 0.25}, groundFar[3] = {0.1, 0.08, 0.06};
  const double strip = 4.0 * saturate((ry - 0.8) * 10.0);
  const double softbox = 3.0 * saturate((rx - 0.75) * 8.0) * saturate((0.4 - std::abs(ry)) * 8.0);
  for (int c = 0; c < 3; ++c)
    rgb[c] = (ry >= 0 ? lerp(horizon[c], zenith[c], ry) : lerp(groundNear[c], groundFar[c], -ry)) + strip + softbox;
}

void sphereEnvTexel(uint32_t x, uint32_t y, uint32_t width, uint32_t height, double rgba[4]) {
  double sx = 2.0 * (x + 0.5) / width - 1.0, sy = 1.0 - 2.0 * (y + 0.5) / height;
  double r2 = sx * sx + sy * sy;
  if (r2 > 1.0) {
    const double len = std::sqrt(r2);
    sx /= len, sy /= len, r2 = 1.0;
  }
  const double nz = std::sqrt(std::max(0.0, 1.0 - r2));
  sphereEnvDirection(2.0 * nz * sx, 2.0 * nz * sy, 2.0 * nz * nz - 1.0, rgba);
  rgba[3] = 1.0;
}

}  // namespace postfx
