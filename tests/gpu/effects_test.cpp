// Every effect case × backend × format against its double-precision CPU
// reference, on generated images. Prints the error measured.
//
// Tolerances: tests/support/tolerances.hpp (the RGBA8, RGBA8_SRGB, RGBA16F and
// RGBA32F rows of docs/testing.md's table, with their reasons). Chains: the
// reference stores its intermediate in fp16 as the chain does; one more fp16
// ulp per intermediate for the rounding-mode difference. RGBA32F is bounded
// per value, relative to that value (never to the image's maximum).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <tuple>

#include "gpu/effect_cases.hpp"
#include "postfx/support/image_io.hpp"
#include "support/compare.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

using Param = std::tuple<std::string, size_t, Format>;

class EffectVsReference : public ::testing::TestWithParam<Param> {};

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
      EXPECT_LE(d.maxLsb, tolerance::kRgba8Lsb) << input.id;
    } else if (format == Format::RGBA16F) {
      EXPECT_LE(d.maxUlpHalf, tolerance::kRgba16fUlps + tolerance::kUlpsPerFp16Intermediate * double(intermediates))
          << input.id;
    } else {
      // An fp16 intermediate may round differently on the GPU (toward zero)
      // than in the reference (to nearest): one ulp at the intermediate's
      // magnitude (bounded by twice the value's for these chains).
      const double over =
          worstOverBound(gpu, ref, [&](double e) { return tolerance::rgba32fBound(e, intermediates); });
      std::cout << "    per-value rgba32f error: " << over << " of the bound\n";
      EXPECT_LE(over, 1.0) << input.id;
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
