// CPU references of the edge filters (catalogue §3.2), double precision,
// clamp-to-edge borders, on the colour as read (linear light). Written
// independently of the shaders; the tests compare against these.
#pragma once

#include <string>
#include <vector>

#include "postfx/image.hpp"

namespace postfx::reference {

// edges_color_difference: e = gain · Σ over the 4 neighbours (left, right,
// up, down) of |Δr| + |Δg| + |Δb|; output (e, e, e, 1).
struct ColorDifferenceParams {
  double gain = 1.0;
};
PixelsD edgesColorDifference(const PixelsD& in, const ColorDifferenceParams& p);

// sobel: Gx, Gy of the Rec. 709 relative luminance with [-1 0 1] ⊗ [1 2 1]ᵀ
// (y down). Outputs as the effect: magnitude (m, m, m, 1); direction
// ((atan2(Gy, Gx) + π) / 2π, m, 0, 1), 0 where Gx = Gy = 0; gradient
// (gain·Gx, gain·Gy, m, 1), where m = gain · (sqrt(Gx²+Gy²) | |Gx|+|Gy|).
struct SobelParams {
  std::string norm = "l2";          // l2 | l1
  std::string output = "magnitude"; // magnitude | direction | gradient
  double gain = 1.0;
};
PixelsD sobel(const PixelsD& in, const SobelParams& p);

// The unscaled gradients per pixel, and for error bounds the sums of the
// absolute terms that make them up: sx = |right column sum| + |left column
// sum| (= Σ|w_k·Y_k| over Gx's six taps for Y >= 0), sy likewise: the scale
// that fp32 rounding in a shader is relative to.
struct SobelGradients {
  uint32_t width = 0, height = 0;
  std::vector<double> gx, gy, sx, sy;  // one per pixel, top row first
};
SobelGradients sobelGradients(const PixelsD& in);

// Rec. 709 relative luminance of linear RGB.
double relativeLuminance(const double* rgb);

}  // namespace postfx::reference

namespace postfx::reference {

// edges_depth_normal (Hertzmann; see the shader's header for the rules):
// depth .r = linear view depth (background: not > 0, or non-finite),
// normals .xyz. Returns the edge mask (1 per edge pixel) and, per pixel, the
// smallest gap between a tested quantity and its threshold (for tolerances).
struct DepthNormalEdges {
  std::vector<uint8_t> edge;
  std::vector<double> margin;
};
DepthNormalEdges edgesDepthNormal(const PixelsD& depth, const PixelsD& normals, double depthThreshold,
                                  double normalThreshold);

}  // namespace postfx::reference
