// The `tonemap` built-in's hard cases on every backend (the ordinary images go
// through effects_test.cpp / cross_backend_test.cpp via effect_cases.cpp):
// an HDR ramp up to the largest fp16, non-finite and negative pixels, extreme
// exposure and white point, and fusion with the other per-pixel effects.
//
// Bounds, the same as the shared reference test's and for the same reasons
// (effects_test.cpp): RGBA16F output 2 fp16 ulps at the reference's magnitude,
// RGBA32F output relative 2e-5 per value (|err| <= 2e-5 * max(1, |ref|); here
// per value rather than against the image's largest value, which for these
// ramps up to 65504 would allow anything). Besides: every output finite, and
// along a non-decreasing input ramp every output channel non-decreasing
// (exactly: the curves are monotonic and fp32 evaluation of them is too, at
// fp16 output resolution).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "postfx/support/test_images.hpp"
#include "reference/reference_tonemap.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const char* const kCurves[] = {"reinhard", "reinhard_white", "aces", "clamp"};

class TonemapTest : public ::testing::TestWithParam<std::string> {
 protected:
  TestBackend& backend() { return sharedBackend(GetParam()); }
};

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

ParamOverrides overrides(const reference::TonemapParams& p) {
  return {{"curve", p.curve}, {"exposure", p.exposure}, {"white", p.white}};
}

std::string label(const reference::TonemapParams& p) {
  std::ostringstream s;
  s << p.curve << " exposure " << p.exposure << " white " << p.white;
  return s.str();
}

// Row 0 grey, row 1 coloured (r = v, g = v/2, b = v/8), alpha 1: v from 0, then
// geometric from 2^-14 (the smallest normal fp16) up to 65504 (the largest).
PixelsD hdrRampToHalfMax(uint32_t width) {
  PixelsD p{width, 2, std::vector<double>(size_t(width) * 2 * 4)};
  for (uint32_t x = 0; x < width; ++x) {
    const double v = x == 0 ? 0.0 : std::exp2(-14.0 + std::log2(65504.0 / std::exp2(-14.0)) * (x - 1) / (width - 2));
    const double row[2][3] = {{v, v, v}, {v, v / 2, v / 8}};
    for (uint32_t y = 0; y < 2; ++y) {
      double* c = p.at(x, y);
      for (int k = 0; k < 3; ++k) c[k] = row[y][k];
      c[3] = 1.0;
    }
  }
  p.at(width - 1, 0)[0] = p.at(width - 1, 0)[1] = p.at(width - 1, 0)[2] = 65504.0;  // exactly, despite exp2/log2
  p.at(width - 1, 1)[0] = 65504.0;
  return p;
}

// Specials in every channel position, with ordinary neighbours.
PixelsD specials() {
  const double v[][4] = {
      {kNaN, kNaN, kNaN, 1},   {kInf, kInf, kInf, 1},  {-kInf, -kInf, -kInf, 1}, {-1, -0.5, -1e4, 1},
      {kNaN, 0.5, kInf, kNaN}, {kInf, 0.25, 0, 0.5},   {-kInf, 2.0, kNaN, 1},    {0, 0, 0, 0},
      {-0.0, 0.0, -0.0, 1},    {65504, -65504, 1, 1},  {0.5, kInf, -1, 1},       {1e-8, 1e-7, 6e-8, 1},
  };
  PixelsD p{uint32_t(std::size(v)), 1, {}};
  for (const auto& px : v) p.rgba.insert(p.rgba.end(), px, px + 4);
  return p;
}

// Checks `gpu` against the reference on `shaderView` (what the shader read);
// returns the decoded output.
PixelsD expectMatchesReference(const Image& gpu, const PixelsD& shaderView, const reference::TonemapParams& p,
                               const std::string& what) {
  const PixelsD out = decode(gpu);
  const PixelsD ref = reference::tonemap(shaderView, p);
  EXPECT_EQ(out.rgba.size(), ref.rgba.size());
  if (out.rgba.size() != ref.rgba.size()) return out;
  const PixelsD expected = decode(encode(ref, gpu.format));  // the reference as the target stores it
  double worstUlp = 0, worstRel = 0;
  size_t nonFinite = 0;
  for (size_t i = 0; i < out.rgba.size(); ++i) {
    const double a = out.rgba[i], e = expected.rgba[i];
    if (!std::isfinite(a)) {
      ++nonFinite;
      ADD_FAILURE() << what << ": non-finite output " << a << " at value " << i << " (input " << shaderView.rgba[i]
                    << ")";
      continue;
    }
    const double err = std::fabs(a - e);
    if (gpu.format == Format::RGBA16F) {
      const double ulp = err / halfUlp(e);
      worstUlp = std::max(worstUlp, ulp);
      EXPECT_LE(ulp, tolerance::kRgba16fUlps) << what << ": value " << i << " input " << shaderView.rgba[i] << ": " << a << " vs " << e;
    } else {
      const double rel = err / std::max(1.0, std::fabs(e));
      worstRel = std::max(worstRel, rel);
      EXPECT_LE(rel, tolerance::kRgba32fRelative) << what << ": value " << i << " input " << shaderView.rgba[i] << ": " << a << " vs " << e;
    }
  }
  std::cout << "  [tonemap] " << what << ": max fp16 ulp " << worstUlp << ", max rel " << worstRel
            << ", non-finite " << nonFinite << "\n";
  return out;
}

TEST_P(TonemapTest, HdrRampToHalfMaxStaysFiniteAndMonotonic) {
  DebugMessageGuard guard(backend());
  const Image in = encode(hdrRampToHalfMax(1024), Format::RGBA16F);
  const PixelsD view = decode(in);
  for (Format outFormat : {Format::RGBA16F, Format::RGBA32F})
    for (const char* curve : kCurves)
      for (double exposure : {0.0, 4.0, -4.0}) {
        reference::TonemapParams p;
        p.curve = curve, p.exposure = exposure;
        const std::string what = GetParam() + " ramp " + label(p) + " -> " + std::string(toString(outFormat));
        const Image gpu = runChain(backend().device(), testRegistry(), in, {{"tonemap", overrides(p)}}, outFormat);
        ASSERT_FALSE(gpu.bytes.empty());
        const PixelsD out = expectMatchesReference(gpu, view, p, what);
        for (uint32_t y = 0; y < out.height; ++y)
          for (uint32_t x = 1; x < out.width; ++x)
            for (int k = 0; k < 3; ++k)
              ASSERT_GE(out.at(x, y)[k], out.at(x - 1, y)[k]) << what << ": not monotonic at " << x << "," << y
                                                              << " ch" << k;
        // The top of the ramp: the bounded curves reach 1 (65504 * 2^-4 is
        // still far beyond their knee); reinhard_white passes its white point.
        const double top = out.at(out.width - 1, 0)[0];
        if (std::string(curve) != "reinhard_white") EXPECT_NEAR(top, 1.0, 1e-3) << what;
        else EXPECT_GT(top, 1.0) << what;
      }
}

TEST_P(TonemapTest, NonFiniteAndNegativePixelsGiveTheDocumentedOutputs) {
  DebugMessageGuard guard(backend());
  const PixelsD pixels = specials();
  for (Format format : {Format::RGBA16F, Format::RGBA32F}) {
    const Image in = encode(pixels, format);
    const PixelsD view = decode(in);
    for (const char* curve : kCurves) {
      reference::TonemapParams p;
      p.curve = curve;
      const std::string what = GetParam() + " specials " + label(p) + " " + std::string(toString(format));
      const Image gpu = runChain(backend().device(), testRegistry(), in, {{"tonemap", overrides(p)}});
      ASSERT_FALSE(gpu.bytes.empty());
      const PixelsD out = expectMatchesReference(gpu, view, p, what);
      // The policy, spelled out (tonemap.hlsl): NaN -> 0, -Inf and negatives
      // -> 0, +Inf -> 1 (65504 for reinhard_white), NaN alpha -> 0.
      const bool white = std::string(curve) == "reinhard_white";
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(out.at(0, 0)[k], 0.0) << what << ": NaN";
        EXPECT_NEAR(out.at(1, 0)[k], white ? 65504.0 : 1.0, white ? 0.0 : 1e-6) << what << ": +Inf";
        EXPECT_EQ(out.at(2, 0)[k], 0.0) << what << ": -Inf";
        EXPECT_EQ(out.at(3, 0)[k], 0.0) << what << ": negative";
        EXPECT_EQ(out.at(7, 0)[k], 0.0) << what << ": zero";
        EXPECT_EQ(out.at(8, 0)[k], 0.0) << what << ": signed zero";
      }
      EXPECT_EQ(out.at(4, 0)[0], 0.0) << what << ": NaN next to finite";
      EXPECT_EQ(out.at(4, 0)[3], 0.0) << what << ": NaN alpha";
      EXPECT_EQ(out.at(5, 0)[3], 0.5) << what << ": alpha passes through";
      EXPECT_EQ(out.at(6, 0)[0], 0.0) << what << ": -Inf next to finite";
      EXPECT_EQ(out.at(6, 0)[2], 0.0) << what << ": NaN next to finite";
      EXPECT_EQ(out.at(9, 0)[1], 0.0) << what << ": -65504";
    }
  }
}

TEST_P(TonemapTest, ExtremeExposureAndWhitePointStayFinite) {
  DebugMessageGuard guard(backend());
  PixelsD pixels = hdrRampToHalfMax(256);
  const PixelsD s = specials();
  // Append the specials as a third row (padded with 65504).
  pixels.rgba.resize(size_t(pixels.width) * 3 * 4, 65504.0);
  for (size_t i = 0; i < s.rgba.size(); ++i) pixels.rgba[size_t(pixels.width) * 2 * 4 + i] = s.rgba[i];
  pixels.height = 3;
  for (Format format : {Format::RGBA16F, Format::RGBA32F}) {
    const Image in = encode(pixels, format);
    const PixelsD view = decode(in);
    std::vector<reference::TonemapParams> params;
    for (const char* curve : kCurves)
      for (double exposure : {-16.0, 16.0}) params.push_back({curve, exposure, 4.0});
    for (double white : {0.01, 1e4})
      for (double exposure : {-16.0, 0.0, 16.0}) params.push_back({"reinhard_white", exposure, white});
    for (const auto& p : params) {
      const std::string what = GetParam() + " extremes " + label(p) + " " + std::string(toString(format));
      const Image gpu = runChain(backend().device(), testRegistry(), in, {{"tonemap", overrides(p)}});
      ASSERT_FALSE(gpu.bytes.empty());
      const PixelsD out = expectMatchesReference(gpu, view, p, what);
      for (double v : out.rgba) {
        ASSERT_TRUE(std::isfinite(v)) << what;
        ASSERT_GE(v, 0.0) << what;
        ASSERT_LE(v, 65504.0) << what;
      }
    }
  }
}

// Uploads, applies a chain with `options`, downloads.
Image apply(Device& device, const Image& input, const std::vector<EffectStep>& steps, ChainOptions options) {
  return runChainWith(device, testRegistry(), input, steps, options);
}

TEST_P(TonemapTest, FusesWithMonochromeAndSepia) {
  DebugMessageGuard guard(backend());
  const ParamOverrides bright = {{"curve", std::string("reinhard_white")}, {"exposure", 1.0}, {"white", 3.0}};
  const std::vector<std::vector<EffectStep>> chains = {
      {{"tonemap", {}}, {"monochrome", {}}},
      {{"sepia", {}}, {"tonemap", bright}},
      {{"tonemap", bright}, {"sepia", {{"method", std::string("lut")}}}, {"tonemap", {{"curve", std::string("reinhard")}}}},
  };
  const std::string labels[] = {"fused(tonemap+monochrome)", "fused(sepia+tonemap)", "fused(tonemap+sepia+tonemap)"};
  for (size_t n = 0; n < chains.size(); ++n) {
    Chain chain(backend().device(), testRegistry());
    for (const auto& step : chains[n]) ASSERT_TRUE(chain.insert(step.name, step.params).ok());
    auto plan = chain.plan({64, 48, Format::RGBA8_UNORM});
    ASSERT_TRUE(plan.ok()) << plan.error().describe();
    ASSERT_EQ(plan->passes.size(), 1u) << plan->describe();
    EXPECT_EQ(plan->passes[0].label, labels[n]);

    ChainOptions apart;
    apart.fuse = false;
    for (Format f : {Format::RGBA8_UNORM, Format::RGBA8_SRGB, Format::RGBA16F}) {
      const Image in = encode(support::photoLike(64, 48, isFloat(f) ? 6.0 : 1.0), f);
      const Image fused = apply(backend().device(), in, chains[n], {});
      const Image unfused = apply(backend().device(), in, chains[n], apart);
      const Difference d = compare(fused, unfused);
      std::cout << "  [tonemap] " << GetParam() << " " << labels[n] << " fused vs apart, " << toString(f) << ": "
                << describe(d) << "\n";
      EXPECT_EQ(d.nonFinite, 0u);
      // 8-bit: 1 LSB. RGBA16F: the fp16 intermediates the fused pass skips,
      // 1 ulp each (at most twice the output's magnitude) plus the 2 of the
      // reference bound, as in effects_test.cpp.
      if (isFloat(f))
        EXPECT_LE(d.maxUlpHalf, tolerance::kRgba16fUlps + 2.0 * tolerance::kUlpsPerFp16Intermediate *
                                                             double(chains[n].size() - 1))
            << labels[n];
      else EXPECT_LE(d.maxLsb, tolerance::kRgba8Lsb) << labels[n];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, TonemapTest, ::testing::ValuesIn(backendNames()), backendName);

}  // namespace
}  // namespace postfx::testing
