// The unit and the catalogue: what one effect costs, in copies.
#include "bench_cases.hpp"

namespace postfx::bench {
namespace {

Case single(const std::string& group, Step step, Input input = Input::Ldr) {
  Case c;
  c.name = caseName(group, step, input);
  c.steps = {std::move(step)};
  c.input = input;
  return c;
}

}  // namespace

std::vector<Case> effectCases() {
  std::vector<Case> cases;
  // The unit: one full-screen pass that reads a texel and writes it
  // (RGBA8 sRGB in and out). Every case interleaves it (bench_frame.hpp);
  // measured as a case of its own too, x_copy ≈ 1 shows the method's noise.
  Case copy;
  copy.name = "unit/copy";
  copy.steps = {{copyEffect(), {}}};
  copy.unit = true;
  cases.push_back(copy);
  // What the waiting method costs on its own (inside every number).
  Case probe;
  probe.name = "unit/sync_probe";
  cases.push_back(probe);
  // The same copy on the HDR input (twice the bytes per pixel).
  Case copyHdr = copy;
  copyHdr.name = "unit/copy@rgba16f";
  copyHdr.input = Input::Hdr;
  copyHdr.unit = false;
  cases.push_back(copyHdr);

  // Every built-in with its defaults (HDR effects on the HDR input).
  for (const char* name : {"monochrome", "sepia", "gaussian_blur", "edges_color_difference", "sobel", "canny"})
    cases.push_back(single("effect", {name, {}}));
  for (const char* name : {"tonemap", "auto_exposure", "bloom"}) cases.push_back(single("effect", {name, {}}, Input::Hdr));
  // Scene-aware and temporal effects (bench_scene.hpp supplies depth,
  // normals and velocity; the chain keeps the previous frames itself).
  for (const char* name : {"cartoon", "edges_depth_normal", "depth_of_field", "heat_shimmer", "motion_blur_velocity",
                           "motion_blur_accumulate", "motion_blur_feedback"})
    cases.push_back(single("effect", {name, {}}));
  // Any built-in not named above (added since), with its defaults on the LDR
  // input, so the catalogue is always covered.
  for (const EffectSummary& e : Registry::withBuiltins().available()) {
    if (e.origin != "built-in") continue;
    bool listed = false;
    for (const Case& c : cases)
      for (const Step& st : c.steps) listed = listed || st.effect == e.name;
    if (!listed) cases.push_back(single("effect", {e.name, {}}));
  }

  // Variants.
  cases.push_back(single("variant", {"monochrome", {{"weights", std::string("rec601")}}}));
  cases.push_back(single("variant", {"sepia", {{"method", std::string("lut")}}}));
  cases.push_back(single("variant", {"sepia", {{"domain", std::string("linear")}}}));
  cases.push_back(single("variant", {"sobel", {{"norm", std::string("l1")}}}));
  cases.push_back(single("variant", {"lut", {{"interpolation", std::string("tetrahedral")}}}));
  cases.push_back(single("variant", {"sobel", {{"output", std::string("gradient")}}}));
  cases.push_back(single("variant", {"canny", {{"check_every", int64_t(1)}}}));
  cases.push_back(single("variant", {"cartoon", {{"edges", std::string("depth_normal")}}}));
  for (const char* downsample : {"1", "4"})
    cases.push_back(single("variant", {"depth_of_field", {{"downsample", std::string(downsample)}}}));
  cases.push_back(single("variant", {"motion_blur_velocity", {{"samples", int64_t(16)}}}));
  for (const char* preset : {"10", "39"}) cases.push_back(single("variant", {"fxaa", {{"preset", std::string(preset)}}}));
  cases.push_back(single("variant", {"smaa", {{"max_search_steps", int64_t(32)}}}));
  cases.push_back(single("variant", {"smaa", {{"edge_detection", std::string("color")}}}));
  cases.push_back(single("variant", {"smaa", {{"max_search_steps_diag", int64_t(0)}}}));
  for (const char* curve : {"reinhard", "reinhard_white", "aces", "clamp"})
    cases.push_back(single("variant", {"tonemap", {{"curve", std::string(curve)}}}, Input::Hdr));
  for (const char* levels : {"3", "6"})
    for (const char* sampling : {"discrete", "linear"})
      cases.push_back(
          single("variant", {"bloom", {{"levels", std::string(levels)}, {"sampling", std::string(sampling)}}}, Input::Hdr));
  return cases;
}

}  // namespace postfx::bench
