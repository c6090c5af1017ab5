// FXAA, the quality path of Lottes' FXAA 3.11, in texel coordinates (pixel
// centres at k + 0.5). With L(q) the luma of texel q (see fxaa_luma) and M, N,
// S, W, E, NW, ... the 3×3 neighbourhood (N is the row above):
//  1. range = max − min of L over M, N, S, W, E. Early exit, the pixel as
//     read, when range < max(edge_threshold_min, edge_threshold · max), and
//     when range is 0 (a flat cross; also what a NaN comparison gives).
//  2. Orientation: edgeHorz = |N − 2M + S|·2 + |NW − 2W + SW| + |NE − 2E + SE|,
//     edgeVert the same transposed. horizontal = edgeHorz ≥ edgeVert: the edge
//     runs along x, the search goes along x and the blend moves in y (and the
//     other way round). The two sums are written so that a neighbourhood
//     symmetric under transposition gives bit-equal values.
//  3. Across the edge the neighbours n1 (N or W) and n2 (S or E): the pair is
//     n1's when |n1 − M| ≥ |n2 − M|; s = −1 towards n1, +1 towards n2;
//     gradient = max of the two; average = (M + the pair's neighbour) / 2.
//  4. Search: from B = the pixel centre moved half a texel towards the pair
//     (on the boundary between M and its neighbour), both ways along the edge
//     by the preset's steps P[0..n−1]: at each position, d = bilinear L −
//     average; a side is done once |d| ≥ gradient / 4. Every position but the
//     last is looked at; the last step is taken blind (the edge is guessed to
//     go on).
//  5. The nearer end (distN < distP, else P) decides: if its d has the sign
//     opposite to M − average, the edge offset is 0.5 − nearer / (distN + distP),
//     else 0.
//  6. Subpixel: c = saturate(|(2(N + S + W + E) + NW + NE + SW + SE) / 12 − M| /
//     range), f = (3 − 2c) c², offset_subpix = f² · subpix.
//  7. out.rgb = bilinear colour at the pixel centre + max(edge, subpix offset) ·
//     s across the edge; out.a = the pixel's alpha as read.
// Bilinear by hand, clamped to the edge: the blend is pfx_sample_clamped (four
// Loads, fp32 weights); a search position is a constant number of half texels
// along the boundary between two texel rows (or columns), so its bilinear luma
// is the mean of 2 or 4 Loaded lumas (fxaa_boundary_luma). GL and Vulkan read
// the same values and the double reference (tests/reference/reference_fxaa.*)
// reproduces them.
#include "postfx/color.hlsli"
#include "postfx/lens.hlsli"

cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float subpix;
  float edge_threshold;
  float edge_threshold_min;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

// The preset's search steps (FXAA 3.11's FXAA_QUALITY__P0..Pn), in texels.
#if PRESET == PRESET_10
#define FXAA_STEPS 3
static const float kStep[FXAA_STEPS] = {1.5, 3.0, 12.0};
#elif PRESET == PRESET_12
#define FXAA_STEPS 5
static const float kStep[FXAA_STEPS] = {1.0, 1.5, 2.0, 4.0, 12.0};
#elif PRESET == PRESET_15
#define FXAA_STEPS 8
static const float kStep[FXAA_STEPS] = {1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 12.0};
#elif PRESET == PRESET_20
#define FXAA_STEPS 3
static const float kStep[FXAA_STEPS] = {1.5, 2.0, 8.0};
#elif PRESET == PRESET_29
#define FXAA_STEPS 12
static const float kStep[FXAA_STEPS] = {1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0};
#else  // PRESET_39
#define FXAA_STEPS 12
static const float kStep[FXAA_STEPS] = {1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0};
#endif

// computed: √(Rec.709 luminance of the colour clamped to [0, 1]), a
// perceptual luma (gamma 2) from linear light; alpha: the input's alpha.
float fxaa_luma(float4 c) {
#if LUMA == LUMA_alpha
  return c.a;
#else
  return sqrt(pfx_dot3(saturate(c.rgb), PFX_REC709));
#endif
}

float fxaa_luma_at(int2 p, int2 last) { return fxaa_luma(source.Load(int3(clamp(p, int2(0, 0), last), 0))); }

// Bilinear luma at `pos` (texels), clamped to the texel centres; the lumas of
// the four texels are interpolated (as FXAA 3.11 filters its luma channel).
float fxaa_luma_bilinear(float2 pos, int2 size) {
  const float2 p = clamp(pos, float2(0.5, 0.5), float2(size) - 0.5) - 0.5;
  const float2 cell = floor(p);
  precise const float2 f = p - cell;
  const int2 i0 = int2(cell);
  const int2 i1 = min(i0 + 1, size - 1);
  const float a = fxaa_luma(source.Load(int3(i0.x, i0.y, 0))), b = fxaa_luma(source.Load(int3(i1.x, i0.y, 0)));
  const float c = fxaa_luma(source.Load(int3(i0.x, i1.y, 0))), d = fxaa_luma(source.Load(int3(i1.x, i1.y, 0)));
  precise const float top = a + (b - a) * f.x;
  precise const float bottom = c + (d - c) * f.x;
  precise const float r = top + (bottom - top) * f.y;
  return r;
}

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 size = int2(pfx_input_size);
  const int2 last = size - 1;
  const int2 p = int2(position.xy);
  const float4 centre = source.Load(int3(p, 0));
  const float lumaM = fxaa_luma(centre);
  const float lumaN = fxaa_luma_at(p + int2(0, -1), last), lumaS = fxaa_luma_at(p + int2(0, 1), last);
  const float lumaW = fxaa_luma_at(p + int2(-1, 0), last), lumaE = fxaa_luma_at(p + int2(1, 0), last);

  // 1. Local contrast.
  const float rangeMax = max(max(lumaN, lumaW), max(max(lumaS, lumaE), lumaM));
  const float rangeMin = min(min(lumaN, lumaW), min(min(lumaS, lumaE), lumaM));
  precise const float range = rangeMax - rangeMin;
  precise const float limit = max(edge_threshold_min, rangeMax * edge_threshold);
  if (!(range >= limit) || !(range > 0.0)) return centre;

  const float lumaNW = fxaa_luma_at(p + int2(-1, -1), last), lumaNE = fxaa_luma_at(p + int2(1, -1), last);
  const float lumaSW = fxaa_luma_at(p + int2(-1, 1), last), lumaSE = fxaa_luma_at(p + int2(1, 1), last);

  // 2. Orientation (second differences across rows for edgeHorz, across
  // columns for edgeVert).
  precise const float lumaNS = lumaN + lumaS, lumaWE = lumaW + lumaE;
  precise const float edgeHorz = (abs(-2.0 * lumaW + (lumaNW + lumaSW)) + abs(-2.0 * lumaE + (lumaNE + lumaSE))) +
                                 2.0 * abs(-2.0 * lumaM + lumaNS);
  precise const float edgeVert = (abs(-2.0 * lumaN + (lumaNW + lumaNE)) + abs(-2.0 * lumaS + (lumaSW + lumaSE))) +
                                 2.0 * abs(-2.0 * lumaM + lumaWE);
  const bool horizontal = edgeHorz >= edgeVert;

  // 6 (first half). Subpixel contrast: the 3×3 low-pass against the centre.
  precise const float lowpass = (2.0 * (lumaNS + lumaWE) + ((lumaNW + lumaSW) + (lumaNE + lumaSE))) / 12.0;
  precise const float subpixC = saturate(abs(lowpass - lumaM) / range);

  // 3. The pair across the edge.
  const float lumaN1 = horizontal ? lumaN : lumaW, lumaN2 = horizontal ? lumaS : lumaE;
  precise const float gradient1 = abs(lumaN1 - lumaM), gradient2 = abs(lumaN2 - lumaM);
  const bool pair1 = gradient1 >= gradient2;
  const float across = pair1 ? -1.0 : 1.0;
  precise const float average = ((pair1 ? lumaN1 : lumaN2) + lumaM) * 0.5;
  precise const float gradientScaled = max(gradient1, gradient2) * 0.25;
  precise const float lumaMM = lumaM - average;

  // 4. End-of-edge search.
  const float2 along = horizontal ? float2(1.0, 0.0) : float2(0.0, 1.0);
  const float2 posM = position.xy;
  const float2 posB = posM + (horizontal ? float2(0.0, 0.5 * across) : float2(0.5 * across, 0.0));
  float2 posN = posB - along * kStep[0];
  float2 posP = posB + along * kStep[0];
  precise float endN = fxaa_luma_bilinear(posN, size) - average;
  precise float endP = fxaa_luma_bilinear(posP, size) - average;
  bool doneN = abs(endN) >= gradientScaled;
  bool doneP = abs(endP) >= gradientScaled;
  [unroll] for (int k = 1; k < FXAA_STEPS; ++k) {
    if (!doneN) posN -= along * kStep[k];
    if (!doneP) posP += along * kStep[k];
    if (k + 1 < FXAA_STEPS) {
      if (!doneN) {
        endN = fxaa_luma_bilinear(posN, size) - average;
        doneN = abs(endN) >= gradientScaled;
      }
      if (!doneP) {
        endP = fxaa_luma_bilinear(posP, size) - average;
        doneP = abs(endP) >= gradientScaled;
      }
    }
  }

  // 5. Edge offset from the nearer end.
  precise const float dstN = horizontal ? posM.x - posN.x : posM.y - posN.y;
  precise const float dstP = horizontal ? posP.x - posM.x : posP.y - posM.y;
  const bool nearerN = dstN < dstP;
  const bool goodSpan = ((nearerN ? endN : endP) < 0.0) != (lumaMM < 0.0);
  precise const float edgeOffset = goodSpan ? 0.5 - min(dstN, dstP) / (dstN + dstP) : 0.0;

  // 6 and 7. Subpixel offset, the blend.
  precise const float subpixF = (3.0 - 2.0 * subpixC) * (subpixC * subpixC);
  precise const float subpixOffset = (subpixF * subpixF) * subpix;
  precise const float offset = max(edgeOffset, subpixOffset) * across;
  const float2 at = posM + (horizontal ? float2(0.0, offset) : float2(offset, 0.0));
  return float4(pfx_sample_clamped(source, at, size).rgb, centre.a);
}
