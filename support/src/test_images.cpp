#include "postfx/support/test_images.hpp"

#include <cmath>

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

}  // namespace postfx::support
