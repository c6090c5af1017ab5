// gaussian_blur's downsample path (box down → blur at σ/f → bilinear up).
//
// ExactPathMatchesReference: every pixel against the exact reference of that
// path (reference_resample.hpp: the shared block partition, box average,
// bilinear up at the texel centre, clamp-to-edge; reference_blur.cpp at σ/f),
// factors 2/4/8, both samplings, σ 2 and 6, in RGBA8, RGBA16F and RGBA32F on
// the odd-size photo set (451x300, 600x400, 97x61, 3x517: short blocks on
// both axes, a level 1 texel wide). Bounds (per value, e the reference):
//   RGBA8: 1 LSB — every pass is fp32 into an rgba32f intermediate, the final
//     write the only significant rounding;
//   RGBA16F: 2 fp16 ulps at |e| (llvmpipe's toward-zero write: 1; fp32 sums)
//     + C;
//   RGBA32F: 4e-6 · max(1, |e|) + C — fp32 sums of ≤ 64 texels and
//     ≤ 2·⌈3σ⌉+1 taps (~1e-7 relative each); llvmpipe applies bilinear weights
//     to rgba32f textures at full precision (the linear taps' 8-bit sub-texel
//     quantisation, blur_test.cpp, is for 8-bit textures, and only the down
//     pass, which Loads, reads the input);
//   C: the up pass's sampling coordinate, u·w_level − ½ in fp32 from
//     u = (x + ½)/w, is off by ≤ 3·2^-24·w_level texels per axis, which moves
//     a value by that times the largest step D between neighbouring texels of
//     the blurred level: C = 2 · 3·2^-24 · max(w, h)_level · D (e.g. 2.3e-5
//     at 600x400, f 2, on the HDR photo whose sun edge has D ≈ 1.9).
// Measured (llvmpipe, printed): see docs/testing.md.
//
// CostAgainstFullResolution: what the path costs against the full-resolution
// blur, printed per σ and factor (docs/testing.md quotes it).
//
// Measured here (llvmpipe, mean / max in 8-bit LSB): σ 8: f2 0.10/2.1,
// f4 0.34/5.5, f8 1.1/15; σ 4: 0.17/4.6, 0.62/12, 1.7/26; σ 2: 0.36/12,
// 1.0/33, 2.6/60; σ 1: 0.72/33, 2.1/69, 5.0/120. The bounds encode
// the catalogue's rule of thumb (docs/catalogue.md §3.1) (fine for large σ, wrong on fine detail for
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
#include "reference/reference_resample.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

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

// The exact reference of the downsample path at factor f, with the blurred
// level and the sampler's coordinate allowance for the up pass: the texel
// position u·w_level - 0.5 is computed in fp32 from u = (x + ½)/w (two
// roundings and a product: ≤ 3·2^-24·w_level texels per axis), so a value can
// move by that times the largest step between neighbouring level texels, D,
// per axis.
struct PathReference {
  PixelsD exact;
  double coordinate = 0;  // 2 · 3·2^-24·max(w, h)_level · D
};
PathReference downsampledBlur(const PixelsD& in, double sigma, uint32_t f) {
  const uint32_t w = (in.width + f - 1) / f, h = (in.height + f - 1) / f;
  reference::GaussianBlurParams rp;
  rp.sigma = sigma / f;
  const PixelsD level = reference::gaussianBlur(reference::boxDown(in, w, h), rp);
  double step = 0;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) {
        if (x + 1 < w) step = std::max(step, std::fabs(level.at(x + 1, y)[c] - level.at(x, y)[c]));
        if (y + 1 < h) step = std::max(step, std::fabs(level.at(x, y + 1)[c] - level.at(x, y)[c]));
      }
  return {reference::bilinearUp(level, in.width, in.height), tolerance::downsampleCoordinateTerm(std::max(w, h), step)};
}

// The largest error, and the largest in units of the format's bound (> 1 fails).
struct Worst {
  double lsb = 0, ulp = 0, abs = 0, overBound = 0;
};
Worst measureAgainst(const Image& gpu, const PathReference& ref) {
  const PixelsD g = decode(gpu);
  const Image rounded = encode(ref.exact, gpu.format);
  Worst w;
  for (size_t i = 0; i < g.rgba.size(); ++i) {
    const double e = ref.exact.rgba[i], err = std::fabs(g.rgba[i] - e);
    if (gpu.format == Format::RGBA8_UNORM) {
      const double lsb = std::fabs(double(gpu.bytes[i]) - double(rounded.bytes[i]));
      w.lsb = std::max(w.lsb, lsb);
      w.overBound = std::max(w.overBound, lsb / tolerance::kRgba8Lsb);
      continue;
    }
    double bound = ref.coordinate;
    if (gpu.format == Format::RGBA16F) bound += tolerance::kRgba16fUlps * halfUlp(e), w.ulp = std::max(w.ulp, err / halfUlp(e));
    else bound += tolerance::kDownsampleRgba32fRelative * std::max(1.0, std::fabs(e));
    w.abs = std::max(w.abs, err);
    w.overBound = std::max(w.overBound, err / bound);
  }
  return w;
}

TEST_P(BlurDownsample, ExactPathMatchesReference) {
  TestBackend& backend = sharedBackend(GetParam());
  DebugMessageGuard guard(backend);
  for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F}) {
    Worst worst;
    for (const support::NamedImage& img : support::photoSet(isFloat(f) ? 6.0 : 1.0)) {
      const Image in = encode(img.pixels, f);
      const PixelsD src = decode(in);
      for (double sigma : {2.0, 6.0})
        for (uint32_t factor : {2u, 4u, 8u}) {
          const PathReference exact = downsampledBlur(src, sigma, factor);
          for (const char* sampling : {"discrete", "linear"}) {
            const Image gpu = runChain(backend.device(), testRegistry(), in,
                                       {{"gaussian_blur", {{"sigma", sigma},
                                                           {"downsample", std::to_string(factor)},
                                                           {"sampling", std::string(sampling)}}}});
            ASSERT_FALSE(gpu.bytes.empty());
            const Worst w = measureAgainst(gpu, exact);
            EXPECT_LE(w.overBound, 1.0) << toString(f) << " " << img.id << " sigma " << sigma << " factor " << factor
                                        << " " << sampling << ": " << describe(compare(gpu, encode(exact.exact, f)));
            worst.lsb = std::max(worst.lsb, w.lsb), worst.ulp = std::max(worst.ulp, w.ulp);
            worst.abs = std::max(worst.abs, w.abs), worst.overBound = std::max(worst.overBound, w.overBound);
          }
        }
    }
    std::cout << "  [downsample exact] " << GetParam() << " " << toString(f) << ": max " << worst.lsb << " LSB, "
              << worst.ulp << " fp16 ulp, |err| " << worst.abs << " (" << worst.overBound
              << " of the bound) over 451x300, 600x400, 97x61, 3x517, sigma 2/6, factor 2/4/8, both samplings\n";
  }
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
