// The lens and film effects (vignette, chromatic_aberration, film_grain, cas with its upscale path)
// on every backend against their double-precision references
// (reference_lens.*), GL against Vulkan, the identities at their "off"
// parameters, and film grain's frame seed.
//
// Inputs: the standard images (gradient 256x64, noise 97x61, photo-like
// 128x96), the odd-size photo set without the two big ones (97x61, 3x517),
// and a 1x1 noise pixel; formats RGBA8 UNORM and sRGB, RGBA16F, RGBA32F
// (float inputs carry an HDR highlight of 6).
//
// Tolerances, per value (err = |gpu - reference as the target stores it|):
// - 8-bit: 1 LSB. The reference rounds to nearest, the GPU rounds its fp32
//   value: only values within fp32 noise of a rounding boundary may land on
//   the neighbouring code. (sRGB: the reference starts from the hardware's
//   decode of the input, as in effects_test.cpp.)
// - RGBA16F: 2 fp16 ulps at the reference's magnitude (llvmpipe rounds fp16
//   writes toward zero, plus fp32 arithmetic: tan, sqrt, division) + slack.
// - RGBA32F: 2e-5 * max(1, |ref|) + slack.
// slack is 0 except for the resampling effects (chromatic_aberration,
// deband, lens_distortion: 1e-3, 1e-3, 2e-3): their sample positions (up to
// ~520 texels on 3x517) are computed in fp32, whose ulp there is 6.1e-5
// texel; a few roundings of the position times a neighbour difference of up
// to 6 (the HDR highlight) give 1e-3 at the very worst; measured errors are
// printed. lens_distortion adds the fp32 Newton steps of its inverse.
// deband's hard threshold: values whose reference decision lies within 1e-4
// of the threshold are not compared (counted, printed, at most 1 %).
// GL vs Vulkan: bit-identical in every format. cross_backend_test.cpp allows
// 1 fp16 ulp in float formats for the sampler's linear filtering; these
// effects never use it (every sample is Load()ed and weighted in the shader),
// so nothing excuses a difference. The differing pixels are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>

#include "postfx/support/test_images.hpp"
#include "reference/reference_lens.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"
#include "support/reused_chain.hpp"

namespace postfx::testing {
namespace {

struct LensCase {
  std::string id;
  std::vector<EffectStep> steps;
  std::function<PixelsD(const PixelsD&)> reference;
  double slack = 0.0;  // absolute, see the header
  // Values whose reference took a hard decision within fp32 noise of its
  // threshold (deband): not compared, counted and printed.
  std::function<std::vector<bool>(const PixelsD&)> ambiguous;
};

// Deband's threshold decisions: fp32 sample positions (~1e-5 texel) times
// neighbour differences up to 1, plus fp32 sums: 1e-4 covers it.
using tolerance::kDebandMargin;

const std::vector<LensCase>& lensCases() {
  using namespace reference;
  static const std::vector<LensCase> cases = [] {
    std::vector<LensCase> c;
    c.push_back({"vignette_natural", {{"vignette", {}}}, [](const PixelsD& in) { return vignette(in, {}); }});
    c.push_back({"vignette_natural_wide_half",
                 {{"vignette", {{"fov_y", 120.0}, {"strength", 0.5}}}},
                 [](const PixelsD& in) {
                   VignetteParams p;
                   p.fovY = 120, p.strength = 0.5;
                   return vignette(in, p);
                 }});
    c.push_back({"vignette_artistic",
                 {{"vignette", {{"mode", std::string("artistic")}, {"radius", 0.3}, {"softness", 0.6}}}},
                 [](const PixelsD& in) {
                   VignetteParams p;
                   p.mode = "artistic", p.radius = 0.3, p.softness = 0.6;
                   return vignette(in, p);
                 }});
    c.push_back({"vignette_artistic_hard",
                 {{"vignette", {{"mode", std::string("artistic")}, {"radius", 0.8}, {"softness", 0.0}, {"strength", 0.75}}}},
                 [](const PixelsD& in) {
                   VignetteParams p;
                   p.mode = "artistic", p.radius = 0.8, p.softness = 0, p.strength = 0.75;
                   return vignette(in, p);
                 }});
    for (double amount : {2.0, -5.0, 24.0})
      c.push_back({"chromatic_aberration_" + std::to_string(int(amount)),
                   {{"chromatic_aberration", {{"amount", amount}}}},
                   [amount](const PixelsD& in) { return chromaticAberration(in, amount); }, tolerance::kChromaticAberrationSlack});
    c.push_back({"film_grain_default", {{"film_grain", {}}}, [](const PixelsD& in) { return filmGrain(in, {}); }});
    c.push_back({"film_grain_seed7_full_response",
                 {{"film_grain", {{"seed", 7}, {"amount", 0.2}, {"response", 1.0}}}},
                 [](const PixelsD& in) {
                   FilmGrainParams p;
                   p.seed = 7, p.amount = 0.2, p.response = 1;
                   return filmGrain(in, p);
                 }});
    c.push_back({"film_grain_flat", {{"film_grain", {{"response", 0.0}, {"amount", 0.1}, {"seed", 123456}}}},
                 [](const PixelsD& in) {
                   FilmGrainParams p;
                   p.response = 0, p.amount = 0.1, p.seed = 123456;
                   return filmGrain(in, p);
                 }});
    for (double s : {0.0, 0.4, 1.0})
      c.push_back({"cas_" + std::to_string(int(s * 10)), {{"cas", {{"sharpness", s}}}},
                   [s](const PixelsD& in) { return cas(in, s); }});
    for (const auto& [s, up] : {std::pair{0.4, std::string("1.5")}, std::pair{1.0, std::string("2")},
                                std::pair{0.0, std::string("1.25")}})
      c.push_back({"cas_" + std::to_string(int(s * 10)) + "_upscale_" + up, {{"cas", {{"sharpness", s}, {"upscale", up}}}},
                   [s = s, up = up](const PixelsD& in) { return casUpscale(in, s, std::stod(up)); }});
    const auto debandCase = [&c](const std::string& id, const DebandParams& p, const ParamOverrides& o) {
      c.push_back({id, {{"deband", o}}, [p](const PixelsD& in) { return deband(in, p); }, tolerance::kDebandSlack,
                   [p](const PixelsD& in) {
                     std::vector<bool> a;
                     deband(in, p, &a, kDebandMargin);
                     return a;
                   }});
    };
    debandCase("deband_default", {}, {});
    debandCase("deband_strong", {0.02, 8.0, 4, 0.004, 3},
               {{"threshold", 0.02}, {"range", 8.0}, {"iterations", 4}, {"dither", 0.004}, {"seed", 3}});
    debandCase("deband_no_dither_wide", {0.01, 40.0, 2, 0.0, 0},
               {{"threshold", 0.01}, {"range", 40.0}, {"iterations", 2}, {"dither", 0.0}});
    const auto lensCase = [&c](const std::string& id, const LensDistortionParams& p) {
      c.push_back({id, {{"lens_distortion", {{"k1", p.k1}, {"k2", p.k2}, {"invert", p.invert}}}},
                   [p](const PixelsD& in) { return lensDistortion(in, p); }, tolerance::kLensDistortionSlack});
    };
    lensCase("lens_distortion_barrel", {0.1, 0.0, false});
    lensCase("lens_distortion_pincushion_k2", {-0.2, 0.05, false});
    lensCase("lens_distortion_invert", {0.3, 0.1, true});
    lensCase("lens_distortion_invert_negative", {-0.15, 0.0, true});
    return c;
  }();
  return cases;
}

std::vector<support::NamedImage> lensInputs(Format format) {
  const double highlight = isFloat(format) ? 6.0 : 1.0;
  std::vector<support::NamedImage> in = {{"gradient", support::gradient(256, 64)},
                                         {"noise", support::noise(97, 61, 7)},
                                         {"photo", support::photoLike(128, 96, highlight)},
                                         {"odd_1x1", support::noise(1, 1, 3)}};
  for (auto& img : support::photoSet(highlight, false)) in.push_back(std::move(img));
  return in;
}

const Format kFormats[] = {Format::RGBA8_UNORM, Format::RGBA8_SRGB, Format::RGBA16F, Format::RGBA32F};

struct Measured {
  double worst = 0;       // largest err / bound
  double maxAbs = 0;      // largest err
  double maxLsbOrUlp = 0; // 8-bit: codes; 16F: fp16 ulps; 32F: 0
  std::string where;
  size_t skipped = 0;     // ambiguous values not compared
};

// Per value: err <= bound (header); returns the measurement.
Measured checkAgainst(const Image& gpu, const PixelsD& refPixels, double slack, const std::string& what,
                      const std::vector<bool>* skip = nullptr) {
  Measured m;
  const PixelsD out = decode(gpu);
  const PixelsD expected = decode(encode(refPixels, gpu.format));
  EXPECT_EQ(out.rgba.size(), expected.rgba.size()) << what;
  if (out.rgba.size() != expected.rgba.size()) return m;
  for (size_t i = 0; i < out.rgba.size(); ++i) {
    if (skip && (*skip)[i]) {
      ++m.skipped;
      continue;
    }
    const double a = out.rgba[i], e = expected.rgba[i];
    if (!std::isfinite(a) || !std::isfinite(e)) {
      EXPECT_TRUE(std::isfinite(a) == std::isfinite(e)) << what << ": value " << i << ": " << a << " vs " << e;
      continue;
    }
    const double err = std::fabs(a - e);
    double bound, unit = 0;
    if (!isFloat(gpu.format)) {
      // 1 LSB in code space: sRGB codes are compared after decoding, so
      // measure in codes by re-encoding both, in the value's own channel
      // (alpha is stored linearly, colour through the sRGB curve).
      const size_t ch = i % 4;
      PixelsD pa{1, 1, {0, 0, 0, 0}}, pe{1, 1, {0, 0, 0, 0}};
      pa.rgba[ch] = a, pe.rgba[ch] = e;
      const Image one = encode(pa, gpu.format), two = encode(pe, gpu.format);
      unit = std::fabs(double(one.bytes[ch]) - double(two.bytes[ch]));
      bound = tolerance::kRgba8Lsb;
      m.maxLsbOrUlp = std::max(m.maxLsbOrUlp, unit);
      const double ratio = unit / bound;
      if (ratio > m.worst) {
        m.worst = ratio;
        m.where = "value " + std::to_string(i) + ": " + std::to_string(a) + " vs " + std::to_string(e);
      }
      m.maxAbs = std::max(m.maxAbs, err);
      continue;
    }
    if (gpu.format == Format::RGBA16F) {
      bound = tolerance::kRgba16fUlps * halfUlp(e) + slack;
      m.maxLsbOrUlp = std::max(m.maxLsbOrUlp, err / halfUlp(e));
    } else {
      bound = tolerance::rgba32fBound(e) + slack;
    }
    m.maxAbs = std::max(m.maxAbs, err);
    if (err / bound > m.worst) {
      m.worst = err / bound;
      std::ostringstream s;
      s << "value " << i << " (pixel " << i / 4 % out.width << "," << i / 4 / out.width << " ch" << i % 4 << "): " << a
        << " vs " << e;
      m.where = s.str();
    }
  }
  EXPECT_LE(m.worst, 1.0) << what << ": worst " << m.where;
  return m;
}

class LensEffectVsReference : public BackendTest {};

TEST_P(LensEffectVsReference, EveryCaseEveryFormatMatchesTheReference) {
  ReusedChain copy(device(), {{"copy", {}}}, [] {
    ChainOptions o;
    o.outputFormat = Format::RGBA32F;
    return o;
  }());
  for (const LensCase& c : lensCases()) {
    ReusedChain chain(device(), c.steps);
    for (Format format : kFormats) {
      Measured worst;
      std::string worstInput;
      size_t skipped = 0, values = 0;
      for (const auto& input : lensInputs(format)) {
        const Image in = encode(input.pixels, format);
        const Image gpu = chain.run(in);
        ASSERT_FALSE(gpu.bytes.empty()) << c.id;
        const PixelsD view = isSrgb(format) ? decode(copy.run(in)) : decode(in);
        const std::vector<bool> skip = c.ambiguous ? c.ambiguous(view) : std::vector<bool>();
        const Measured m = checkAgainst(gpu, c.reference(view), c.slack,
                                        GetParam() + " " + c.id + " " + std::string(toString(format)) + " " + input.id,
                                        c.ambiguous ? &skip : nullptr);
        skipped += m.skipped, values += view.rgba.size();
        if (m.worst >= worst.worst) worst = m, worstInput = input.id;
      }
      // Ambiguous decisions must stay rare, or the comparison says little
      // (the 1e-4 margin takes 0.2-0.4 % of the values on these images).
      EXPECT_LE(double(skipped), tolerance::kDebandSkippedShare * double(values)) << c.id << " " << toString(format);
      std::cout << "  [lens] " << GetParam() << " " << c.id << " " << toString(format) << ": max abs " << worst.maxAbs
                << (isFloat(format) ? (format == Format::RGBA16F ? ", max fp16 ulp " : "") : ", max LSB ")
                << (format == Format::RGBA32F ? std::string() : std::to_string(worst.maxLsbOrUlp))
                << ", worst/bound " << worst.worst << " (" << worstInput << " " << worst.where << ")"
                << (c.ambiguous ? ", threshold-ambiguous values skipped " + std::to_string(skipped) + " of " +
                                      std::to_string(values)
                                : std::string())
                << "\n";
    }
  }
}

// strength / amount 0: culled by the plan, and (cull off) the shader itself
// returns its input bit for bit.
TEST_P(LensEffectVsReference, OffParametersAreTheIdentity) {
  const std::vector<EffectStep> offs = {{"vignette", {{"strength", 0.0}}},
                                        {"vignette", {{"strength", 0.0}, {"mode", std::string("artistic")}}},
                                        {"chromatic_aberration", {{"amount", 0.0}}},
                                        {"film_grain", {{"amount", 0.0}}},
                                        {"deband", {{"threshold", 0.0}, {"dither", 0.0}, {"iterations", 3}}},
                                        {"lens_distortion", {{"k1", 0.0}, {"k2", 0.0}}},
                                        {"lens_distortion", {{"k1", 0.0}, {"k2", 0.0}, {"invert", true}}}};
  for (const EffectStep& step : offs) {
    ChainOptions noCull;
    noCull.cull = false;
    ReusedChain culled(device(), {step}), computed(device(), {step}, noCull);
    for (Format format : {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F})
      for (const auto& input : lensInputs(format)) {
        const Image in = encode(input.pixels, format);
        for (bool cull : {true, false}) {
          const Image out = (cull ? culled : computed).run(in);
          const Difference d = compare(out, in);
          EXPECT_EQ(d.differingPixels, 0u) << step.name << " cull " << cull << " " << toString(format) << " "
                                           << input.id << ": " << describe(d);
        }
        if (std::string(input.id) == "noise" && format == Format::RGBA16F)
          std::cout << "  [lens] " << GetParam() << " " << step.name << " off: identical (culled and computed)\n";
      }
  }
}

// One frame of film grain at `time` seconds.
Image grainAt(Device& device, const Image& in, const ParamOverrides& params, double time) {
  Chain chain(device, testRegistry(), {});
  if (auto h = chain.insert("film_grain", params); !h) {
    ADD_FAILURE() << h.error().describe();
    return {};
  }
  auto tex = device.createTexture({in.width, in.height, in.format});
  EXPECT_TRUE(bool(tex));
  if (!tex) return {};
  EXPECT_TRUE(bool(device.upload(*tex, in.bytes)));
  auto result = chain.apply({*tex, time, 0.0});
  EXPECT_TRUE(bool(result));
  Image out;
  if (result) {
    out = Image(in.width, in.height, in.format);
    EXPECT_TRUE(bool(device.download(*result, out.bytes)));
  }
  device.destroyTexture(*tex);
  return out;
}

// The frame seed is seed + floor(time * rate): time 1.5 s at 24/s is seed + 36;
// the pattern changes with the frame and is fixed with rate 0.
TEST_P(LensEffectVsReference, FilmGrainFrameSeedFollowsTime) {
  const Image in = encode(support::photoLike(128, 96, 6.0), Format::RGBA32F);
  const ParamOverrides base = {{"amount", 0.1}, {"seed", 5}};
  const Image atTime = grainAt(device(), in, base, 1.5);
  const Image explicitSeed = grainAt(device(), in, {{"amount", 0.1}, {"seed", 41}}, 0.0);
  const Image nextFrame = grainAt(device(), in, base, 1.5 + 1.0 / 24.0 + 1e-4);
  const Image frozen0 = grainAt(device(), in, {{"amount", 0.1}, {"seed", 5}, {"rate", 0.0}}, 0.0);
  const Image frozen1 = grainAt(device(), in, {{"amount", 0.1}, {"seed", 5}, {"rate", 0.0}}, 100.25);
  ASSERT_FALSE(atTime.bytes.empty() || explicitSeed.bytes.empty() || nextFrame.bytes.empty());
  EXPECT_EQ(compare(atTime, explicitSeed).differingPixels, 0u);
  EXPECT_GT(compare(atTime, nextFrame).differingPixels, in.width * in.height / 2);
  EXPECT_EQ(compare(frozen0, frozen1).differingPixels, 0u);
  reference::FilmGrainParams p;
  p.amount = 0.1, p.seed = 5, p.time = 1.5;
  const Measured m = checkAgainst(atTime, reference::filmGrain(decode(in), p), 0.0, GetParam() + " grain at 1.5 s");
  std::cout << "  [lens] " << GetParam() << " film_grain at t=1.5 s: max abs " << m.maxAbs
            << "; t=1.5 == seed+36: yes; next frame differs in " << compare(atTime, nextFrame).differingPixels << " of "
            << in.width * in.height << " pixels\n";
}

// lens_distortion then its inverse (same k1, k2, rgba32f between them) gives
// the input back wherever no sample was clamped: on the gradient (linear
// ramps, which bilinear interpolation reproduces exactly) the residual is the
// inverse's accuracy. Bound 1e-4 (fp32 positions and Newton steps, measured
// below).
TEST_P(LensEffectVsReference, LensDistortionThenInvertIsTheIdentityInside) {
  const PixelsD pixels = support::gradient(128, 96);
  const Image in = encode(pixels, Format::RGBA32F);
  for (const auto& [k1, k2] : {std::pair{0.2, 0.05}, std::pair{-0.15, 0.0}, std::pair{0.5, 0.2}}) {
    ChainOptions options;
    options.intermediateFormat = Format::RGBA32F;
    const Image out = runChainWith(device(), testRegistry(), in,
                                   {{"lens_distortion", {{"k1", k1}, {"k2", k2}}},
                                    {"lens_distortion", {{"k1", k1}, {"k2", k2}, {"invert", true}}}},
                                   options);
    ASSERT_FALSE(out.bytes.empty());
    const PixelsD o = decode(out);
    const double cx = 64, cy = 48, n = std::sqrt(cx * cx + cy * cy);
    const auto inside = [&](double x, double y) { return x >= 0.5 && x <= 127.5 && y >= 0.5 && y <= 95.5; };
    double worst = 0;
    size_t checked = 0;
    for (uint32_t y = 0; y < 96; ++y)
      for (uint32_t x = 0; x < 128; ++x) {
        // Where the inverse read the intermediate, and whether each of the
        // four texels it interpolated read the input without clamping.
        const double ux = (x + 0.5 - cx) / n, uy = (y + 0.5 - cy) / n, rho = std::hypot(ux, uy);
        const double s = rho > 0 ? reference::radialInverse(rho, k1, k2) / rho : 1.0;
        const double px = cx + n * ux * s, py = cy + n * uy * s;
        bool clean = inside(px, py);
        for (double tx : {std::floor(px - 0.5) + 0.5, std::floor(px - 0.5) + 1.5})
          for (double ty : {std::floor(py - 0.5) + 0.5, std::floor(py - 0.5) + 1.5}) {
            const double vx = (tx - cx) / n, vy = (ty - cy) / n, g = 1 + k1 * (vx * vx + vy * vy) + k2 * std::pow(vx * vx + vy * vy, 2);
            clean = clean && inside(cx + n * vx * g, cy + n * vy * g);
          }
        if (!clean) continue;
        ++checked;
        for (int k = 0; k < 4; ++k) worst = std::max(worst, std::fabs(o.at(x, y)[k] - pixels.at(x, y)[k]));
      }
    EXPECT_GT(checked, 1000u);
    EXPECT_LE(worst, 1e-4) << "k1 " << k1 << " k2 " << k2;
    std::cout << "  [lens] " << GetParam() << " lens_distortion k1 " << k1 << " k2 " << k2
              << " then invert: max abs " << worst << " over " << checked << " unclamped pixels of 12288\n";
  }
}

// A banded ramp (64 levels, 4 pixels each) comes closer to the smooth ramp
// through the bands' centres, (x - 1.5) / 252: the mean distance (1/252 for
// the bands) must drop below 60 % of it; a hard edge (0 | 1) is kept exactly.
TEST_P(LensEffectVsReference, DebandSmoothsBandsAndKeepsEdges) {
  PixelsD p{256, 16, std::vector<double>(256 * 16 * 4)};
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 256; ++x) {
      const double band = std::floor(x / 4.0) / 63.0;
      double* c = p.at(x, y);
      c[0] = c[1] = c[2] = y < 12 ? band : (x < 128 ? 0.0 : 1.0);
      c[3] = 1;
    }
  const Image in = encode(p, Format::RGBA16F);
  const Image out = runChain(device(), testRegistry(), in,
                             {{"deband", {{"threshold", 0.02}, {"range", 8.0}, {"iterations", 2}, {"dither", 0.0}}}});
  ASSERT_FALSE(out.bytes.empty());
  const PixelsD o = decode(out), banded = decode(in);
  double before = 0, after = 0;
  size_t count = 0;
  for (uint32_t y = 0; y < 10; ++y)
    for (uint32_t x = 12; x < 244; ++x) {
      const double ideal = (x - 1.5) / 252.0;
      before += std::fabs(banded.at(x, y)[0] - ideal), after += std::fabs(o.at(x, y)[0] - ideal), ++count;
    }
  before /= double(count), after /= double(count);
  EXPECT_LT(after, 0.6 * before);
  EXPECT_EQ(o.at(127, 14)[0], 0.0);
  EXPECT_EQ(o.at(128, 14)[0], 1.0);
  std::cout << "  [lens] " << GetParam() << " deband: mean distance from the smooth ramp " << before << " -> " << after
            << "; edge kept\n";
}

// What `postfx list` shows: the six are built in, consecutive in the
// catalogue's order, with their parameters (registered per backend only
// because ctest runs this binary's tests by backend name; it uses no device).
TEST_P(LensEffectVsReference, CatalogueListsThemWithTheirParameters) {
  const Registry registry = Registry::withBuiltins();
  const auto list = registry.available();
  const std::vector<std::pair<std::string, size_t>> expected = {
      {"vignette", 5}, {"chromatic_aberration", 1}, {"film_grain", 4}, {"cas", 2}, {"deband", 5}, {"lens_distortion", 3}};
  const auto first = std::find_if(list.begin(), list.end(), [](const EffectSummary& e) { return e.name == "vignette"; });
  ASSERT_GE(size_t(list.end() - first), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    const auto& entry = first[std::ptrdiff_t(i)];
    EXPECT_EQ(entry.name, expected[i].first);
    EXPECT_EQ(entry.params.size(), expected[i].second) << entry.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, LensEffectVsReference, ::testing::ValuesIn(backendNames()), backendParamName);

TEST(LensEffectsCrossBackend, GlMatchesVulkan) {
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (const std::string gl : {"glspirv", "glglsl"}) {
    TestBackend& other = sharedBackend(gl);
    DebugMessageGuard glGuard(other);
    for (const LensCase& c : lensCases()) {
      ReusedChain onVulkan(vk.device(), c.steps), onGl(other.device(), c.steps);
      for (Format format : kFormats) {
        size_t differing = 0;
        double maxUlp = 0, maxAbs = 0;
        for (const auto& input : lensInputs(format)) {
          const Image in = encode(input.pixels, format);
          const Image a = onVulkan.run(in);
          const Image b = onGl.run(in);
          const Difference d = compare(b, a);
          differing += d.differingPixels;
          maxUlp = std::max(maxUlp, d.maxUlpHalf), maxAbs = std::max(maxAbs, d.maxAbs);
          EXPECT_EQ(d.nonFinite, 0u) << gl << " " << c.id << " " << input.id;
          EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels) << gl << " " << c.id << " " << input.id << ": " << describe(d);
        }
        std::cout << "  [cross] " << gl << " " << c.id << " " << toString(format) << ": differing pixels " << differing
                  << ", max abs " << maxAbs << ", max fp16 ulp " << maxUlp << " (vs vulkan)\n";
      }
    }
  }
}

}  // namespace
}  // namespace postfx::testing
