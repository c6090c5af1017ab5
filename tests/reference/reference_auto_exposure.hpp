// CPU reference of the `auto_exposure` built-in (catalogue §8), in double
// precision, written from the definition (shaders_src/effects/auto_exposure.hlsl
// states the same): everything in stops (base 2).
//   logAverage: the input is partitioned into kAutoExposureBlocks² blocks, block
//     (i, j) = columns [floor(i*W/B), floor((i+1)*W/B)) x rows likewise (every
//     pixel in exactly one block, some blocks empty when W or H < B); each block
//     averages log2(max(L, eps)) over its pixels whose Rec.709 luminance L is
//     finite (NaN/Inf L excluded, negative L counts as eps); the log-average is
//     the count-weighted mean of the block means, log2(eps) if nothing counted.
//   target = log2(key) - logAverage
//   adapted = first frame ? target : prev + (target - prev)(1 - exp(-dt speed)),
//     dt <= 0 -> prev; then clamped to [min_ev, max_ev].
//   output = input * 2^adapted per colour channel, alpha unchanged.
#pragma once

#include <vector>

#include "postfx/image.hpp"

namespace postfx::reference {

struct AutoExposureParams {
  double key = 0.18;
  double speed = 1.5;  // 1/s
  double minEv = -16.0, maxEv = 16.0;
};

inline constexpr unsigned kAutoExposureBlocks = 64;  // the log_luma pass is 64x64
inline constexpr double kAutoExposureEpsilon = 1e-6;

// The mean of log2(max(L, eps)) by the block partition above.
double autoExposureLogAverage(const PixelsD& in);
// One step of the recurrence; `previous` null on the first frame.
double autoExposureAdapt(const double* previous, double logAverage, double dt, const AutoExposureParams& p);
// The exposure (EV) after each frame of a sequence; dts[k] is frame k's dt.
std::vector<double> autoExposureSequence(const std::vector<PixelsD>& frames, const std::vector<double>& dts,
                                         const AutoExposureParams& p);
// input * 2^ev, alpha unchanged.
PixelsD applyExposure(const PixelsD& in, double ev);

}  // namespace postfx::reference
