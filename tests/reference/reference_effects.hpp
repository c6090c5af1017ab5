// CPU references: the definitions of the effects, in double precision, in the
// same colour domain as the shaders. Input and output are shader-view values
// (what the shader reads / writes before the target's encoding).
#pragma once

#include <string>
#include <vector>

#include "postfx/image.hpp"
#include "postfx/params.hpp"

namespace postfx::reference {

struct MonochromeParams {
  std::string weights = "rec709";  // rec709 (linear) | rec601 (display-encoded)
  double tintDark[3] = {0, 0, 0};
  double tintLight[3] = {1, 1, 1};
};
PixelsD monochrome(const PixelsD& in, const MonochromeParams& p);

struct SepiaParams {
  std::string method = "yiq";     // yiq | lut
  std::string domain = "display"; // display | linear
  double i = 0.2, q = 0.0;
  unsigned lutWidth = 256;        // the built-in's "tone" resource width
};
PixelsD sepia(const PixelsD& in, const SepiaParams& p);

// Gaussian blur (catalogue §3.1): separable discrete convolution with
// clamp-to-edge, all four channels, in double. Weights g1(i) = exp(-i²/2σ²) /
// (√(2π)σ) for |i| <= ceil(k·σ) (k = 3 or 4), divided by their sum so the
// truncated kernel sums to 1; σ < 1e-3 is the identity. The GPU's linear
// (tap-pair) sampling is the same convolution in real arithmetic.
struct GaussianBlurParams {
  double sigma = 2.0;
  std::string quality = "3sigma";  // 3sigma | 4sigma
};
std::vector<double> gaussianWeights(const GaussianBlurParams& p);  // index i + radius, i in [-radius, radius]
PixelsD gaussianBlur(const PixelsD& in, const GaussianBlurParams& p);

}  // namespace postfx::reference
