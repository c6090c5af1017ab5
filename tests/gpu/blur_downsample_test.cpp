// What the thesis's downsample → blur → upsample path costs: gaussian_blur
// with downsample 2/4/8 against the full-resolution CPU reference, on the
// photo-like image (smooth regions, hard edges, fine texture). Prints the
// error per σ and factor (docs/testing.md quotes it).
//
// Measured here (llvmpipe, mean / max in 8-bit LSB): σ 8: f2 0.10/2.1,
// f4 0.34/5.5, f8 1.1/15; σ 4: 0.17/4.6, 0.62/12, 1.7/26; σ 2: 0.36/12,
// 1.0/33, 2.6/60; σ 1: 0.72/33, 2.1/69, 5.0/120. The bounds encode
// EFFECTS.md's rule of thumb (fine for large σ, wrong on fine detail for
// small σ) with margin:
//   σ = 8, factor 2: mean error ≤ 1 LSB;
//   σ = 1, factor 8: mean error ≥ 3 LSB (the box-down alone averages 8×8
//   blocks, far wider than the kernel).
// Every case must also stay finite and keep the image's mean (a blur and a
// box filter both preserve it) within 1 LSB.
#include <gtest/gtest.h>

#include <cmath>

#include "postfx/support/test_images.hpp"
#include "reference/reference_effects.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

class BlurDownsample : public ::testing::TestWithParam<std::string> {};

struct Errors {
  double mean = 0, max = 0, meanShift = 0;  // in 8-bit LSB
};

Errors measure(const Image& gpu, const PixelsD& exact) {
  const PixelsD g = decode(gpu);
  Errors e;
  double sumG = 0, sumE = 0;
  size_t n = 0;
  for (size_t i = 0; i < g.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double d = std::fabs(g.rgba[i] - exact.rgba[i]) * 255.0;
    e.mean += d, e.max = std::max(e.max, d);
    sumG += g.rgba[i], sumE += exact.rgba[i], ++n;
  }
  e.mean /= double(n);
  e.meanShift = std::fabs(sumG - sumE) / double(n) * 255.0;
  return e;
}

TEST_P(BlurDownsample, CostAgainstFullResolution) {
  TestBackend& backend = sharedBackend(GetParam());
  DebugMessageGuard guard(backend);
  const Image in = encode(support::photoLike(256, 144), Format::RGBA16F);
  const PixelsD src = decode(in);
  for (double sigma : {1.0, 2.0, 4.0, 8.0}) {
    reference::GaussianBlurParams rp;
    rp.sigma = sigma;
    const PixelsD exact = reference::gaussianBlur(src, rp);
    for (const char* factor : {"2", "4", "8"}) {
      const Image gpu = runChain(backend.device(), testRegistry(), in,
                                 {{"gaussian_blur", {{"sigma", sigma}, {"downsample", std::string(factor)}}}});
      ASSERT_FALSE(gpu.bytes.empty());
      const Errors e = measure(gpu, exact);
      std::cout << "  [downsample] " << GetParam() << " sigma " << sigma << " factor " << factor << ": mean "
                << e.mean << " LSB, max " << e.max << " LSB, mean shift " << e.meanShift << " LSB\n";
      EXPECT_TRUE(std::isfinite(e.max));
      EXPECT_LE(e.meanShift, 1.0) << "box down + blur + bilinear up keep the mean";
      if (sigma == 8.0 && std::string(factor) == "2") {
        EXPECT_LE(e.mean, 1.0) << "fine for large sigma";
      }
      if (sigma == 1.0 && std::string(factor) == "8") {
        EXPECT_GE(e.mean, 3.0) << "visibly wrong for small sigma";
      }
    }
  }
}

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }
INSTANTIATE_TEST_SUITE_P(Backends, BlurDownsample, ::testing::ValuesIn(backendNames()), backendName);

}  // namespace
}  // namespace postfx::testing
