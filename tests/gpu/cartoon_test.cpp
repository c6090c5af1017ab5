// cartoon on every backend against the double reference
// (reference_cartoon.cpp): cel levels, Sobel outlines, scene (depth+normal)
// outlines, none; only edges = depth_normal makes the plan ask for scene
// buffers.
//
// Tolerance: RGBA8 1 LSB per channel (fp32 arithmetic, one rounding), except
// at pixels where a decision is within 1e-3 of a luma step boundary or 1e-4
// of the outline threshold (fp32 pow / sqrt may take the other side there;
// the reference marks them; counted and printed). Cap on the excused: at most
// 1 % of the pixels may be fragile. A pixel is fragile within 1e-3 texel of
// one of the L − 1 ≤ 6 step boundaries of the 256-entry table (share
// 2e-3 · 6 / 256 ≈ 5e-5 for spread-out lumas) or 1e-4 of the outline
// threshold; 8-bit inputs put many pixels on one luma code, so the cap allows
// a few whole codes (measured: 0 fragile pixels on every image here). A
// systematic bias at a boundary would excuse far more and fails.
#include <gtest/gtest.h>

#include <cmath>

#include "postfx/support/test_images.hpp"
#include "reference/reference_cartoon.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

class CartoonTest : public BackendTest {
 protected:
  void check(const std::string& what, const PixelsD& pixels, const ParamOverrides& params,
             const reference::CartoonParams& rp, const PixelsD* depth = nullptr, const PixelsD* normals = nullptr) {
    const Image in = encode(pixels, Format::RGBA8_UNORM);
    Chain chain(device(), testRegistry());
    ASSERT_TRUE(chain.insert("cartoon", params).ok());
    std::vector<TextureHandle> textures;
    auto upload = [&](const Image& img) {
      auto t = device().createTexture({img.width, img.height, img.format});
      EXPECT_TRUE(t.ok() && device().upload(*t, img.bytes).ok());
      textures.push_back(*t);
      return *t;
    };
    FrameInputs frame{upload(in)};
    PixelsD quantisedNormals;
    if (depth) {
      frame.depth = upload(encode(*depth, Format::RGBA32F));
      const Image n = encode(*normals, Format::RGBA16F);
      quantisedNormals = decode(n);
      frame.normals = upload(n);
    }
    auto out = chain.apply(frame);
    ASSERT_TRUE(out.ok()) << out.error().describe();
    Image gpu(in.width, in.height, in.format);
    ASSERT_TRUE(device().download(*out, gpu.bytes).ok());
    for (TextureHandle t : textures) device().destroyTexture(t);
    const auto ref = reference::cartoon(decode(in), rp, depth, depth ? &quantisedNormals : nullptr);
    const Image expected = encode(ref.image, Format::RGBA8_UNORM);
    size_t bad = 0, fragile = 0, fragileDiffer = 0;
    int worst = 0;
    for (size_t i = 0; i < ref.fragile.size(); ++i) {
      int d = 0;
      for (int ch = 0; ch < 4; ++ch) d = std::max(d, std::abs(int(gpu.bytes[i * 4 + ch]) - int(expected.bytes[i * 4 + ch])));
      fragile += ref.fragile[i];
      if (ref.fragile[i]) {
        fragileDiffer += d > tolerance::kRgba8Lsb;
        continue;
      }
      worst = std::max(worst, d);
      bad += d > tolerance::kRgba8Lsb;
    }
    std::cout << "  " << what << ": worst " << worst << " LSB outside " << fragile << " fragile px (" << fragileDiffer
              << " of those differ by > 1 LSB)\n";
    EXPECT_EQ(bad, 0u) << what << " (pixels more than " << tolerance::kRgba8Lsb << " LSB off outside the fragile ones)";
    EXPECT_LE(double(fragile), tolerance::kCartoonFragileShare * double(ref.fragile.size())) << what << ": too many excused (fragile) pixels";
  }

};


TEST_P(CartoonTest, MatchesReference) {
  const PixelsD photo = support::photoLike(128, 80);
  for (const int levels : {2, 4, 7}) {
    reference::CartoonParams rp;
    rp.levels = levels;
    check("photo-like, sobel outlines, " + std::to_string(levels) + " levels", photo, {{"levels", int64_t(levels)}}, rp);
  }
  reference::CartoonParams none;
  none.edges = "none";
  check("gradient, no outlines", support::gradient(96, 64), {{"edges", std::string("none")}}, none);
  reference::CartoonParams red;
  red.line[0] = 1.0;
  check("noise, red outlines", support::noise(64, 48, 5), {{"line_color", std::array<double, 3>{1, 0, 0}}}, red);
}

TEST_P(CartoonTest, SceneOutlinesUseDepthAndNormals) {
  // A box in front of a tilted floor: its silhouette is outlined, the floor is not.
  const uint32_t w = 64, h = 48;
  PixelsD depth{w, h, std::vector<double>(w * h * 4, 1.0)}, normals{w, h, std::vector<double>(w * h * 4, 0.0)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* z = depth.at(x, y);
      double* n = normals.at(x, y);
      z[0] = 1.0 / (0.05 + 0.002 * y);
      n[1] = 1.0;
      if (x >= 20 && x < 40 && y >= 10 && y < 30) z[0] = 3.0, n[1] = 0.0, n[2] = -1.0;
    }
  reference::CartoonParams rp;
  rp.edges = "depth_normal";
  check("photo-like, scene outlines", support::photoLike(w, h), {{"edges", std::string("depth_normal")}}, rp, &depth,
        &normals);
}

TEST_P(CartoonTest, OnlySceneOutlinesAskForSceneBuffers) {
  for (const char* edges : {"sobel", "none", "depth_normal"}) {
    Chain chain(device(), testRegistry());
    ASSERT_TRUE(chain.insert("cartoon", {{"edges", std::string(edges)}}).ok());
    auto plan = chain.plan({32, 16, Format::RGBA8_UNORM});
    ASSERT_TRUE(plan.ok());
    const bool scene = std::string(edges) == "depth_normal";
    EXPECT_EQ(plan->inputs.depth, scene) << edges;
    EXPECT_EQ(plan->inputs.normals, scene) << edges;
    EXPECT_EQ(plan->passes.size(), std::string(edges) == "none" ? 1u : 2u) << edges;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, CartoonTest, ::testing::ValuesIn(backendNames()), backendParamName);

}  // namespace
}  // namespace postfx::testing
