// depth_of_field on every backend against the double reference
// (reference_depth_of_field.cpp): a depth ramp through the focus band, a
// background (sky) region, full resolution and downsample 2/4, tiny and odd
// sizes; in-focus pixels are the input exactly; σ = 0 is culled.
//
// Tolerances (tests/support/tolerances.hpp): RGBA8 1 LSB everywhere (fp32,
// one rounding; with linear taps the sampler's 8-bit sub-texel weights move
// each fetch by ≤ 1/512 of the local contrast, so the unrounded value stays
// < 0.5 LSB off and the rounded code ≤ 1 away; the downsample path's taps
// read the rgba32f down level, filtered at full precision); RGBA16F 2 fp16
// ulps (the toward-zero write and fp32 sums). Measured: 1 LSB, 1 fp16 ulp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "postfx/support/test_images.hpp"
#include "reference/reference_depth_of_field.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/scene_run.hpp"
#include "support/tolerances.hpp"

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
  };
  for (const Case& k : {Case{"full res, discrete", 1, "discrete"}, Case{"full res, linear", 1, "linear"},
                        Case{"downsample 2", 2, "linear"}, Case{"downsample 4", 4, "linear"}}) {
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
      if (f == Format::RGBA8_UNORM) EXPECT_LE(d.maxLsb, tolerance::kRgba8Lsb) << k.id;
      else EXPECT_LE(d.maxUlpHalf, tolerance::kRgba16fUlps) << k.id;
    }
  }
}

// The odd-size photo set (451x300, 600x400, 97x61, 3x517) with the synthetic
// scene's depth (sky, box, roof, a floor through the focus band), every
// downsample factor and both samplings, RGBA8 / RGBA16F / RGBA32F, per pixel.
// Bounds (tests/support/tolerances.hpp): RGBA8 1 LSB (see the header).
// Float targets: linear taps at full resolution read the input through the
// sampler (kLinearTapsRangeFraction · range, absolute); the blur's bound
// (blur_downsample_test.cpp: fp32 sums + the up pass's coordinate term, here
// taken as kDofCoordinateRangeFraction · range, 2.7x its measured maximum,
// 2.1e-5 on the HDR photo of range 5.7) + 2 fp16 ulps (RGBA16F) /
// kDownsampleRgba32fRelative · max(1, |e|) (RGBA32F).
TEST_P(DepthOfFieldTest, OddPhotoSetMatchesReference) {
  for (const Format f : {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F}) {
    double worstLsb = 0, worstOver = 0;
    for (const support::NamedImage& img : support::photoSet(isFloat(f) ? 6.0 : 1.0)) {
      const Image in = encode(img.pixels, f);
      const PixelsD view = decode(in);
      const SceneBuffers scene = syntheticScene(in.width, in.height);
      double lo = 1e300, hi = -1e300;
      for (double v : view.rgba) lo = std::min(lo, v), hi = std::max(hi, v);
      for (const int down : {1, 2, 4})
        for (const char* sampling : {"discrete", "linear"}) {
          const Image gpu = runWithScene(device(), in, scene,
                                         {{"depth_of_field", {{"downsample", std::to_string(down)},
                                                              {"sampling", std::string(sampling)}}}});
          ASSERT_FALSE(gpu.bytes.empty());
          reference::DepthOfFieldParams rp;
          rp.downsample = down;
          const PixelsD exact = reference::depthOfField(view, scene.depth, rp);
          const Difference d = compare(gpu, encode(exact, f));
          const bool subtexel = down == 1 && std::string(sampling) == "linear";
          EXPECT_EQ(d.nonFinite, 0u);
          if (f == Format::RGBA8_UNORM) {
            EXPECT_LE(d.maxLsb, tolerance::kRgba8Lsb) << img.id << " down " << down << " " << sampling << ": " << describe(d);
            worstLsb = std::max(worstLsb, d.maxLsb);
            continue;
          }
          const PixelsD g = decode(gpu);
          const double sub = subtexel ? tolerance::kLinearTapsRangeFraction * (hi - lo) : 0.0;
          for (size_t i = 0; i < g.rgba.size(); ++i) {
            const double e = exact.rgba[i];
            const double bound = sub + tolerance::kDofCoordinateRangeFraction * (hi - lo) +
                                 (f == Format::RGBA16F ? tolerance::kRgba16fUlps * halfUlp(e)
                                                       : tolerance::kDownsampleRgba32fRelative * std::max(1.0, std::fabs(e)));
            worstOver = std::max(worstOver, std::fabs(g.rgba[i] - e) / bound);
          }
          EXPECT_LE(worstOver, 1.0) << img.id << " down " << down << " " << sampling << ": " << describe(d);
          worstLsb = std::max(worstLsb, f == Format::RGBA16F ? d.maxUlpHalf : d.maxAbs);
        }
    }
    std::cout << "  [dof odd photos] " << toString(f) << ": worst "
              << worstLsb << (f == Format::RGBA8_UNORM ? " LSB" : f == Format::RGBA16F ? " fp16 ulp" : " abs")
              << (isFloat(f) ? ", " + std::to_string(worstOver) + " of the bound" : std::string()) << "\n";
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
    EXPECT_LE(d.maxUlpHalf, tolerance::kRgba16fUlps);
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
