// CPU reference of the Canny edge detector (catalogue §3.2), double
// precision, written from the specification in shaders_src/effects/canny.hlsl's
// header (not from the shader code): Gaussian pre-blur (reference
// gaussianBlur), Sobel gradients of Rec. 709 luminance (reference
// sobelGradients), four-sector non-maximum suppression with the tie broken
// toward p - d and magnitude 0 outside the image, strict double threshold,
// and hysteresis as an exact breadth-first search over weak pixels from the
// strong ones (8-connectivity) — so it also knows how many propagation runs
// the GPU's iterative version needs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "postfx/image.hpp"

namespace postfx::reference {

struct CannyParams {
  double sigma = 1.4;
  std::string quality = "3sigma";
  std::string norm = "l2";  // l2 | l1
  double low = 0.2;
  double high = 0.5;
  uint32_t maxIterations = 256;  // hysteresis runs allowed
};

struct CannyResult {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> state;   // after suppression: 0 none, 1 weak, 2 strong
  std::vector<uint32_t> depth;  // runs that reach this pixel: 0 for strong, k for a weak pixel k steps
                                // from the strong set, UINT32_MAX unreachable / not weak
  std::vector<uint8_t> edge;    // the output: strong, or weak with depth <= maxIterations
  // Per pixel, the smallest gap of any comparison its own decision made
  // (magnitude vs its two neighbours along the gradient, vs the thresholds,
  // |Gy| vs the sector boundaries; 0 for exact ties): where it is below the
  // GPU's fp32 error, the GPU may decide differently.
  std::vector<double> margin;
  std::vector<double> magnitude;  // m per pixel
  uint32_t runsNeeded = 0;  // the largest finite depth: the run after it changes nothing
  double maxMagnitude = 0;
};
CannyResult canny(const PixelsD& in, const CannyParams& p);

// Runs of a repeated pass the chain reports for a fixed point reached after
// `needed` changing runs, checking every `checkEvery` runs, bound `bound`.
uint32_t expectedRuns(uint32_t needed, uint32_t checkEvery, uint32_t bound);

}  // namespace postfx::reference
