// Chains: what fusion saves, and the thesis's budget — 15 full-screen
// effects at 30 FPS. On CPU rasterisers the frames/s counter only gives a
// ratio: the chain costs `x_copy` copy passes, so on a device whose 1080p
// copy pass takes c ms the budget holds when x_copy · c <= 33.3 ms.
#include "bench_cases.hpp"

namespace postfx::bench {
namespace {

Case withFusion(Case c, bool fuse) {
  c.name += fuse ? ":fused" : ":no-fuse";
  c.options.fuse = fuse;
  c.fps = true;
  return c;
}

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

}  // namespace

std::vector<Case> chainCases() {
  std::vector<Case> cases;
  Case pair;
  pair.name = "chain/sepia+monochrome";
  pair.steps = {{"sepia", {}}, {"monochrome", {}}};
  cases.push_back(withFusion(pair, true));
  cases.push_back(withFusion(pair, false));

  Case budget;
  budget.name = "chain/budget15";
  budget.steps = budget15();
  budget.input = Input::Hdr;
  budget.options.outputFormat = Format::RGBA8_SRGB;
  for (bool fuse : {true, false}) {
    Case c = withFusion(budget, fuse);
    c.name += "@rgba16f";
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace postfx::bench
