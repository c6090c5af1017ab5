// Images the project generates itself (tests, demo, benchmarks): no shipped
// assets. All are deterministic functions of their arguments.
#pragma once

#include <cstdint>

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

}  // namespace postfx::support
