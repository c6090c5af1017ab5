// gaussian_blur on every backend against the double-precision reference
// (reference_blur.cpp), the hard cases of catalogue §3.1, and GL vs Vulkan.
// Prints the error measured for every case.
//
// Tolerances (tests/support/tolerances.hpp, docs/testing.md's table):
// - RGBA8: 1 LSB, discrete and linear taps. The reference is rounded to
//   nearest; the GPU sums the same (fp32-stored) weights in fp32. With linear
//   tap pairs the sampler quantises each fetch's sub-texel fraction to 8 bits
//   (Mesa, round to nearest: |Δ| <= 1/512); a pair of weight W between texels
//   a, b is off by <= W·|c_a - c_b|/512, the pair weights sum to < 1 per pass
//   and only the first pass reads an 8-bit texture (llvmpipe filters the fp32
//   intermediate at full precision), so the unrounded value is off by
//   < range/512 <= 0.5 LSB: two values less than 1 LSB apart round to codes
//   at most 1 apart.
// - float targets: RGBA16F 2 fp16 ulps (llvmpipe rounds fp16 writes toward
//   zero: 1 ulp, plus fp32 accumulation); RGBA32F kBlurSumsRelative ×
//   max(1, the image's maximum) (fp32 sums of terms up to the maximum); with
//   linear taps + kLinearTapsRangeFraction × the input's range, absolute
//   (both passes, for inputs whose texels the sampler filters at 8 bits).
// Measured on llvmpipe (printed, "worst ..."): discrete RGBA8 0 LSB, linear
// RGBA8 1 LSB; RGBA16F 1 fp16 ulp (the toward-zero write) for both; the raw
// sub-texel error, RGBA8 input to an RGBA32F target, is 1.07e-3 (0.27 LSB,
// within q = 1.95e-3: only the first pass sees it, llvmpipe filters the fp32
// intermediate at full precision: 6.6e-7 on fp32 inputs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "gpu/effect_cases.hpp"
#include "postfx/support/test_images.hpp"
#include "reference/reference_effects.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

using tolerance::kLinearTapsRangeFraction;

struct BlurCase {
  double sigma;
  std::string quality;
  std::string sampling;
  std::string id() const { return "sigma" + std::to_string(sigma).substr(0, 3) + "_" + quality + "_" + sampling; }
  EffectStep step() const {
    return {"gaussian_blur", {{"sigma", sigma}, {"quality", quality}, {"sampling", sampling}}};
  }
  reference::GaussianBlurParams ref() const { return {sigma, quality}; }
};

std::vector<BlurCase> casesFor(const std::string& sampling) {
  std::vector<BlurCase> c;
  for (double s : {0.5, 2.0, 5.0})
    for (const char* q : {"3sigma", "4sigma"}) c.push_back({s, q, sampling});
  return c;
}


double range(const PixelsD& p) {
  auto [lo, hi] = std::minmax_element(p.rgba.begin(), p.rgba.end());
  return *hi - *lo;
}

// Checks gpu against the reference of `c` on `in`; returns the difference.
Difference check(TestBackend& backend, const BlurCase& c, const PixelsD& pixels, Format f, const std::string& what) {
  const Image in = encode(pixels, f);
  const Image gpu = runChain(backend.device(), testRegistry(), in, {c.step()});
  if (gpu.bytes.empty()) {
    ADD_FAILURE() << what << ": no output";
    return {};
  }
  const PixelsD view = decode(in);
  const PixelsD refPixels = reference::gaussianBlur(view, c.ref());
  const Difference d = compare(gpu, encode(refPixels, f));
  std::cout << "  " << c.id() << " " << toString(f) << " " << what << ": " << describe(d) << "\n";
  EXPECT_EQ(d.nonFinite, 0u) << what;
  const bool linear = c.sampling == "linear";
  if (f == Format::RGBA8_UNORM) {
    EXPECT_LE(d.maxLsb, tolerance::kRgba8Lsb) << c.id() << " " << what;
  } else {
    double mag = 0;
    for (double v : refPixels.rgba) mag = std::max(mag, std::fabs(v));
    const double sub = linear ? kLinearTapsRangeFraction * range(view) : 0.0;
    if (f == Format::RGBA16F && !linear) EXPECT_LE(d.maxUlpHalf, tolerance::kRgba16fUlps) << c.id() << " " << what;
    else if (f == Format::RGBA16F)
      EXPECT_LE(d.maxAbs, sub + tolerance::kRgba16fUlps * halfUlp(mag)) << c.id() << " " << what;
    else EXPECT_LE(d.maxAbs, sub + tolerance::kBlurSumsRelative * std::max(1.0, mag)) << c.id() << " " << what;
  }
  return d;
}

using Param = std::tuple<std::string, std::string>;  // backend, sampling
class GaussianBlur : public ::testing::TestWithParam<Param> {
 protected:
  TestBackend& backend() { return sharedBackend(std::get<0>(GetParam())); }
  const std::string& sampling() { return std::get<1>(GetParam()); }
};

TEST_P(GaussianBlur, MatchesReference) {
  DebugMessageGuard guard(backend());
  for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F}) {
    double worst = 0;
    for (const BlurCase& c : casesFor(sampling()))
      for (const InputImage& in : standardImages(f)) {
        const Difference d = check(backend(), c, in.pixels, f, in.id);
        worst = std::max(worst, f == Format::RGBA8_UNORM ? d.maxLsb : d.maxAbs);
      }
    std::cout << "  worst " << sampling() << " " << toString(f) << ": " << worst
              << (f == Format::RGBA8_UNORM ? " LSB\n" : " abs\n");
  }
}

// The sampler's sub-texel error itself, unrounded: RGBA8 input (where
// llvmpipe's bilinear lerp uses 8-bit weights), RGBA32F output.
TEST_P(GaussianBlur, SubtexelErrorOnRgba8Input) {
  DebugMessageGuard guard(backend());
  double worst = 0;
  for (const BlurCase& c : casesFor(sampling()))
    for (const InputImage& in : standardImages(Format::RGBA8_UNORM)) {
      const Image img = encode(in.pixels, Format::RGBA8_UNORM);
      const Image gpu = runChain(backend().device(), testRegistry(), img, {c.step()}, Format::RGBA32F);
      ASSERT_FALSE(gpu.bytes.empty());
      const Difference d = compare(gpu, encode(reference::gaussianBlur(decode(img), c.ref()), Format::RGBA32F));
      worst = std::max(worst, d.maxAbs);
      EXPECT_LE(d.maxAbs, (sampling() == "linear" ? kLinearTapsRangeFraction : 0.0) + tolerance::kBlurSumsRelative)
          << c.id() << " " << in.id;
    }
  std::cout << "  worst " << sampling() << " rgba8 -> rgba32f: " << worst << " abs (" << worst * 255 << " LSB)\n";
}

TEST_P(GaussianBlur, ZeroSigmaIsBitExactIdentity) {
  DebugMessageGuard guard(backend());
  for (double sigma : {0.0, 5e-4})
    for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F}) {
      const Image in = encode(support::hdrRamp(67, 13, isFloat(f) ? 8.0 : 1.0), f);
      const Image out = runChain(backend().device(), testRegistry(), in,
                                 {{"gaussian_blur", {{"sigma", sigma}, {"sampling", sampling()}}}});
      EXPECT_EQ(out.bytes, in.bytes) << "sigma " << sigma << " " << toString(f);
    }
}

TEST_P(GaussianBlur, WideSigmaKeepsAConstant) {
  DebugMessageGuard guard(backend());
  PixelsD flat{40, 24, {}};
  for (size_t i = 0; i < size_t(flat.width) * flat.height; ++i)
    flat.rgba.insert(flat.rgba.end(), {77 / 255.0, 200 / 255.0, 3 / 255.0, 1.0});
  for (const char* q : {"3sigma", "4sigma"})
    for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F}) {
      const Image in = encode(flat, f);
      const Image out = runChain(backend().device(), testRegistry(), in,
                                 {{"gaussian_blur", {{"sigma", 64.0}, {"quality", std::string(q)}, {"sampling", sampling()}}}});
      const Difference d = compare(out, in);
      std::cout << "  sigma 64 " << q << " " << toString(f) << " constant: " << describe(d) << "\n";
      EXPECT_EQ(d.nonFinite, 0u);
      if (f == Format::RGBA8_UNORM) EXPECT_EQ(out.bytes, in.bytes) << q;
      else EXPECT_LE(d.maxUlpHalf, tolerance::kConstantBlurRgba16fUlps) << q;
    }
}

TEST_P(GaussianBlur, TinyAndOddImages) {
  DebugMessageGuard guard(backend());
  for (auto [w, h] : {std::pair{1u, 1u}, {2u, 1u}, {3u, 517u}})
    for (double sigma : {2.0, 5.0})
      for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F})
        check(backend(), {sigma, "4sigma", sampling()}, support::noise(w, h, 5), f,
              std::to_string(w) + "x" + std::to_string(h));
}

// The intermediate format (the targets between the passes) as an accuracy
// knob: rgba16f adds one fp16 rounding of the horizontal pass's result (on
// llvmpipe toward zero: up to 1 fp16 ulp, relative 2^-10), which the
// vertical pass's weights (summing to 1) carry to the output. Bounds: RGBA8
// 1 LSB (the final rounding still dominates: 2^-10 of 255 is 0.25 LSB);
// RGBA16F 3 fp16 ulps (the intermediate's one, the toward-zero write's one,
// fp32 sums); RGBA32F one fp16 ulp at the reference's magnitude plus 1e-5.
TEST_P(GaussianBlur, IntermediateFormatIsAnAccuracyKnob) {
  DebugMessageGuard guard(backend());
  for (const char* intermediate : {"rgba32f", "rgba16f"})
    for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F}) {
      Difference worst;
      for (double sigma : {2.0, 5.0})
        for (const InputImage& input : standardImages(f)) {
          const Image in = encode(input.pixels, f);
          const EffectStep step{"gaussian_blur", {{"sigma", sigma}, {"sampling", sampling()},
                                                  {"intermediate", std::string(intermediate)}}};
          const Image gpu = runChain(backend().device(), testRegistry(), in, {step});
          ASSERT_FALSE(gpu.bytes.empty());
          const PixelsD refPixels = reference::gaussianBlur(decode(in), {sigma, "3sigma"});
          const Difference d = compare(gpu, encode(refPixels, f));
          double mag = 0;
          for (double v : refPixels.rgba) mag = std::max(mag, std::fabs(v));
          const double sub = sampling() == "linear" ? kLinearTapsRangeFraction * range(decode(in)) : 0.0;
          if (f == Format::RGBA8_UNORM) EXPECT_LE(d.maxLsb, 1.0 + sub * 255.0) << intermediate << " " << input.id;
          else if (f == Format::RGBA16F) EXPECT_LE(d.maxAbs, sub + 3.0 * halfUlp(mag)) << intermediate << " " << input.id;
          else EXPECT_LE(d.maxAbs, sub + halfUlp(mag) + 1e-5) << intermediate << " " << input.id;
          if (d.maxAbs >= worst.maxAbs) worst = d;
        }
      std::cout << "  intermediate " << intermediate << ", " << sampling() << " " << toString(f)
                << ", worst of sigma 2/5 over the standard images: " << describe(worst) << "\n";
    }
}

std::string name(const ::testing::TestParamInfo<Param>& info) {
  return std::get<0>(info.param) + "_" + std::get<1>(info.param);
}

INSTANTIATE_TEST_SUITE_P(Backends, GaussianBlur,
                         ::testing::Combine(::testing::ValuesIn(backendNames()),
                                            ::testing::Values(std::string("discrete"), std::string("linear"))),
                         name);

// GL (both shader paths) against Vulkan, same SPIR-V: RGBA8 bit-identical.
// (Named without a backend so ctest lists it under "cross." only.)
class CrossBackendBlur : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossBackendBlur, GlMatchesVulkanRgba8) {
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (const std::string gl : {"glspirv", "glglsl"}) {
    TestBackend& other = sharedBackend(gl);
    DebugMessageGuard glGuard(other);
    for (const BlurCase& c : casesFor(GetParam()))
      for (const InputImage& input : standardImages(Format::RGBA8_UNORM)) {
        const Image in = encode(input.pixels, Format::RGBA8_UNORM);
        const Image a = runChain(vk.device(), testRegistry(), in, {c.step()});
        const Image b = runChain(other.device(), testRegistry(), in, {c.step()});
        const Difference d = compare(b, a);
        if (d.differingPixels)
          std::cout << "  " << gl << " vs vulkan " << c.id() << " " << input.id << ": " << describe(d) << "\n";
        EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels) << gl << " " << c.id() << " " << input.id;
      }
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, CrossBackendBlur,
                         ::testing::Values(std::string("discrete"), std::string("linear")),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace postfx::testing
