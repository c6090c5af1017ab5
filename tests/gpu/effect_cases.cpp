#include "gpu/effect_cases.hpp"

#include "postfx/support/test_images.hpp"
#include "reference/reference_tonemap.hpp"

namespace postfx::testing {

const std::vector<EffectCase>& effectCases() {
  using namespace reference;
  static const std::vector<EffectCase> cases = [] {
    std::vector<EffectCase> c;
    c.push_back({"monochrome_rec709", {{"monochrome", {}}}, [](const PixelsD& in) { return monochrome(in, {}); }});
    c.push_back({"monochrome_rec601", {{"monochrome", {{"weights", std::string("rec601")}}}},
                 [](const PixelsD& in) { MonochromeParams p; p.weights = "rec601"; return monochrome(in, p); }});
    c.push_back({"monochrome_green_on_black",
                 {{"monochrome", {{"tint_light", std::array<double, 3>{0.2, 1.0, 0.2}}}}},
                 [](const PixelsD& in) {
                   MonochromeParams p;
                   p.tintLight[0] = 0.2, p.tintLight[2] = 0.2;
                   return monochrome(in, p);
                 }});
    c.push_back({"sepia_yiq", {{"sepia", {}}}, [](const PixelsD& in) { return sepia(in, {}); }});
    c.push_back({"sepia_yiq_linear", {{"sepia", {{"domain", std::string("linear")}}}},
                 [](const PixelsD& in) { SepiaParams p; p.domain = "linear"; return sepia(in, p); }});
    c.push_back({"sepia_lut", {{"sepia", {{"method", std::string("lut")}}}},
                 [](const PixelsD& in) { SepiaParams p; p.method = "lut"; return sepia(in, p); }});
    c.push_back({"sepia_lut_cool", {{"sepia", {{"method", std::string("lut")}, {"i", -0.1}, {"q", 0.15}}}},
                 [](const PixelsD& in) {
                   SepiaParams p;
                   p.method = "lut", p.i = -0.1, p.q = 0.15;
                   return sepia(in, p);
                 }});
    // Both are per-pixel: the chain fuses them into one pass, so no fp16
    // intermediate stands between them (plan_test checks fused vs apart).
    c.push_back({"sepia_then_monochrome", {{"sepia", {}}, {"monochrome", {}}},
                 [](const PixelsD& in) { return monochrome(sepia(in, {}), {}); }});
    // Tone mapping (catalogue §8); the non-finite and extreme cases are in tonemap_test.cpp.
    c.push_back({"tonemap_aces", {{"tonemap", {}}}, [](const PixelsD& in) { return tonemap(in, {}); }});
    c.push_back({"tonemap_reinhard", {{"tonemap", {{"curve", std::string("reinhard")}}}},
                 [](const PixelsD& in) { TonemapParams p; p.curve = "reinhard"; return tonemap(in, p); }});
    c.push_back({"tonemap_reinhard_white", {{"tonemap", {{"curve", std::string("reinhard_white")}, {"white", 2.0}}}},
                 [](const PixelsD& in) {
                   TonemapParams p;
                   p.curve = "reinhard_white", p.white = 2.0;
                   return tonemap(in, p);
                 }});
    c.push_back({"tonemap_exposure_minus2", {{"tonemap", {{"exposure", -2.0}}}},
                 [](const PixelsD& in) { TonemapParams p; p.exposure = -2.0; return tonemap(in, p); }});
    c.push_back({"tonemap_clamp_exposure_1_5", {{"tonemap", {{"curve", std::string("clamp")}, {"exposure", 1.5}}}},
                 [](const PixelsD& in) {
                   TonemapParams p;
                   p.curve = "clamp", p.exposure = 1.5;
                   return tonemap(in, p);
                 }});
    return c;
  }();
  return cases;
}

std::vector<InputImage> standardImages(Format format) {
  return {{"gradient", support::gradient(256, 64)},
          {"noise", support::noise(97, 61, 7)},
          {"photo", support::photoLike(128, 96, isFloat(format) ? 6.0 : 1.0)}};
}

std::vector<InputImage> inputsFor(Format format) {
  std::vector<InputImage> in = standardImages(format);
  in.push_back({"odd_1x1", support::noise(1, 1, 3)});
  in.push_back({"odd_3x517", support::gradient(3, 517)});
  if (isFloat(format)) in.push_back({"hdr_ramp", support::hdrRamp(128, 32, 16.0)});
  return in;
}

}  // namespace postfx::testing
