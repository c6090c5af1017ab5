// GL (both shader paths) against Vulkan on every resampling path and on the
// effects that read scene buffers, on the odd-size photo set
// (support::photoSet: 451x300, 600x400, 97x61, 3x517): gaussian_blur
// downsample 2/4/8 with both samplings, bloom at every depth and bright-pass
// variant, depth_of_field at downsample 1/2/4, cartoon (Sobel and scene
// outlines), edges_depth_normal.
//
// Bound: every format bit-identical (RGBA8, RGBA16F and RGBA32F: 0 differing
// pixels). The same SPIR-V runs on the same Mesa code generator; what made the
// backends differ was input the drivers compute differently, never the
// shader's arithmetic: llvmpipe interpolates TEXCOORD0 1 fp32 ulp apart for GL
// and Vulkan on ~6 % of pixels (CrossBackendInterpolation below measures it),
// which moved the bilinear up-sample's sub-texel weights and flipped 1-11
// 8-bit codes per image at 451x300 / 600x400. The passes now derive every
// sampling position from SV_Position (exact texel centres on both), and dot()
// is never used (docs/testing.md). A broken version that reads TEXCOORD0
// again fails here.
#include <gtest/gtest.h>

#include <cmath>

#include "postfx/support/test_images.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/scene_run.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

struct ResampleCase {
  std::string id;
  std::vector<EffectStep> steps;
};

std::vector<ResampleCase> resampleCases() {
  std::vector<ResampleCase> c;
  for (const char* f : {"2", "4", "8"})
    for (const char* s : {"discrete", "linear"})
      c.push_back({std::string("blur_down") + f + "_" + s,
                   {{"gaussian_blur", {{"sigma", 6.0}, {"downsample", std::string(f)}, {"sampling", std::string(s)}}}}});
  for (const char* l : {"3", "4", "5", "6"})
    c.push_back({std::string("bloom_levels") + l,
                 {{"bloom", {{"levels", std::string(l)}, {"threshold", 0.5}, {"intensity", 0.5}}}}});
  c.push_back({"bloom_tonemap", {{"bloom", {{"bright_pass", std::string("tonemap")}, {"threshold", 0.5}}}}});
  c.push_back({"bloom_alpha_mask_discrete",
               {{"bloom", {{"bright_pass", std::string("alpha_mask")}, {"intensity", 1.0}, {"sampling", std::string("discrete")}}}}});
  for (const char* f : {"1", "2", "4"})
    c.push_back({std::string("dof_down") + f, {{"depth_of_field", {{"downsample", std::string(f)}}}}});
  c.push_back({"cartoon_sobel", {{"cartoon", {}}}});
  c.push_back({"cartoon_scene", {{"cartoon", {{"edges", std::string("depth_normal")}}}}});
  c.push_back({"edges_depth_normal", {{"edges_depth_normal", {}}}});
  return c;
}

class CrossBackendResample : public ::testing::TestWithParam<size_t> {};

TEST_P(CrossBackendResample, GlMatchesVulkanOnOddPhotos) {
  const ResampleCase c = resampleCases()[GetParam()];
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F})
    for (const support::NamedImage& img : support::photoSet(isFloat(f) ? 6.0 : 1.0, f == Format::RGBA8_UNORM)) {
      const Image in = encode(img.pixels, f);
      const SceneBuffers scene = syntheticScene(in.width, in.height);
      const Image a = runWithScene(vk.device(), in, scene, c.steps);
      ASSERT_FALSE(a.bytes.empty()) << c.id;
      for (const std::string gl : {"glspirv", "glglsl"}) {
        TestBackend& other = sharedBackend(gl);
        DebugMessageGuard glGuard(other);
        const Image b = runWithScene(other.device(), in, scene, c.steps);
        const Difference d = compare(b, a);
        std::cout << "  [cross] " << gl << " " << c.id << " " << toString(f) << " " << img.id << ": "
                  << d.differingPixels << "/" << d.pixels << " px differ, max LSB " << d.maxLsb << ", max |err| "
                  << d.maxAbs << " (vs vulkan; bound 0)\n";
        EXPECT_EQ(d.nonFinite, 0u) << gl << " " << c.id << " " << img.id;
        EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels) << gl << " " << c.id << " " << toString(f) << " " << img.id << ": "
                                         << describe(d);
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Paths, CrossBackendResample, ::testing::Range(size_t(0), resampleCases().size()),
                         [](const ::testing::TestParamInfo<size_t>& i) { return resampleCases()[i.param].id; });

// Why the passes never sample at TEXCOORD0: the interpolated coordinate
// differs between the backends (by 1 fp32 ulp, measured and printed), while
// SV_Position is the exact texel centre on both. If a driver update made them
// agree this still passes; if SV_Position ever differed, every pass that
// derives positions from it would need another source.
TEST(CrossBackendInterpolation, SvPositionIsExactTexcoordIsNot) {
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (const std::string gl : {"glspirv", "glglsl"}) {
    TestBackend& other = sharedBackend(gl);
    DebugMessageGuard glGuard(other);
    for (auto [w, h] : {std::pair{451u, 300u}, std::pair{97u, 61u}}) {
      const Image in = encode(support::photoLike(w, h), Format::RGBA32F);
      const PixelsD a = decode(runChain(vk.device(), testRegistry(), in, {{"uv_probe", {}}}, Format::RGBA32F));
      const PixelsD b = decode(runChain(other.device(), testRegistry(), in, {{"uv_probe", {}}}, Format::RGBA32F));
      ASSERT_EQ(a.rgba.size(), size_t(w) * h * 4);
      ASSERT_EQ(b.rgba.size(), a.rgba.size());
      size_t uvDiffer = 0, positionWrong = 0;
      double uvMax = 0;
      for (size_t i = 0; i < a.rgba.size(); i += 4) {
        const double px = double((i / 4) % w) + 0.5, py = double((i / 4) / w) + 0.5;
        for (const PixelsD* p : {&a, &b}) positionWrong += p->rgba[i + 2] != px || p->rgba[i + 3] != py;
        for (int k = 0; k < 2; ++k) {
          const double d = std::fabs(a.rgba[i + k] - b.rgba[i + k]);
          uvDiffer += d != 0;
          uvMax = std::max(uvMax, d / std::ldexp(1.0, -24));  // in ulps of [0.5, 1)
        }
      }
      std::cout << "  [interpolation] " << gl << " vs vulkan " << w << "x" << h << ": TEXCOORD0 differs in "
                << uvDiffer << "/" << 2 * size_t(w) * h << " components, max " << uvMax
                << " x 2^-24; SV_Position off the texel centre: " << positionWrong << "\n";
      EXPECT_EQ(positionWrong, 0u);
      EXPECT_LE(uvMax, 4.0) << "TEXCOORD0 further apart than fp32 rounding";
    }
  }
}

}  // namespace
}  // namespace postfx::testing
