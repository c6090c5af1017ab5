// Every tolerance the tests assert, in one place, each with the reason that
// justifies it. docs/testing.md's "Tolerances, and why" table is rendered from
// toleranceRows() (the unit test ToleranceTable.DocumentMatchesTheConstants
// fails when the document and these constants disagree; regenerate with
// `bash tools/tolerance_table.sh`). A test states its bound by naming one of
// these constants or functions, never with a literal of its own.
//
// Units: LSB = one 8-bit code; "fp16 ulp" = the fp16 spacing at the
// reference value's magnitude (support::halfUlp); absolute values are in the
// shader's view of the pixel (decoded, linear for sRGB formats).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace postfx::testing::tolerance {

// --- Every effect against its reference, per target format ------------------
inline constexpr double kRgba8Lsb = 1.0;
inline constexpr double kRgba16fUlps = 2.0;
// Added per fp16 intermediate target of a chain (RGBA16F: in ulps at the
// output; RGBA32F: one fp16 ulp at twice the value, see rgba32fBound).
inline constexpr double kUlpsPerFp16Intermediate = 1.0;
inline constexpr double kRgba32fRelative = 2e-5;

// RGBA32F, per value e of the reference.
inline double rgba32fBound(double e, size_t fp16Intermediates = 0) {
  const double a = std::fabs(e);
  int exp2 = 0;
  std::frexp(std::max(2.0 * a, std::ldexp(1.0, -14)), &exp2);
  const double ulpAtTwice = std::ldexp(1.0, exp2 - 11);
  return kRgba32fRelative * std::max(1.0, a) + double(fp16Intermediates) * ulpAtTwice;
}

// --- GL against Vulkan ---------------------------------------------------------
// Differing pixels allowed between the backends, every path and format,
// except the two below.
inline constexpr size_t kCrossBackendDifferingPixels = 0;
// plasma_glass (RGBA16F): its reflection uses dot() and normalize(), which
// Mesa's GL and Vulkan drivers lower to different arithmetic (the dot() trap
// of docs/testing.md). At most this many fp16 ulps on this share of pixels.
inline constexpr double kCrossBackendPlasmaGlassUlps = 1.0;
inline constexpr double kCrossBackendPlasmaGlassShare = 1e-3;
// motion_blur_velocity's camera velocity output (RGBA32F, pixels): mul()
// with the matrices is dot products, lowered differently by the two drivers.
inline constexpr double kCrossBackendCameraVelocityPx = 1e-4;

// --- The sampler's 8-bit sub-texel weights ------------------------------------
// One bilinear fetch of an 8-bit texture is off by up to this fraction of the
// two texels' difference (Mesa quantises the fraction to 8 bits, rounding).
// A weighted average of such fetches (weights summing to <= 1) is then off by
// < range/512 <= 0.5 LSB before the write rounds, so RGBA8 keeps kRgba8Lsb:
// two values less than 1 LSB apart round to codes at most 1 apart. This holds
// for gaussian_blur and depth_of_field with linear taps, heat_shimmer and
// motion_blur_velocity.
inline constexpr double kSubtexelFraction = 1.0 / 512.0;
// Float targets of an 8-bit input with linear tap pairs, both blur passes:
// <= 2 * kSubtexelFraction of the input's range, absolute, on top of the
// format's bound.
inline constexpr double kLinearTapsRangeFraction = 2.0 * kSubtexelFraction;

// --- gaussian_blur, float targets ---------------------------------------------
// RGBA32F: fp32 sums of terms up to the image's maximum magnitude.
inline constexpr double kBlurSumsRelative = 1e-5;
// A constant through sigma 64 (513 taps) in RGBA16F: the toward-zero write.
inline constexpr double kConstantBlurRgba16fUlps = 1.0;

// --- Downsample paths (blur, depth of field) against their exact reference ----
inline constexpr double kDownsampleRgba32fRelative = 4e-6;
// C = kDownsampleCoordinateUlps * 2^-24 * max(w, h)_level * D (D the largest
// step between neighbouring level texels).
inline constexpr double kDownsampleCoordinateUlps = 2.0 * 3.0;
inline double downsampleCoordinateTerm(double levelExtent, double largestStep) {
  return kDownsampleCoordinateUlps * std::ldexp(1.0, -24) * levelExtent * largestStep;
}
// depth_of_field on the odd photo set: the coordinate term taken as a share
// of the input's range (the blur's measured maximum is 0.37 of it).
inline constexpr double kDofCoordinateRangeFraction = 1e-5;

// --- bloom ---------------------------------------------------------------------
// Per value, the format's own bound (every intermediate is rgba32f, filtered
// at full precision by llvmpipe). A firefly's added energy: within this share
// of the reference's, and under the Karis bound times kBloomFireflyMargin.
inline constexpr double kBloomFireflyEnergyRelative = 0.02;
inline constexpr double kBloomFireflyMargin = 1.05;

// --- fire, clouds, plasma_glass (RGBA16F) ------------------------------------
inline constexpr double kPerturbationFloatAbs = 0.01;

// --- motion_blur_velocity: camera velocity reconstructed from depth -----------
// In pixels, images <= 64 px; and at far/near ratios up to 1e5.
inline constexpr double kCameraVelocityPx = 2e-4;
inline constexpr double kCameraVelocityFarPx = 2e-3;

// --- lens effects: absolute slack of the resampling ones ----------------------
inline constexpr double kChromaticAberrationSlack = 1e-3;
inline constexpr double kDebandSlack = 1e-3;
inline constexpr double kLensDistortionSlack = 2e-3;
// deband: values whose reference decision is within this of its threshold are
// skipped; at most this share of the values.
inline constexpr double kDebandMargin = 1e-4;
inline constexpr double kDebandSkippedShare = 0.01;

// --- fxaa ------------------------------------------------------------------------
// Absolute slack on float targets: the blend offset is a continuous function
// of fp32 lumas (~1e-6 texel off) times neighbour steps up to 6 (HDR).
inline constexpr double kFxaaSlack = 1e-4;
// Where the reference takes a hard decision (early exit, orientation, pair,
// end test, sign) within this of going the other way, both outcomes are
// legitimate (fp32 lumas are ~1e-6 off the double ones; some decisions tie
// exactly in real arithmetic): the GPU must match one of them.
inline constexpr double kFxaaDecisionMargin = 1e-5;
// The property: RMS distance of aliased shapes from their supersampled
// rendering after FXAA below this share of the distance before.
inline constexpr double kFxaaAliasingRatio = 0.75;

// --- smaa ------------------------------------------------------------------------
// Per value the format's own bound, no slack: edge bits and line ends are exact
// (0/1 texels; the searches' bilinear reads are used only as rounded codes),
// the areas are fp32 roundings of exact values, the blend a few fp32 operations.
// The edge tests decide in fp32 (sRGB encode by pow, a luma dot product:
// ~1e-6 off the double values); the test inputs must have no edge decision
// within this of going the other way (the reference counts them).
inline constexpr double kSmaaEdgeMargin = 1e-4;
// The blend's axis decision compares fp32 products of fp32-rounded areas
// (~1e-7 relative): within this share of the larger weight, either axis is
// accepted (and the no-blend test within this of 1e-5).
inline constexpr double kSmaaBlendMargin = 1e-6;
// The property: RMS distance of aliased shapes from their supersampled
// rendering after SMAA below this share of the distance before.
inline constexpr double kSmaaAliasingRatio = 0.75;

// --- Binary and excused-pixel outputs -----------------------------------------
inline constexpr double kCannyMargin = 1e-4;
inline constexpr double kCannyLinearMargin = 1e-2;
inline constexpr size_t kCannyExcusedMin = 8;
inline constexpr double kCannyExcusedShare = 0.15;
// cartoon: fragile within this of a luma step (texels of the 256-entry
// table) or of the outline threshold; at most this share of the pixels.
inline constexpr double kCartoonLumaMargin = 1e-3;
inline constexpr double kCartoonOutlineMargin = 1e-4;
inline constexpr double kCartoonFragileShare = 0.01;
inline constexpr double kEdgesDepthNormalMargin = 1e-3;
inline constexpr double kEdgesDepthNormalExcusedShare = 0.01;

// One row of docs/testing.md's table: what, the bound (rendered from the
// constants above) and why.
struct Row {
  std::string target;
  std::string bound;
  std::string why;
};
std::vector<Row> toleranceRows();
// The Markdown table of toleranceRows(), header included, one line per row.
std::string toleranceTableMarkdown();

// The README's one-sentence summary of the bounds, rendered from the same
// constants (the README may wrap it across lines anywhere).
std::string readmeSummary();

// The markers that enclose the generated table in docs/testing.md.
inline constexpr const char* kTableBegin = "<!-- tolerances:begin (generated from tests/support/tolerances.cpp) -->";
inline constexpr const char* kTableEnd = "<!-- tolerances:end -->";

// The text between the markers in `document` (without the marker lines), or
// an error message naming the missing marker in `error`.
std::string tableBlockOf(const std::string& document, std::string& error);
// `document` with the text between the markers replaced by `table`; empty
// with `error` set when a marker is missing.
std::string withTableBlock(const std::string& document, const std::string& table, std::string& error);
// The lines that differ, by line number: "- docs" (the document's) and
// "+ constants" (the generated one).
std::string lineDiff(const std::string& documented, const std::string& generated);

}  // namespace postfx::testing::tolerance
