#include "postfx/support/test_images.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace postfx::support {
namespace {

PixelsD blank(uint32_t w, uint32_t h) {
  PixelsD p;
  p.width = w;
  p.height = h;
  p.rgba.assign(size_t(w) * h * 4, 0.0);
  return p;
}

// A small deterministic generator (xorshift32), so images are identical everywhere.
struct Rng {
  uint32_t s;
  double next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return (s >> 8) / double(1 << 24);
  }
};

double denom(uint32_t n) { return n > 1 ? double(n - 1) : 1.0; }

// Integer hash of a lattice point -> [0, 1).
double latticeValue(int x, int y, uint32_t seed) {
  uint32_t h = uint32_t(x) * 374761393u + uint32_t(y) * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return (h >> 8) / double(1 << 24);
}

// Smooth value noise of the given cell size (pixels), in [0, 1).
double valueNoise(double x, double y, double cell, uint32_t seed) {
  const double u = x / cell, v = y / cell;
  const int i = int(std::floor(u)), j = int(std::floor(v));
  const double fu = u - i, fv = v - j;
  const double su = fu * fu * (3 - 2 * fu), sv = fv * fv * (3 - 2 * fv);
  const double a = latticeValue(i, j, seed), b = latticeValue(i + 1, j, seed);
  const double c = latticeValue(i, j + 1, seed), d = latticeValue(i + 1, j + 1, seed);
  return (a + (b - a) * su) * (1 - sv) + (c + (d - c) * su) * sv;
}

double fractal(double x, double y, uint32_t seed) {
  return 0.5 * valueNoise(x, y, 16, seed) + 0.3 * valueNoise(x, y, 5, seed + 1) + 0.2 * valueNoise(x, y, 2, seed + 2);
}

void setRgb(double* c, double r, double g, double b) { c[0] = r, c[1] = g, c[2] = b; }

}  // namespace

PixelsD gradient(uint32_t w, uint32_t h) {
  PixelsD p = blank(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* c = p.at(x, y);
      c[0] = x / denom(w);
      c[1] = y / denom(h);
      c[2] = (x + y) / (denom(w) + denom(h));
      c[3] = 1.0 - 0.5 * x / denom(w);
    }
  return p;
}

PixelsD noise(uint32_t w, uint32_t h, uint32_t seed) {
  PixelsD p = blank(w, h);
  Rng rng{seed * 2654435761u + 1u};
  for (double& v : p.rgba) v = rng.next();
  return p;
}

PixelsD hdrRamp(uint32_t w, uint32_t h, double peak) {
  PixelsD p = blank(w, h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* c = p.at(x, y);
      const double t = x / denom(w);
      c[0] = peak * t;
      c[1] = peak * t * t;
      c[2] = peak * (1.0 - t) * (y / denom(h));
      c[3] = 1.0;
      if ((x * 7 + y * 13) % 97 == 0) c[0] = c[1] = c[2] = peak * 4.0;
    }
  return p;
}

PixelsD markedCorners(uint32_t w, uint32_t h) {
  PixelsD p = blank(w, h);
  for (uint32_t x = 0; x < w; ++x) {
    double* c = p.at(x, 0);
    c[0] = 0.0, c[1] = 0.0, c[2] = 1.0, c[3] = 1.0;  // top row blue
  }
  for (size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] = 1.0;
  auto set = [&](uint32_t x, uint32_t y, double r, double g, double b) {
    double* c = p.at(x, y);
    c[0] = r, c[1] = g, c[2] = b, c[3] = 1.0;
  };
  set(w - 1, h - 1, 1, 1, 1);  // bottom-right white (set first: on 1-pixel images
  set(0, h - 1, 0, 1, 0);      // the later marks win)
  set(w - 1, 0, 1, 1, 0);      // top-right yellow
  set(0, 0, 1, 0, 0);          // top-left red
  return p;
}

PixelsD photoLike(uint32_t w, uint32_t h, double highlight) {
  PixelsD p = blank(w, h);
  const double sunX = 0.72 * w, sunY = 0.22 * h, sunR = 0.06 * std::min(w, h) + 0.5;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* c = p.at(x, y);
      const double u = (x + 0.5) / w, v = (y + 0.5) / h;
      // Sky: smooth vertical gradient.
      c[0] = 0.15 + 0.35 * v, c[1] = 0.3 + 0.35 * v, c[2] = 0.75 - 0.2 * v;
      // Sun: disc with a bright core (the HDR highlight when highlight > 1).
      const double d = std::hypot(x + 0.5 - sunX, y + 0.5 - sunY);
      if (d < sunR) c[0] = c[1] = c[2] = 0.95 * highlight, c[2] *= 0.85;
      else if (d < 2.5 * sunR) {
        const double glow = 0.3 * (2.5 * sunR - d) / (1.5 * sunR);
        c[0] += glow, c[1] += glow * 0.9, c[2] += glow * 0.5;
      }
      // Hills: a sharp silhouette edge.
      const double hill = 0.62 + 0.08 * std::sin(u * 9.0) + 0.04 * std::sin(u * 23.0 + 1.0);
      if (v > hill) {
        c[0] = 0.12 + 0.1 * (v - hill), c[1] = 0.35 - 0.2 * (v - hill), c[2] = 0.1;
        // Fine texture: grass stripes and a checkered field.
        if (((x / 2) + (y / 3)) % 3 == 0) c[1] += 0.08;
        if (u > 0.1 && u < 0.35 && v > 0.8 && ((x / 4 + y / 4) % 2 == 0)) c[0] = c[1] = c[2] = 0.85;
      }
      // A red object with a hard edge.
      if (u > 0.45 && u < 0.6 && v > 0.55 && v < 0.85) c[0] = 0.8, c[1] = 0.08, c[2] = 0.05;
      c[3] = 1.0;
    }
  return p;
}

PixelsD photoDetailed(uint32_t w, uint32_t h, double highlight, uint32_t seed) {
  PixelsD p = blank(w, h);
  Rng grain{seed * 747796405u + 12345u};
  const double sunX = 0.7 * w, sunY = 0.12 * h, sunR = 0.04 * std::min(w, h) + 1.0;
  // Iso-luminant pairs (Rec. 709 linear luminance): red (0.6, 0, 0) and green
  // (0, 0.6 * 0.2126 / 0.7152, 0); blue (0, 0, 0.9) and grey 0.9 * 0.0722.
  const double isoGreen = 0.6 * 0.2126 / 0.7152, isoGrey = 0.9 * 0.0722;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* c = p.at(x, y);
      const double u = (x + 0.5) / w, v = (y + 0.5) / h;
      c[3] = 1.0;
      if (v < 0.3) {  // sky, sun, glow
        setRgb(c, 0.2 + 0.3 * v + 0.1 * u, 0.35 + 0.3 * v, 0.8 - 0.3 * v);
        const double d = std::hypot(x + 0.5 - sunX, y + 0.5 - sunY);
        if (d < sunR) setRgb(c, 0.95 * highlight, 0.93 * highlight, 0.8 * highlight);
        else if (d < 3 * sunR) {
          const double glow = 0.35 * (3 * sunR - d) / (2 * sunR);
          c[0] += glow, c[1] += 0.85 * glow, c[2] += 0.4 * glow;
        }
      } else if (v < 0.38) {  // saturated patches: R, G, B, C, M, Y, white, black
        static const double patch[8][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1},
                                           {1, 0, 1}, {1, 1, 0}, {1, 1, 1}, {0, 0, 0}};
        const double* q = patch[(x * 8 / std::max(w, 1u) + (y % 2) * (w < 8 ? 3 : 0)) % 8];
        setRgb(c, q[0], q[1], q[2]);
      } else if (v < 0.46) {  // iso-luminant red/green, diagonal boundary
        const bool red = std::fmod(x + 0.7 * y, 14.0) < 7.0;
        setRgb(c, red ? 0.6 : 0.0, red ? 0.0 : isoGreen, 0.0);
      } else if (v < 0.5) {  // iso-luminant blue/grey
        const bool blue = std::fmod(x + 1.3 * y, 10.0) < 5.0;
        if (blue) setRgb(c, 0, 0, 0.9);
        else setRgb(c, isoGrey, isoGrey, isoGrey);
      } else if (v < 0.7) {  // textured wall with brick joints, glow mask in alpha
        const double t = fractal(x, y, seed);
        setRgb(c, 0.35 + 0.4 * t, 0.2 + 0.25 * t, 0.12 + 0.1 * t);
        const uint32_t row = y / 6;
        if (y % 6 == 0 || (x + (row % 2) * 7) % 14 == 0) setRgb(c, 0.55, 0.53, 0.5);
        c[3] = std::clamp(2.5 * valueNoise(x, y, 11, seed + 7) - 1.0, 0.0, 1.0);
      } else if (v < 0.85) {  // fine detail
        if (u < 0.25) {
          const double l = x % 2 ? 0.9 : 0.1;  // 1-pixel vertical lines
          setRgb(c, l, l, l);
        } else if (u < 0.5) {
          const double l = (x + y) % 2 ? 0.8 : 0.15;  // 1-pixel checker
          setRgb(c, l, 0.5 * l, 0.2);
        } else if (u < 0.75) {
          const double l = ((x / 2) + (y / 2)) % 2 ? 0.7 : 0.05;  // 2-pixel checker
          setRgb(c, 0.1, l, 0.6 * l);
        } else {
          setRgb(c, 0.3, 0.3, 0.35);
          if ((x + y) % 9 == 0) setRgb(c, 0.95, 0.9, 0.2);  // thin diagonal
        }
        if (w < 8) {  // a thin image: the detail runs down its rows instead
          const double l = y % 2 ? 0.85 : 0.1;
          setRgb(c, l, (y / 2) % 2 ? l : 0.3, 0.4);
        }
      } else {  // dark ground
        const double t = valueNoise(x, y, 7, seed + 3);
        setRgb(c, 0.05 + 0.1 * t + 0.05 * u, 0.08 + 0.12 * t, 0.03 + 0.04 * v);
      }
      const double g = 0.02 * (grain.next() - 0.5);
      const bool isoLuminant = v >= 0.38 && v < 0.5;  // exact pairs: no grain
      if (!isoLuminant)
        for (int k = 0; k < 3; ++k) c[k] = std::max(0.0, c[k] + g * (1.0 + 0.5 * k));
      if (highlight <= 1.0)
        for (int k = 0; k < 3; ++k) c[k] = std::min(c[k], 1.0);
    }
  return p;
}

std::vector<NamedImage> photoSet(double highlight, bool large) {
  std::vector<NamedImage> set;
  std::vector<std::pair<uint32_t, uint32_t>> sizes = {{97, 61}, {3, 517}};
  if (large) sizes.insert(sizes.begin(), {{451, 300}, {600, 400}});
  for (auto [w, h] : sizes)
    set.push_back({"photo_" + std::to_string(w) + "x" + std::to_string(h), photoDetailed(w, h, highlight, w + h)});
  return set;
}

}  // namespace postfx::support
