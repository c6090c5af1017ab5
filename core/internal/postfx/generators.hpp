// Textures the library generates for effects (never shipped as images).
// An effect file names a generator in its "resources"; the chain calls it
// when the effect is inserted and again whenever a parameter it reads changes.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "postfx/effect.hpp"

namespace postfx {

// A table read from a file, at the file's own size (RGBA floats, row 0 first).
struct FileTexture {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;
};

struct Generator {
  const char* name;
  // Parameters the generator reads (by name); all must be declared by the effect.
  std::span<const char* const> params;
  // Fills `rgba` (4 floats per texel, row-major, row 0 on top: width × height
  // texels of `resource`) from the parameter values.
  void (*generate)(const EffectDescription& effect, const ResourceDesc& resource,
                   std::span<const ParamComponents> values, std::span<float> rgba);
  // 2D maps (any height); the 1D lookups need height 1.
  bool twoDimensional = false;
  // Reads the resource's period / octaves / seed (others refuse those keys).
  bool noiseSettings = false;
  // Tables whose used length depends on the parameters: how many entries
  // (texels from 0) `generate` fills for these values; a "defines" rule
  // {"entries": resource} reads it. Null: not offered.
  uint32_t (*entries)(const EffectDescription& effect, const ResourceDesc& resource,
                      std::span<const ParamComponents> values) = nullptr;
  // File-backed tables (the resource's "file" key names a `file` parameter):
  // reads the parameter's path ("": the generator's default table) when the
  // effect is inserted and whenever the parameter is set; `generate` is not
  // called for them. Null: generated from parameters.
  Result<FileTexture> (*load)(const std::string& path) = nullptr;
};

const Generator* findGenerator(std::string_view name);

// Resource size limits (checked when the effect file is parsed).
inline constexpr uint32_t kMaxResourceSide = 4096;
inline constexpr uint64_t kMaxResourceTexels = uint64_t(1) << 20;
inline constexpr uint32_t kMaxNoiseOctaves = 8;

// ---- 2D maps (tileable where noted). All are computed from integers, + − × ÷
// and sqrt in IEEE double, then rounded to the resource format, so every
// platform and backend gets the same texels.
//
// Lattice hash: mix(h) = lowbias32 (h ^= h >> 16; h *= 0x7feb352d;
// h ^= h >> 15; h *= 0x846ca68b; h ^= h >> 16; all uint32). The lattice value
// of cell corner (i, j) of channel c at octave o is
//   L = (mix(i + mix(j + mix(c + 4·o + mix(seed)))) >> 8) / 2^24   in [0, 1).
double latticeValue(uint32_t i, uint32_t j, uint32_t channel, uint32_t octave, uint32_t seed);
//
// Periodic value noise of channel c at integer texel (x, y) of a W × H map
// (x, y may be any integer; the map repeats with period W, H): octave o has
// P = period · 2^o lattice cells per axis (P must divide W and H), cell size
// cw = W / P, ch = H / P; i = floor(x / cw), fx = (x − i·cw) / cw (texel x
// sits on lattice column i when fx = 0), s(f) = f²(3 − 2f), corners wrapped
// mod P; v_o = bilerp of the four corners by (s(fx), s(fy)); the texel is
// Σ_o 2^-o · v_o / Σ_o 2^-o, in [0, 1).
double periodicNoise(int64_t x, int64_t y, uint32_t channel, const ResourceDesc& r);
//
// "noise": four independent periodic value-noise fields, channels 0..3 in
// R, G, B, A (values in [0, 1)). Settings: width, height, period, octaves, seed.
// "perturbation": the same fields as offsets in [-1, 1): texel = 2·noise − 1,
// two 2D offset fields (R, G) and (B, A). Needs a float format (negative values).
//
// "fire_base" (no settings but the size): the flame shape. With
// u = (x + ½)/W, h = 1 − (y + ½)/H (height above the base: 0 at the bottom
// row, 1 at the top), d = |2u − 1| and half-width w = 1 − 0.9·h:
//   I = max(0, 1 − (d/w)²) · (1 − h),
//   texel = (sat(3I), sat(3I − 1), sat(3I − 2), I)   (black → red → yellow → white).
void fireBaseTexel(uint32_t x, uint32_t y, uint32_t width, uint32_t height, double rgba[4]);
//
// "sphere_env" (no settings but the size): a procedural studio/sky sphere map
// (the classic sphere-map layout: texel (s, t) is the reflection off a unit
// sphere seen from +z). With sx = 2(x + ½)/W − 1, sy = 1 − 2(y + ½)/H,
// (sx, sy) scaled onto the unit circle where r² = sx² + sy² > 1, nz = √(1 − r²):
// R = (2·nz·sx, 2·nz·sy, 2·nz² − 1). Colour of direction R (linear, HDR):
//   Ry ≥ 0: lerp((0.9, 0.9, 0.95), (0.2, 0.4, 0.9), Ry)   sky, horizon → zenith
//   Ry < 0: lerp((0.35, 0.3, 0.25), (0.1, 0.08, 0.06), −Ry)  ground
//   + 4 · sat((Ry − 0.8) · 10)                              overhead light strip
//   + 3 · sat((Rx − 0.75) · 8) · sat((0.4 − |Ry|) · 8)      softbox on the right
// A = 1. A shader looks direction R up at s = Rx/m + ½, t = Ry/m + ½,
// m = 2√(Rx² + Ry² + (Rz + 1)²), texture coordinate (s, 1 − t).
void sphereEnvDirection(double rx, double ry, double rz, double rgb[3]);
void sphereEnvTexel(uint32_t x, uint32_t y, uint32_t width, uint32_t height, double rgba[4]);

// "gaussian_taps" (the gaussian_blur effect; reads sigma, quality, sampling):
// one side of a symmetric 1D kernel of radius ceil(k·σ) (k = 3 or 4 by
// quality; radius 0 when σ < 1e-3: exactly the identity). Weights are
// exp(-i²/2σ²) normalised by their truncated sum, in double, so they sum to 1.
// Texel j holds (weight_j, offset_j, -, 0); texel 0 is the centre (offset 0)
// and its B channel holds the entry count n (texels n.. are zero).
// discrete: entry j is tap i = j (offset j). linear: entry j > 0 is the tap
// pair (2j-1, 2j) as one bilinear fetch: weight w + w', offset at their
// weighted mean (Rákos 2010). A shader sums w0·c(0) + Σ w_j·(c(+o_j) + c(-o_j)).
// Its `entries` is n (1 + radius discrete, 1 + ceil(radius / 2) linear).

// The sepia tone curve of the dependent-read method: entry k holds the YIQ
// sepia colour (display-encoded, clamped to [0,1]) of luma Y = k / (width-1)
// with the effect's I and Q. Exposed for the CPU reference.
void sepiaToneEntry(double y, double i, double q, double rgb[3]);

// "color_lut" (the lut effect; file-backed): the .cube or PNG strip LUT the
// path names, identityLut() for "", in the layout of lutTexture()
// (color_lut.hpp), RGBA32F.

// "cel_steps" (the cartoon effect; reads levels): the step function of cel
// shading on display-encoded luma. Entry k of width covers Y' in
// [k/width, (k+1)/width) and holds, in R, G and B, the linear luminance of the
// level its centre falls in: q_k = sRGB-decode(min(floor((k + ½)/width ·
// L), L − 1) / (L − 1)), L = levels ≥ 2: black stays black, white white.
double celStepEntry(size_t k, size_t width, int levels);

// ---- smaa's tables (core/src/effects/smaa_area.cpp, smaa_search.cpp).
//
// Edge texels (the edge pass's output): R = an edge on the texel's left
// border, G = on its top border, 0 or 1. The edge search reads a pair of
// texels along a line with one bilinear fetch placed ¼ texel from the nearer
// one (the "near" texel, weight ¾; the "far" one ¼) and ⅛ texel from the
// line's own row or column (the "main" one, weight ⅞; the row above or the
// column to the left, the "other", ⅛). Each channel of that read is then
// code/32 with code = 21·near_main + 7·far_main + 3·near_other + 1·far_other.
struct SmaaPairBits {
  bool nearMain = false, farMain = false, nearOther = false, farOther = false;
};
// Decodes a code in [0, 32]; false when no 0/1 edges give it.
bool smaaDecodePair(int code, SmaaPairBits& bits);
//
// "smaa_search" (33 × 33 or more; no settings): texel (x, y) with x the code
// of the crossing channel and y the code of the line's channel (G for a
// horizontal line, R for a vertical one) of the search's last read holds, in
// R, how many of the pair's texels (0, 1, 2) the line still covers when the
// search goes towards −x (or −y), counted from the near texel (the line goes
// on onto a texel when its line bit in the main row is set and no crossing
// edge, in either row, lies on the border crossed to reach it); in G the same
// towards +x (or +y). The line's end texel is then near + 1 − R towards −,
// near − 1 + G towards +. Codes no pair gives hold 0.
struct SmaaSearchStep {
  int towardsNegative = 0, towardsPositive = 0;
};
SmaaSearchStep smaaSearchStep(int lineCode, int crossingCode);
void smaaSearchTable(uint32_t width, uint32_t height, std::span<float> rgba);
//
// "smaa_area" (at least 4·kSmaaAreaTile + 4·kSmaaDiagTile = 344 wide and
// 4·kSmaaAreaTile = 260 high; no settings). Orthogonal lines, in the left
// 260 × 260: the share of a pixel on an orthogonal edge line that takes the
// colour across the line. The line runs along the pixel's border over the pixels from the one at
// distance l before it to the one at distance r after it (d = l + r + 1
// pixels, the pixel at [l, l + 1] along it). At each end a crossing edge (on
// the border past the end texel) lies on the pixel's own side ("down", code
// 1), the far side ("up", 2), both (3) or neither (0). The reconstructed edge
// is a line y(t) across the border (y < 0 on the pixel's side):
//   ends of one crossing each, on the same side s (±½): U, from (0, s) to
//     (d/2, 0) and on to (d, s);
//   one end with one crossing on side s and the other end with one on the
//     opposite side or with both: Z, from s at that end to −s at the other;
//   one crossing at one end and none at the other: L, from s at that end to
//     0 at the middle (d/2);
//   otherwise (none, or both at both ends) no line.
// own = ∫ over [l, l + 1] ∩ the line of max(−y, 0) (the pixel's area past the
// line, which takes the colour across the border), across = ∫ max(y, 0) (the
// neighbour's area past the line, which takes this pixel's). Texel
// (c_l·T + l, c_r·T + r), T = kSmaaAreaTile, holds (own, across, 0, 1).
// Distances 0..64: a search of s reads ends at most 2s texels away towards +
// (it starts at the next texel) and 2s − 1 towards −; s ≤ 32.
inline constexpr uint32_t kSmaaAreaTile = 65;
inline constexpr int kSmaaCrossingNone = 0, kSmaaCrossingDown = 1, kSmaaCrossingUp = 2, kSmaaCrossingBoth = 3;
struct SmaaArea {
  double own = 0, across = 0;
};
SmaaArea smaaOrthogonalArea(int leftCode, int rightCode, int leftDistance, int rightDistance);
//
// Diagonal lines, from x = 4·kSmaaAreaTile: a run of n = f + l + 1 pixels
// along a 45° staircase of single steps (the pixel f after its first end, l
// before its last, u = f + ½ along it), each cut at one corner by the line
// through the steps' midpoints. At each end the edge past the run goes on
// so that the line bends into the pixels (code 1, offset +½), away from them
// (2, −½), or tells nothing (0; 3 both ways, also 0). Offset o(u) as the
// orthogonal shapes with n for d: U (equal ends) o = e·|2u/n − 1|; Z o =
// e_f + (e_l − e_f)·u/n; L from a single end to 0 at the middle, 0 beyond;
// none: 0. With s = clamp(½ + o, 0, 1) the leg the line cuts off the pixel's
// corner (the line taken at 45° within the pixel): own = s²/2, across =
// (1 − s)²/2 (the pixel across the border on the corner's side, cut by the
// same line). Texel (4·kSmaaAreaTile + c_f·kSmaaDiagTile + f, c_l·kSmaaDiagTile + l).
inline constexpr uint32_t kSmaaDiagTile = 21;  // distances 0..20: diagonal searches of up to 20 steps
inline constexpr int kSmaaDiagNone = 0, kSmaaDiagInto = 1, kSmaaDiagAway = 2;
SmaaArea smaaDiagonalArea(int firstCode, int lastCode, int firstDistance, int lastDistance);
void smaaAreaTable(uint32_t width, uint32_t height, std::span<float> rgba);

}  // namespace postfx
