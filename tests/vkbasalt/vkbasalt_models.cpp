#include "vkbasalt/vkbasalt_models.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "reference/reference_fxaa.hpp"
#include "reference/reference_lens.hpp"
#include "reference/reference_smaa.hpp"

namespace postfx::vkbasalt {

const std::vector<EffectMatch>& effectMatches() {
  // postfx's parameter ranges and vkBasalt's keys: shaders_src/effects/*.pfx
  // and vkBasalt's documented vkBasalt.conf. Where vkBasalt hard-codes a
  // choice (FXAA quality preset 39), postfx is set to the same.
  static const std::vector<EffectMatch> table = {
      {"lut", "lut:file={cube}:interpolation=trilinear:domain=display", "lutFile = {cube}\n", "yes"},
      {"cas", "cas:sharpness=0.4", "casSharpness = 0.4\n",
       "no: vkBasalt sharpens sRGB-encoded values with the 3x3 soft min/max (CAS_BETTER_DIAGONALS); "
       "postfx linear values with the cross min/max"},
      {"fxaa", "fxaa:preset=39:subpix=0.75:edge_threshold=0.166:edge_threshold_min=0.0833",
       "fxaaQualitySubpix = 0.75\nfxaaQualityEdgeThreshold = 0.166\nfxaaQualityEdgeThresholdMin = 0.0833\n",
       "no: vkBasalt's luma is linear green (FXAA_GREEN_AS_LUMA read through an sRGB view); "
       "postfx's sqrt of the Rec.709 luminance"},
      {"deband", "deband:range=16:iterations=1", "debandRange = 16\ndebandIterations = 1\n",
       "no: different algorithms (vkBasalt: haasn's fuzzy-logic deband with ordered dither, as ReShade's "
       "Deband.fx; postfx: threshold replacement with hashed triangular dither)"},
      {"smaa", "smaa:threshold=0.05:max_search_steps=32:max_search_steps_diag=16:corner_rounding=25",
       "smaaEdgeDetection = luma\nsmaaThreshold = 0.05\nsmaaMaxSearchSteps = 32\nsmaaMaxSearchStepsDiag = 16\n"
       "smaaCornerRounding = 25\n",
       "partly: the same passes and orthogonal patterns; postfx's diagonal areas follow its own definition "
       "(docs/effects.md), and its edges and search use no predication or reprojection"},
  };
  return table;
}

const EffectMatch* findEffect(const std::string& name) {
  for (const EffectMatch& e : effectMatches())
    if (e.name == name) return &e;
  return nullptr;
}

namespace {

double sCurve(double x) { return x - 0.06 * std::sin(2.0 * std::numbers::pi * x); }

}  // namespace

reference::LutTable testLut() {
  reference::LutTable t;
  t.dimensions = 3;
  t.size = 17;
  t.rgb.resize(size_t(17) * 17 * 17 * 3);
  const double warm[3] = {0.035, 0.0, -0.035};
  for (int b = 0; b < 17; ++b)
    for (int g = 0; g < 17; ++g)
      for (int r = 0; r < 17; ++r) {
        const double c[3] = {r / 16.0, g / 16.0, b / 16.0};
        const double y = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
        double* o = &t.rgb[(size_t(r) + 17 * (size_t(g) + 17 * size_t(b))) * 3];
        for (int k = 0; k < 3; ++k) o[k] = std::clamp(sCurve(y + (c[k] - y) * 0.8) + warm[k], 0.0, 1.0);
      }
  return t;
}

std::string testLutCube() {
  const reference::LutTable t = testLut();
  std::string s = "TITLE \"postfx vs vkBasalt test LUT\"\nLUT_3D_SIZE 17\n";
  char line[96];
  for (size_t i = 0; i < t.rgb.size(); i += 3) {
    std::snprintf(line, sizeof line, "%.9f %.9f %.9f\n", t.rgb[i], t.rgb[i + 1], t.rgb[i + 2]);
    s += line;
  }
  return s;
}

PixelsD casDiagonals(const PixelsD& in, double sharpness) {
  PixelsD out = in;
  const double peak = -1.0 / (8.0 + (5.0 - 8.0) * sharpness);
  const auto at = [&](int x, int y, int k) {
    x = std::clamp(x, 0, int(in.width) - 1), y = std::clamp(y, 0, int(in.height) - 1);
    return std::clamp(in.at(uint32_t(x), uint32_t(y))[k], 0.0, 1.0);
  };
  for (int y = 0; y < int(in.height); ++y)
    for (int x = 0; x < int(in.width); ++x)
      for (int k = 0; k < 3; ++k) {
        const double b = at(x, y - 1, k), d = at(x - 1, y, k), e = at(x, y, k), f = at(x + 1, y, k),
                     h = at(x, y + 1, k);
        const double a = at(x - 1, y - 1, k), c = at(x + 1, y - 1, k), g = at(x - 1, y + 1, k),
                     i = at(x + 1, y + 1, k);
        const double crossMin = std::min({b, d, e, f, h}), crossMax = std::max({b, d, e, f, h});
        const double mn = crossMin + std::min({crossMin, a, c, g, i});  // 2x the soft minimum
        const double mx = crossMax + std::max({crossMax, a, c, g, i});  // 2x the soft maximum
        const double amp = mx > 0 ? std::sqrt(std::clamp(std::min(mn, 2.0 - mx) / mx, 0.0, 1.0)) : 0.0;
        const double w = amp * peak;
        out.at(uint32_t(x), uint32_t(y))[k] = std::clamp((w * (b + d + f + h) + e) / (1.0 + 4.0 * w), 0.0, 1.0);
      }
  return out;
}

namespace {

// The same bytes read as another format (the swapchain image's UNORM or sRGB view).
Image reinterpret(const Image& img, Format f) {
  Image out = img;
  out.format = f;
  return out;
}

Image opaque(Image img) {
  for (size_t i = 3; i < img.bytes.size(); i += 4) img.bytes[i] = 255;
  return img;
}

reference::FxaaParams fxaaParams(const std::string& luma) {
  reference::FxaaParams p;
  p.preset = "39";
  p.luma = luma;
  p.subpix = 0.75;
  p.edgeThreshold = 0.166;
  p.edgeThresholdMin = 0.0833;
  return p;
}

}  // namespace

std::optional<Image> vkbasaltModel(const std::string& effect, const Image& captured) {
  if (effect == "cas") {  // UNORM view: encoded values in, encoded values out
    const PixelsD e = decode(reinterpret(captured, Format::RGBA8_UNORM));
    return opaque(reinterpret(encode(casDiagonals(e, 0.4), Format::RGBA8_UNORM), Format::RGBA8_SRGB));
  }
  if (effect == "fxaa") {  // sRGB view: linear values; luma = green
    PixelsD l = decode(reinterpret(captured, Format::RGBA8_SRGB));
    for (size_t i = 0; i < l.rgba.size(); i += 4) l.rgba[i + 3] = l.rgba[i + 1];
    return opaque(encode(reference::fxaa(l, fxaaParams("alpha")), Format::RGBA8_SRGB));
  }
  if (effect == "lut") {  // UNORM view: the table applied to the encoded values as they are
    const PixelsD e = decode(reinterpret(captured, Format::RGBA8_UNORM));
    reference::LutOptions o;
    o.display = false;
    return opaque(reinterpret(encode(reference::colorLut(e, testLut(), o), Format::RGBA8_UNORM), Format::RGBA8_SRGB));
  }
  return std::nullopt;
}

std::optional<Image> postfxReference(const std::string& effect, const Image& captured) {
  const PixelsD l = decode(reinterpret(captured, Format::RGBA8_SRGB));
  if (effect == "cas") return opaque(encode(reference::cas(l, 0.4), Format::RGBA8_SRGB));
  if (effect == "fxaa") return opaque(encode(reference::fxaa(l, fxaaParams("computed")), Format::RGBA8_SRGB));
  if (effect == "lut") {
    reference::LutOptions o;
    o.display = true;
    return opaque(encode(reference::colorLut(l, testLut(), o), Format::RGBA8_SRGB));
  }
  if (effect == "deband") {
    reference::DebandParams p;
    p.range = 16;
    p.iterations = 1;
    return opaque(encode(reference::deband(l, p), Format::RGBA8_SRGB));
  }
  if (effect == "smaa") {  // the table's settings
    reference::SmaaParams p;
    p.threshold = 0.05, p.maxSearchSteps = 32, p.maxSearchStepsDiag = 16, p.cornerRounding = 25;
    return opaque(encode(reference::smaa(l, p), Format::RGBA8_SRGB));
  }
  return std::nullopt;
}

}  // namespace postfx::vkbasalt
