// Textures the library generates for effects (never shipped as images).
// An effect file names a generator in its "resources"; the chain calls it
// when the effect is inserted and again whenever a parameter it reads changes.
#pragma once

#include <span>
#include <string_view>

#include "postfx/effect.hpp"

namespace postfx {

struct Generator {
  const char* name;
  // Parameters the generator reads (by name); all must be declared by the effect.
  std::span<const char* const> params;
  // Fills `rgba` (4 floats per texel, width texels) from the parameter values.
  void (*generate)(const EffectDescription& effect, std::span<const ParamComponents> values,
                   std::span<float> rgba);
};

const Generator* findGenerator(std::string_view name);

// "gaussian_taps" (the gaussian_blur effect; reads sigma, quality, sampling):
// one side of a symmetric 1D kernel of radius ceil(k·σ) (k = 3 or 4 by
// quality; radius 0 when σ < 1e-3: exactly the identity). Weights are
// exp(-i²/2σ²) normalised by their truncated sum, in double, so they sum to 1.
// Texel j holds (weight_j, offset_j, -, 0); texel 0 is the centre (offset 0)
// and its B channel holds the entry count n (texels n.. are zero).
// discrete: entry j is tap i = j (offset j). linear: entry j > 0 is the tap
// pair (2j-1, 2j) as one bilinear fetch: weight w + w', offset at their
// weighted mean (Rákos 2010). A shader sums w0·c(0) + Σ w_j·(c(+o_j) + c(-o_j)).

// The sepia tone curve of the dependent-read method: entry k holds the YIQ
// sepia colour (display-encoded, clamped to [0,1]) of luma Y = k / (width-1)
// with the effect's I and Q. Exposed for the CPU reference.
void sepiaToneEntry(double y, double i, double q, double rgb[3]);

// "cel_steps" (the cartoon effect; reads levels): the step function of cel
// shading on display-encoded luma. Entry k of width covers Y' in
// [k/width, (k+1)/width) and holds, in R, G and B, the linear luminance of the
// level its centre falls in: q_k = sRGB-decode(min(floor((k + ½)/width ·
// L), L − 1) / (L − 1)), L = levels ≥ 2: black stays black, white white.
double celStepEntry(size_t k, size_t width, int levels);

}  // namespace postfx
