// depth_of_field on every backend against the double reference
// (reference_depth_of_field.cpp): a depth ramp through the focus band, a
// background (sky) region, full resolution and downsample 2/4, tiny and odd
// sizes; in-focus pixels are the input exactly; σ = 0 is culled.
//
// Tolerances: RGBA8 1 LSB with discrete taps at full resolution (fp32, one
// rounding); 2 LSB with linear taps or the downsample path (the sampler's
// 8-bit sub-texel weights move each bilinear fetch by ≤ 1/512 of the local
// contrast, blur_test measures ~0.27 LSB per pass); RGBA16F 1 fp16 ulp more
// than the same in ulps.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "postfx/support/test_images.hpp"
#include "reference/reference_depth_of_field.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

PixelsD depthRamp(uint32_t w, uint32_t h) {
  PixelsD d{w, h, std::vector<double>(size_t(w) * h * 4, 0.0)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* p = d.at(x, y);
      p[0] = 1.0 + 11.0 * x / std::max(1u, w - 1);  // 1 .. 12: near blur, sharp band at 4..6, far blur
      if (y < h / 6) p[0] = std::numeric_limits<double>::infinity();  // sky
      p[3] = 1;
    }
  return d;
}

class DepthOfFieldTest : public BackendTest {
 protected:
  Image run(const Image& color, const PixelsD& depth, const ParamOverrides& params) {
    Chain chain(device(), testRegistry());
    auto h = chain.insert("depth_of_field", params);
    EXPECT_TRUE(h.ok()) << h.error().describe();
    const TextureHandle c = upload(color), d = upload(encode(depth, Format::RGBA32F));
    FrameInputs frame{c};
    frame.depth = d;
    auto out = chain.apply(frame);
    EXPECT_TRUE(out.ok()) << out.error().describe();
    Image img = out.ok() ? download(*out) : Image{};
    device().destroyTexture(c);
    device().destroyTexture(d);
    return img;
  }

};


TEST_P(DepthOfFieldTest, MatchesReference) {
  struct Case {
    const char* id;
    int downsample;
    const char* sampling;
    double lsb;
  };
  for (const Case& k : {Case{"full res, discrete", 1, "discrete", 1}, Case{"full res, linear", 1, "linear", 2},
                        Case{"downsample 2", 2, "linear", 2}, Case{"downsample 4", 4, "linear", 2}}) {
    for (const Format f : {Format::RGBA8_UNORM, Format::RGBA16F}) {
      const Image in = encode(support::photoLike(96, 64), f);
      const PixelsD depth = depthRamp(96, 64);
      const Image gpu = run(in, depth,
                            {{"downsample", std::to_string(k.downsample)}, {"sampling", std::string(k.sampling)}});
      reference::DepthOfFieldParams rp;
      rp.downsample = k.downsample;
      const Difference d = compare(gpu, encode(reference::depthOfField(decode(in), depth, rp), f));
      std::cout << "  " << k.id << " " << toString(f) << ": " << describe(d) << "\n";
      EXPECT_EQ(d.nonFinite, 0u);
      if (f == Format::RGBA8_UNORM) EXPECT_LE(d.maxLsb, k.lsb) << k.id;
      else EXPECT_LE(d.maxUlpHalf, k.lsb + 1) << k.id;
    }
  }
}

TEST_P(DepthOfFieldTest, InFocusPixelsAreTheInputExactly) {
  const Image in = encode(support::photoLike(64, 40), Format::RGBA8_UNORM);
  PixelsD depth = depthRamp(64, 40);
  for (double& v : depth.rgba) v = 5.0;  // all at the focus distance
  const Image gpu = run(in, depth, {});
  EXPECT_TRUE(gpu.bytes == in.bytes);
}

TEST_P(DepthOfFieldTest, TinyAndOddSizes) {
  for (const auto& [w, h] : {std::pair{1u, 1u}, std::pair{2u, 1u}, std::pair{3u, 517u}}) {
    const Image in = encode(support::noise(w, h, 2), Format::RGBA16F);
    const PixelsD depth = depthRamp(w, h);
    const Image gpu = run(in, depth, {});
    const Difference d = compare(gpu, encode(reference::depthOfField(decode(in), depth, {}), Format::RGBA16F));
    std::cout << "  " << w << "x" << h << ": " << describe(d) << "\n";
    EXPECT_EQ(d.nonFinite, 0u);
    EXPECT_LE(d.maxUlpHalf, 3.0);
  }
}

TEST_P(DepthOfFieldTest, SigmaZeroIsCulledAndThePlanAsksForDepth) {
  Chain chain(device(), testRegistry());
  auto h = chain.insert("depth_of_field");
  ASSERT_TRUE(h.ok());
  auto plan = chain.plan({64, 40, Format::RGBA8_UNORM});
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->inputs.depth);
  std::cout << "  plan: " << plan->describe();
  ASSERT_TRUE(chain.setParam(*h, "sigma", 0.0).ok());
  plan = chain.plan({64, 40, Format::RGBA8_UNORM});
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->passes.empty());
}

INSTANTIATE_TEST_SUITE_P(Backends, DepthOfFieldTest, ::testing::ValuesIn(backendNames()), backendParamName);

}  // namespace
}  // namespace postfx::testing
