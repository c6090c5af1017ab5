// The `bloom` built-in (EFFECTS.md §5) on every backend, against the double
// reference (tests/reference/reference_bloom.hpp), plus its hard cases.
//
// Bounds against the reference, per value, e the reference as the target
// stores it:  |gpu - e| <= out(e) + intensity * levelMax / 128, where
//   out(e) = 2 fp16 ulps at |e| (RGBA16F target) or 2e-5 * max(1, |e|)
//            (RGBA32F): the output rounding plus fp32 arithmetic;
//   levelMax / 128: the 1/8-level's error. The bright/down passes are exact
//            partitions in fp32 (negligible); the error is the sampler's
//            8-bit sub-texel quantisation (llvmpipe): each linear tap pair of
//            the blur (default sampling "linear") and the final bilinear
//            upsample read a fraction off by <= 1/512 per axis, i.e. an error
//            <= levelMax / 512 per blur pass and <= 2 * levelMax / 512 for the
//            2D upsample: 4/512 = 1/128 in all.
// Firefly bound (Karis): a single grey pixel of any value v >= threshold on
// black gives its half-resolution texel (b/(1+L)) / (3 + 1/(1+L)) < 1/3 (b <=
// v = L), the box downs and the blur keep the sum (away from the borders) and
// the upsample spreads each 1/8 texel over 64 pixels with total weight 64, so
// the energy added to the image is < intensity * 4 * 1/3 per channel
// (asserted with 5% margin); without the weights it would be ~intensity * v.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "postfx/chain.hpp"
#include "postfx/support/test_images.hpp"
#include "reference/reference_bloom.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

class BloomTest : public ::testing::TestWithParam<std::string> {
 protected:
  TestBackend& backend() { return sharedBackend(GetParam()); }
};

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

PixelsD constant(uint32_t w, uint32_t h, double v) {
  PixelsD p{w, h, std::vector<double>(size_t(w) * h * 4, v)};
  for (size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] = 1.0;
  return p;
}

// Checks every value against the reference; returns the worst error over the bound.
double expectMatchesReference(const Image& gpu, const PixelsD& view, const reference::BloomParams& p,
                              const std::string& what) {
  const PixelsD out = decode(gpu);
  const PixelsD ref = reference::bloom(view, p);
  EXPECT_EQ(out.rgba.size(), ref.rgba.size()) << what;
  if (out.rgba.size() != ref.rgba.size()) return 0;
  const PixelsD level = reference::bloomLevel(view, p);
  double levelMax = 0;
  for (double v : level.rgba) levelMax = std::max(levelMax, v);
  const PixelsD expected = decode(encode(ref, gpu.format));
  double worst = 0, worstAbs = 0, worstUlp = 0;
  for (size_t i = 0; i < out.rgba.size(); ++i) {
    const double a = out.rgba[i], e = expected.rgba[i];
    if (!std::isfinite(a)) {
      ADD_FAILURE() << what << ": non-finite output at value " << i;
      continue;
    }
    const double err = std::fabs(a - e);
    const double outBound = gpu.format == Format::RGBA16F ? 2.0 * halfUlp(e) : 2e-5 * std::max(1.0, std::fabs(e));
    const double bound = outBound + p.intensity * levelMax / 128.0;
    worst = std::max(worst, err / bound);
    worstAbs = std::max(worstAbs, err);
    worstUlp = std::max(worstUlp, err / halfUlp(e));
    EXPECT_LE(err, bound) << what << ": value " << i << ": " << a << " vs " << e;
  }
  std::cout << "  [bloom] " << what << " " << toString(gpu.format) << ": max abs " << worstAbs << ", max fp16 ulp "
            << worstUlp << ", worst/bound " << worst << " (level max " << levelMax << ")\n";
  return worst;
}

TEST_P(BloomTest, MatchesReference) {
  DebugMessageGuard guard(backend());
  const reference::BloomParams p;
  const struct {
    const char* id;
    PixelsD pixels;
  } images[] = {{"photo", support::photoLike(160, 96, 6.0)}, {"hdr_ramp", support::hdrRamp(128, 40)}};
  for (const auto& img : images)
    for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
      const Image in = encode(img.pixels, f);
      const Image gpu = runChain(backend().device(), testRegistry(), in, {{"bloom", {}}});
      ASSERT_FALSE(gpu.bytes.empty());
      expectMatchesReference(gpu, decode(in), p, img.id);
    }
}

TEST_P(BloomTest, DiscreteSamplingAndKnee) {
  DebugMessageGuard guard(backend());
  reference::BloomParams p;
  p.threshold = 2.0, p.knee = 0.0, p.intensity = 0.5, p.sigma = 1.5;
  const Image in = encode(support::photoLike(128, 72, 6.0), Format::RGBA32F);
  const Image gpu = runChain(backend().device(), testRegistry(), in,
                             {{"bloom", {{"threshold", 2.0}, {"knee", 0.0}, {"intensity", 0.5}, {"sigma", 1.5},
                                         {"sampling", std::string("discrete")}}}});
  ASSERT_FALSE(gpu.bytes.empty());
  expectMatchesReference(gpu, decode(in), p, "photo hard threshold discrete");
}

// One firefly on black: finite, and the added energy bounded by the Karis weights.
TEST_P(BloomTest, FireflyEnergyIsBounded) {
  DebugMessageGuard guard(backend());
  const reference::BloomParams p;
  for (double v : {1e4, 65504.0}) {
    PixelsD px = constant(64, 64, 0.0);
    for (int k = 0; k < 3; ++k) px.at(32, 32)[k] = v;
    const Image in = encode(px, Format::RGBA16F);
    const Image gpu = runChain(backend().device(), testRegistry(), in, {{"bloom", {}}}, Format::RGBA32F);
    ASSERT_FALSE(gpu.bytes.empty());
    const PixelsD out = decode(gpu);
    double added[3] = {0, 0, 0};
    for (uint32_t y = 0; y < 64; ++y)
      for (uint32_t x = 0; x < 64; ++x)
        for (int k = 0; k < 3; ++k) {
          const double a = out.at(x, y)[k];
          ASSERT_TRUE(std::isfinite(a)) << v << " at " << x << "," << y;
          if (x != 32 || y != 32) added[k] += a;
        }
    const double bound = p.intensity * 4.0 / 3.0 * 1.05;
    std::cout << "  [bloom] firefly " << v << ": added energy " << added[0] << " " << added[1] << " " << added[2]
              << " (bound " << bound << ")\n";
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(added[k], bound) << v;
      EXPECT_GT(added[k], 0.5 * p.intensity) << v << ": the firefly still blooms";
    }
  }
}

// NaN and +Inf pixels: output finite; the NaN pixel becomes 0 (rgb and alpha)
// and changes nothing else; the +Inf pixel acts as a 65504 pixel, its bloom
// confined to the blur's reach (bright 2 + down 8 + blur radius 6 at 1/8 = 48
// + upsample 8 pixels: 72 is safe).
TEST_P(BloomTest, NonFinitePixelsAreContained) {
  DebugMessageGuard guard(backend());
  const PixelsD clean = constant(256, 128, 0.5);
  PixelsD dirty = clean;
  for (int k = 0; k < 4; ++k) dirty.at(20, 64)[k] = kNaN;
  for (int k = 0; k < 3; ++k) dirty.at(200, 64)[k] = kInf;
  for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
    const Image a = runChain(backend().device(), testRegistry(), encode(clean, f), {{"bloom", {}}});
    const Image b = runChain(backend().device(), testRegistry(), encode(dirty, f), {{"bloom", {}}});
    ASSERT_FALSE(a.bytes.empty());
    ASSERT_FALSE(b.bytes.empty());
    const PixelsD pa = decode(a), pb = decode(b);
    size_t changed = 0;
    for (uint32_t y = 0; y < 128; ++y)
      for (uint32_t x = 0; x < 256; ++x) {
        for (int k = 0; k < 4; ++k) ASSERT_TRUE(std::isfinite(pb.at(x, y)[k])) << x << "," << y;
        const bool near = std::abs(int(x) - 200) <= 72 && std::abs(int(y) - 64) <= 72;
        bool differs = false;
        for (int k = 0; k < 4; ++k) differs |= pa.at(x, y)[k] != pb.at(x, y)[k];
        if (x == 20 && y == 64) {
          for (int k = 0; k < 4; ++k) EXPECT_EQ(pb.at(x, y)[k], 0.0) << "NaN -> 0, channel " << k;
        } else if (!near) {
          EXPECT_FALSE(differs) << "spread to " << x << "," << y;
        }
        changed += differs;
      }
    EXPECT_EQ(pb.at(200, 64)[0], 65504.0) << "+Inf -> 65504";
    std::cout << "  [bloom] NaN/Inf " << toString(f) << ": " << changed << " pixels changed\n";
    expectMatchesReference(b, decode(encode(dirty, f)), reference::BloomParams{}, "nan_inf");
  }
}

TEST_P(BloomTest, TinyAndOddSizes) {
  DebugMessageGuard guard(backend());
  for (auto [w, h] : {std::pair{1u, 1u}, std::pair{2u, 1u}, std::pair{3u, 517u}}) {
    const PixelsD px = w == 3 ? support::hdrRamp(w, h) : constant(w, h, 4.0);
    const Image in = encode(px, Format::RGBA16F);
    const Image gpu = runChain(backend().device(), testRegistry(), in, {{"bloom", {}}});
    ASSERT_FALSE(gpu.bytes.empty());
    EXPECT_EQ(gpu.width, w);
    EXPECT_EQ(gpu.height, h);
    std::ostringstream id;
    id << w << "x" << h;
    expectMatchesReference(gpu, decode(in), reference::BloomParams{}, id.str());
  }
}

TEST_P(BloomTest, IntensityZeroIsCulled) {
  DebugMessageGuard guard(backend());
  Chain chain(backend().device(), testRegistry());
  ASSERT_TRUE(chain.insert("bloom", {{"intensity", 0.0}}).ok());
  auto plan = chain.plan({64, 48, Format::RGBA16F});
  ASSERT_TRUE(plan.ok()) << plan.error().describe();
  EXPECT_TRUE(plan->passes.empty()) << plan->describe();
  const Image in = encode(support::photoLike(64, 48, 6.0), Format::RGBA16F);
  const Image gpu = runChain(backend().device(), testRegistry(), in, {{"bloom", {{"intensity", 0.0}}}});
  EXPECT_EQ(gpu.bytes, in.bytes);
}

INSTANTIATE_TEST_SUITE_P(Backends, BloomTest, ::testing::ValuesIn(backendNames()), backendName);

// GL (both shader paths) against Vulkan on the photo case, RGBA16F. Linear
// fp16 sampling may differ by 1 fp16 ulp between the drivers' paths
// (TOOLCHAIN.md); the differing pixels are counted and bounded.
TEST(CrossBackendBloom, GlMatchesVulkanPhoto) {
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  const Image in = encode(support::photoLike(160, 96, 6.0), Format::RGBA16F);
  const Image a = runChain(vk.device(), testRegistry(), in, {{"bloom", {}}});
  ASSERT_FALSE(a.bytes.empty());
  for (const std::string gl : {"glspirv", "glglsl"}) {
    TestBackend& other = sharedBackend(gl);
    DebugMessageGuard glGuard(other);
    const Image b = runChain(other.device(), testRegistry(), in, {{"bloom", {}}});
    const Difference d = compare(b, a);
    std::cout << "  [cross] bloom " << gl << " photo RGBA16F: " << describe(d) << " (vs vulkan)\n";
    EXPECT_EQ(d.nonFinite, 0u);
    EXPECT_LE(d.maxUlpHalf, 1.0);
    EXPECT_LE(d.differingPixels, d.pixels / 100) << "at most 1% of pixels differ";
  }
}

}  // namespace
}  // namespace postfx::testing
