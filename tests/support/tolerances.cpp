#include "support/tolerances.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace postfx::testing::tolerance {
namespace {

// A constant as the document writes it: k/512 for the sampler's sub-texel
// fractions, the shortest exact scientific form below 0.01 ("2e-5"), else %g.
std::string num(double v) {
  char buf[32];
  const double k = v * 512.0;
  if (v > 0 && v < 0.05 && k == std::floor(k)) {
    std::snprintf(buf, sizeof buf, "%g/512", k);
    return buf;
  }
  if (v != 0 && std::fabs(v) < 0.01) {
    for (int p = 0; p < 17; ++p) {
      std::snprintf(buf, sizeof buf, "%.*e", p, v);
      if (std::strtod(buf, nullptr) == v) break;
    }
  } else {
    std::snprintf(buf, sizeof buf, "%g", v);
  }
  std::string s = buf;
  for (const char* from : {"e-0", "e+0"}) {
    const size_t at = s.find(from);
    if (at != std::string::npos) s.replace(at, 3, std::string(from).substr(0, 2));
  }
  return s;
}
std::string num(size_t v) { return std::to_string(v); }
std::string percent(double share) { return num(share * 100.0) + " %"; }

}  // namespace

std::vector<Row> toleranceRows() {
  return {
      {"RGBA8", num(kRgba8Lsb) + " LSB",
       "the GPU evaluates in fp32 and rounds; values within fp32 noise of a rounding boundary may take the "
       "neighbouring code"},
      {"RGBA8_SRGB", num(kRgba8Lsb) + " LSB, from the hardware-decoded input",
       "llvmpipe's sRGB decode is an approximation (up to 1.2e-3 off the exact curve near 0.7, always inside the "
       "code's bin — `DeviceTest.SrgbSurvivesACopyAndDecodesOnRead`); sepia's blue in linear light subtracts 0.22 "
       "and would amplify that into 3 codes in the darks, so the reference starts from what the shader read"},
      {"lut, RGBA8_SRGB input", num(kRgba8Lsb) + " LSB from the exact input (exact sRGB curve) in the display domain; "
       "from the hardware-decoded input for tables applied in linear light",
       "in the display domain the shader re-encodes what it read, so the decode's approximation stays inside each "
       "code's bin (measured 1 LSB); a linear-light table carries it into the dark output codes (measured 2 LSB from "
       "the exact start, 1 from the hardware's)"},
      {"RGBA16F",
       num(kRgba16fUlps) + " fp16 ulps at the reference's magnitude (+" + num(kUlpsPerFp16Intermediate) +
           " per fp16 intermediate)",
       "llvmpipe rounds fp16 writes toward zero (docs/platform-notes.md), the reference to nearest: 1 ulp; fp32 pow "
       "in the sRGB curves and 8-bit sub-texel lerp weights in the LUT: < 1 ulp"},
      {"RGBA32F",
       num(kRgba32fRelative) + " × max(1, \\|e\\|) per value e (+" + num(kUlpsPerFp16Intermediate) +
           " fp16 ulp at 2\\|e\\| per fp16 intermediate)",
       "fp32 pow/exp2 approximations (~1e-6 relative); LUT lerp weights quantised to 8 bits: ≤ (1/255)/512 ≈ 8e-6; "
       "relative to each value, never to the image's maximum"},
      {"GL vs Vulkan",
       num(kCrossBackendDifferingPixels) +
           " differing pixels: every effect case, resampling path, scene-buffer effect, motion blur and perturbation, "
           "every format — except plasma_glass (RGBA16F: ≤ " +
           num(kCrossBackendPlasmaGlassUlps) + " fp16 ulp on ≤ " + percent(kCrossBackendPlasmaGlassShare) +
           " of the pixels; measured 1 ulp on 3 of 5917) and motion_blur_velocity's velocity output (≤ " +
           num(kCrossBackendCameraVelocityPx) + " px; measured 3.1e-5; its blur is bit-identical)",
       "same SPIR-V, same Mesa code generator; the passes sample at `SV_Position` (never TEXCOORD0) and write dot "
       "products out (the two traps below). The two exceptions still call `dot()`/`normalize()` (plasma_glass's "
       "reflection) and `mul()` with a matrix (the velocity reconstruction), which the drivers lower differently"},
      {"8-bit textures read through linear filtering (gaussian_blur and depth_of_field with linear taps, "
       "heat_shimmer, motion_blur_velocity)",
       "RGBA8 " + num(kRgba8Lsb) + " LSB; float targets the format's bound + " + num(kLinearTapsRangeFraction) +
           " × the input's range, absolute (two blur passes)",
       "the sampler quantises each fetch's sub-texel fraction to 8 bits (≤ " + num(kSubtexelFraction) +
           " of the two texels' difference); weights summing to ≤ 1 keep the unrounded error below 0.5 LSB, and two "
           "values less than 1 LSB apart round to codes at most 1 apart. Measured: 1 LSB; 1.07e-3 unrounded into "
           "RGBA32F (0.27 of the float term)"},
      {"gaussian_blur, float targets",
       "RGBA16F " + num(kRgba16fUlps) + " fp16 ulps; RGBA32F " + num(kBlurSumsRelative) +
           " × max(1, the image's maximum); a constant through σ 64 in RGBA16F " + num(kConstantBlurRgba16fUlps) +
           " fp16 ulp",
       "fp32 sums of up to 513 terms as large as the image's maximum; llvmpipe's toward-zero fp16 write"},
      {"downsample paths (blur, depth of field) vs their exact reference",
       "RGBA8 " + num(kRgba8Lsb) + " LSB; RGBA16F " + num(kRgba16fUlps) + " fp16 ulps + C; RGBA32F " +
           num(kDownsampleRgba32fRelative) + "·max(1,\\|e\\|) + C",
       "C = " + num(kDownsampleCoordinateUlps) +
           "·2⁻²⁴·max(w,h)_level·D, the up pass's fp32 sampling coordinate times the largest step D between "
           "neighbouring level texels; depth_of_field takes C as " +
           num(kDofCoordinateRangeFraction) + " × the input's range (2.7× its measured maximum)"},
      {"bloom",
       "the format's bound per value (RGBA8 " + num(kRgba8Lsb) + " LSB, RGBA16F " + num(kRgba16fUlps) +
           " fp16 ulps, RGBA32F " + num(kRgba32fRelative) + " × max(1, \\|e\\|)); a firefly's added energy within " +
           percent(kBloomFireflyEnergyRelative) + " of the reference's and under intensity·4/3·Gx·Gy × " +
           num(kBloomFireflyMargin),
       "every intermediate (bright, downs, both blur passes) is rgba32f, which llvmpipe filters at full precision, "
       "so the linear taps and the bilinear up add only fp32 arithmetic. Measured: RGBA8 1 LSB, RGBA16F 1 ulp, "
       "RGBA32F 0.004 of the bound. Hardware that quantises float filtering would need intensity × the deepest "
       "level's maximum × 4/512 more"},
      {"fire, clouds, plasma_glass", "RGBA16F " + num(kPerturbationFloatAbs) + " absolute",
       "the flame and environment maps go through 8-bit sub-texel weights: ≤ 1/512 of steps up to ~4 (≤ 0.008), "
       "plus the fp16 write (≤ 0.001 at the fire's ~2)"},
      {"motion_blur_velocity (camera velocity from depth)",
       num(kCameraVelocityPx) + " px (" + num(kCameraVelocityFarPx) + " px at far/near up to 1e5)",
       "fp32 ndc and reprojection round at ~2⁻²⁴ relative on images ≤ 64 px (measured ≤ 4e-5 px); far below the "
       "sampler's 1/256 px position quantisation"},
      {"chromatic_aberration, deband, lens_distortion",
       "the format's bound + " + num(kChromaticAberrationSlack) + ", " + num(kDebandSlack) + ", " +
           num(kLensDistortionSlack) + " absolute; deband skips values within " + num(kDebandMargin) +
           " of its threshold, at most " + percent(kDebandSkippedShare) + " of them",
       "fp32 sample positions up to ~520 texels times neighbour steps up to the HDR highlight 6; deband's hard "
       "threshold decides in fp32"},
      {"fxaa",
       "the format's bound + " + num(kFxaaSlack) +
           " absolute in float formats, against one of the reference's outcomes: its own, or one with its hard "
           "decisions within " + num(kFxaaDecisionMargin) +
           " of flipping flipped; on aliased shapes the RMS distance from a 16×16-supersampled rendering must drop "
           "below " + num(kFxaaAliasingRatio) + " of the aliased one's",
       "the blend offset is continuous in fp32 lumas (~1e-6 texel off, times steps up to the HDR highlight 6); the "
       "early exit, orientation, pair and end-of-edge tests decide in fp32, and some tie exactly in real arithmetic "
       "(a two-colour edge at a 1.5-texel step: \\|end\\| = gradient/4), where rounding decides"},
      {"smaa",
       "the format's bound per value (RGBA8 " + num(kRgba8Lsb) + " LSB, RGBA16F " + num(kRgba16fUlps) +
           " fp16 ulps, RGBA32F " + num(kRgba32fRelative) +
           " × max(1, \\|e\\|)); inputs with no edge decision within " + num(kSmaaEdgeMargin) +
           " of flipping; either blend axis where the decision is within " + num(kSmaaBlendMargin) +
           " of the larger weight; on aliased shapes the RMS distance from a 16×16-supersampled rendering must drop "
           "below " + num(kSmaaAliasingRatio) + " of the aliased one's",
       "edge bits and line ends are exact (0/1 texels; the searches' bilinear reads are used only as rounded "
       "codes), areas are fp32 roundings of exact values and the blend is a few fp32 operations; the edge tests "
       "decide in fp32 (pow, a luma sum: ~1e-6 off), the axis compares fp32 products"},
      {"canny (binary output)",
       "every pixel equal, except where a decision is within " + num(kCannyMargin) + " (" +
           num(kCannyLinearMargin) +
           " with linear pre-blur taps) of going the other way, and what hysteresis connects to such pixels; at "
           "most max(" +
           num(kCannyExcusedMin) + ", " + percent(kCannyExcusedShare) + " of the edge pixels) excused (measured ≤ 11 %)",
       "the reference decides in double; fp32 magnitudes differ by ≤ ~1e-5 (Sobel) and 8-bit sub-texel taps move "
       "blurred values by ~1e-3, so ties and near-threshold pixels may flip; anything else is a bug. The "
       "hysteresis run count must equal the reference's breadth-first prediction whenever no pixel differs"},
      {"cartoon",
       num(kRgba8Lsb) + " LSB except fragile pixels (a luma step within " + num(kCartoonLumaMargin) +
           ", the outline threshold within " + num(kCartoonOutlineMargin) + "); at most " +
           percent(kCartoonFragileShare) + " of the pixels fragile (measured 0)",
       "fp32 pow/sqrt near a decision"},
      {"edges_depth_normal (binary output)",
       "every pixel equal except where the tested quantity is within " + num(kEdgesDepthNormalMargin) +
           " of its threshold; at most " + percent(kEdgesDepthNormalExcusedShare) + " of the pixels excused",
       "fp32 division and the rgba16f normals' quantisation (\\|n\\|² off 1 by ≤ 1e-3)"},
      {"repeated passes", "exact run counts, exact changed-pixel counts",
       "integer state; the detector sums counts ≤ 2^24 in fp32"},
  };
}

std::string readmeSummary() {
  return "(" + num(kRgba8Lsb) + " LSB on 8-bit targets, " + num(kRgba16fUlps) + " fp16 ulps on RGBA16F, " +
         num(kRgba32fRelative) +
         " relative per value on RGBA32F, with the exceptions the table states and justifies), and GL to Vulkan "
         "byte for byte in every format, except plasma_glass (" +
         num(kCrossBackendPlasmaGlassUlps) + " fp16 ulp on at most " + percent(kCrossBackendPlasmaGlassShare) +
         " of the pixels) and motion_blur_velocity's velocity output (" + num(kCrossBackendCameraVelocityPx) + " px).";
}

std::string toleranceTableMarkdown() {
  std::ostringstream out;
  out << "| target | bound | why |\n|---|---|---|\n";
  for (const Row& r : toleranceRows()) out << "| " << r.target << " | " << r.bound << " | " << r.why << " |\n";
  return out.str();
}

}  // namespace postfx::testing::tolerance

namespace postfx::testing::tolerance {
namespace {

// [begin, end) of the block between the marker lines, or npos with `error`.
std::pair<size_t, size_t> blockRange(const std::string& doc, std::string& error) {
  const size_t b = doc.find(kTableBegin);
  if (b == std::string::npos) {
    error = std::string("marker '") + kTableBegin + "' not found";
    return {std::string::npos, std::string::npos};
  }
  const size_t start = doc.find('\n', b);
  const size_t e = doc.find(kTableEnd, b);
  if (start == std::string::npos || e == std::string::npos) {
    error = std::string("marker '") + kTableEnd + "' not found after '" + kTableBegin + "'";
    return {std::string::npos, std::string::npos};
  }
  return {start + 1, e};
}

std::vector<std::string> linesOf(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

std::string tableBlockOf(const std::string& document, std::string& error) {
  const auto [b, e] = blockRange(document, error);
  return b == std::string::npos ? std::string() : document.substr(b, e - b);
}

std::string withTableBlock(const std::string& document, const std::string& table, std::string& error) {
  const auto [b, e] = blockRange(document, error);
  if (b == std::string::npos) return {};
  return document.substr(0, b) + table + document.substr(e);
}

std::string lineDiff(const std::string& documented, const std::string& generated) {
  const std::vector<std::string> a = linesOf(documented), g = linesOf(generated);
  std::ostringstream out;
  for (size_t i = 0; i < std::max(a.size(), g.size()); ++i) {
    const std::string* x = i < a.size() ? &a[i] : nullptr;
    const std::string* y = i < g.size() ? &g[i] : nullptr;
    if (x && y && *x == *y) continue;
    out << "line " << i + 1 << " of the table:\n";
    if (x) out << "- docs:      " << *x << "\n";
    if (y) out << "+ constants: " << *y << "\n";
  }
  return out.str();
}

}  // namespace postfx::testing::tolerance
