// The `bloom` built-in (catalogue §5) on every backend, against the double
// reference (tests/reference/reference_bloom.hpp), plus its hard cases, for
// every depth (`levels` 3..6: the blur at 1/8 .. 1/64) and every bright-pass
// variant (`bright_pass`: soft_knee, tonemap, alpha_mask).
//
// Bounds against the reference, per value, e the reference as the target
// stores it (tests/support/tolerances.hpp, the "bloom" row): the format's
// own bound — RGBA8 1 LSB (in codes), RGBA16F 2 fp16 ulps at |e|, RGBA32F
// rgba32fBound(e). Every intermediate (bright, the downs, both blur passes)
// is rgba32f, and llvmpipe filters rgba32f textures at full precision (the
// sampler's 8-bit sub-texel quantisation applies to 8-bit textures,
// blur_test.cpp: 6.6e-7 on fp32), so the linear taps and the bilinear up add
// only fp32 arithmetic. Measured (printed): RGBA8 1 LSB, RGBA16F 1 ulp,
// RGBA32F 0.004 of the bound. (Hardware that quantises float filtering too
// would need intensity × the deepest level's maximum × 4/512 on top: two
// blur passes of 1/512 and the 2D up of 2/512.)
// Firefly bound (Karis), every depth and variant: a single grey pixel of value
// v >= threshold + knee on black has b <= v = L (soft_knee: b = v - threshold;
// tonemap: b < 1; alpha_mask at alpha 1: b = v), so its half-resolution texel
// is (b/(1+L)) / (3 + 1/(1+L)) = b / (3L + 4) < 1/3. On a 64x64 image every
// level is an exact 2x2 partition, so the box downs keep the texel's share of
// the sum (each level texel stands for 4^level pixels) and the bilinear
// upsample spreads each texel with total weight 4^level; the clamp-to-edge
// blur multiplies the texel's weight by its column sums Gx, Gy (exactly 1 away
// from the borders or on a level 1 or 2 texels wide, < 1 where the kernel is
// cut by a border, > 1 only for texels within the radius of the border of a
// level >= 3 wide), so the energy added to the image is
//   E = intensity * 4 * b / (3L + 4) * Gx * Gy < intensity * 4/3 * Gx * Gy
// per channel (asserted with kBloomFireflyMargin, 5 %, for fp32 sums);
// without the weights it would be ~intensity * v.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "postfx/chain.hpp"
#include "postfx/plan.hpp"
#include "postfx/support/test_images.hpp"
#include "reference/reference_bloom.hpp"
#include "reference/reference_effects.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kAllLevels[] = {3, 4, 5, 6};
const char* const kBrightPasses[] = {"soft_knee", "tonemap", "alpha_mask"};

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

// An 8-bit-range scene whose glowing object writes its glow mask into alpha:
// photoLike (highlight 1, so nothing exceeds 1) with alpha 1 on a "lamp"
// rectangle, a horizontal ramp 0..1 on the bottom quarter, 0 elsewhere; with
// `outOfRange` a few alphas outside [0, 1] (2, -0.5) that saturate() clamps.
PixelsD maskedScene(uint32_t w, uint32_t h, bool outOfRange) {
  PixelsD p = support::photoLike(w, h, 1.0);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double a = 0.0;
      if (x >= w / 4 && x < w / 2 && y >= h / 4 && y < h / 2) a = 1.0;
      if (y >= 3 * h / 4) a = double(x) / double(w - 1);
      p.at(x, y)[3] = a;
    }
  if (outOfRange) {
    p.at(w - 10, 10)[3] = 2.0;
    p.at(w - 20, 10)[3] = -0.5;
  }
  return p;
}

std::string levelsName(int levels) { return std::to_string(levels); }

ParamOverrides overridesOf(const reference::BloomParams& p, const std::string& sampling = "linear") {
  return {{"threshold", p.threshold},
          {"knee", p.knee},
          {"intensity", p.intensity},
          {"sigma", p.sigma},
          {"quality", p.quality},
          {"levels", levelsName(p.levels)},
          {"bright_pass", p.brightPass},
          {"sampling", sampling}};
}

std::string describeParams(const reference::BloomParams& p) {
  std::ostringstream s;
  s << "levels " << p.levels << " " << p.brightPass;
  return s.str();
}

// Checks every value against the reference; returns the worst error over the bound.
double expectMatchesReference(const Image& gpu, const PixelsD& view, const reference::BloomParams& p,
                              const std::string& what) {
  const PixelsD out = decode(gpu);
  const PixelsD ref = reference::bloom(view, p);
  EXPECT_EQ(out.rgba.size(), ref.rgba.size()) << what;
  if (out.rgba.size() != ref.rgba.size()) return 0;
  const Image expectedImage = encode(ref, gpu.format);
  const PixelsD expected = decode(expectedImage);
  const bool eightBit = !isFloat(gpu.format);
  double worst = 0, worstAbs = 0, worstUlp = 0;
  size_t failures = 0;
  for (size_t i = 0; i < out.rgba.size(); ++i) {
    const double a = out.rgba[i], e = expected.rgba[i];
    if (!std::isfinite(a)) {
      if (failures++ < 5) ADD_FAILURE() << what << ": non-finite output at value " << i;
      continue;
    }
    const double err = std::fabs(a - e);
    // RGBA8 in codes; floats per value.
    const double over = eightBit ? std::fabs(double(gpu.bytes[i]) - double(expectedImage.bytes[i])) / tolerance::kRgba8Lsb
                        : gpu.format == Format::RGBA16F ? err / (tolerance::kRgba16fUlps * halfUlp(e))
                                                        : err / tolerance::rgba32fBound(e);
    worst = std::max(worst, over);
    worstAbs = std::max(worstAbs, err);
    worstUlp = std::max(worstUlp, err / halfUlp(e));
    if (over > 1.0 && failures++ < 5)
      ADD_FAILURE() << what << ": value " << i << " (pixel " << i / 4 % gpu.width << "," << i / 4 / gpu.width
                    << "): " << a << " vs " << e << ", " << over << " of the bound";
  }
  std::cout << "  [bloom] " << what << " " << toString(gpu.format) << ": max abs " << worstAbs << ", max fp16 ulp "
            << worstUlp << ", worst/bound " << worst << " (bound: "
            << (gpu.format == Format::RGBA16F ? "2 fp16 ulps" : gpu.format == Format::RGBA32F ? "2e-5 rel" : "1 LSB")
            << ")\n";
  return worst;
}

Image runBloom(TestBackend& backend, const Image& in, const reference::BloomParams& p,
               const std::string& sampling = "linear", std::optional<Format> outputFormat = std::nullopt) {
  return runChain(backend.device(), testRegistry(), in, {{"bloom", overridesOf(p, sampling)}}, outputFormat);
}

// The plan of bloom at `levels` on a w x h input: bright, down2..down<levels>,
// horizontal, vertical, combine, each level the previous halved with ceil and
// at least 1; the deeper downs culled as skipped.
void expectPlanFollowsTheRounding(TestBackend& backend, uint32_t w, uint32_t h, int levels) {
  Chain chain(backend.device(), testRegistry());
  ASSERT_TRUE(chain.insert("bloom", {{"levels", levelsName(levels)}}).ok());
  auto plan = chain.plan({w, h, Format::RGBA16F});
  ASSERT_TRUE(plan.ok()) << plan.error().describe();
  struct Expected {
    std::string label;
    uint32_t w, h;
  };
  std::vector<Expected> expected{{"bloom.bright", reference::bloomLevelSize(w, 1), reference::bloomLevelSize(h, 1)}};
  for (int l = 2; l <= levels; ++l)
    expected.push_back({"bloom.down" + std::to_string(l), reference::bloomLevelSize(w, l), reference::bloomLevelSize(h, l)});
  const uint32_t lw = reference::bloomLevelSize(w, levels), lh = reference::bloomLevelSize(h, levels);
  expected.push_back({"bloom.horizontal", lw, lh});
  expected.push_back({"bloom.vertical", lw, lh});
  expected.push_back({"bloom.combine", w, h});
  ASSERT_EQ(plan->passes.size(), expected.size()) << plan->describe();
  std::ostringstream sizes;
  for (size_t i = 0; i < expected.size(); ++i) {
    const PlanPass& pp = plan->passes[i];
    EXPECT_EQ(pp.label, expected[i].label) << plan->describe();
    EXPECT_EQ(pp.output.width, expected[i].w) << pp.label << " at " << w << "x" << h << " levels " << levels;
    EXPECT_EQ(pp.output.height, expected[i].h) << pp.label << " at " << w << "x" << h << " levels " << levels;
    if (i < size_t(levels)) sizes << (i ? " " : "") << pp.output.width << "x" << pp.output.height;
  }
  for (int l = levels + 1; l <= 6; ++l) {
    const std::string name = "bloom.down" + std::to_string(l);
    const bool culled = std::any_of(plan->culled.begin(), plan->culled.end(), [&](const PlanCulled& c) {
      return c.what == name && c.why.find("skipped") != std::string::npos;
    });
    EXPECT_TRUE(culled) << name << " should be skipped at levels " << levels << ":\n" << plan->describe();
  }
  std::cout << "  [bloom] plan " << w << "x" << h << " levels " << levels << ": " << sizes.str() << "\n";
}

// Which texel of level `level` (1 = bright) holds full-size pixel x of an axis n wide.
uint32_t levelTexel(uint32_t x, uint32_t n, int level) {
  for (int l = 0; l < level; ++l) {
    const uint32_t out = std::max(1u, (n + 1) / 2);
    uint32_t p = 0;
    while (p + 1 < out) {  // the block [first(p), last(p)) of resample.hlsl's partition holding x
      const uint32_t last = std::max(uint32_t(uint64_t(p) * n / out) + 1, std::min(uint32_t(uint64_t(p + 1) * n / out), n));
      if (x < last) break;
      ++p;
    }
    x = p, n = out;
  }
  return x;
}

// The full-size pixels [lo, hi] along one axis whose output can change when
// pixel x changes (finitely): its level texel t, the blur's texels within
// `radius` of t, and every pixel whose bilinear upsample touches one of them
// (both taps counted even at weight 0, and u widened by 1e-3 against the
// sampler's rounding).
void reach(uint32_t x, uint32_t n, int levels, int radius, int& lo, int& hi) {
  const int ln = int(reference::bloomLevelSize(n, levels));
  const int t = int(levelTexel(x, n, levels));
  const int a = std::max(0, t - radius), b = std::min(ln - 1, t + radius);
  lo = int(x), hi = int(x);
  for (int px = 0; px < int(n); ++px) {
    const double u = (px + 0.5) * ln / double(n) - 0.5;
    const int i0 = std::clamp(int(std::floor(u - 1e-3)), 0, ln - 1);
    const int i1 = std::clamp(int(std::floor(u + 1e-3)) + 1, 0, ln - 1);
    if (i1 >= a && i0 <= b) lo = std::min(lo, px), hi = std::max(hi, px);
  }
}

// The column sum of the clamp-to-edge blur at texel t of a level n wide: the
// total weight texel t has in the blurred level.
double clampedGain(int t, int n, const std::vector<double>& w) {
  const int r = int(w.size() / 2);
  double g = 0;
  for (int x = 0; x < n; ++x)
    for (int i = -r; i <= r; ++i)
      if (std::clamp(x + i, 0, n - 1) == t) g += w[size_t(i + r)];
  return g;
}

int blurRadius(const reference::BloomParams& p) {
  return int(reference::gaussianWeights({p.sigma, p.quality}).size() / 2);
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

// levels 3..6 (1/8 .. 1/64) on an HDR photo, both float formats.
TEST_P(BloomTest, EveryDepthMatchesReference) {
  DebugMessageGuard guard(backend());
  const PixelsD photo = support::photoLike(160, 96, 6.0);
  for (int levels : kAllLevels)
    for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
      reference::BloomParams p;
      p.levels = levels;
      const Image in = encode(photo, f);
      const Image gpu = runBloom(backend(), in, p);
      ASSERT_FALSE(gpu.bytes.empty());
      expectMatchesReference(gpu, decode(in), p, "photo " + describeParams(p));
    }
}

// The other bright-pass variants (soft_knee: the tests above): tonemap on the
// HDR photo and ramp, alpha_mask on the masked 8-bit-range scene (RGBA8 too:
// the point of the mask), at the default depth and the deepest.
TEST_P(BloomTest, BrightPassVariantsMatchReference) {
  DebugMessageGuard guard(backend());
  for (const char* variant : {"tonemap", "alpha_mask"})
    for (int levels : {3, 6}) {
      reference::BloomParams p;
      p.brightPass = variant;
      p.levels = levels;
      const bool mask = p.brightPass == "alpha_mask";
      if (mask) p.intensity = 1.0;  // an 8-bit scene: make the glow visible in 8-bit codes
      const std::vector<Format> formats = mask ? std::vector<Format>{Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F}
                                               : std::vector<Format>{Format::RGBA16F, Format::RGBA32F};
      for (Format f : formats) {
        const PixelsD pixels = mask ? maskedScene(160, 96, isFloat(f)) : support::photoLike(160, 96, 6.0);
        const Image in = encode(pixels, f);
        const Image gpu = runBloom(backend(), in, p);
        ASSERT_FALSE(gpu.bytes.empty());
        expectMatchesReference(gpu, decode(in), p, (mask ? "masked " : "photo ") + describeParams(p));
        if (!mask) {
          const Image ramp = encode(support::hdrRamp(128, 40), f);
          const Image g2 = runBloom(backend(), ramp, p);
          ASSERT_FALSE(g2.bytes.empty());
          expectMatchesReference(g2, decode(ramp), p, "hdr_ramp " + describeParams(p));
        }
      }
    }
}

// The tonemap variant's weight is finite for every sanitised input: a black
// image at threshold 0 (L = 0 = threshold, where e / L would be 0/0), values
// at and above the fp16 maximum, and a threshold above every value.
TEST_P(BloomTest, TonemapBrightPassIsFiniteEverywhere) {
  DebugMessageGuard guard(backend());
  PixelsD px = constant(40, 24, 0.0);
  for (uint32_t x = 20; x < 40; ++x)
    for (uint32_t y = 0; y < 24; ++y)
      for (int k = 0; k < 3; ++k) px.at(x, y)[k] = y < 8 ? 65504.0 : y < 16 ? 1e-6 * x : 3.0 + x;
  for (double threshold : {0.0, 1.0, 65504.0})
    for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
      reference::BloomParams p;
      p.brightPass = "tonemap";
      p.threshold = threshold;
      const Image in = encode(px, f);
      const Image gpu = runBloom(backend(), in, p);
      ASSERT_FALSE(gpu.bytes.empty());
      expectMatchesReference(gpu, decode(in), p, "tonemap threshold " + std::to_string(int(threshold)));
    }
}

TEST_P(BloomTest, DiscreteSamplingAndKnee) {
  DebugMessageGuard guard(backend());
  reference::BloomParams p;
  p.threshold = 2.0, p.knee = 0.0, p.intensity = 0.5, p.sigma = 1.5;
  const Image in = encode(support::photoLike(128, 72, 6.0), Format::RGBA32F);
  for (int levels : {3, 6}) {
    p.levels = levels;
    const Image gpu = runBloom(backend(), in, p, "discrete");
    ASSERT_FALSE(gpu.bytes.empty());
    expectMatchesReference(gpu, decode(in), p, "photo hard threshold discrete " + describeParams(p));
  }
}

// One firefly on black at every depth and bright-pass variant (1e4 and 65504
// with soft_knee, 65504 with the others): finite, the added energy equal to
// the reference's and within the Karis bound (header).
TEST_P(BloomTest, FireflyEnergyIsBounded) {
  DebugMessageGuard guard(backend());
  for (const char* variant : kBrightPasses)
    for (int levels : kAllLevels)
      for (double v : {1e4, 65504.0}) {
        if (v == 1e4 && std::string(variant) != "soft_knee") continue;
        reference::BloomParams p;
        p.levels = levels;
        p.brightPass = variant;
        PixelsD px = constant(64, 64, 0.0);
        for (int k = 0; k < 3; ++k) px.at(32, 32)[k] = v;
        const Image in = encode(px, Format::RGBA16F);
        const Image gpu = runBloom(backend(), in, p, "linear", Format::RGBA32F);
        ASSERT_FALSE(gpu.bytes.empty());
        const PixelsD out = decode(gpu);
        const PixelsD ref = reference::bloom(decode(in), p);
        double added[3] = {0, 0, 0}, expected[3] = {0, 0, 0};
        for (uint32_t y = 0; y < 64; ++y)
          for (uint32_t x = 0; x < 64; ++x)
            for (int k = 0; k < 3; ++k) {
              const double a = out.at(x, y)[k];
              ASSERT_TRUE(std::isfinite(a)) << v << " at " << x << "," << y;
              if (x != 32 || y != 32) added[k] += a, expected[k] += ref.at(x, y)[k];
            }
        const int n = int(reference::bloomLevelSize(64, levels));
        const int t = int(levelTexel(32, 64, levels));
        const double g = clampedGain(t, n, reference::gaussianWeights({p.sigma, p.quality}));
        const double bound = p.intensity * 4.0 / 3.0 * g * g * tolerance::kBloomFireflyMargin;
        std::cout << "  [bloom] firefly " << v << " " << describeParams(p) << ": added energy " << added[0] << " "
                  << added[1] << " " << added[2] << " (reference " << expected[0] << ", bound " << bound
                  << " with G = " << g << " at texel " << t << " of " << n << ")\n";
        for (int k = 0; k < 3; ++k) {
          EXPECT_LE(added[k], bound) << v << " " << describeParams(p);
          // The same energy as the reference: the sampler's sub-texel error
          // (<= 1/128 of the level's maximum per value, header) averages out
          // over the glow; 2% plus fp32 noise.
          EXPECT_NEAR(added[k], expected[k], tolerance::kBloomFireflyEnergyRelative * expected[k] + 1e-7) << v << " " << describeParams(p);
        }
      }
}

// The corner of an odd image: ceil halving makes the first column and row
// 1-pixel blocks at every level (97 -> 49: block 0 is [0, 1)). Without care a
// firefly at (0, 0) would have no Karis neighbours and never be averaged
// down while the upsample spreads its texel as if it covered ~57 pixels
// (measured before the fix: 5.4e4 added energy for v = 1e4). The bright pass
// counts a short block's missing texels as black (Karis weight 1) and the
// downs are area-weighted (down_padded), so the same bound as anywhere holds
// at (0, 0), (1, 1) and the centre.
TEST_P(BloomTest, FireflyInTheCornerOfAnOddImage) {
  DebugMessageGuard guard(backend());
  for (auto [x, y] : {std::pair{0u, 0u}, std::pair{1u, 1u}, std::pair{48u, 30u}})
    for (int levels : {3, 6}) {
      reference::BloomParams p;
      p.levels = levels;
      PixelsD px = constant(97, 61, 0.0);
      for (int k = 0; k < 3; ++k) px.at(x, y)[k] = 1e4;
      const Image in = encode(px, Format::RGBA16F);
      const Image gpu = runBloom(backend(), in, p, "linear", Format::RGBA32F);
      ASSERT_FALSE(gpu.bytes.empty());
      const PixelsD out = decode(gpu), ref = reference::bloom(decode(in), p);
      double added = 0, expected = 0;
      for (uint32_t j = 0; j < 61; ++j)
        for (uint32_t i = 0; i < 97; ++i) {
          ASSERT_TRUE(std::isfinite(out.at(i, j)[0])) << i << "," << j;
          if (i != x || j != y) added += out.at(i, j)[0], expected += ref.at(i, j)[0];
        }
      std::cout << "  [bloom] firefly 1e4 at " << x << "," << y << " of 97x61 " << describeParams(p) << ": added energy "
                << added << " (reference " << expected << "; Karis bound for 2x2 blocks " << p.intensity * 4 / 3 << ")\n";
      EXPECT_NEAR(added, expected, tolerance::kBloomFireflyEnergyRelative * expected + 1e-7) << x << "," << y << " " << describeParams(p);
      // Short blocks count their missing texels as black (bright) and 0
      // (the area-weighted downs), so the corner is bounded like the rest:
      // 4/3 · intensity times the clamp-to-edge blur's gains at the pixel's
      // level texel (> 1 at the border: the clamped taps pile onto it).
      const auto weights = reference::gaussianWeights({p.sigma, p.quality});
      const double gx = clampedGain(int(levelTexel(x, 97, levels)), int(reference::bloomLevelSize(97, levels)), weights);
      const double gy = clampedGain(int(levelTexel(y, 61, levels)), int(reference::bloomLevelSize(61, levels)), weights);
      const double bound = p.intensity * 4.0 / 3.0 * gx * gy * tolerance::kBloomFireflyMargin;
      std::cout << "    bound " << bound << " (gains " << gx << ", " << gy << ")\n";
      EXPECT_LT(added, bound) << x << "," << y << " " << describeParams(p);
    }
}

// NaN and +Inf pixels (separate images), at the default and the deepest
// level: output finite; the NaN pixel becomes 0 (rgb and alpha) and, below
// the threshold, changes no other pixel at all; the +Inf pixel acts as a
// 65504 pixel, its bloom confined to its reach (reach() above: level texel,
// blur radius (+1 for linear tap pairs), bilinear upsample), and matches the
// reference. At 1/64 of 256x128 (4x2 texels) the default blur reaches every
// pixel, so the deepest level is also run with sigma 0.3 (radius 1, discrete),
// which leaves a third of the image out of reach.
TEST_P(BloomTest, NonFinitePixelsAreContained) {
  DebugMessageGuard guard(backend());
  const PixelsD clean = constant(256, 128, 0.5);
  PixelsD withNaN = clean, withInf = clean;
  for (int k = 0; k < 4; ++k) withNaN.at(20, 64)[k] = kNaN;
  for (int k = 0; k < 3; ++k) withInf.at(200, 64)[k] = kInf;
  const struct {
    int levels;
    double sigma;
    const char* sampling;
  } configs[] = {{3, 2.0, "linear"}, {6, 2.0, "linear"}, {6, 0.3, "discrete"}};
  for (const auto& c : configs)
    for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
      reference::BloomParams p;
      p.levels = c.levels;
      p.sigma = c.sigma;
      const std::string sampling = c.sampling;
      const Image a = runBloom(backend(), encode(clean, f), p, sampling);
      const Image bn = runBloom(backend(), encode(withNaN, f), p, sampling);
      const Image bi = runBloom(backend(), encode(withInf, f), p, sampling);
      ASSERT_FALSE(a.bytes.empty());
      ASSERT_FALSE(bn.bytes.empty());
      ASSERT_FALSE(bi.bytes.empty());
      const PixelsD pa = decode(a), pn = decode(bn), pi = decode(bi);
      const int radius = blurRadius(p) + (sampling == "linear" ? 1 : 0);
      int xlo, xhi, ylo, yhi;
      reach(200, 256, p.levels, radius, xlo, xhi);
      reach(64, 128, p.levels, radius, ylo, yhi);
      size_t changedNaN = 0, changedInf = 0, outside = 0;
      int seenLo = 200, seenHi = 200;
      for (uint32_t y = 0; y < 128; ++y)
        for (uint32_t x = 0; x < 256; ++x) {
          bool dn = false, di = false;
          for (int k = 0; k < 4; ++k) {
            ASSERT_TRUE(std::isfinite(pn.at(x, y)[k])) << x << "," << y;
            ASSERT_TRUE(std::isfinite(pi.at(x, y)[k])) << x << "," << y;
            dn |= pa.at(x, y)[k] != pn.at(x, y)[k];
            di |= pa.at(x, y)[k] != pi.at(x, y)[k];
          }
          if (x == 20 && y == 64) {
            for (int k = 0; k < 4; ++k) EXPECT_EQ(pn.at(x, y)[k], 0.0) << "NaN -> 0, channel " << k;
          } else {
            EXPECT_FALSE(dn) << "NaN spread to " << x << "," << y << " at levels " << p.levels;
          }
          const bool near = int(x) >= xlo && int(x) <= xhi && int(y) >= ylo && int(y) <= yhi;
          if (!near) {
            ++outside;
            EXPECT_FALSE(di) << "+Inf spread to " << x << "," << y << " at levels " << p.levels;
          }
          if (di) seenLo = std::min(seenLo, int(x)), seenHi = std::max(seenHi, int(x));
          changedNaN += dn, changedInf += di;
        }
      EXPECT_EQ(pi.at(200, 64)[0], 65504.0) << "+Inf -> 65504";
      const std::string id = describeParams(p) + " sigma " + std::to_string(p.sigma).substr(0, 3) + " " + sampling;
      std::cout << "  [bloom] NaN/Inf " << toString(f) << " " << id << ": NaN changed " << changedNaN
                << " pixel(s), +Inf changed " << changedInf << " pixels (x " << seenLo << ".." << seenHi
                << "), reach x " << xlo << ".." << xhi << " y " << ylo << ".." << yhi << " (" << outside
                << " pixels outside, checked unchanged)\n";
      expectMatchesReference(bi, decode(encode(withInf, f)), p, "inf " + id);
      expectMatchesReference(bn, decode(encode(withNaN, f)), p, "nan " + id);
    }
}

// 1x1, 2x1, 3x517 and 97x61 through every depth: the plan's sizes follow the
// ceil rounding, the output is finite and matches the reference.
TEST_P(BloomTest, TinyAndOddSizesAtEveryDepth) {
  DebugMessageGuard guard(backend());
  for (auto [w, h] : {std::pair{1u, 1u}, std::pair{2u, 1u}, std::pair{3u, 517u}, std::pair{97u, 61u}}) {
    const PixelsD px = w == 3 ? support::hdrRamp(w, h) : w == 97 ? support::photoLike(w, h, 6.0) : constant(w, h, 4.0);
    const Image in = encode(px, Format::RGBA16F);
    for (int levels : kAllLevels) {
      expectPlanFollowsTheRounding(backend(), w, h, levels);
      reference::BloomParams p;
      p.levels = levels;
      const Image gpu = runBloom(backend(), in, p);
      ASSERT_FALSE(gpu.bytes.empty());
      EXPECT_EQ(gpu.width, w);
      EXPECT_EQ(gpu.height, h);
      std::ostringstream id;
      id << w << "x" << h << " " << describeParams(p);
      expectMatchesReference(gpu, decode(in), p, id.str());
    }
  }
}

// The odd-size photo set (451x300, 600x400, 97x61, 3x517: short blocks on both
// axes at every level, levels 1 texel wide) in RGBA8 (highlight 1, threshold
// 0.5 so the sky's glow and the saturated patches bloom) and RGBA16F / RGBA32F
// (HDR highlight 6, default threshold), at depths 3 and 6, both samplings,
// every value against the reference within the bound stated at the top.
TEST_P(BloomTest, OddPhotoSetMatchesReference) {
  DebugMessageGuard guard(backend());
  for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F}) {
    double worst = 0;
    for (const support::NamedImage& img : support::photoSet(isFloat(f) ? 6.0 : 1.0))
      for (int levels : {3, 6})
        for (const char* sampling : {"discrete", "linear"}) {
          reference::BloomParams p;
          p.levels = levels;
          if (!isFloat(f)) p.threshold = 0.5, p.intensity = 0.5;
          const Image in = encode(img.pixels, f);
          const Image gpu = runBloom(backend(), in, p, sampling);
          ASSERT_FALSE(gpu.bytes.empty());
          worst = std::max(worst, expectMatchesReference(gpu, decode(in), p, img.id + " " + describeParams(p) + " " + sampling));
        }
    std::cout << "  [bloom odd photos] " << toString(f) << ": worst/bound " << worst << "\n";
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

// GL (both shader paths) against Vulkan, RGBA16F and RGBA32F: the default,
// the deepest level and the other two bright-pass variants. Bound: 0
// differing pixels in both formats (docs/testing.md's GL-vs-Vulkan row;
// measured since combine samples at SV_Position;
// resample_cross_backend_test.cpp says why).
TEST(CrossBackendBloom, GlMatchesVulkanPhoto) {
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  const struct {
    const char* id;
    int levels;
    const char* brightPass;
  } configs[] = {{"default", 3, "soft_knee"}, {"levels_4", 4, "soft_knee"}, {"levels_6", 6, "soft_knee"},
                 {"tonemap", 3, "tonemap"}, {"alpha_mask", 3, "alpha_mask"}};
  for (const auto& c : configs)
    for (Format f : {Format::RGBA16F, Format::RGBA32F}) {
      reference::BloomParams p;
      p.levels = c.levels;
      p.brightPass = c.brightPass;
      const bool mask = p.brightPass == "alpha_mask";
      const Image in = encode(mask ? maskedScene(160, 96, true) : support::photoLike(160, 96, 6.0), f);
      const Image a = runBloom(vk, in, p);
      ASSERT_FALSE(a.bytes.empty());
      for (const std::string gl : {"glspirv", "glglsl"}) {
        TestBackend& other = sharedBackend(gl);
        DebugMessageGuard glGuard(other);
        const Image b = runBloom(other, in, p);
        const Difference d = compare(b, a);
        std::cout << "  [cross] bloom " << c.id << " " << gl << " " << (mask ? "masked " : "photo ") << toString(f)
                  << ": " << describe(d) << " (vs vulkan; bound 1 fp16 ulp)\n";
        EXPECT_EQ(d.nonFinite, 0u) << c.id;
        // Since combine samples at SV_Position (not TEXCOORD0), measured 0.
        EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels)
            << c.id << ": the backends must be identical";
      }
    }
}

}  // namespace
}  // namespace postfx::testing
