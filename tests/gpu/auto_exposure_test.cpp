// The `auto_exposure` built-in on every backend against the double-precision
// reference (tests/reference/reference_auto_exposure.hpp), and GL against
// Vulkan bit for bit.
//
// The exposure the GPU used is read back from the output, which is RGBA32F:
// EV = log2(out / in) at the input's largest finite channel value (exact to
// ~2e-7 stops: out = fl(in * fl(2^EV))). Bounds, stated and printed:
//   exposure   |EV - EV_ref| <= 1e-4 stops (fp32 log2 per pixel, fp32 sums of
//              up to ~500 block values and of 4096 block means);
//   pixels     relative 1e-4 per value (2^1e-4 - 1 = 7e-5, plus fp32 rounding);
//              RGBA16F outputs within 1 fp16 ulp of the encoded reference;
//   sequences  |EV - EV_ref| <= 5e-4 stops per frame (each frame's fp32 error
//              is damped by the recurrence, at most ~1/(1 - exp(-dt speed))
//              frames of it add up).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "postfx/support/test_images.hpp"
#include "reference/reference_auto_exposure.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

using reference::AutoExposureParams;

constexpr double kEvBound = 1e-4;
constexpr double kPixelRelBound = 1e-4;
constexpr double kSequenceEvBound = 5e-4;
constexpr double kFrameDt = 1.0 / 60.0;

ParamOverrides overrides(const AutoExposureParams& p) {
  return {{"key", p.key}, {"speed", p.speed}, {"min_ev", p.minEv}, {"max_ev", p.maxEv}};
}

// One chain with auto_exposure, fed a sequence of frames of one size.
class Sequence {
 public:
  Sequence(Device& device, const AutoExposureParams& p, std::optional<Format> output = Format::RGBA32F)
      : device_(device), chain_(device, testRegistry(), options(output)) {
    auto h = chain_.insert("auto_exposure", overrides(p));
    if (!h) ADD_FAILURE() << h.error().describe();
  }
  ~Sequence() {
    if (tex_) device_.destroyTexture(*tex_);
  }
  Image frame(const Image& in, double dt) {
    if (!tex_) {
      auto t = device_.createTexture({in.width, in.height, in.format});
      if (!t) {
        ADD_FAILURE() << t.error().describe();
        return {};
      }
      tex_ = *t;
    }
    if (auto up = device_.upload(*tex_, in.bytes); !up) {
      ADD_FAILURE() << up.error().describe();
      return {};
    }
    auto r = chain_.apply({*tex_, time_, dt});
    time_ += dt;
    if (!r) {
      ADD_FAILURE() << "apply: " << r.error().describe();
      return {};
    }
    auto desc = device_.describe(*r);
    Image out(desc->width, desc->height, desc->format);
    if (auto down = device_.download(*r, out.bytes); !down) {
      ADD_FAILURE() << down.error().describe();
      return {};
    }
    return out;
  }
  Chain& chain() { return chain_; }

 private:
  static ChainOptions options(std::optional<Format> output) {
    ChainOptions o;
    o.outputFormat = output;
    return o;
  }
  Device& device_;
  Chain chain_;
  std::optional<TextureHandle> tex_;
  double time_ = 0.0;
};

// log2(out / in) at the largest finite input channel value (NaN if none > 0).
double exposureOf(const PixelsD& in, const PixelsD& out) {
  double best = 0.0;
  size_t at = 0;
  for (size_t i = 0; i < in.rgba.size(); ++i)
    if (i % 4 != 3 && std::isfinite(in.rgba[i]) && in.rgba[i] > best) best = in.rgba[i], at = i;
  if (best <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return std::log2(out.rgba[at] / in.rgba[at]);
}

// Largest relative error of `out` against `ref` (finite values; 0 must be 0).
double maxRelError(const PixelsD& out, const PixelsD& ref) {
  double worst = 0.0;
  for (size_t i = 0; i < out.rgba.size(); ++i) {
    const double a = out.rgba[i], e = ref.rgba[i];
    if (!std::isfinite(e)) continue;
    if (!std::isfinite(a)) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, e == 0.0 ? (a == 0.0 ? 0.0 : 1.0) : std::fabs(a - e) / std::fabs(e));
  }
  return worst;
}

class AutoExposureTest : public ::testing::TestWithParam<std::string> {
 protected:
  TestBackend& backend() { return sharedBackend(GetParam()); }
  Device& device() { return backend().device(); }

  // One frame: the EV error against the reference, printed and checked.
  double checkOneFrame(const PixelsD& pixels, Format format, const AutoExposureParams& p, const std::string& what) {
    const Image in = encode(pixels, format);
    const PixelsD view = decode(in);
    const double logAverage = reference::autoExposureLogAverage(view);
    const double refEv = reference::autoExposureAdapt(nullptr, logAverage, 0.0, p);
    Sequence seq(device(), p);
    const Image gpu = seq.frame(in, 0.0);
    if (gpu.bytes.empty()) return 0.0;
    const PixelsD out = decode(gpu);
    const double ev = exposureOf(view, out);
    const double evErr = std::fabs(ev - refEv);
    const double rel = maxRelError(out, reference::applyExposure(view, refEv));
    std::cout << "  [auto_exposure] " << GetParam() << " " << what << " " << toString(format) << " " << in.width << "x"
              << in.height << ": logAverage " << logAverage << ", EV " << ev << " vs " << refEv << ", |dEV| " << evErr
              << " (bound " << kEvBound << "), pixels max rel " << rel << " (bound " << kPixelRelBound << ")\n";
    EXPECT_LE(evErr, kEvBound) << what;
    EXPECT_LE(rel, kPixelRelBound) << what;
    return evErr;
  }
};

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

TEST_P(AutoExposureTest, OneFrameMatchesReference) {
  DebugMessageGuard guard(backend());
  const std::pair<std::string, PixelsD> images[] = {
      {"photoLike(6)", support::photoLike(64, 48, 6.0)},
      {"hdrRamp", support::hdrRamp(64, 48)},
  };
  for (Format f : {Format::RGBA16F, Format::RGBA32F})
    for (const auto& [name, pixels] : images) {
      checkOneFrame(pixels, f, {}, name);
      AutoExposureParams bright;
      bright.key = 0.5;
      checkOneFrame(pixels, f, bright, name + " key 0.5");
    }
  // The output in the input's format (RGBA16F): within 1 fp16 ulp.
  const Image in = encode(support::photoLike(64, 48, 6.0), Format::RGBA16F);
  const PixelsD view = decode(in);
  const double refEv = reference::autoExposureAdapt(nullptr, reference::autoExposureLogAverage(view), 0.0, {});
  const Image gpu = runChain(device(), testRegistry(), in, {{"auto_exposure", {}}});
  ASSERT_FALSE(gpu.bytes.empty());
  const Difference d = compare(gpu, encode(reference::applyExposure(view, refEv), Format::RGBA16F));
  std::cout << "  [auto_exposure] " << GetParam() << " photoLike(6) rgba16f -> rgba16f: " << describe(d)
            << " (bound 1 fp16 ulp)\n";
  EXPECT_EQ(d.nonFinite, 0u);
  EXPECT_LE(d.maxUlpHalf, 1.0);
}

TEST_P(AutoExposureTest, NonFinitePixelsAreExcluded) {
  DebugMessageGuard guard(backend());
  PixelsD pixels = support::photoLike(32, 16, 6.0);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  pixels.at(3, 2)[0] = nan;
  pixels.at(7, 9)[1] = inf;
  pixels.at(20, 5)[2] = -inf;
  pixels.at(31, 15)[0] = -1.0;  // negative L: counts as eps
  checkOneFrame(pixels, Format::RGBA32F, {}, "photoLike(6) with NaN/Inf/negative pixels");
}

TEST_P(AutoExposureTest, BlackFrameGivesMaxEvAndZeroImage) {
  DebugMessageGuard guard(backend());
  PixelsD black{32, 16, std::vector<double>(32 * 16 * 4, 0.0)};
  for (size_t i = 3; i < black.rgba.size(); i += 4) black.rgba[i] = 1.0;
  PixelsD ones = black;
  for (double& v : ones.rgba) v = 1.0;
  for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
    Sequence seq(device(), {});
    const PixelsD out = decode(seq.frame(encode(black, f), kFrameDt));
    ASSERT_EQ(out.rgba.size(), black.rgba.size());
    for (size_t i = 0; i < out.rgba.size(); ++i) ASSERT_EQ(out.rgba[i], i % 4 == 3 ? 1.0 : 0.0) << i;
    // The exposure it left: a frame of ones with dt = 0 (which keeps it) shows 2^EV.
    const PixelsD probe = decode(seq.frame(encode(ones, f), 0.0));
    ASSERT_EQ(probe.rgba.size(), ones.rgba.size());
    std::cout << "  [auto_exposure] " << GetParam() << " black " << toString(f) << ": EV "
              << std::log2(probe.rgba[0]) << " (reference "
              << reference::autoExposureAdapt(nullptr, reference::autoExposureLogAverage(black), 0, {}) << ")\n";
    EXPECT_EQ(probe.rgba[0], std::exp2(16.0)) << "clamped to max_ev";
    for (size_t i = 0; i < probe.rgba.size(); ++i) ASSERT_TRUE(std::isfinite(probe.rgba[i]));
  }
}

TEST_P(AutoExposureTest, ZeroDtKeepsTheExposureBitIdentical) {
  DebugMessageGuard guard(backend());
  // Every frame has a (1, 1, 1) probe at pixel 0, whose output is exactly 2^EV.
  auto withProbe = [](PixelsD p) {
    p.at(0, 0)[0] = p.at(0, 0)[1] = p.at(0, 0)[2] = 1.0;
    return p;
  };
  PixelsD black{48, 32, std::vector<double>(48 * 32 * 4, 0.0)};
  const std::vector<PixelsD> frames = {withProbe(support::photoLike(48, 32, 6.0)), withProbe(support::hdrRamp(48, 32)),
                                       withProbe(black), withProbe(support::photoLike(48, 32, 1.0)),
                                       withProbe(support::hdrRamp(48, 32, 100.0))};
  for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
    Sequence seq(device(), {});
    float first[3] = {};
    for (size_t k = 0; k < frames.size(); ++k) {
      const Image out = seq.frame(encode(frames[k], f), k == 0 ? kFrameDt : 0.0);
      ASSERT_EQ(out.format, Format::RGBA32F);
      ASSERT_GE(out.bytes.size(), sizeof first);
      if (k == 0) {
        std::memcpy(first, out.bytes.data(), sizeof first);
        const double ref = reference::autoExposureAdapt(
            nullptr, reference::autoExposureLogAverage(decode(encode(frames[0], f))), 0, {});
        std::cout << "  [auto_exposure] " << GetParam() << " dt=0 " << toString(f) << ": EV " << std::log2(first[0])
                  << " (reference " << ref << ")\n";
        EXPECT_NEAR(std::log2(first[0]), ref, kEvBound);
      } else {
        EXPECT_EQ(std::memcmp(first, out.bytes.data(), sizeof first), 0) << "frame " << k << " changed the exposure";
      }
    }
  }
}

TEST_P(AutoExposureTest, AdaptationFollowsTheReferenceRecurrence) {
  DebugMessageGuard guard(backend());
  const PixelsD bright = support::photoLike(48, 32, 6.0);
  PixelsD dark = bright;
  for (size_t i = 0; i < dark.rgba.size(); ++i)
    if (i % 4 != 3) dark.rgba[i] *= 1.0 / 64.0;  // exactly 6 stops darker: the target rises by 6
  std::vector<PixelsD> frames;
  std::vector<double> dts;
  for (int k = 0; k < 125; ++k) frames.push_back(k < 5 ? bright : dark), dts.push_back(kFrameDt);
  for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
    std::vector<PixelsD> views;
    for (const auto& fr : frames) views.push_back(decode(encode(fr, f)));
    const AutoExposureParams p;
    const std::vector<double> ref = reference::autoExposureSequence(views, std::vector<double>(dts.begin(), dts.end()), p);
    const double target = reference::autoExposureAdapt(nullptr, reference::autoExposureLogAverage(views.back()), 0, p);
    Sequence seq(device(), p);
    double worst = 0.0, previousDistance = std::numeric_limits<double>::infinity(), ev = 0.0;
    for (size_t k = 0; k < frames.size(); ++k) {
      const Image in = encode(frames[k], f);
      const Image gpu = seq.frame(in, float(dts[k]));
      ASSERT_FALSE(gpu.bytes.empty());
      ev = exposureOf(views[k], decode(gpu));
      worst = std::max(worst, std::fabs(ev - ref[k]));
      ASSERT_LE(std::fabs(ev - ref[k]), kSequenceEvBound) << "frame " << k << ": " << ev << " vs " << ref[k];
      if (k >= 5) {
        const double distance = std::fabs(target - ev);
        EXPECT_LT(distance, previousDistance) << "frame " << k << " did not move toward the target";
        previousDistance = distance;
      }
    }
    std::cout << "  [auto_exposure] " << GetParam() << " bright->dark " << toString(f) << " " << frames.size()
              << " frames dt 1/60: max |dEV| vs reference " << worst << " (bound " << kSequenceEvBound
              << "), final EV " << ev << " (reference " << ref.back() << "), target " << target << "\n";
    // 120 dark frames at speed 1.5: 6 stops * exp(-3) = 0.30 stops left.
    EXPECT_NEAR(target - ev, 6.0 * std::exp(-120.0 * 1.5 / 60.0), 0.01);
  }
}

TEST_P(AutoExposureTest, SizesGiveTheReferenceLogAverage) {
  DebugMessageGuard guard(backend());
  for (auto [w, h] : {std::pair<uint32_t, uint32_t>{1, 1}, {3, 517}, {1920, 1080}})
    for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
      if (w == 1920 && f != Format::RGBA16F) continue;  // one large case, for time
      checkOneFrame(support::photoLike(w, h, 6.0), f, {}, "photoLike(6)");
    }
}

TEST_P(AutoExposureTest, PlanReportsPreviousFramesAndTime) {
  DebugMessageGuard guard(backend());
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("auto_exposure").ok());
  ASSERT_TRUE(chain.insert("tonemap").ok());
  auto plan = chain.plan({64, 48, Format::RGBA16F});
  ASSERT_TRUE(plan.ok()) << plan.error().describe();
  std::cout << "  plan: " << plan->describe();
  EXPECT_TRUE(plan->inputs.previousFrames);
  EXPECT_TRUE(plan->inputs.time);
  EXPECT_EQ(plan->passes.size(), 5u) << "log_luma, reduce, adapt, apply, tonemap";
}

INSTANTIATE_TEST_SUITE_P(Backends, AutoExposureTest, ::testing::ValuesIn(backendNames()), backendName);

// GL (both shader paths) against Vulkan: the same frames, bit-identical
// outputs (and so exposures: each output is input * 2^EV in fp32).
TEST(CrossBackendAutoExposure, BitIdenticalAcrossBackends) {
  const std::vector<std::pair<PixelsD, double>> frames = {
      {support::photoLike(64, 48, 6.0), kFrameDt}, {support::hdrRamp(64, 48), kFrameDt},
      {support::hdrRamp(64, 48), 0.0},             {support::photoLike(64, 48, 1.0), 1.0 / 30.0},
  };
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
    std::vector<Image> expected;
    {
      Sequence seq(vk.device(), {});
      for (const auto& [px, dt] : frames) expected.push_back(seq.frame(encode(px, f), dt));
    }
    for (const std::string gl : {"glspirv", "glglsl"}) {
      TestBackend& other = sharedBackend(gl);
      DebugMessageGuard glGuard(other);
      Sequence seq(other.device(), {});
      for (size_t k = 0; k < frames.size(); ++k) {
        const Image out = seq.frame(encode(frames[k].first, f), frames[k].second);
        const Difference d = compare(out, expected[k]);
        std::cout << "  [cross] " << gl << " auto_exposure " << toString(f) << " frame " << k << ": " << describe(d)
                  << " (vs vulkan)\n";
        EXPECT_EQ(out.bytes, expected[k].bytes) << gl << " frame " << k;
      }
    }
  }
}

}  // namespace
}  // namespace postfx::testing
