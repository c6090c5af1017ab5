// edges_color_difference and sobel on every backend against the
// double-precision references (reference_edges.cpp), the hard cases of
// catalogue §3.2, and GL (both shader paths) vs Vulkan. Prints the error
// measured for every case.
//
// Tolerances. The GPU computes in fp32 from the values it reads; the bounds
// below are on that computation, per pixel, before the target's write:
// - edges_color_difference: 12 absolute differences summed, times gain: no
//   cancellation between terms, but each difference cancels its operands, so
//   the bound is relative to S = gain·Σ(|c| + |n|) over the 12 terms:
//   16·2⁻²⁴·S (1 rounding per operation, inputs read to within 1 fp32 ulp).
// - sobel: Y (3 products, 2 sums, the Rec. 709 constants rounded to fp32, the
//   read) is within 6·2⁻²⁴·Y; Gx sums six |w|·Y terms (5 more roundings), so
//   |δGx| <= 11·2⁻²⁴·sx with sx = Σ|w_k·Y_k| (the reference returns it); we
//   allow εx = 16·2⁻²⁴·sx (εy likewise). Magnitude: εx + εy + 4·2⁻²⁴·m. All
//   times gain. Direction: |δθ| <= (εx + εy)/|G| + the driver's atan2 error
//   (kAtan2Error, Mesa's polynomial: measured below it), over 2π, compared on
//   the circle (θ' = 0 and 1 are the same angle, θ = ±π); unbounded where the
//   reference gradient is 0 or tiny against εx + εy.
// Then the write: RGBA8 1 LSB against the rounded reference (the fp32 bounds
// are < 1e-4 LSB, so only values within that of a rounding boundary move; an
// angle may add its bound, in LSB); RGBA16F the bound plus 1 fp16 ulp
// (llvmpipe writes fp16 toward zero); RGBA32F the bound plus 2⁻²⁴ relative.
// Measured on llvmpipe/lavapipe, all three backends alike (printed, "worst
// ..."): RGBA8 <= 1 LSB everywhere (0 for sobel l2 magnitude; the 1s are
// ties such as gain 3.5 on codes); RGBA16F <= 1 fp16 ulp at the result plus
// the fp32 cancellation (<= 0.998 of the bound; 1.4 ulp / 4.2 ulp at small
// Gy, Gx·3 values); RGBA32F <= 0.14 of the bound (1.2e-5 abs on values near
// 100, 2.6e-6 for sobel); atan2 1.5e-5 rad. Every pixel whose reference
// gradient is exactly 0 is exactly 0 on the GPU too (checked, bound 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>
#include <tuple>

#include "gpu/effect_cases.hpp"
#include "postfx/support/test_images.hpp"
#include "reference/reference_edges.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

const double kEps = std::ldexp(1.0, -24);
// Mesa lowers atan2 to a polynomial (nir_atan2): measured 1.5e-5 rad worst
// (DirectionAngleError prints it); the allowance has ~6x headroom.
constexpr double kAtan2Error = 1e-4;


std::vector<Format> formats() { return {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F}; }

// --- Per-pixel comparison with per-pixel bounds ------------------------------

// Absolute bound on the fp32 computation of (pixel, channel), before the write.
using Bound = std::function<double(size_t pixel, int channel)>;

struct Measured {
  double maxAbs = 0.0;    // shader-view units
  double maxLsb = 0.0;    // RGBA8: codes
  double maxUlp = 0.0;    // RGBA16F: fp16 ulps at the reference's magnitude
  double maxRatio = 0.0;  // error / allowed
  size_t failures = 0, nonFinite = 0;
  size_t undefinedAngles = 0;  // direction values whose bound is >= half a turn (|G| ~ 0): not in the maxima
  std::string worst;
  void merge(const Measured& o) {
    maxAbs = std::max(maxAbs, o.maxAbs), maxLsb = std::max(maxLsb, o.maxLsb), maxUlp = std::max(maxUlp, o.maxUlp);
    maxRatio = std::max(maxRatio, o.maxRatio);
    failures += o.failures, nonFinite += o.nonFinite, undefinedAngles += o.undefinedAngles;
  }
  std::string describe() const {
    std::ostringstream s;
    s << "max |err| " << maxAbs << ", max LSB " << maxLsb << ", max fp16 ulp " << maxUlp << ", " << maxRatio
      << " of bound";
    if (undefinedAngles) s << ", " << undefinedAngles << " angles at |G| ~ 0 unchecked";
    if (failures) s << ", " << failures << " over bound";
    if (nonFinite) s << ", " << nonFinite << " non-finite";
    if (!worst.empty()) s << " (worst: " << worst << ")";
    return s.str();
  }
};

// `circularR`: channel 0 is a fraction of a turn (sobel direction).
Measured measure(const Image& gpu, const PixelsD& ref, const Bound& bound, bool circularR = false) {
  Measured m;
  if (gpu.width != ref.width || gpu.height != ref.height) {
    m.failures = 1;
    m.worst = "size mismatch";
    return m;
  }
  const PixelsD actual = decode(gpu);
  const Image refImage = encode(ref, gpu.format);
  const bool eightBit = !isFloat(gpu.format);
  for (size_t i = 0; i < actual.rgba.size(); ++i) {
    const size_t pixel = i / 4;
    const int ch = int(i % 4);
    const double av = actual.rgba[i], ev = ref.rgba[i];
    if (!std::isfinite(av)) {
      ++m.nonFinite, ++m.failures;
      continue;
    }
    const bool wrap = circularR && ch == 0;
    const double b = bound(pixel, ch);
    if (wrap && b >= 0.5) {  // the reference's gradient is 0 or within rounding of it: any angle is right
      ++m.undefinedAngles;
      continue;
    }
    double err, allowed;
    if (eightBit) {
      double lsb = std::fabs(double(gpu.bytes[i]) - double(refImage.bytes[i]));
      if (wrap) lsb = std::min(lsb, 255.0 - lsb);
      err = lsb / 255.0;
      allowed = (1.0 + b * 255.0) / 255.0;
      m.maxLsb = std::max(m.maxLsb, lsb);
    } else {
      err = std::fabs(av - ev);
      if (wrap) err = std::min(err, std::fabs(1.0 - err));
      const double write = gpu.format == Format::RGBA16F ? halfUlp(std::fabs(ev) + b) : kEps * std::fabs(ev);
      allowed = b + write;
    }
    if (gpu.format == Format::RGBA16F) m.maxUlp = std::max(m.maxUlp, err / halfUlp(ev));
    const double ratio = allowed > 0 ? err / allowed : (err > 0 ? INFINITY : 0.0);
    if (ratio > m.maxRatio) {
      std::ostringstream w;
      w << "pixel " << pixel % gpu.width << "," << pixel / gpu.width << " ch" << ch << ": " << av << " vs " << ev
        << ", allowed " << allowed;
      m.worst = w.str();
    }
    m.maxAbs = std::max(m.maxAbs, err);
    m.maxRatio = std::max(m.maxRatio, ratio);
    if (err > allowed) ++m.failures;
  }
  return m;
}

// --- edges_color_difference ----------------------------------------------------

Bound colorDifferenceBound(const PixelsD& in, double gain) {
  std::vector<double> scale(size_t(in.width) * in.height);
  const int w = int(in.width), h = int(in.height);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double* c = in.at(uint32_t(x), uint32_t(y));
      double s = 0;
      for (auto [dx, dy] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
        const double* n = in.at(uint32_t(std::clamp(x + dx, 0, w - 1)), uint32_t(std::clamp(y + dy, 0, h - 1)));
        for (int ch = 0; ch < 3; ++ch) s += std::fabs(c[ch]) + std::fabs(n[ch]);
      }
      scale[size_t(y) * in.width + size_t(x)] = 16 * kEps * gain * s;
    }
  return [scale](size_t pixel, int ch) { return ch == 3 ? 0.0 : scale[pixel]; };
}

EffectStep colorDifferenceStep(double gain) { return {"edges_color_difference", {{"gain", gain}}}; }

Measured checkColorDifference(TestBackend& backend, const PixelsD& pixels, Format f, double gain,
                              const std::string& what) {
  const Image in = encode(pixels, f);
  const Image gpu = runChain(backend.device(), testRegistry(), in, {colorDifferenceStep(gain)});
  if (gpu.bytes.empty()) {
    ADD_FAILURE() << what << ": no output";
    return {};
  }
  const PixelsD view = decode(in);
  const Measured m = measure(gpu, reference::edgesColorDifference(view, {gain}), colorDifferenceBound(view, gain));
  std::cout << "  color_difference gain " << gain << " " << toString(f) << " " << what << ": " << m.describe() << "\n";
  EXPECT_EQ(m.failures, 0u) << "gain " << gain << " " << toString(f) << " " << what << ": " << m.describe();
  return m;
}

class EdgesColorDifference : public ::testing::TestWithParam<std::string> {
 protected:
  TestBackend& backend() { return sharedBackend(GetParam()); }
};

TEST_P(EdgesColorDifference, MatchesReference) {
  DebugMessageGuard guard(backend());
  for (Format f : formats()) {
    Measured worst;
    for (double gain : {1.0, 0.2, 3.5})
      for (const InputImage& in : standardImages(f)) worst.merge(checkColorDifference(backend(), in.pixels, f, gain, in.id));
    std::cout << "  worst color_difference " << toString(f) << ": " << worst.describe() << "\n";
  }
}

// A 1-pixel vertical line: |Δ| summed over RGB is 3v across the line, so the
// line's column reads 6v, its neighbours 3v, everything else exactly 0; a line
// on column 0 (clamp-to-edge: its left neighbour is itself) reads 3v there.
TEST_P(EdgesColorDifference, VerticalLineResponse) {
  DebugMessageGuard guard(backend());
  for (Format f : formats()) {
    // Exact in every format: 0.5 in float, 40/255 (sums are codes) in RGBA8.
    const double v = isFloat(f) ? 0.5 : 40.0 / 255.0;
    for (uint32_t lineX : {4u, 0u}) {
      PixelsD img{9, 5, std::vector<double>(9 * 5 * 4, 0.0)};
      for (uint32_t y = 0; y < img.height; ++y) {
        double* c = img.at(lineX, y);
        c[0] = c[1] = c[2] = v, c[3] = 1.0;
        for (uint32_t x = 0; x < img.width; ++x) img.at(x, y)[3] = 1.0;
      }
      const Image gpu = runChain(backend().device(), testRegistry(), encode(img, f), {colorDifferenceStep(1.0)});
      ASSERT_FALSE(gpu.bytes.empty());
      const PixelsD out = decode(gpu);
      for (uint32_t y = 0; y < img.height; ++y)
        for (uint32_t x = 0; x < img.width; ++x) {
          const int dist = std::abs(int(x) - int(lineX));
          const double expected = dist == 0 ? (lineX == 0 ? 3 * v : 6 * v) : dist == 1 ? 3 * v : 0.0;
          for (int ch = 0; ch < 3; ++ch)
            EXPECT_EQ(out.at(x, y)[ch], decode(encode({1, 1, {expected, expected, expected, 1.0}}, f)).rgba[0])
                << toString(f) << " line " << lineX << " at " << x << "," << y;
          EXPECT_EQ(out.at(x, y)[3], 1.0);
        }
    }
  }
}

TEST_P(EdgesColorDifference, TinyAndOddImages) {
  DebugMessageGuard guard(backend());
  for (auto [w, h] : {std::pair{1u, 1u}, {2u, 1u}, {3u, 517u}})
    for (Format f : formats()) {
      const std::string what = std::to_string(w) + "x" + std::to_string(h);
      checkColorDifference(backend(), support::noise(w, h, 5), f, 1.0, what);
      if (w == 1 && h == 1) {  // every neighbour is the pixel itself
        const Image gpu = runChain(backend().device(), testRegistry(), encode(support::noise(1, 1, 5), f),
                                   {colorDifferenceStep(1.0)});
        ASSERT_FALSE(gpu.bytes.empty());
        const PixelsD out = decode(gpu);
        EXPECT_EQ(out.rgba, (std::vector<double>{0, 0, 0, 1})) << toString(f);
      }
    }
}

// --- sobel ---------------------------------------------------------------------

struct SobelCase {
  std::string norm, output;
  double gain = 1.0;
  std::string id() const {
    std::ostringstream s;
    s << norm << "_" << output;
    if (gain != 1.0) s << "_gain" << gain;
    return s.str();
  }
  EffectStep step() const { return {"sobel", {{"norm", norm}, {"output", output}, {"gain", gain}}}; }
  reference::SobelParams ref() const { return {norm, output, gain}; }
};

std::vector<SobelCase> sobelCases() {
  std::vector<SobelCase> c;
  for (const char* norm : {"l2", "l1"})
    for (const char* output : {"magnitude", "direction", "gradient"}) c.push_back({norm, output, 1.0});
  c.push_back({"l2", "magnitude", 0.25});
  c.push_back({"l1", "gradient", 3.0});
  return c;
}

// The formats each output is checked in: gradient's signed values need a
// float target (RGBA8 clamps them; still checked against the clamped reference).
std::vector<Format> sobelFormats(const SobelCase&) { return formats(); }

Bound sobelBound(const PixelsD& in, const SobelCase& c) {
  const reference::SobelGradients g = reference::sobelGradients(in);
  const size_t n = g.gx.size();
  std::vector<double> ex(n), ey(n), em(n), et(n);
  for (size_t k = 0; k < n; ++k) {
    const double x = 16 * kEps * g.sx[k], y = 16 * kEps * g.sy[k];
    const double mag = c.norm == "l1" ? std::fabs(g.gx[k]) + std::fabs(g.gy[k]) : std::hypot(g.gx[k], g.gy[k]);
    ex[k] = c.gain * x + kEps * c.gain * std::fabs(g.gx[k]);
    ey[k] = c.gain * y + kEps * c.gain * std::fabs(g.gy[k]);
    em[k] = c.gain * (x + y + 4 * kEps * mag) + kEps * c.gain * mag;
    const double l2 = std::hypot(g.gx[k], g.gy[k]);
    // A zero reference gradient must give exactly 0 (the GPU sees the same
    // texel values, so its sums cancel exactly too).
    const double angle = l2 > 0 ? (x + y) / l2 + kAtan2Error : 0.0;
    et[k] = l2 > 0 ? std::min(1.0, angle / (2 * std::numbers::pi) + 4 * kEps) : 0.0;
  }
  const std::string output = c.output;
  return [=](size_t pixel, int ch) -> double {
    if (ch == 3) return 0.0;
    if (output == "magnitude") return em[pixel];
    if (output == "direction") return ch == 0 ? et[pixel] : ch == 1 ? em[pixel] : 0.0;
    return ch == 0 ? ex[pixel] : ch == 1 ? ey[pixel] : em[pixel];
  };
}

Measured checkSobel(TestBackend& backend, const SobelCase& c, const PixelsD& pixels, Format f, const std::string& what) {
  const Image in = encode(pixels, f);
  const Image gpu = runChain(backend.device(), testRegistry(), in, {c.step()});
  if (gpu.bytes.empty()) {
    ADD_FAILURE() << what << ": no output";
    return {};
  }
  const PixelsD view = decode(in);
  const Measured m = measure(gpu, reference::sobel(view, c.ref()), sobelBound(view, c), c.output == "direction");
  std::cout << "  sobel " << c.id() << " " << toString(f) << " " << what << ": " << m.describe() << "\n";
  EXPECT_EQ(m.failures, 0u) << c.id() << " " << toString(f) << " " << what << ": " << m.describe();
  return m;
}

class Sobel : public ::testing::TestWithParam<std::string> {
 protected:
  TestBackend& backend() { return sharedBackend(GetParam()); }
};

TEST_P(Sobel, MatchesReference) {
  DebugMessageGuard guard(backend());
  for (const SobelCase& c : sobelCases())
    for (Format f : sobelFormats(c)) {
      Measured worst;
      for (const InputImage& in : standardImages(f)) worst.merge(checkSobel(backend(), c, in.pixels, f, in.id));
      std::cout << "  worst sobel " << c.id() << " " << toString(f) << ": " << worst.describe() << "\n";
    }
}

// The raw angle error (direction, RGBA32F target) against the reference, on
// pixels whose gradient is well conditioned (|G| > 1e-2): the driver's atan2.
TEST_P(Sobel, DirectionAngleError) {
  DebugMessageGuard guard(backend());
  double worst = 0;
  for (const InputImage& in : standardImages(Format::RGBA32F)) {
    const Image img = encode(in.pixels, Format::RGBA32F);
    const Image gpu = runChain(backend().device(), testRegistry(), img, {{"sobel", {{"output", std::string("direction")}}}});
    ASSERT_FALSE(gpu.bytes.empty());
    const PixelsD view = decode(img), out = decode(gpu);
    const reference::SobelGradients g = reference::sobelGradients(view);
    const PixelsD ref = reference::sobel(view, {"l2", "direction", 1.0});
    for (size_t k = 0; k < g.gx.size(); ++k) {
      if (std::hypot(g.gx[k], g.gy[k]) <= 1e-2) continue;
      double e = std::fabs(out.rgba[k * 4] - ref.rgba[k * 4]);
      e = std::min(e, 1.0 - e) * 2 * std::numbers::pi;
      worst = std::max(worst, e);
    }
  }
  std::cout << "  worst direction angle error (|G| > 1e-2): " << worst << " rad\n";
  EXPECT_LE(worst, kAtan2Error);
}

// A 1-pixel white line on black, RGBA32F, gradient output: Y = 1 on the line,
// so Gx = +4 on the column left of it, -4 right of it, exactly 0 on the line
// and elsewhere, Gy exactly 0 everywhere (rows are identical); direction gives
// θ' = 0.5 (θ = 0) left, 1 or 0 (θ = ±π) right, exactly 0 elsewhere. On
// column 0, clamp-to-edge replicates the line outside the image: Gx = -4 on
// columns 0 and 1 (OpenCV's REFLECT_101 would give 0 on column 0).
TEST_P(Sobel, VerticalLineResponse) {
  DebugMessageGuard guard(backend());
  const double y4 = 4.0;  // 4·Y with Y = 0.2126 + 0.7152 + 0.0722 = 1
  for (uint32_t lineX : {4u, 0u}) {
    PixelsD img{9, 5, std::vector<double>(9 * 5 * 4, 0.0)};
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x) {
        double* c = img.at(x, y);
        c[0] = c[1] = c[2] = x == lineX ? 1.0 : 0.0;
        c[3] = 1.0;
      }
    const Image in = encode(img, Format::RGBA32F);
    auto expectedGx = [&](uint32_t x) {
      if (lineX == 0) return x <= 1 ? -y4 : 0.0;
      return x + 1 == lineX ? y4 : x == lineX + 1 ? -y4 : 0.0;
    };
    for (const char* norm : {"l2", "l1"}) {
      const Image grad = runChain(backend().device(), testRegistry(), in,
                                  {{"sobel", {{"norm", std::string(norm)}, {"output", std::string("gradient")}}}});
      const Image dir = runChain(backend().device(), testRegistry(), in,
                                 {{"sobel", {{"norm", std::string(norm)}, {"output", std::string("direction")}}}});
      ASSERT_FALSE(grad.bytes.empty());
      ASSERT_FALSE(dir.bytes.empty());
      const PixelsD g = decode(grad), d = decode(dir);
      for (uint32_t y = 0; y < img.height; ++y)
        for (uint32_t x = 0; x < img.width; ++x) {
          const std::string at = std::string(norm) + " line " + std::to_string(lineX) + " at " + std::to_string(x) +
                                 "," + std::to_string(y);
          const double gx = expectedGx(x);
          const double* gp = g.at(x, y);
          const double* dp = d.at(x, y);
          EXPECT_EQ(gp[1], 0.0) << at;  // Gy
          EXPECT_EQ(gp[3], 1.0) << at;
          if (gx == 0.0) {
            EXPECT_EQ(gp[0], 0.0) << at;
            EXPECT_EQ(gp[2], 0.0) << at;
            EXPECT_EQ(dp[0], 0.0) << at;
            EXPECT_EQ(dp[1], 0.0) << at;
          } else {
            EXPECT_NEAR(gp[0], gx, 1e-5) << at;
            EXPECT_NEAR(gp[2], std::fabs(gx), 1e-5) << at;
            const double turn = gx > 0 ? 0.5 : 1.0;
            double e = std::fabs(dp[0] - turn);
            EXPECT_LE(std::min(e, 1.0 - e), 1e-5) << at << ": " << dp[0];
            EXPECT_NEAR(dp[1], std::fabs(gx), 1e-5) << at;
          }
        }
    }
  }
}

// A constant image has no edges: every output, every norm, every format,
// exactly (0, 0, 0, 1), for sobel and edges_color_difference alike.
TEST_P(Sobel, ConstantImageGivesExactlyZero) {
  DebugMessageGuard guard(backend());
  for (Format f : formats()) {
    const double peak = isFloat(f) ? 5.0 : 1.0;
    PixelsD flat{23, 11, {}};
    for (size_t i = 0; i < size_t(flat.width) * flat.height; ++i)
      flat.rgba.insert(flat.rgba.end(), {77 / 255.0 * peak, 200 / 255.0 * peak, 3 / 255.0 * peak, 0.5});
    const Image in = encode(flat, f);
    std::vector<EffectStep> steps = {colorDifferenceStep(1.0), colorDifferenceStep(1000.0)};
    for (const SobelCase& c : sobelCases()) steps.push_back(c.step());
    for (const char* norm : {"l2", "l1"})
      for (const char* output : {"magnitude", "direction", "gradient"})
        steps.push_back({"sobel", {{"norm", std::string(norm)}, {"output", std::string(output)}, {"gain", 1000.0}}});
    for (const EffectStep& step : steps) {
      const Image gpu = runChain(backend().device(), testRegistry(), in, {step});
      ASSERT_FALSE(gpu.bytes.empty());
      const PixelsD out = decode(gpu);
      size_t bad = 0;
      for (size_t i = 0; i < out.rgba.size(); ++i) bad += out.rgba[i] != (i % 4 == 3 ? 1.0 : 0.0);
      EXPECT_EQ(bad, 0u) << step.name << " " << toString(f);
    }
  }
}

// Where the gradient is zero, direction is exactly 0 (never NaN, never
// atan2(0, 0)); on a step image, pixels away from the steps are exactly
// (0, 0, 0, 1), the rest matches the reference (a horizontal step gives
// θ = ±π/2: θ' = 0.25 / 0.75).
TEST_P(Sobel, ZeroGradientDirectionIsExactlyZero) {
  DebugMessageGuard guard(backend());
  PixelsD img{31, 17, {}};
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      const double v = (x >= 20 ? 0.6 : 0.1) + (y >= 9 ? 0.3 : 0.0);
      img.rgba.insert(img.rgba.end(), {v, v * 0.5, v * 0.25, 1.0});
    }
  for (Format f : formats())
    for (const char* norm : {"l2", "l1"}) {
      const SobelCase c{norm, "direction", 1.0};
      checkSobel(backend(), c, img, f, "steps");
      const Image gpu = runChain(backend().device(), testRegistry(), encode(img, f), {c.step()});
      ASSERT_FALSE(gpu.bytes.empty());
      const PixelsD out = decode(gpu);
      size_t zeros = 0;
      for (uint32_t y = 0; y < img.height; ++y)
        for (uint32_t x = 0; x < img.width; ++x) {
          const double* p = out.at(x, y);
          for (int ch = 0; ch < 4; ++ch) EXPECT_FALSE(std::isnan(p[ch])) << x << "," << y;
          const bool nearStep = x == 19 || x == 20 || y == 8 || y == 9;  // its 3x3 straddles a step
          if (nearStep) continue;
          ++zeros;
          EXPECT_EQ(p[0], 0.0) << toString(f) << " " << x << "," << y;
          EXPECT_EQ(p[1], 0.0) << toString(f) << " " << x << "," << y;
        }
      EXPECT_GT(zeros, 300u);
    }
}

TEST_P(Sobel, TinyAndOddImages) {
  DebugMessageGuard guard(backend());
  for (auto [w, h] : {std::pair{1u, 1u}, {2u, 1u}, {3u, 517u}})
    for (const SobelCase& c : sobelCases())
      for (Format f : sobelFormats(c)) {
        const std::string what = std::to_string(w) + "x" + std::to_string(h);
        checkSobel(backend(), c, support::noise(w, h, 5), f, what);
      }
}

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(Backends, EdgesColorDifference, ::testing::ValuesIn(backendNames()), backendName);
INSTANTIATE_TEST_SUITE_P(Backends, Sobel, ::testing::ValuesIn(backendNames()), backendName);

// GL (both shader paths) against Vulkan, same SPIR-V: RGBA8 bit-identical for
// every case of both effects. (Named without a backend so ctest lists it
// under "cross." only.)
class CrossBackendEdges : public ::testing::TestWithParam<std::string> {};

std::vector<EffectStep> crossSteps(const std::string& effect) {
  if (effect == "color_difference") return {colorDifferenceStep(1.0), colorDifferenceStep(0.2), colorDifferenceStep(3.5)};
  std::vector<EffectStep> steps;
  for (const SobelCase& c : sobelCases())
    if (c.norm == effect.substr(6)) steps.push_back(c.step());
  return steps;
}

TEST_P(CrossBackendEdges, GlMatchesVulkanRgba8) {
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (const std::string gl : {"glspirv", "glglsl"}) {
    TestBackend& other = sharedBackend(gl);
    DebugMessageGuard glGuard(other);
    for (const EffectStep& step : crossSteps(GetParam())) {
      std::vector<InputImage> inputs = standardImages(Format::RGBA8_UNORM);
      inputs.push_back({"3x517", support::noise(3, 517, 5)});
      for (const InputImage& input : inputs) {
        const Image in = encode(input.pixels, Format::RGBA8_UNORM);
        const Image a = runChain(vk.device(), testRegistry(), in, {step});
        const Image b = runChain(other.device(), testRegistry(), in, {step});
        const Difference d = compare(b, a);
        if (d.differingPixels)
          std::cout << "  " << gl << " vs vulkan " << step.name << " " << input.id << ": " << describe(d) << "\n";
        EXPECT_EQ(d.differingPixels, 0u) << gl << " " << step.name << " " << input.id;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, CrossBackendEdges,
                         ::testing::Values(std::string("color_difference"), std::string("sobel_l2"),
                                           std::string("sobel_l1")),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace postfx::testing
