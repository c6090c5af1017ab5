// smaa on every backend against its double-precision reference
// (reference_smaa.*), GL against Vulkan, flat images unchanged, and what it is
// for: aliased shapes come closer to the same shapes supersampled 16×16.
//
// Inputs: aliased shapes (one sample per pixel at its centre: a rotated
// rectangle, a disc with alpha 0.6, a long 2-pixel line at slope 1/30, a
// triangle, text-like strokes and a 1-pixel vertical line) at 97×61 and
// 128×96 (and at 7×3 and 1×1, where every search and neighbour read is
// clamped), two 100-pixel edges a step apart at 200×10 (longer than any
// search) and diagonal shapes at 96×64 (a diamond, bars at slopes 0.85 and
// −1.2: 45° staircases with and without double steps), in a handful of flat colours whose luma steps all lie clearly off
// the threshold and off the contrast adaptation's ratio, so no edge decision
// depends on rounding (the reference counts the decisions within
// kSmaaEdgeMargin; the test asserts there are none). Formats RGBA8 UNORM and
// RGBA16F for every case, also sRGB and RGBA32F for the default one (float
// inputs carry an HDR colour of 5 in the rectangle and the diamond). Cases:
// the defaults, colour edges, 1/4/32 search steps, 0/20 diagonal steps,
// corner rounding 0/100, threshold 0.25 with adaptation 3.
//
// Tolerance (tests/support/tolerances.hpp): the format's own bound per value
// (1 LSB, 2 fp16 ulps, 2e-5 × max(1, |e|)), nothing more: the edge bits and
// the searched ends are exact (0/1 texels, bilinear reads whose codes are
// rounded), the areas are the table's fp32 roundings of the exact values
// (2^-24 relative), and the blend is a few fp32 operations on values up to 5.
// Where the blend's axis decision (or its no-blend test) is within
// kSmaaBlendMargin of going the other way, both outcomes are accepted (the
// pixels are counted and printed).
// GL vs Vulkan: bit-identical, every case in RGBA32F, the default in every
// format.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "postfx/format.hpp"
#include "reference/reference_smaa.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/reused_chain.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

using reference::SmaaParams;
using reference::SmaaTrace;

// --- Aliased test content -------------------------------------------------------
// The colour (linear RGBA) at (px, py) in pixels of a w × h image, painter's order.
void shapesAt(double w, double h, double px, double py, double hdr, double* c) {
  const auto set = [&](double r, double g, double b, double a) { c[0] = r, c[1] = g, c[2] = b, c[3] = a; };
  set(0.02, 0.03, 0.06, 1.0);
  // A rectangle rotated by 0.3 rad.
  const double cr = std::cos(0.3), sr = std::sin(0.3), rx = px - 0.36 * w, ry = py - 0.45 * h;
  const double u = cr * rx + sr * ry, v = -sr * rx + cr * ry;
  if (std::fabs(u) < 0.22 * w && std::fabs(v) < 0.2 * h) set(0.8 * hdr, 0.55, 0.05, 1.0);
  // A disc, partly transparent.
  const double dx = px - 0.7 * w, dy = py - 0.35 * h, r = 0.18 * std::min(w, h);
  if (dx * dx + dy * dy <= r * r) set(0.05, 0.45, 0.12, 0.6);
  // A triangle (edges of slopes ~0.3, ~-2.5 and vertical).
  const auto side = [&](double ax, double ay, double bx, double by) { return (bx - ax) * (py - ay) - (by - ay) * (px - ax); };
  const double t[6] = {0.62 * w, 0.62 * h, 0.95 * w, 0.72 * h, 0.62 * w, 0.95 * h};
  if (side(t[0], t[1], t[2], t[3]) >= 0 && side(t[2], t[3], t[4], t[5]) >= 0 && side(t[4], t[5], t[0], t[1]) >= 0)
    set(0.6, 0.6, 0.65, 1.0);
  // Text-like strokes: an "E" and an "L" of 2-pixel strokes, axis-aligned.
  const double gx = px - 0.08 * w, gy = py - 0.7 * h;
  const bool inE = gx >= 0 && gx < 9 && gy >= 0 && gy < 14 && (gx < 2 || gy < 2 || (gy >= 6 && gy < 8) || gy >= 12);
  const bool inL = gx >= 12 && gx < 21 && gy >= 0 && gy < 14 && (gx < 14 || gy >= 12);
  if (inE || inL) set(0.9, 0.9, 0.9, 1.0);
  // A long line 2 pixels thick at slope 1/30, and a 1-pixel vertical line.
  const double across = (py - 0.9 * h) - (px - 0.05 * w) / 30.0;
  if (std::fabs(across) < 1.0 && px > 0.05 * w && px < 0.98 * w) set(0.35, 0.02, 0.4, 1.0);
  if (px >= 0.5 * w && px < 0.5 * w + 1 && py > 0.1 * h && py < 0.3 * h) set(0.9, 0.9, 0.9, 1.0);
}

PixelsD aliasedShapes(uint32_t width, uint32_t height, double hdr, int samples = 1) {
  PixelsD p{width, height, std::vector<double>(size_t(width) * height * 4)};
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      double sum[4] = {0, 0, 0, 0}, c[4];
      for (int j = 0; j < samples; ++j)
        for (int i = 0; i < samples; ++i) {
          shapesAt(width, height, x + (i + 0.5) / samples, y + (j + 0.5) / samples, hdr, c);
          for (int k = 0; k < 4; ++k) sum[k] += c[k];
        }
      for (int k = 0; k < 4; ++k) p.at(x, y)[k] = sum[k] / (samples * samples);
    }
  return p;
}

PixelsD flat(uint32_t width, uint32_t height) {
  PixelsD p{width, height, std::vector<double>(size_t(width) * height * 4)};
  for (size_t i = 0; i < p.rgba.size(); i += 4) p.rgba[i] = 0.6, p.rgba[i + 1] = 0.3, p.rgba[i + 2] = 0.1, p.rgba[i + 3] = 0.8;
  return p;
}

// Two long horizontal edges with a one-pixel step between them at the
// middle: lines longer than the longest search (2 · 32 texels) on both sides.
PixelsD longSteps(double hdr) {
  PixelsD p{200, 10, std::vector<double>(200 * 10 * 4)};
  for (uint32_t y = 0; y < p.height; ++y)
    for (uint32_t x = 0; x < p.width; ++x) {
      const bool bright = y < (x < 100 ? 4u : 5u);
      double* c = p.at(x, y);
      c[0] = bright ? 0.8 * hdr : 0.02, c[1] = bright ? 0.55 : 0.03, c[2] = bright ? 0.05 : 0.06, c[3] = 1.0;
    }
  return p;
}

// Diagonal lines: a diamond (45° on all four sides), and bars at slopes 0.85
// and −1.2 (near-45° staircases with occasional double steps).
PixelsD diagonalShapes(uint32_t width, uint32_t height, double hdr, int samples = 1) {
  PixelsD p{width, height, std::vector<double>(size_t(width) * height * 4)};
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      double sum[4] = {0, 0, 0, 0};
      for (int j = 0; j < samples; ++j)
        for (int i = 0; i < samples; ++i) {
          const double px = x + (i + 0.5) / samples, py = y + (j + 0.5) / samples;
          double c[4] = {0.02, 0.03, 0.06, 1.0};
          if (std::fabs(px - 0.3 * width) + std::fabs(py - 0.5 * height) < 0.3 * height) c[0] = 0.8 * hdr, c[1] = 0.55, c[2] = 0.05;
          if (std::fabs((py - 0.5 * height) + 0.85 * (px - 0.72 * width)) < 2.0 && std::fabs(px - 0.72 * width) < 0.2 * width)
            c[0] = 0.05, c[1] = 0.45, c[2] = 0.12;
          if (std::fabs((py - 0.5 * height) - 1.2 * (px - 0.72 * width)) < 2.5 && std::fabs(py - 0.5 * height) < 0.4 * height)
            c[0] = 0.9, c[1] = 0.9, c[2] = 0.9;
          for (int k = 0; k < 4; ++k) sum[k] += c[k];
        }
      for (int k = 0; k < 4; ++k) p.at(x, y)[k] = sum[k] / (samples * samples);
    }
  return p;
}

struct NamedInput {
  std::string id;
  PixelsD pixels;
};
std::vector<NamedInput> smaaInputs(Format format) {
  const double hdr = isFloat(format) ? 5.0 : 1.0;
  return {{"shapes_97x61", aliasedShapes(97, 61, hdr)},
          {"shapes_128x96", aliasedShapes(128, 96, hdr)},
          {"shapes_7x3", aliasedShapes(7, 3, hdr)},
          {"shapes_1x1", aliasedShapes(1, 1, hdr)},
          {"long_steps_200x10", longSteps(hdr)},
          {"diagonals_96x64", diagonalShapes(96, 64, hdr)}};
}

struct SmaaCase {
  std::string id;
  SmaaParams params;
};

ParamOverrides overridesOf(const SmaaParams& p) {
  return {{"edge_detection", p.edgeDetection},
          {"threshold", p.threshold},
          {"contrast_adaptation", p.contrastAdaptation},
          {"max_search_steps", int64_t(p.maxSearchSteps)},
          {"max_search_steps_diag", int64_t(p.maxSearchStepsDiag)},
          {"corner_rounding", p.cornerRounding}};
}

const std::vector<SmaaCase>& smaaCases() {
  static const std::vector<SmaaCase> cases = [] {
    std::vector<SmaaCase> c;
    c.push_back({"default", {}});
    SmaaParams p;
    p.edgeDetection = "color";
    c.push_back({"color", p});
    for (int steps : {1, 4, 32}) {
      p = {}, p.maxSearchSteps = steps;
      c.push_back({"steps_" + std::to_string(steps), p});
    }
    for (int steps : {0, 20}) {
      p = {}, p.maxSearchStepsDiag = steps;
      c.push_back({"diagonal_steps_" + std::to_string(steps), p});
    }
    for (double rounding : {0.0, 100.0}) {
      p = {}, p.cornerRounding = rounding;
      c.push_back({"rounding_" + std::to_string(int(rounding)), p});
    }
    p = {}, p.threshold = 0.25, p.contrastAdaptation = 3.0;
    c.push_back({"threshold_0.25_adaptation_3", p});
    return c;
  }();
  return cases;
}

const Format kFormats[] = {Format::RGBA8_UNORM, Format::RGBA8_SRGB, Format::RGBA16F, Format::RGBA32F};

ChainOptions floatOutput() {
  ChainOptions o;
  o.outputFormat = Format::RGBA32F;
  return o;
}

// The shader's view of `in`: for sRGB, what the hardware decoded.
PixelsD viewOf(ReusedChain& copy, const Image& in) { return isSrgb(in.format) ? decode(copy.run(in)) : decode(in); }

struct Measured {
  double worst = 0, maxAbs = 0, maxUnit = 0;  // unit: LSB (8-bit) or fp16 ulps
  size_t tookAlternative = 0;
  std::string where;
};

// |gpu − expected| / the format's bound, the largest over one pixel's values.
double pixelRatio(const Image& gpu, const PixelsD& out, size_t px, const Image& stored, const PixelsD& expected,
                  size_t epx, double& maxAbs, double& maxUnit) {
  double ratio = 0;
  maxAbs = maxUnit = 0;
  for (size_t c = 0; c < 4; ++c) {
    const double a = out.rgba[px * 4 + c], e = expected.rgba[epx * 4 + c];
    double unit = 0, r;
    if (!isFloat(gpu.format)) {
      unit = std::fabs(double(gpu.bytes[px * 4 + c]) - double(stored.bytes[epx * 4 + c]));
      r = unit / tolerance::kRgba8Lsb;
    } else if (gpu.format == Format::RGBA16F) {
      unit = std::fabs(a - e) / halfUlp(e);
      r = unit / tolerance::kRgba16fUlps;
    } else {
      r = std::fabs(a - e) / tolerance::rgba32fBound(e);
    }
    if (!std::isfinite(a)) r = INFINITY;
    ratio = std::max(ratio, r), maxAbs = std::max(maxAbs, std::fabs(a - e)), maxUnit = std::max(maxUnit, unit);
  }
  return ratio;
}

Measured checkAgainst(const Image& gpu, const PixelsD& view, const SmaaParams& params, SmaaTrace& trace,
                      const std::string& what) {
  Measured m;
  trace.edgeMargin = tolerance::kSmaaEdgeMargin, trace.blendMargin = tolerance::kSmaaBlendMargin;
  const PixelsD expected = reference::smaa(view, params, &trace);
  if (gpu.width != view.width || gpu.height != view.height) {
    ADD_FAILURE() << what << ": size";
    return m;
  }
  const PixelsD out = decode(gpu);
  const Image stored = encode(expected, gpu.format);
  PixelsD alternatives{uint32_t(trace.alternatives.size()), 1, {}};
  for (const auto& a : trace.alternatives) alternatives.rgba.insert(alternatives.rgba.end(), a.second.begin(), a.second.end());
  const Image altStored = encode(alternatives, gpu.format);
  for (size_t px = 0; px < size_t(gpu.width) * gpu.height; ++px) {
    double maxAbs = 0, maxUnit = 0;
    double best = pixelRatio(gpu, out, px, stored, expected, px, maxAbs, maxUnit);
    for (size_t k = 0; k < trace.alternatives.size() && best > 1.0; ++k) {
      if (trace.alternatives[k].first != px) continue;
      double altAbs = 0, altUnit = 0;
      const double r = pixelRatio(gpu, out, px, altStored, alternatives, k, altAbs, altUnit);
      if (r < best) best = r, maxAbs = altAbs, maxUnit = altUnit, ++m.tookAlternative;
    }
    m.maxAbs = std::max(m.maxAbs, maxAbs), m.maxUnit = std::max(m.maxUnit, maxUnit);
    if (best > m.worst) {
      m.worst = best;
      std::ostringstream where;
      where << "pixel " << px % gpu.width << "," << px / gpu.width << ": " << out.rgba[px * 4] << ","
            << out.rgba[px * 4 + 1] << "," << out.rgba[px * 4 + 2] << "," << out.rgba[px * 4 + 3] << " vs "
            << expected.rgba[px * 4] << "," << expected.rgba[px * 4 + 1] << "," << expected.rgba[px * 4 + 2] << ","
            << expected.rgba[px * 4 + 3];
      m.where = where.str();
    }
  }
  EXPECT_LE(m.worst, 1.0) << what << ": worst " << m.where;
  EXPECT_EQ(trace.nearEdgeDecisions, 0u) << what << ": the input has edge decisions within " << trace.edgeMargin
                                         << " (closest " << trace.closestEdgeDecision << ")";
  return m;
}

class SmaaVsReference : public BackendTest {};

TEST_P(SmaaVsReference, EveryCaseEveryFormatMatchesTheReference) {
  ReusedChain copy(device(), {{"copy", {}}}, floatOutput());
  for (const SmaaCase& c : smaaCases()) {
    ReusedChain chain(device(), {{"smaa", overridesOf(c.params)}});
    for (Format format : kFormats) {
      if (format != Format::RGBA8_UNORM && format != Format::RGBA16F && c.id != "default") continue;
      for (const auto& input : smaaInputs(format)) {
        const Image in = encode(input.pixels, format);
        const Image gpu = chain.run(in);
        ASSERT_FALSE(gpu.bytes.empty()) << c.id;
        SmaaTrace trace;
        const std::string what = GetParam() + " " + c.id + " " + std::string(toString(format)) + " " + input.id;
        const Measured m = checkAgainst(gpu, viewOf(copy, in), c.params, trace, what);
        std::cout << "  [smaa] " << what << ": max abs " << m.maxAbs
                  << (format == Format::RGBA32F ? "" : (isFloat(format) ? ", max fp16 ulp " : ", max LSB ") +
                                                           std::to_string(m.maxUnit))
                  << ", worst/bound " << m.worst << "; blended " << trace.blendedPixels << " of "
                  << in.width * in.height << " pixels, edge pixels " << trace.edgePixels
                  << ", closest edge decision " << trace.closestEdgeDecision << ", near blend decisions "
                  << trace.alternatives.size() << " (took the other " << m.tookAlternative << ")\n";
      }
    }
  }
}

// No edges, no change: a flat image and a smooth ramp (steps far below the
// threshold) come back bit for bit in every format.
TEST_P(SmaaVsReference, ImagesWithoutEdgesAreUnchangedExactly) {
  ReusedChain chain(device(), {{"smaa", {}}});
  PixelsD ramp = flat(40, 24);
  for (uint32_t y = 0; y < ramp.height; ++y)
    for (uint32_t x = 0; x < ramp.width; ++x) ramp.at(x, y)[0] = 0.2 + 0.01 * x, ramp.at(x, y)[1] = 0.3 + 0.005 * y;
  const std::vector<NamedInput> inputs = {{"flat 16x16", flat(16, 16)}, {"ramp 40x24", ramp}};
  for (Format format : kFormats)
    for (const NamedInput& input : inputs) {
      const Image in = encode(input.pixels, format);
      const Difference d = compare(chain.run(in), in);
      EXPECT_EQ(d.differingPixels, 0u) << toString(format) << ": " << describe(d);
      std::cout << "  [smaa] " << GetParam() << " " << toString(format) << " " << input.id << ": differing pixels "
                << d.differingPixels << "\n";
    }
}

// What SMAA is for: the aliased shapes come closer to their 16×16-supersampled
// rendering (RMS over every value, linear light, RGBA16F).
TEST_P(SmaaVsReference, ReducesAliasingAgainstSupersampledShapes) {
  for (const uint32_t w : {97u, 128u, 96u}) {
    const uint32_t h = w == 97u ? 61u : w == 128u ? 96u : 64u;
    const bool diagonal = w == 96u;
    const PixelsD ideal = diagonal ? diagonalShapes(w, h, 1.0, 16) : aliasedShapes(w, h, 1.0, 16);
    const PixelsD aliased = diagonal ? diagonalShapes(w, h, 1.0) : aliasedShapes(w, h, 1.0);
    const auto rms = [&](const PixelsD& p) {
      double s = 0;
      for (size_t i = 0; i < p.rgba.size(); ++i) s += (p.rgba[i] - ideal.rgba[i]) * (p.rgba[i] - ideal.rgba[i]);
      return std::sqrt(s / double(p.rgba.size()));
    };
    const double before = rms(aliased);
    for (const int64_t diagonalSteps : {int64_t(8), int64_t(0)}) {
      const Image out = runChain(device(), testRegistry(), encode(aliased, Format::RGBA16F),
                                 {{"smaa", {{"max_search_steps_diag", diagonalSteps}}}});
      ASSERT_FALSE(out.bytes.empty());
      const double after = rms(decode(out));
      EXPECT_LT(after, tolerance::kSmaaAliasingRatio * before) << w << "x" << h;
      std::cout << "  [smaa] " << GetParam() << (diagonal ? " diagonals " : " aliased ") << w << "x" << h
                << " diagonal steps " << diagonalSteps << ": RMS vs 16x16 supersampled " << before << " -> " << after
                << " (" << after / before << ")\n";
    }
  }
}

// A 45° staircase of single steps: with the diagonal search every pixel
// inside it gets 1/8 on its top border (the area a straight 45° line through
// the steps' midpoints cuts off it and off the pixel above); without it, the
// staircase is a chain of one-pixel Z lines and gets 1/8 on both borders,
// which blends the same (docs/effects.md, "SMAA"). Checked on the reference
// (the GPU matches it on the shapes above); registered per backend only
// because ctest runs this binary's tests by backend name, like the next one.
TEST_P(SmaaVsReference, FortyFiveDegreeStaircaseGetsAnEighth) {
  // x + y ≥ 64 dark: the staircase runs from (63, 1) to (1, 63); rows 12..52
  // are more than 8 diagonal steps from both of its ends, where the image's
  // border makes it bend.
  PixelsD img = flat(64, 64);
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 64; ++x)
      if (x + y >= 64) img.at(x, y)[0] = 0.05, img.at(x, y)[1] = 0.05, img.at(x, y)[2] = 0.05;
  size_t checked = 0;
  for (const int diagonalSteps : {8, 0}) {
    SmaaParams p;
    p.maxSearchStepsDiag = diagonalSteps;
    const PixelsD weights = reference::smaaWeights(reference::smaaEdges(img, p), p);
    for (uint32_t y = 12; y <= 52; ++y) {
      const double* w = weights.at(64 - y, y);  // the staircase's first pixel in row y
      for (int k = 0; k < 4; ++k)
        EXPECT_DOUBLE_EQ(w[k], k < 2 || diagonalSteps == 0 ? 0.125 : 0.0) << "row " << y << " channel " << k;
      ++checked;
    }
  }
  std::cout << "  [smaa] 45-degree staircase: " << checked << " pixels with weights 1/8 (diagonal steps 8, 0)\n";
}

// `postfx list` shows it, built in, with its five parameters.
TEST_P(SmaaVsReference, CatalogueListsItWithItsParameters) {
  const auto list = Registry::withBuiltins().available();
  const auto it = std::find_if(list.begin(), list.end(), [](const EffectSummary& e) { return e.name == "smaa"; });
  ASSERT_NE(it, list.end());
  EXPECT_EQ(it->origin, "built-in");
  ASSERT_EQ(it->params.size(), 6u);
  EXPECT_EQ(it->params[0].name, "edge_detection");
  EXPECT_EQ(it->params[3].name, "max_search_steps");
}

INSTANTIATE_TEST_SUITE_P(Backends, SmaaVsReference, ::testing::ValuesIn(backendNames()), backendParamName);

TEST(SmaaCrossBackend, GlMatchesVulkan) {
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (const std::string gl : {"glspirv", "glglsl"}) {
    TestBackend& other = sharedBackend(gl);
    DebugMessageGuard glGuard(other);
    for (const SmaaCase& c : smaaCases()) {
      ReusedChain onVulkan(vk.device(), {{"smaa", overridesOf(c.params)}});
      ReusedChain onGl(other.device(), {{"smaa", overridesOf(c.params)}});
      for (Format format : kFormats) {
        if (format != Format::RGBA32F && c.id != "default") continue;
        size_t differing = 0;
        double maxAbs = 0;
        for (const auto& input : smaaInputs(format)) {
          const Image in = encode(input.pixels, format);
          const Difference d = compare(onGl.run(in), onVulkan.run(in));
          differing += d.differingPixels, maxAbs = std::max(maxAbs, d.maxAbs);
          EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels)
              << gl << " " << c.id << " " << toString(format) << " " << input.id << ": " << describe(d);
        }
        std::cout << "  [cross] " << gl << " smaa " << c.id << " " << toString(format) << ": differing pixels "
                  << differing << ", max abs " << maxAbs << " (vs vulkan)\n";
      }
    }
  }
}

}  // namespace
}  // namespace postfx::testing
