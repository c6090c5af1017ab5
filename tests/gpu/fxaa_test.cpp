// fxaa on every backend against its double-precision reference
// (reference_fxaa.*), GL against Vulkan, the early exit on flat areas, and
// what it is for: it brings a hard-edged (aliased) rendering closer to the
// same shapes rendered with 16×16 supersampling.
//
// Inputs: aliased shapes (a triangle, a disc, a rotated bar and a 1-pixel
// line on a flat background, sampled once per pixel) at 97×61 and 256×256,
// the odd-size photo set without the two big ones (97×61, 3×517) and a flat
// 16×16 image; formats RGBA8 UNORM and RGBA16F for every case, also sRGB and
// RGBA32F for the default one (float inputs carry the photo's HDR highlight
// of 6). Cases: every preset, luma from alpha, subpix 0 and 1, the published
// lowest thresholds.
//
// Tolerances (tests/support/tolerances.hpp), per value:
// - the format's bound (1 LSB, 2 fp16 ulps, 2e-5 relative) + kFxaaSlack
//   absolute in float formats: the blend's offset is a continuous function of
//   fp32 lumas (sqrt, sums of 12, a division by the range), off by ~1e-6
//   texel, times neighbour steps up to the HDR highlight 6.
// - FXAA decides hard (early exit, orientation, pair, each end test, signs),
//   and some decisions tie exactly in real arithmetic on ordinary content
//   (reference_fxaa.hpp), where rounding decides. Where the reference met a
//   decision within kFxaaDecisionMargin of going the other way (fp32 lumas
//   are ~1e-6 off), it enumerates the outcomes of both ways (and of every
//   near decision after it); the pixel must match one of them. The pixels
//   with such decisions, and how many took a flipped one, are printed.
// GL vs Vulkan: bit-identical (every sample is Load()ed and weighted in the
// shader, dot products written out), every case in RGBA32F and preset 12 in
// every format, every input.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "postfx/format.hpp"
#include "postfx/support/test_images.hpp"
#include "reference/reference_fxaa.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"
#include "support/reused_chain.hpp"

namespace postfx::testing {
namespace {

using reference::FxaaParams;
using tolerance::kFxaaDecisionMargin;

// --- Aliased test content -------------------------------------------------------
// Coverage of the shapes at (u, v) in [0, 1]² (image fractions), painter's
// order; returns the colour (linear) there.
struct Shapes {
  double w, h;
  // Edge function of the directed segment a→b at p, in pixels.
  static double side(double ax, double ay, double bx, double by, double px, double py) {
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
  }
  void colourAt(double px, double py, double* c) const {
    const double bg[3] = {0.05, 0.08, 0.12};
    std::copy(bg, bg + 3, c);
    // A triangle with edges of slopes ~0.2, ~3 and ~-1.4.
    const double t[6] = {0.08 * w, 0.15 * h, 0.62 * w, 0.27 * h, 0.25 * w, 0.9 * h};
    if (side(t[0], t[1], t[2], t[3], px, py) >= 0 && side(t[2], t[3], t[4], t[5], px, py) >= 0 &&
        side(t[4], t[5], t[0], t[1], px, py) >= 0)
      c[0] = 0.9, c[1] = 0.55, c[2] = 0.2;
    // A disc.
    const double dx = px - 0.72 * w, dy = py - 0.62 * h, r = 0.22 * std::min(w, h);
    if (dx * dx + dy * dy <= r * r) c[0] = 0.15, c[1] = 0.7, c[2] = 0.35;
    // A bar 4 px wide at slope 2.3 (through its centre line).
    const double ux = 1.0 / std::sqrt(1 + 2.3 * 2.3), uy = 2.3 * ux;  // along
    const double ox = px - 0.45 * w, oy = py - 0.5 * h;
    const double alongBar = ox * ux + oy * uy, acrossBar = -ox * uy + oy * ux;
    if (std::fabs(acrossBar) <= 2.0 && std::fabs(alongBar) <= 0.35 * h) c[0] = 0.2, c[1] = 0.3, c[2] = 0.9;
    // A line 1 px wide at slope -0.27 across the image.
    const double lx = 1.0 / std::sqrt(1 + 0.27 * 0.27), ly = -0.27 * lx;
    const double across = -(px - 0.05 * w) * ly + (py - 0.8 * h) * lx;
    if (std::fabs(across) <= 0.5 && px > 0.05 * w && px < 0.95 * w) c[0] = c[1] = 0.95, c[2] = 0.9;
  }
};

// One sample per pixel at its centre (`samples` 1), or the box average of
// samples × samples sub-pixel positions (the anti-aliased ideal).
PixelsD aliasedShapes(uint32_t width, uint32_t height, int samples = 1) {
  PixelsD p{width, height, std::vector<double>(size_t(width) * height * 4)};
  const Shapes shapes{double(width), double(height)};
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      double sum[3] = {0, 0, 0}, c[3];
      for (int j = 0; j < samples; ++j)
        for (int i = 0; i < samples; ++i) {
          shapes.colourAt(x + (i + 0.5) / samples, y + (j + 0.5) / samples, c);
          for (int k = 0; k < 3; ++k) sum[k] += c[k];
        }
      double* o = p.at(x, y);
      for (int k = 0; k < 3; ++k) o[k] = sum[k] / (samples * samples);
      o[3] = 1.0;
    }
  return p;
}

PixelsD flat(uint32_t width, uint32_t height) {
  PixelsD p{width, height, std::vector<double>(size_t(width) * height * 4)};
  for (size_t i = 0; i < p.rgba.size(); i += 4) p.rgba[i] = 0.6, p.rgba[i + 1] = 0.3, p.rgba[i + 2] = 0.1, p.rgba[i + 3] = 0.8;
  return p;
}

std::vector<support::NamedImage> fxaaInputs(Format format) {
  std::vector<support::NamedImage> in = {{"aliased_97x61", aliasedShapes(97, 61)},
                                         {"aliased_256x256", aliasedShapes(256, 256)},
                                         {"flat_16x16", flat(16, 16)}};
  for (auto& img : support::photoSet(isFloat(format) ? 6.0 : 1.0, false)) in.push_back(std::move(img));
  return in;
}

// The luma-in-alpha cases read an RGBL image: alpha replaced by the computed
// luma (what a host's previous pass would write).
PixelsD withLumaInAlpha(PixelsD p) {
  for (size_t i = 0; i < p.rgba.size(); i += 4) {
    const auto sat = [](double v) { return std::clamp(v, 0.0, 1.0); };
    p.rgba[i + 3] = std::sqrt(sat(p.rgba[i]) * 0.2126 + sat(p.rgba[i + 1]) * 0.7152 + sat(p.rgba[i + 2]) * 0.0722);
  }
  return p;
}

struct FxaaCase {
  std::string id;
  FxaaParams params;
};

ParamOverrides overridesOf(const FxaaParams& p) {
  return {{"preset", p.preset},
          {"luma", p.luma},
          {"subpix", p.subpix},
          {"edge_threshold", p.edgeThreshold},
          {"edge_threshold_min", p.edgeThresholdMin}};
}

const std::vector<FxaaCase>& fxaaCases() {
  static const std::vector<FxaaCase> cases = [] {
    std::vector<FxaaCase> c;
    for (const char* preset : {"10", "12", "15", "20", "29", "39"}) {
      FxaaParams p;
      p.preset = preset;
      c.push_back({std::string("preset_") + preset, p});
    }
    FxaaParams alpha;
    alpha.luma = "alpha";
    c.push_back({"luma_alpha", alpha});
    for (double s : {0.0, 1.0}) {
      FxaaParams p;
      p.subpix = s;
      c.push_back({"subpix_" + std::to_string(int(s)), p});
    }
    FxaaParams low;  // the published "overkill" / "visible slowdown" ends
    low.preset = "39", low.edgeThreshold = 0.063, low.edgeThresholdMin = 0.0312;
    c.push_back({"low_thresholds_39", low});
    return c;
  }();
  return cases;
}

const Format kFormats[] = {Format::RGBA8_UNORM, Format::RGBA8_SRGB, Format::RGBA16F, Format::RGBA32F};

struct Measured {
  double worst = 0, maxAbs = 0, maxUnit = 0;  // unit: LSB (8-bit) or fp16 ulps
  size_t pixels = 0, filtered = 0, tied = 0, tookOther = 0, truncated = 0;
  std::string where;
};

// err / bound of one value (header) for float targets; `unit` gets fp16 ulps.
double floatRatio(double a, double e, Format format, double& unit) {
  if (!std::isfinite(a) || !std::isfinite(e)) return a == e ? 0.0 : INFINITY;
  const double err = std::fabs(a - e);
  if (format == Format::RGBA16F) {
    unit = err / halfUlp(e);
    return err / (tolerance::kRgba16fUlps * halfUlp(e) + tolerance::kFxaaSlack);
  }
  unit = 0;
  return err / (tolerance::rgba32fBound(e) + tolerance::kFxaaSlack);
}

// Every pixel within the header's bound of one of its legitimate outcomes
// (the reference's own, or one with near decisions flipped). 8-bit targets
// compare codes (the GPU's bytes against the encoded outcome).
Measured checkAgainst(const Image& gpu, const PixelsD& view, const FxaaParams& params, const std::string& what) {
  Measured m;
  const std::vector<reference::FxaaOutcomes> outcomes = reference::fxaaOutcomes(view, params, kFxaaDecisionMargin);
  std::vector<reference::FxaaPixelTrace> trace;
  const PixelsD own = reference::fxaa(view, params, &trace);  // = every pixel's outcome 0
  if (gpu.width != view.width || gpu.height != view.height) {
    ADD_FAILURE() << what << ": size";
    return m;
  }
  const bool eightBit = !isFloat(gpu.format);
  const PixelsD out = decode(gpu);
  const Image ownStored = encode(own, gpu.format);
  const PixelsD ownDecoded = decode(ownStored);
  m.pixels = outcomes.size();
  for (size_t px = 0; px < outcomes.size(); ++px) {
    const reference::FxaaOutcomes& o = outcomes[px];
    m.filtered += trace[px].earlyExit ? 0 : 1;
    m.tied += o.values.size() > 1, m.truncated += o.truncated;
    double best = INFINITY, bestUnit = 0, bestAbs = 0;
    size_t bestIndex = 0;
    int bestChannel = 0;
    double bestExpected = 0;
    for (size_t k = 0; k < o.values.size(); ++k) {
      Image alt;
      PixelsD altDecoded;
      if (k > 0) {
        alt = encode(PixelsD{1, 1, {o.values[k].begin(), o.values[k].end()}}, gpu.format);
        altDecoded = decode(alt);
      }
      double ratio = 0, maxUnit = 0, maxAbs = 0, expectedAt = 0;
      int channel = 0;
      for (int c = 0; c < 4; ++c) {
        const double a = out.rgba[px * 4 + c];
        const double e = k == 0 ? ownDecoded.rgba[px * 4 + c] : altDecoded.rgba[c];
        double unit = 0, r;
        if (eightBit) {
          const uint8_t code = k == 0 ? ownStored.bytes[px * 4 + c] : alt.bytes[c];
          unit = std::fabs(double(gpu.bytes[px * 4 + c]) - double(code));
          r = unit / tolerance::kRgba8Lsb;
        } else {
          r = floatRatio(a, e, gpu.format, unit);
        }
        maxUnit = std::max(maxUnit, unit), maxAbs = std::max(maxAbs, std::fabs(a - e));
        if (r > ratio) ratio = r, channel = c, expectedAt = e;
      }
      if (ratio < best)
        best = ratio, bestIndex = k, bestUnit = maxUnit, bestAbs = maxAbs, bestChannel = channel, bestExpected = expectedAt;
    }
    m.tookOther += bestIndex > 0;
    m.maxAbs = std::max(m.maxAbs, bestAbs), m.maxUnit = std::max(m.maxUnit, bestUnit);
    if (best > m.worst) {
      m.worst = best;
      std::ostringstream where;
      where << "pixel " << px % out.width << "," << px / out.width << " ch" << bestChannel << ": "
            << out.rgba[px * 4 + bestChannel] << " vs " << bestExpected << " (" << o.values.size() << " outcomes)";
      m.where = where.str();
    }
  }
  EXPECT_LE(m.worst, 1.0) << what << ": worst " << m.where;
  return m;
}

// The shader's view of `in`: for sRGB, what the hardware decoded (a copy to
// RGBA32F), as the other reference tests do.
PixelsD viewOf(ReusedChain& copy, const Image& in) { return isSrgb(in.format) ? decode(copy.run(in)) : decode(in); }

ChainOptions floatOutput() {
  ChainOptions o;
  o.outputFormat = Format::RGBA32F;
  return o;
}

class FxaaVsReference : public BackendTest {};

TEST_P(FxaaVsReference, EveryCaseEveryFormatMatchesTheReference) {
  ReusedChain copy(device(), {{"copy", {}}}, floatOutput());
  for (const FxaaCase& c : fxaaCases()) {
    ReusedChain chain(device(), {{"fxaa", overridesOf(c.params)}});
    for (Format format : kFormats) {
      // Every case in RGBA8 and RGBA16F; the default also in sRGB and RGBA32F
      // (each format is a pipeline to compile, and the cases share the
      // formats' conversions).
      if (format != Format::RGBA8_UNORM && format != Format::RGBA16F && c.id != "preset_12") continue;
      Measured total, worst;
      std::string worstInput;
      for (const auto& input : fxaaInputs(format)) {
        const PixelsD pixels = c.params.luma == "alpha" ? withLumaInAlpha(input.pixels) : input.pixels;
        const Image in = encode(pixels, format);
        const Image gpu = chain.run(in);
        ASSERT_FALSE(gpu.bytes.empty()) << c.id;
        const Measured m = checkAgainst(gpu, viewOf(copy, in), c.params,
                                        GetParam() + " " + c.id + " " + std::string(toString(format)) + " " + input.id);
        total.pixels += m.pixels, total.filtered += m.filtered, total.tied += m.tied;
        total.tookOther += m.tookOther, total.truncated += m.truncated;
        if (m.worst >= worst.worst) worst = m, worstInput = input.id;
      }
      EXPECT_EQ(total.truncated, 0u) << c.id;
      std::cout << "  [fxaa] " << GetParam() << " " << c.id << " " << toString(format) << ": max abs " << worst.maxAbs
                << (format == Format::RGBA32F ? "" : (isFloat(format) ? ", max fp16 ulp " : ", max LSB ") +
                                                         std::to_string(worst.maxUnit))
                << ", worst/bound " << worst.worst << " (" << worstInput << " " << worst.where << "); filtered "
                << total.filtered << " of " << total.pixels << " pixels; near decisions at " << total.tied
                << ", which took a flipped outcome at " << total.tookOther << "\n";
    }
  }
}

// Flat neighbourhoods leave by the early exit: a flat image, also with both
// thresholds 0, comes back bit for bit, and on the aliased and photo inputs
// every pixel the reference exits early on is unchanged exactly.
TEST_P(FxaaVsReference, FlatAreasAreUnchangedExactly) {
  FxaaParams zero;
  zero.edgeThreshold = 0, zero.edgeThresholdMin = 0;
  ReusedChain byDefault(device(), {{"fxaa", {}}}), noThreshold(device(), {{"fxaa", overridesOf(zero)}});
  ReusedChain copy(device(), {{"copy", {}}}, floatOutput());
  for (Format format : kFormats) {
    const Image flatIn = encode(flat(16, 16), format);
    for (ReusedChain* chain : {&byDefault, &noThreshold}) {
      const Difference d = compare(chain->run(flatIn), flatIn);
      EXPECT_EQ(d.differingPixels, 0u) << toString(format) << ": " << describe(d);
    }
    size_t exits = 0, checked = 0;
    for (const auto& input : fxaaInputs(format)) {
      const Image in = encode(input.pixels, format), out = byDefault.run(in);
      ASSERT_FALSE(out.bytes.empty());
      std::vector<reference::FxaaPixelTrace> trace;
      reference::fxaa(viewOf(copy, in), FxaaParams{}, &trace);
      const size_t bpp = in.bytes.size() / trace.size();
      for (size_t px = 0; px < trace.size(); ++px) {
        if (!trace[px].earlyExit || trace[px].closestDecision < kFxaaDecisionMargin) continue;
        ++checked;
        exits += std::equal(in.bytes.begin() + px * bpp, in.bytes.begin() + (px + 1) * bpp, out.bytes.begin() + px * bpp);
      }
    }
    EXPECT_EQ(exits, checked) << toString(format);
    std::cout << "  [fxaa] " << GetParam() << " " << toString(format) << ": flat 16x16 identical (default and zero "
              << "thresholds); early-exit pixels unchanged " << exits << " of " << checked << "\n";
  }
}

// What FXAA is for: the aliased shapes come closer to their 16×16-supersampled
// rendering. RMS over every value (linear light, RGBA16F); bound: FXAA must
// remove at least a quarter of the aliased image's error (measured below).
TEST_P(FxaaVsReference, ReducesAliasingAgainstSupersampledShapes) {
  for (const uint32_t size : {97u, 256u}) {
    const uint32_t w = size, h = size == 97u ? 61u : 256u;
    const PixelsD ideal = aliasedShapes(w, h, 16), aliased = aliasedShapes(w, h);
    const auto rms = [&](const PixelsD& p) {
      double s = 0;
      for (size_t i = 0; i < p.rgba.size(); ++i) s += (p.rgba[i] - ideal.rgba[i]) * (p.rgba[i] - ideal.rgba[i]);
      return std::sqrt(s / double(p.rgba.size()));
    };
    const double before = rms(aliased);
    for (const char* preset : {"10", "12", "39"}) {
      const Image out = runChain(device(), testRegistry(), encode(aliased, Format::RGBA16F),
                                 {{"fxaa", {{"preset", std::string(preset)}}}});
      ASSERT_FALSE(out.bytes.empty());
      const double after = rms(decode(out));
      EXPECT_LT(after, tolerance::kFxaaAliasingRatio * before) << w << "x" << h << " preset " << preset;
      std::cout << "  [fxaa] " << GetParam() << " aliased " << w << "x" << h << " preset " << preset
                << ": RMS vs 16x16 supersampled " << before << " -> " << after << " (" << after / before << ")\n";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, FxaaVsReference, ::testing::ValuesIn(backendNames()), backendParamName);

TEST(FxaaCrossBackend, GlMatchesVulkan) {
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (const std::string gl : {"glspirv", "glglsl"}) {
    TestBackend& other = sharedBackend(gl);
    DebugMessageGuard glGuard(other);
    for (const FxaaCase& c : fxaaCases()) {
      ReusedChain onVulkan(vk.device(), {{"fxaa", overridesOf(c.params)}}), onGl(other.device(), {{"fxaa", overridesOf(c.params)}});
      for (Format format : kFormats) {
        // Every case in RGBA32F, which keeps every bit of the fp32 arithmetic;
        // the default case also through the formats' own conversions (8-bit,
        // sRGB decode and encode, fp16), which the other cases share with it.
        if (format != Format::RGBA32F && c.id != "preset_12") continue;
        size_t differing = 0;
        double maxAbs = 0;
        for (const auto& input : fxaaInputs(format)) {
          const Image in = encode(c.params.luma == "alpha" ? withLumaInAlpha(input.pixels) : input.pixels, format);
          const Difference d = compare(onGl.run(in), onVulkan.run(in));
          differing += d.differingPixels, maxAbs = std::max(maxAbs, d.maxAbs);
          EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels)
              << gl << " " << c.id << " " << toString(format) << " " << input.id << ": " << describe(d);
        }
        std::cout << "  [cross] " << gl << " fxaa " << c.id << " " << toString(format) << ": differing pixels "
                  << differing << ", max abs " << maxAbs << " (vs vulkan)\n";
      }
    }
  }
}

}  // namespace
}  // namespace postfx::testing
