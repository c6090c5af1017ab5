// Double-precision references of the lens and film effects (vignette,
// chromatic_aberration, film_grain, cas): the formulas in the shaders' header
// comments, evaluated in double. The input is the shader's view of the image
// (decoded values).
#pragma once

#include <cstdint>
#include <string>

#include "postfx/image.hpp"

namespace postfx::reference {

struct VignetteParams {
  std::string mode = "natural";  // "natural" or "artistic"
  double strength = 1.0;
  double fovY = 60.0;  // degrees
  double radius = 0.6;
  double softness = 0.5;
};
PixelsD vignette(const PixelsD& in, const VignetteParams& p);

// `amount`: pixels at the corners, red outwards, blue inwards.
PixelsD chromaticAberration(const PixelsD& in, double amount);

struct FilmGrainParams {
  double amount = 0.04;
  double response = 0.5;
  uint32_t seed = 0;
  double rate = 24.0;
  double time = 0.0;  // the frame's time in seconds (pfx_time)
};
PixelsD filmGrain(const PixelsD& in, const FilmGrainParams& p);
// The shader's integer hash (pfx_hash32 in postfx/lens.hlsli).
uint32_t hash32(uint32_t x);

PixelsD cas(const PixelsD& in, double sharpness);

// Bilinear at `x, y` in texels (centres at k + 0.5), clamped to the texel
// centres (pfx_sample_clamped), channel `k`.
double sampleClamped(const PixelsD& in, double x, double y, int k);

}  // namespace postfx::reference
