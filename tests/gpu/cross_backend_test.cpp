// GL (both shader paths) against Vulkan on the same inputs and SPIR-V.
// Every format bit-identical (tolerance::kCrossBackendDifferingPixels, the
// "GL vs Vulkan" row of docs/testing.md): the number of differing pixels is
// printed. (The float formats were once allowed 1 fp16 ulp; measured 0 on
// every case since the shaders stopped calling dot().)
#include <gtest/gtest.h>

#include <tuple>

#include "gpu/effect_cases.hpp"
#include "support/compare.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

using Param = std::tuple<size_t, Format>;
class CrossBackend : public ::testing::TestWithParam<Param> {};

TEST_P(CrossBackend, GlMatchesVulkan) {
  const auto& [caseIndex, format] = GetParam();
  const EffectCase& c = effectCases()[caseIndex];
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (const std::string gl : {"glspirv", "glglsl"}) {
    TestBackend& other = sharedBackend(gl);
    DebugMessageGuard glGuard(other);
    for (const InputImage& input : inputsFor(format)) {
      const Image in = encode(input.pixels, format);
      const Image a = runChain(vk.device(), testRegistry(), in, c.steps);
      const Image b = runChain(other.device(), testRegistry(), in, c.steps);
      const Difference d = compare(b, a);
      std::cout << "  [cross] " << gl << " " << c.id << " " << toString(format) << " " << input.id << ": "
                << describe(d) << " (vs vulkan)\n";
      EXPECT_EQ(d.nonFinite, 0u);
      EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels) << input.id << ": " << describe(d);
    }
  }
}

std::string name(const ::testing::TestParamInfo<Param>& info) {
  const auto& [c, f] = info.param;
  return effectCases()[c].id + "_" + std::string(toString(f));
}

std::vector<size_t> allCases() {
  std::vector<size_t> ids;
  for (size_t i = 0; i < effectCases().size(); ++i) ids.push_back(i);
  return ids;
}

INSTANTIATE_TEST_SUITE_P(AllBackends, CrossBackend,
                         ::testing::Combine(::testing::ValuesIn(allCases()),
                                            ::testing::Values(Format::RGBA8_UNORM, Format::RGBA8_SRGB,
                                                              Format::RGBA16F, Format::RGBA32F)),
                         name);

}  // namespace
}  // namespace postfx::testing
