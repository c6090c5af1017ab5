// Double-precision reference of smaa (SMAA 1x): the
// three passes of shaders_src/effects/smaa_{edges,weights,blend}.hlsl, from
// their header comments. The input is the shader's view of the image
// (decoded values). The area of a line is the definition's exact value in
// double (postfx::smaaOrthogonalArea and smaaDiagonalArea, the functions the
// "smaa_area" table is made of); the end-of-line searches are taken texel pair by texel pair from
// the edge bits, without the search table or bilinear codes, so a wrong
// table or a wrong code shows as a difference.
//
// Two kinds of decision are hard: the edge tests (a step against the
// threshold, an edge against the contrast adaptation), in fp32 on the GPU,
// and the blend's axis (max horizontal weight against max vertical), a
// comparison of fp32 products. The reference records every edge decision
// within `edgeMargin` of going the other way (the tests use inputs that have
// none) and, where the axis decision or the no-blend test is within
// `blendMargin`, the pixel's outcome the other way too.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "postfx/image.hpp"

namespace postfx::reference {

struct SmaaParams {
  std::string edgeDetection = "luma";  // or "color"
  double threshold = 0.1;
  double contrastAdaptation = 2.0;
  int maxSearchSteps = 16;
  int maxSearchStepsDiag = 8;  // 0: no diagonal lines
  double cornerRounding = 25.0;
};

struct SmaaTrace {
  double edgeMargin = 1e-4, blendMargin = 1e-6;
  size_t edgePixels = 0;          // pixels with an edge on their left or top border
  size_t nearEdgeDecisions = 0;   // edge decisions within edgeMargin
  double closestEdgeDecision = 1e300;
  size_t blendedPixels = 0;       // pixels the blend changes
  // Pixels (row-major index) whose blend decision was near, with their other outcome.
  std::vector<std::pair<size_t, std::array<double, 4>>> alternatives;
};

// Pass 1: R = edge on the left border, G = on the top border (0/1).
PixelsD smaaEdges(const PixelsD& in, const SmaaParams& p, SmaaTrace* trace = nullptr);
// Pass 2: the blending weights (R, G: top border; B, A: left border).
PixelsD smaaWeights(const PixelsD& edges, const SmaaParams& p);
// Pass 3 and the whole effect.
PixelsD smaaBlend(const PixelsD& in, const PixelsD& weights, SmaaTrace* trace = nullptr);
PixelsD smaa(const PixelsD& in, const SmaaParams& p, SmaaTrace* trace = nullptr);

}  // namespace postfx::reference
