// Double-precision reference of fxaa (FXAA 3.11's quality path): the steps in
// shaders_src/effects/fxaa.hlsl's header comment, evaluated in double. The
// input is the shader's view of the image (decoded values).
//
// FXAA decides hard: the early exit, the orientation, the pair across the
// edge, each end-of-edge test and the span's signs. Some of these tie exactly
// in real arithmetic on ordinary content (a two-colour edge sampled at a
// half-texel step gives |end| = gradient / 4; an isolated extremum gives
// edgeHorz = edgeVert), and there rounding decides, in fp32 as in double. So
// the reference can also enumerate every outcome a pixel may legitimately
// have when each decision within `margin` of flipping goes either way.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "postfx/image.hpp"

namespace postfx::reference {

struct FxaaParams {
  std::string preset = "12";   // "10", "12", "15", "20", "29", "39"
  std::string luma = "computed";  // or "alpha"
  double subpix = 0.75;
  double edgeThreshold = 0.166;
  double edgeThresholdMin = 0.0833;
};

// The preset's search steps in texels (FXAA 3.11's P0..Pn); empty for an
// unknown preset.
std::vector<double> fxaaSteps(const std::string& preset);

// What the reference decided at one pixel (its own decisions, no flips).
struct FxaaPixelTrace {
  bool earlyExit = true;
  bool horizontal = false;
  double offset = 0.0;  // signed offset across the edge, texels
  // The smallest distance of a hard decision from going the other way; +inf
  // when none could flip. Exempt: ties between bit-equal values, which the
  // shader evaluates bit-equal too (the orientation of a neighbourhood
  // symmetric under transposition, the pair between equal neighbour lumas).
  double closestDecision = 0.0;
};

// The reference's own outcome. `trace` (optional): one entry per pixel, row-major.
PixelsD fxaa(const PixelsD& in, const FxaaParams& p, std::vector<FxaaPixelTrace>* trace = nullptr);

using Rgba = std::array<double, 4>;
struct FxaaOutcomes {
  std::vector<Rgba> values;  // values[0] is the reference's own outcome
  bool truncated = false;    // more than the cap: not all enumerated
};
// Per pixel (row-major), every outcome with the decisions within `margin`
// flipped in every combination along the way (at most `cap` per pixel).
std::vector<FxaaOutcomes> fxaaOutcomes(const PixelsD& in, const FxaaParams& p, double margin, size_t cap = 64);

}  // namespace postfx::reference
