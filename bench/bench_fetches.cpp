// How many texture reads a planned pass makes per output pixel: the fetch
// floor's count (bench_floor.hpp). One rule per (effect, pass), read from
// the shader; docs/benchmarks.md has the same table in words.
//
// The counting rule: every Load or SampleLevel of an image the pass's result
// depends on — the effect's input, an earlier pass, a scene buffer, a
// history, or a data map of the effect (LUT, noise, flame, environment) — on
// the path a pixel inside the effect's region takes (early exits of
// data-dependent branches not taken). pfx_sample_clamped / pfx_sample_wrapped
// (postfx/lens.hlsli, perturb.hlsli) are 4 Loads (a bilinear lookup by hand);
// a hardware-filtered SampleLevel is 1. Not counted: reads of a weights table
// (gaussian_blur's `taps`: the floor's constant weights stand for them) and
// GetDimensions. Block loops (resample's down, auto_exposure's log_luma and
// reduce) count their nominal block, ceil(in/out) per axis.
#include <cmath>
#include <vector>

#include "bench_floor.hpp"

namespace postfx::bench {
namespace {

uint32_t ceilDiv(uint32_t a, uint32_t b) { return (a + b - 1) / b; }

uint32_t block(const TextureDesc& in, const TextureDesc& out) {
  return ceilDiv(in.width, out.width) * ceilDiv(in.height, out.height);
}

// gaussian_blur.hlsl's horizontal or vertical pass: the centre plus, per
// side, one fetch per tap (discrete) or per bilinear tap pair (linear);
// radius ceil(k·σ') with σ' = σ / downsample.
uint32_t blurTaps(double sigma, const std::string& quality, const std::string& sampling, double downsample) {
  const double k = quality == "4sigma" ? 4.0 : 3.0;
  const double s = sigma / downsample;
  const uint32_t radius = s < 1e-3 ? 0 : uint32_t(std::ceil(k * s));
  const uint32_t perSide = sampling == "linear" ? (radius + 1) / 2 : radius;
  return 1 + 2 * perSide;
}

// fxaa.hlsl: the 3×3, the blend's bilinear (4), and per search side the
// positions looked at (every reach but the last): 2 Loads where the reach in
// half texels is even (a texel pair across the edge), 4 where it is odd.
uint32_t fxaaFetches(const std::string& preset) {
  const std::vector<int> halfSteps = preset == "10"   ? std::vector<int>{3, 6, 24}
                                     : preset == "12" ? std::vector<int>{2, 3, 4, 8, 24}
                                     : preset == "15" ? std::vector<int>{2, 3, 4, 4, 4, 4, 8, 24}
                                     : preset == "20" ? std::vector<int>{3, 4, 16}
                                     : preset == "29" ? std::vector<int>{2, 3, 4, 4, 4, 4, 4, 4, 4, 4, 8, 16}
                                                      : std::vector<int>{2, 2, 2, 2, 2, 3, 4, 4, 4, 4, 8, 16};
  uint32_t fetches = 9 + 4;
  int reach = 0;
  for (size_t k = 0; k + 1 < halfSteps.size(); ++k) reach += halfSteps[k], fetches += 2 * (reach % 2 ? 4 : 2);
  return fetches;
}

}  // namespace

std::optional<uint32_t> fetchesPerPixel(const std::string& effect, const std::string& pass, const ParamLookup& param,
                                        const PassSizes& sizes) {
  auto num = [&](const char* name) { return param.number(name); };
  auto str = [&](const char* name) { return param.text(name); };
  const std::string e = effect, p = pass;
  // Per-pixel effects: one Load of the input.
  if ((e == "monochrome" || e == "tonemap" || e == "vignette" || e == "film_grain") && p == "main") return 1;
  if (e == "sepia" && p == "main") return str("method") == "lut" ? 2 : 1;  // + the tone LUT
  if (e == "chromatic_aberration" && p == "main") return 1 + 4 + 4;          // centre + red and blue, bilinear by hand
  if (e == "lens_distortion" && p == "main") return 4;                       // one bilinear lookup by hand
  if (e == "cas" && p == "main") return str("upscale") == "1" ? 5 : 16;      // the cross; upscaled: 4x4 around the sample
  // lut: colour + the table's 3-texel header + the cell's entries (a 3D
  // table, as the benchmark's default identity table is: 8 trilinear, 4
  // tetrahedral; a 1D table would read 6).
  if (e == "lut" && p == "main") return 1 + 3 + (str("interpolation") == "tetrahedral" ? 4 : 8);
  if (e == "fxaa" && p == "main") return fxaaFetches(str("preset"));
  // smaa: edges 7 (centre, left, top; past the early exit right, bottom and
  // the two beyond left and top); weights, a pixel with both edges on no
  // diagonal run whose searches run every step: its edges, the diagonal
  // tests (5: "/" reads it and its two diagonal neighbours, "\" it and its
  // right neighbour; none at max_search_steps_diag 0), and per axis
  // 2 · max_search_steps bilinear pair reads, 2 search-table reads, 4
  // crossing Loads, 1 area read and 4 corner Loads (a pixel on a diagonal
  // run reads fewer: 2 · max_search_steps_diag + 9); blend 3 weights + the
  // colour and 2 neighbours.
  if (e == "smaa") {
    if (p == "edges") return 7;
    if (p == "weights")
      return 1 + (num("max_search_steps_diag") > 0 ? 5 : 0) + 2 * (2 * uint32_t(num("max_search_steps")) + 11);
    if (p == "blend") return 6;
  }
  if (e == "deband" && p == "main") return 1 + 16 * uint32_t(num("iterations"));  // 4 bilinear-by-hand per iteration
  if (e == "edges_color_difference" && p == "main") return 5;                // centre + 4 neighbours
  if (e == "sobel" && p == "main") return 8;                                 // 3×3 without the centre
  if (e == "edges_depth_normal" && p == "main") return 1 + 5 + 1 + 4;        // colour, depth cross, normal cross
  if (e == "heat_shimmer" && (p == "main" || p == "scene_mask")) return p == "main" ? 2 : 3;  // (mask,) colour, displaced
  if (e == "clouds") return p == "sky" ? 1 + 1 + 8 : 1 + 8;                  // (depth,) colour, 2 noise lookups by hand
  if (e == "fire") return p == "main" ? 1 + 12 + 1 : 1 + 12 + 1 + uint32_t(num("height"));  // colour, 3 noise, flame (, mask scan)
  if (e == "plasma_glass" && p == "main") return 1 + 1 + 12 + 1 + 1;        // colour, mask, 3 flow, normal, environment
  if (e == "cartoon") {
    if (p == "cel") return 2;                                                // colour + the steps LUT
    if (p == "outline_sobel") return 8 + 1;                                  // Sobel of the input + the cel colour
    if (p == "outline_scene") return 1 + 10;                                 // cel colour + depth/normal crosses
  }
  if (e == "gaussian_blur" || e == "depth_of_field" || e == "bloom" || e == "canny") {
    if (p == "horizontal" || p == "vertical") {
      const double down = e == "gaussian_blur" || e == "depth_of_field" ? std::strtod(str("downsample").c_str(), nullptr) : 1.0;
      return blurTaps(num("sigma"), str("quality"), str("sampling"), down);
    }
    if (p == "down") return block(sizes.chainInput, sizes.output);           // box over the factor²
    if (p.rfind("down", 0) == 0) return block(sizes.previous, sizes.output); // bloom's down2..6: 2×2
    if (p == "up") return 1;                                                 // one bilinear sample
  }
  if (e == "bloom") {
    if (p == "bright") return 4;                                             // 2×2 block
    if (p == "combine") return 2;                                            // colour + the blurred level
  }
  if (e == "canny") {
    if (p == "gradient") return 8;                                           // Sobel
    if (p == "suppress") return 3;                                           // gradient + 2 along it
    if (p == "hysteresis") return 9;                                         // state + 8 neighbours, per run
    if (p == "output") return 1;
  }
  if (e == "depth_of_field") {
    if (p == "coc") return 1;                                                // depth
    if (p == "composite") return 3;                                          // colour, blurred, CoC
  }
  if (e == "auto_exposure") {
    if (p == "log_luma" || p == "reduce") return block(p == "log_luma" ? sizes.chainInput : sizes.previous, sizes.output);
    if (p == "adapt" || p == "apply") return 2;                              // (level, history) / (colour, scale)
  }
  if (e == "motion_blur_velocity" && (p == "main" || p == "reconstructed")) return 1 + uint32_t(num("samples"));
  if (e == "motion_blur_velocity" && (p == "from_depth" || p == "from_both")) return p == "from_depth" ? 1 : 2;
  if (e == "motion_blur_accumulate") {
    if (p == "age") return 1;                                                // its own previous value
    if (p == "frame1" || p == "frame2" || p == "frame3") return 1;           // a copy
    if (p == "combine") return 1 + 3 + 1;                                    // now, 3 older frames, age
  }
  if (e == "motion_blur_feedback") return p == "history" ? 2 : 1;            // blend: colour + history; show: 1
  return std::nullopt;
}

}  // namespace postfx::bench
