// Chains: what planning saves against the naive baseline (ChainOptions::naive:
// each effect on its own, rgba16f between effects, nothing fused, culled or
// shared), what fusion alone saves, and the thesis's budget — 15 full-screen
// effects at 30 FPS. On CPU rasterisers the frames/s counter only gives a
// ratio: the chain costs `x_copy` copy passes, so on a device whose 1080p
// copy pass takes c ms the budget holds when x_copy · c <= 33.3 ms.
//
// Names: "chain/<chain>:planned[@rgba16f]" (default options), ":naive", ":no-fuse";
// tools/bench_table.py puts planned and naive of one chain side by side.
#include "bench_cases.hpp"

namespace postfx::bench {
namespace {

enum class Mode { Planned, Naive, NoFuse };

Case inMode(Case c, Mode mode) {
  c.name += mode == Mode::Planned ? ":planned" : mode == Mode::Naive ? ":naive" : ":no-fuse";
  if (c.input == Input::Hdr) c.name += "@rgba16f";
  c.options.naive = mode == Mode::Naive;
  c.options.fuse = mode != Mode::NoFuse;
  c.fps = true;
  return c;
}

}  // namespace

// Fifteen effects a frame might run, every built-in at least once: the HDR
// stage (exposure, bloom, tone map), grading, edges and blurs in LDR, and a
// user effect file. A cost exercise, not a look. Output: RGBA8 sRGB, the
// display target.
std::vector<Step> budget15() {
  using S = std::string;
  return {
      {"auto_exposure", {}},
      {"bloom", {}},
      {"tonemap", {}},
      {"sepia", {}},
      {"monochrome", {{"tint_light", std::array<double, 3>{1.0, 0.95, 0.8}}}},
      {"gaussian_blur", {{"sigma", 2.0}}},
      {"sobel", {}},
      {"edges_color_difference", {}},
      {"canny", {}},
      {"gaussian_blur", {{"sigma", 8.0}, {"sampling", S("linear")}, {"downsample", S("4")}}},
      {"sepia", {{"method", S("lut")}}},
      {"monochrome", {{"weights", S("rec601")}}},
      {"gaussian_blur", {{"sigma", 1.0}, {"sampling", S("linear")}}},
      {"edges_color_difference", {{"gain", 2.0}}},
      {copyEffect(), {}},
  };
}

std::vector<Case> chainCases() {
  std::vector<Case> cases;
  // Fusion alone: two per-pixel effects, one generated pass or two.
  Case pair;
  pair.name = "chain/sepia+monochrome";
  pair.steps = {{"sepia", {}}, {"monochrome", {}}};
  for (Mode m : {Mode::Planned, Mode::NoFuse}) cases.push_back(inMode(pair, m));

  // Planned against naive: three per-pixel effects (two fuse) ...
  Case grade;
  grade.name = "chain/sepia+monochrome+vignette";
  grade.steps = {{"sepia", {}}, {"monochrome", {}}, {"vignette", {}}};
  // ... an HDR blur, bloom and tone map to the display format ...
  Case hdr;
  hdr.name = "chain/blur+bloom+tonemap";
  hdr.steps = {{"gaussian_blur", {}}, {"bloom", {}}, {"tonemap", {}}};
  hdr.input = Input::Hdr;
  hdr.options.outputFormat = Format::RGBA8_SRGB;
  // ... and the budget.
  Case budget;
  budget.name = "chain/budget15";
  budget.steps = budget15();
  budget.input = Input::Hdr;
  budget.options.outputFormat = Format::RGBA8_SRGB;
  for (const Case* c : {&grade, &hdr, &budget})
    for (Mode m : {Mode::Planned, Mode::Naive}) cases.push_back(inMode(*c, m));
  cases.push_back(inMode(budget, Mode::NoFuse));
  return cases;
}

}  // namespace postfx::bench
