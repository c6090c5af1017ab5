// Double-precision references of the lens and film effects (vignette,
// chromatic_aberration, film_grain, cas): the formulas in the shaders' header
// comments, evaluated in double. The input is the shader's view of the image
// (decoded values).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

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
// CAS's upscale path (cas.hlsl): output ceil(size · upscale) per side.
PixelsD casUpscale(const PixelsD& in, double sharpness, double upscale);

struct DebandParams {
  double threshold = 0.004;
  double range = 16.0;
  int iterations = 1;
  double dither = 0.002;
  uint32_t seed = 0;
};
// `ambiguous` (optional, one per value): set where a threshold decision was
// within `margin` of the threshold, so fp32 may have decided otherwise.
PixelsD deband(const PixelsD& in, const DebandParams& p, std::vector<bool>* ambiguous = nullptr,
               double margin = 0.0);

struct LensDistortionParams {
  double k1 = 0.1, k2 = 0.0;
  bool invert = false;
};
PixelsD lensDistortion(const PixelsD& in, const LensDistortionParams& p);
// The shader's inverse of the radial map (6 guarded Newton steps), and the
// same run to convergence (100 steps) for checking it.
double radialInverse(double rho, double k1, double k2, int steps = 6);

// Bilinear at `x, y` in texels (centres at k + 0.5), clamped to the texel
// centres (pfx_sample_clamped), channel `k`.
double sampleClamped(const PixelsD& in, double x, double y, int k);

}  // namespace postfx::reference
