// The case lists, one file per concept; bench_main.cpp registers each case
// once per backend, in this order (the unit first, so x_copy can be set).
#pragma once

#include <string>
#include <vector>

#include "bench_frame.hpp"

namespace postfx::bench {

// bench_effects.cpp: the unit (copy), the sync probe alone, every built-in
// effect with default parameters, and key variants.
std::vector<Case> effectCases();
// bench_accuracy.cpp: gaussian_blur σ 2/8 × sampling × quality × downsample,
// the cost side of the accuracy-vs-time table.
std::vector<Case> accuracyCases();
// bench_chain.cpp: fusion on/off, and the thesis's budget of 15 effects.
std::vector<Case> chainCases();
// The thesis's budget: 15 full-screen effects (RGBA16F in, RGBA8 sRGB out).
std::vector<Step> budget15();

// bench_startup.cpp: `postfx_bench --postfx_startup=cold|warm`: the budget15
// chain's start-up on each backend, one JSON line each; returns the exit code.
int runStartup(const std::string& mode, const std::string& cacheDir, Size size, const std::string& onlyBackend);

}  // namespace postfx::bench
