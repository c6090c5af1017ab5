// Every effect case × backend × format against its double-precision CPU
// reference, on generated images. Prints the error measured.
//
// Tolerances (see docs/testing.md):
// - 8-bit targets: 1 LSB (sRGB: from the hardware-decoded input, see below).
//   The reference is rounded to nearest; the GPU
//   evaluates in fp32 and rounds the same value, so only values within fp32
//   noise of a rounding boundary may land on the neighbouring code.
// - RGBA16F: 2 fp16 ulps at the reference's magnitude: llvmpipe rounds fp16
//   writes toward zero (1 ulp, docs/platform-notes.md), plus fp32 arithmetic (pow in the
//   sRGB curves, lerp weights quantised to 8 sub-texel bits in the LUT).
//   Chains: the reference stores its intermediate in fp16 as the chain does;
//   1 more ulp per intermediate for the rounding-mode difference.
// - RGBA32F: relative 2e-5 (fp32 pow/exp2 approximations, ~1e-6, and the
//   8-bit sub-texel lerp weights of the LUT method: ≤ (1/255)/512 ≈ 8e-6).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <tuple>

#include "gpu/effect_cases.hpp"
#include "postfx/support/image_io.hpp"
#include "support/compare.hpp"

namespace postfx::testing {
namespace {

using Param = std::tuple<std::string, size_t, Format>;

class EffectVsReference : public ::testing::TestWithParam<Param> {};

double maxMagnitude(const PixelsD& p) {
  double m = 0;
  for (double v : p.rgba) m = std::max(m, std::fabs(v));
  return m;
}

TEST_P(EffectVsReference, MatchesWithinTolerance) {
  const auto& [backendId, caseIndex, format] = GetParam();
  const EffectCase& c = effectCases()[caseIndex];
  TestBackend& backend = sharedBackend(backendId);
  DebugMessageGuard guard(backend);
  const size_t intermediates = c.steps.size() - 1;
  for (const InputImage& input : inputsFor(format)) {
    const Image in = encode(input.pixels, format);
    const Image gpu = runChain(backend.device(), testRegistry(), in, c.steps);
    ASSERT_FALSE(gpu.bytes.empty());
    // The reference starts from the shader's view of the input. For sRGB
    // textures that is the hardware's decode, which llvmpipe approximates
    // (inside each code's bin, up to ~1.2e-3 off the exact curve: DeviceTest);
    // effects that subtract (sepia's blue, in linear light) would amplify that
    // approximation into several output codes in the darks.
    const PixelsD shaderView =
        isSrgb(format) ? decode(runChain(backend.device(), testRegistry(), in, {{"copy", {}}}, Format::RGBA32F))
                       : decode(in);
    const PixelsD refPixels = c.reference(shaderView);
    const Image ref = encode(refPixels, format);
    const Difference d = compare(gpu, ref);
    std::cout << "  [reference] " << backendId << " " << c.id << " " << toString(format) << " " << input.id << ": "
              << describe(d) << "\n";
    EXPECT_EQ(d.nonFinite, 0u);
    if (!isFloat(format)) {
      EXPECT_LE(d.maxLsb, 1.0) << input.id;
    } else if (format == Format::RGBA16F) {
      EXPECT_LE(d.maxUlpHalf, 2.0 + intermediates) << input.id;
    } else {
      // An fp16 intermediate may round differently on the GPU (toward zero)
      // than in the reference (to nearest): one ulp at the intermediate's
      // magnitude (bounded by twice the output's for these chains).
      const double bound = 2e-5 * std::max(1.0, maxMagnitude(refPixels)) +
                           intermediates * halfUlp(2.0 * maxMagnitude(refPixels));
      EXPECT_LE(d.maxAbs, bound) << input.id;
    }
  }
}

std::string name(const ::testing::TestParamInfo<Param>& info) {
  const auto& [b, c, f] = info.param;
  return b + "_" + effectCases()[c].id + "_" + std::string(toString(f));
}

std::vector<size_t> allCases() {
  std::vector<size_t> ids;
  for (size_t i = 0; i < effectCases().size(); ++i) ids.push_back(i);
  return ids;
}

INSTANTIATE_TEST_SUITE_P(Backends, EffectVsReference,
                         ::testing::Combine(::testing::ValuesIn(backendNames()), ::testing::ValuesIn(allCases()),
                                            ::testing::Values(Format::RGBA8_UNORM, Format::RGBA8_SRGB,
                                                              Format::RGBA16F, Format::RGBA32F)),
                         name);

}  // namespace
}  // namespace postfx::testing
