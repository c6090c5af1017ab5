// Images the project generates itself (tests, demo, benchmarks): no shipped
// assets. All are deterministic functions of their arguments.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "postfx/image.hpp"

namespace postfx::support {

// Horizontal R ramp, vertical G ramp, diagonal B ramp, alpha ramp; values in
// [0,1] spanning every 8-bit code on a 256-wide image.
PixelsD gradient(uint32_t width, uint32_t height);
// Uniform white noise in [0,1] per channel (alpha too), seeded.
PixelsD noise(uint32_t width, uint32_t height, uint32_t seed = 1);
// Linear ramps reaching `peak` (> 1: HDR) with a few pixels at peak*4.
PixelsD hdrRamp(uint32_t width, uint32_t height, double peak = 8.0);
// Black with distinct colours in the four corner pixels (and a 1-pixel
// border line of another colour along the top row) for orientation tests.
PixelsD markedCorners(uint32_t width, uint32_t height);
// A "photo-like" scene: smooth sky gradient, a sun disc with HDR highlight
// (scaled by `highlight`; 1 keeps it in [0,1]), hills with sharp edges, fine
// texture (stripes, checker) and a coloured object. Linear light.
PixelsD photoLike(uint32_t width, uint32_t height, double highlight = 1.0);

// A harder photo-like scene for odd sizes, in horizontal bands so that even a
// 3-pixel-wide image crosses every kind of content (top to bottom): a sky
// gradient with a sun disc (value 0.95·highlight) and its glow; fully
// saturated primaries and secondaries side by side; iso-luminant red/green
// stripes (equal Rec. 709 linear luminance, a diagonal boundary) and, below,
// iso-luminant blue/grey; a textured wall (multi-octave value noise, brick
// joints); fine detail (1-pixel lines, 1- and 2-pixel checkers, a thin
// diagonal); dark ground with a gradient. Film grain of up to ±0.02 outside
// the iso-luminant bands (real photos are never flat, and grain puts values
// next to every 8-bit rounding boundary). Alpha: 1, except a soft glow mask (value noise) on the
// wall band. Linear light, in [0, 1] when highlight <= 1.
PixelsD photoDetailed(uint32_t width, uint32_t height, double highlight = 1.0, uint32_t seed = 1);

struct NamedImage {
  std::string id;
  PixelsD pixels;
};
// The odd-size photo set: photoDetailed at 451x300, 600x400, 97x61 and 3x517
// (ids "photo_451x300", ...); `large` false leaves out the two big ones.
std::vector<NamedImage> photoSet(double highlight = 1.0, bool large = true);

}  // namespace postfx::support
