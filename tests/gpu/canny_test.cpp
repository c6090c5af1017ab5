// canny on every backend against the double-precision reference
// (reference_canny.cpp), the hard cases of catalogue §3.2, the hysteresis
// run counts, and GL (both shader paths) vs Vulkan.
//
// Tolerance. The output is binary, so the comparison is per pixel: equal, or
// explained. The GPU's magnitudes carry fp32 error — pre-blur ≤ ~1e-6
// relative, Sobel ≤ 1.2e-5 absolute on [0, 1] luminance (edges_test
// measures both) — so a decision whose reference gap (CannyResult::margin:
// magnitude vs its neighbours along the gradient, vs the thresholds, |Gy| vs
// the sector boundaries) is below kMargin = 1e-4 (8× that) may go either
// way (a pixel whose magnitude is below low - kMargin cannot become an edge
// whatever it decides, so it is never fragile); so may everything
// hysteresis connects to such a pixel. A mismatch anywhere else fails.
// With linear (tap-pair) pre-blur sampling the sampler's 8-bit sub-texel
// offsets move each blurred value by up to ~1.1e-3 (blur_test measures it),
// and Sobel sums 8 of them: kMargin becomes kLinearMargin = 1e-2. The run count must equal what the reference's
// breadth-first search predicts whenever no pixel mismatched.
// Cap on the excused: the mismatched pixels (all explained) may be at most
// max(8, 15 % of the reference's edge pixels). Measured worst: 74 of 652
// (11 %, the photo at σ 0 with the L1 norm, whose 8-bit stripes give exact
// magnitude ties along whole edges, each side of a tie taking the other
// pixel); 4 on the diagonal line, 2 with linear taps, 0 elsewhere. A bias in
// a threshold or the suppression would flip far more and fails here even
// where every flip touches a fragile pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "postfx/support/test_images.hpp"
#include "reference/reference_canny.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

using tolerance::kCannyMargin;
constexpr double kMargin = kCannyMargin;
constexpr double kLinearMargin = tolerance::kCannyLinearMargin;

struct CannyRun {
  Image output;
  IterationReport report;
};

// One canny application: RGBA8 in, RGBA8 out, and the hysteresis report.
CannyRun runCanny(Device& device, const Image& input, const ParamOverrides& params) {
  CannyRun r;
  Chain chain(device, testRegistry());
  auto h = chain.insert("canny", params);
  EXPECT_TRUE(h.ok()) << h.error().describe();
  if (!h.ok()) return r;
  auto tex = device.createTexture({input.width, input.height, input.format});
  EXPECT_TRUE(tex.ok());
  EXPECT_TRUE(device.upload(*tex, input.bytes).ok());
  auto out = chain.apply({*tex});
  EXPECT_TRUE(out.ok()) << out.error().describe();
  if (out.ok()) {
    r.output = Image(input.width, input.height, input.format);
    EXPECT_TRUE(device.download(*out, r.output.bytes).ok());
    EXPECT_EQ(chain.lastIterations().size(), 1u);
    if (!chain.lastIterations().empty()) r.report = chain.lastIterations()[0];
  }
  device.destroyTexture(*tex);
  return r;
}

// Pixels where a mismatch is explained: margin below kMargin, and the
// 8-connected components of {reference state != 0} ∪ those pixels that
// contain one.
std::vector<uint8_t> explained(const reference::CannyResult& ref, double low, double margin) {
  const int w = int(ref.width), h = int(ref.height);
  const size_t n = ref.state.size();
  std::vector<uint8_t> fragile(n, 0), in(n, 0), out(n, 0);
  for (size_t i = 0; i < n; ++i) {
    fragile[i] = ref.margin[i] < margin && ref.magnitude[i] > low - margin;
    in[i] = fragile[i] || ref.state[i] != 0;
  }
  std::vector<int> label(n, -1);
  std::vector<size_t> stack, members;
  for (size_t s = 0; s < n; ++s) {
    if (!in[s] || label[s] >= 0) continue;
    members.clear();
    stack.assign(1, s);
    label[s] = int(s);
    bool touches = false;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      members.push_back(i);
      touches = touches || fragile[i];
      const int x = int(i % size_t(w)), y = int(i / size_t(w));
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox) {
          const int qx = x + ox, qy = y + oy;
          if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
          const size_t q = size_t(qy) * size_t(w) + size_t(qx);
          if (in[q] && label[q] < 0) label[q] = int(s), stack.push_back(q);
        }
    }
    if (touches)
      for (size_t i : members) out[i] = 1;
  }
  return out;
}

struct Comparison {
  size_t mismatched = 0;    // GPU edge != reference edge
  size_t unexplained = 0;   // of those, outside explained()
  size_t fragile = 0;       // pixels with margin < kMargin
  size_t edges = 0;         // reference edge pixels
  bool outputWellFormed = true;  // every pixel (0,0,0,255) or (255,255,255,255)
};

Comparison compare(const Image& gpu, const reference::CannyResult& ref, double low, double margin) {
  Comparison c;
  const std::vector<uint8_t> ok = explained(ref, low, margin);
  for (size_t i = 0; i < ref.edge.size(); ++i) {
    const uint8_t* px = &gpu.bytes[i * 4];
    const bool edge = px[0] == 255;
    c.outputWellFormed = c.outputWellFormed && (px[0] == 0 || px[0] == 255) && px[1] == px[0] && px[2] == px[0] && px[3] == 255;
    c.edges += ref.edge[i];
    c.fragile += ref.margin[i] < margin && ref.magnitude[i] > low - margin;
    if (edge != bool(ref.edge[i])) {
      ++c.mismatched;
      c.unexplained += !ok[i];
    }
  }
  return c;
}

reference::CannyParams refParams(const ParamOverrides& params) {
  reference::CannyParams p;
  for (const auto& [name, value] : params) {
    if (name == "sigma") p.sigma = std::get<double>(value);
    if (name == "low_threshold") p.low = std::get<double>(value);
    if (name == "high_threshold") p.high = std::get<double>(value);
    if (name == "norm") p.norm = std::get<std::string>(value);
    if (name == "quality") p.quality = std::get<std::string>(value);
    if (name == "max_iterations") p.maxIterations = uint32_t(std::get<int64_t>(value));
  }
  return p;
}
uint32_t checkEveryOf(const ParamOverrides& params) {
  for (const auto& [name, value] : params)
    if (name == "check_every") return uint32_t(std::get<int64_t>(value));
  return 8;
}

class CannyTest : public BackendTest {
 protected:
  // Runs canny on `pixels` (as RGBA8), compares with the reference, prints
  // and checks; returns the GPU run.
  CannyRun check(const std::string& what, const PixelsD& pixels, const ParamOverrides& params) {
    const Image input = encode(pixels, Format::RGBA8_UNORM);
    const reference::CannyParams rp = refParams(params);
    const reference::CannyResult ref = reference::canny(decode(input), rp);
    CannyRun run = runCanny(device(), input, params);
    if (run.output.bytes.empty()) return run;
    bool linear = false;
    for (const auto& [name, value] : params) linear = linear || (name == "sampling" && std::get<std::string>(value) == "linear");
    const double margin = linear ? kLinearMargin : kMargin;
    const Comparison c = compare(run.output, ref, rp.low, margin);
    const uint32_t expected = reference::expectedRuns(ref.runsNeeded, checkEveryOf(params), rp.maxIterations);
    std::cout << "  " << what << " " << input.width << "x" << input.height << ": " << c.edges
              << " reference edge px, mismatched " << c.mismatched << " (unexplained " << c.unexplained
              << ", fragile px " << c.fragile << "); hysteresis " << run.report.iterations << " run(s)"
              << (run.report.converged ? " converged" : " not converged") << ", reference needs " << ref.runsNeeded
              << " changing run(s) → expects " << expected << "\n";
    EXPECT_TRUE(c.outputWellFormed) << what << ": output is not a binary (0 or 1, alpha 1) map";
    EXPECT_EQ(c.unexplained, 0u) << what << ": mismatches where no decision was within " << margin;
    EXPECT_LE(double(c.mismatched), std::max(double(tolerance::kCannyExcusedMin), tolerance::kCannyExcusedShare * double(c.edges))) << what << ": too many excused mismatches";
    if (c.mismatched == 0) {
      EXPECT_EQ(run.report.iterations, expected) << what;
      EXPECT_EQ(run.report.converged, ref.runsNeeded < rp.maxIterations && checkEveryOf(params) > 0) << what;
    }
    return run;
  }

};


size_t edgeCount(const Image& img) {
  size_t n = 0;
  for (size_t i = 0; i < img.pixelCount(); ++i) n += img.bytes[i * 4] == 255;
  return n;
}
bool edgeAt(const Image& img, uint32_t x, uint32_t y) { return img.bytes[(size_t(y) * img.width + x) * 4] == 255; }

// A w×h image of grey `base` with `f(x, y)` added (clamped to [0, 1]).
template <typename F>
PixelsD synthetic(uint32_t w, uint32_t h, double base, F f) {
  PixelsD p{w, h, std::vector<double>(size_t(w) * h * 4)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* px = p.at(x, y);
      px[0] = px[1] = px[2] = std::clamp(base + f(x, y), 0.0, 1.0);
      px[3] = 1.0;
    }
  return p;
}

TEST_P(CannyTest, MatchesReferenceOnGeneratedImages) {
  const ParamOverrides defaults;
  check("photo-like, defaults", support::photoLike(192, 128), defaults);
  check("noise, defaults", support::noise(64, 48, 3), defaults);
  check("gradient, defaults", support::gradient(96, 64), defaults);
  check("photo-like, sigma 0, l1", support::photoLike(160, 96), {{"sigma", 0.0}, {"norm", std::string("l1")}});
  check("photo-like, sigma 2 4sigma, linear taps", support::photoLike(160, 96),
        {{"sigma", 2.0}, {"quality", std::string("4sigma")}, {"sampling", std::string("linear")}});
  check("noise, check every run", support::noise(64, 48, 4), {{"check_every", int64_t(1)}});
}

TEST_P(CannyTest, ConstantImageHasNoEdgesEvenWithZeroThresholds) {
  for (const double high : {0.2, 0.0}) {
    const CannyRun r = check("constant 0.6, high " + std::to_string(high), synthetic(40, 30, 0.6, [](auto, auto) { return 0.0; }),
                             {{"low_threshold", 0.0}, {"high_threshold", high}});
    EXPECT_EQ(edgeCount(r.output), 0u) << "a zero gradient is never an edge";
  }
}

TEST_P(CannyTest, AStepGivesAOnePixelWideEdge) {
  for (const double sigma : {0.0, 1.4}) {
    // Vertical step between columns 19 and 20, horizontal between rows 9 and 10.
    const CannyRun v = check("vertical step, sigma " + std::to_string(sigma),
                             synthetic(40, 24, 0.2, [](uint32_t x, uint32_t) { return x >= 20 ? 0.6 : 0.0; }),
                             {{"sigma", sigma}});
    for (uint32_t y = 0; y < 24; ++y) {
      uint32_t n = 0;
      for (uint32_t x = 0; x < 40; ++x) n += edgeAt(v.output, x, y);
      EXPECT_EQ(n, 1u) << "row " << y << " of a vertical step";
      EXPECT_TRUE(edgeAt(v.output, 19, y)) << "the tie between columns 19 and 20 goes to 19 (p - d)";
    }
    const CannyRun h = check("horizontal step, sigma " + std::to_string(sigma),
                             synthetic(24, 40, 0.2, [](uint32_t, uint32_t y) { return y >= 10 ? 0.6 : 0.0; }),
                             {{"sigma", sigma}});
    for (uint32_t x = 0; x < 24; ++x) {
      uint32_t n = 0;
      for (uint32_t y = 0; y < 40; ++y) n += edgeAt(h.output, x, y);
      EXPECT_EQ(n, 1u) << "column " << x << " of a horizontal step";
    }
  }
}

TEST_P(CannyTest, AOnePixelLineGivesOnePixelWideEdges) {
  // A one-pixel bright line: Canny finds a step on each side of it, each one
  // pixel wide (columns 14 and 16 unblurred: the line's own column has
  // Gx = 0), and nothing wider anywhere — also for a diagonal line.
  const CannyRun v = check("vertical line, sigma 0", synthetic(32, 20, 0.1, [](uint32_t x, uint32_t) { return x == 15 ? 0.7 : 0.0; }),
                           {{"sigma", 0.0}});
  for (uint32_t y = 0; y < 20; ++y)
    for (uint32_t x = 0; x < 32; ++x)
      EXPECT_EQ(edgeAt(v.output, x, y), x == 14 || x == 16) << "(" << x << ", " << y << ")";
  for (const double sigma : {0.0, 1.0}) {
    const CannyRun d = check("diagonal line, sigma " + std::to_string(sigma),
                             synthetic(40, 40, 0.1, [](uint32_t x, uint32_t y) { return x == y ? 0.7 : 0.0; }),
                             {{"sigma", sigma}});
    size_t blocks = 0;
    for (uint32_t y = 0; y + 1 < 40; ++y)
      for (uint32_t x = 0; x + 1 < 40; ++x)
        blocks += edgeAt(d.output, x, y) && edgeAt(d.output, x + 1, y) && edgeAt(d.output, x, y + 1) &&
                  edgeAt(d.output, x + 1, y + 1);
    EXPECT_EQ(blocks, 0u) << "no 2x2 block of edge pixels: the edges are one pixel wide";
    EXPECT_GT(edgeCount(d.output), 40u) << "the diagonal line has edges";
  }
}

// A long horizontal step 0.3 → 0.3 + c(x): c = 0.5 (magnitude 2, strong)
// for x < 6, falling linearly to 0.08 (magnitude 0.32, weak: between low
// 0.2 and high 0.5) at x = 30 and 0.08 from there on. The ramp keeps the
// edge row connected (an abrupt drop would make a T-junction, whose corner
// pixel non-maximum suppression removes); hysteresis must walk the weak part,
// ~90 pixels, one pixel per run.
PixelsD longWeakStep(uint32_t w, uint32_t h) {
  return synthetic(w, h, 0.3, [h](uint32_t x, uint32_t y) {
    if (y < h / 2) return 0.0;
    return x < 6 ? 0.5 : x < 30 ? 0.5 - double(x - 6) * (0.42 / 24) : 0.08;
  });
}

TEST_P(CannyTest, HysteresisRunCountsFollowTheReference) {
  const PixelsD img = longWeakStep(120, 16);
  const CannyRun all = check("long weak step, check every run", img, {{"sigma", 0.0}, {"check_every", int64_t(1)}});
  EXPECT_TRUE(all.report.converged);
  EXPECT_GT(all.report.iterations, 80u) << "the weak part is ~90 pixels long";
  check("long weak step, check every 8", img, {{"sigma", 0.0}, {"check_every", int64_t(8)}});
  const CannyRun bounded = check("long weak step, bound 16", img, {{"sigma", 0.0}, {"max_iterations", int64_t(16)}});
  EXPECT_FALSE(bounded.report.converged);
  EXPECT_EQ(bounded.report.iterations, 16u);
  EXPECT_GT(bounded.report.changedLast, 0u);
  check("long weak step, fixed 30 runs", img, {{"sigma", 0.0}, {"max_iterations", int64_t(30)}, {"check_every", int64_t(0)}});
}

TEST_P(CannyTest, TinyAndOddSizes) {
  for (const auto& [w, h] : {std::pair{1u, 1u}, std::pair{2u, 1u}, std::pair{3u, 517u}, std::pair{517u, 3u}}) {
    const CannyRun r = check("noise", support::noise(w, h, 9), {});
    EXPECT_FALSE(r.output.bytes.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, CannyTest, ::testing::ValuesIn(backendNames()), backendParamName);

TEST(CrossBackendCanny, GlMatchesVulkan) {
  const Image input = encode(support::photoLike(192, 128), Format::RGBA8_UNORM);
  Image vk, gl;
  IterationReport vkReport, glReport;
  {
    TestBackend& b = sharedBackend("vulkan");
    DebugMessageGuard guard(b);
    const CannyRun r = runCanny(b.device(), input, {});
    vk = r.output, vkReport = r.report;
  }
  for (const char* name : {"glspirv", "glglsl"}) {
    TestBackend& b = sharedBackend(name);
    DebugMessageGuard guard(b);
    const CannyRun r = runCanny(b.device(), input, {});
    size_t differ = 0;
    for (size_t i = 0; i < r.output.bytes.size(); ++i) differ += r.output.bytes[i] != vk.bytes[i];
    std::cout << "  " << name << " vs vulkan: " << differ << " differing bytes; runs " << r.report.iterations << " vs "
              << vkReport.iterations << "\n";
    EXPECT_EQ(differ, 0u) << name;
    EXPECT_EQ(r.report.iterations, vkReport.iterations) << name;
  }
}

}  // namespace
}  // namespace postfx::testing
