// Generated resources without a GPU: the gaussian_taps table's contract
// (generators.hpp) and the optional resource "format" key of effect files.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "postfx/effect.hpp"
#include "postfx/generators.hpp"

using namespace postfx;

namespace {

const char* kBlurLike = R"({
  "name": "b", "description": "d",
  "parameters": {
    "sigma": { "type": "float", "default": 2, "min": 0, "max": 64 },
    "quality": { "type": "enum", "choices": ["3sigma", "4sigma"], "default": "3sigma" },
    "sampling": { "type": "enum", "choices": ["discrete", "linear"], "default": "discrete" }
  },
  "resources": { "taps": { "generator": "gaussian_taps", "width": 257, "format": "rgba32f" } },
  "passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input", "taps"] } ]
})";

// Runs the generator; returns the table (4 floats per texel).
std::vector<float> taps(const EffectDescription& e, double sigma, int quality, int sampling) {
  std::vector<ParamComponents> values = {{sigma}, {double(quality)}, {double(sampling)}};
  std::vector<float> rgba(size_t(e.resources[0].width) * 4, -1.0f);
  findGenerator("gaussian_taps")->generate(e, e.resources[0], values, rgba);
  return rgba;
}

}  // namespace

TEST(Generators, ResourceFormatKey) {
  auto r = parseEffectDescription("fx/b.pfx", kBlurLike);
  ASSERT_TRUE(r.ok()) << r.error().describe();
  EXPECT_EQ(r->resources[0].format, Format::RGBA32F);
  std::string bad = kBlurLike;
  bad.replace(bad.find("rgba32f"), 7, "rgba8");
  EXPECT_FALSE(parseEffectDescription("fx/b.pfx", bad).ok()) << "only rgba16f / rgba32f resources";
}

TEST(Generators, GaussianTapsAreNormalisedAndFinite) {
  auto e = parseEffectDescription("fx/b.pfx", kBlurLike);
  ASSERT_TRUE(e.ok());
  for (double sigma : {1e-3, 0.5, 2.0, 5.0, 64.0})
    for (int quality : {0, 1})
      for (int sampling : {0, 1}) {
        const auto t = taps(*e, sigma, quality, sampling);
        const int count = int(t[2]);
        const int radius = int(std::ceil((quality ? 4.0 : 3.0) * sigma));
        EXPECT_EQ(count, sampling ? 1 + (radius + 1) / 2 : radius + 1) << sigma;
        double sum = t[0];
        for (int j = 1; j < count; ++j) {
          EXPECT_TRUE(std::isfinite(t[size_t(j) * 4]) && t[size_t(j) * 4] >= 0) << sigma << " tap " << j;
          sum += 2.0 * t[size_t(j) * 4];
          const double o = t[size_t(j) * 4 + 1];
          EXPECT_TRUE(std::isfinite(o)) << sigma << " tap " << j;
          if (sampling) EXPECT_TRUE(o >= 2 * j - 1 && o <= 2 * j) << "pair offset between its taps";
          else EXPECT_EQ(o, double(j));
        }
        EXPECT_NEAR(sum, 1.0, 1e-7) << sigma << " " << quality << " " << sampling;
        for (size_t i = size_t(count) * 4 + 4; i < t.size(); ++i) EXPECT_EQ(t[i], 0.0f);
      }
}

TEST(Generators, GaussianTapsTinySigmaIsTheIdentity) {
  auto e = parseEffectDescription("fx/b.pfx", kBlurLike);
  ASSERT_TRUE(e.ok());
  for (double sigma : {0.0, 5e-4})
    for (int sampling : {0, 1}) {
      const auto t = taps(*e, sigma, 1, sampling);
      EXPECT_EQ(t[0], 1.0f);
      EXPECT_EQ(t[1], 0.0f);
      EXPECT_EQ(t[2], 1.0f);
      EXPECT_EQ(t[4], 0.0f);
    }
}
