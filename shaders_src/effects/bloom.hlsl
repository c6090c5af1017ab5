// Bloom (catalogue §5, thesis 2.5), HDR linear light in and out. Passes (the
// .pfx): bright (1/2) -> down2 (1/4) -> down3 (1/8) [-> down4 (1/16) -> down5
// (1/32) -> down6 (1/64), as deep as `levels`; the deeper downs are skipped by
// skip_when and forward their input] -> horizontal, vertical (gaussian_blur.hlsl's
// entries and "gaussian_taps" table, at 1/2^levels, sigma in that level's
// pixels) -> combine. Sizes round up (ceil), never below 1x1: 3x517 gives
// 2x259, 1x130, 1x65, 1x33, 1x17, 1x9.
//
// Sanitising (both entries, per channel, before anything else):
//   NaN -> 0; -Inf and negatives -> 0; +Inf and values above 65504 -> 65504.
// So a NaN pixel is black to the bloom (it adds no light anywhere) and comes
// out of `combine` as 0 plus the bloom of its neighbours: the NaN goes nowhere,
// not even to its own pixel. A +Inf pixel is a 65504 pixel (a firefly, tamed
// by the Karis weights below), and alpha is sanitised the same way.
//
// bright: output texel p averages the exact partition block of the input that
//   resample.hlsl's `down` uses (at scale 0.5: 1 or 2 columns/rows, so the 2x2
//   candidates are fetched with a 0/1 mask, no loop). Per texel c (sanitised,
//   alpha too), L = Rec.709 luminance of c.rgb, b = c.rgb * w with w by
//   `bright_pass`:
//     soft_knee (0):  curve = clamp(L - threshold + knee, 0, 2 knee)^2 / (4 knee + 1e-5)
//                     w = max(curve, L - threshold) / max(L, 1e-5)
//     tonemap (1):    e = max(L - threshold, 0),  w = e / (max(L, 1e-5) * (1 + e))
//                     (Reinhard on the excess: b has luminance e/(1+e) < 1 and
//                     the pixel's chromaticity; w <= 1/(1+e) <= 1, the
//                     denominator >= 1e-5 and <= 65504 * 65505, so w is finite
//                     for every sanitised input and never a division by 0)
//     alpha_mask (2): w = saturate(c.a) (the scene's glow mask; threshold and
//                     knee are not used), so an 8-bit scene blooms selectively
//   and the block's Karis average sum(k_i b_i) / sum(k_i), k_i = 1 / (1 + L_i)
//   (every variant): a single texel contributes at most b/(1+L) <= c/(1+L)
//   against three black neighbours' weight 3, so a grey firefly of any value
//   above threshold + knee adds at most 1/3 to its half-resolution texel
//   (tonemap: b < 1, far less). A block cut short by an odd size (ceil
//   halving makes the first column/row 1 texel wide) counts its missing
//   texels as black with weight 1, the same as the pixels beyond the border
//   of the light: so the bound holds there too, and a firefly at (0, 0) is
//   damped like any other. Alpha of the bright levels is 0.
// down2 .. down6: resample.hlsl's `down_padded` (the shared box partition,
//   area-weighted: a short block's missing texels count as 0, so a texel is
//   never upsampled over more pixels than it stands for).
// combine: out.rgb = min(c.rgb + intensity * bilinear(vertical, uv), 65504),
//   c the sanitised input; out.a = c.a. Always finite.
// Written-out sums, branch-free selects and pfx_dot3 (never dot()) keep GL and
// Vulkan identical.
#include "postfx/color.hlsli"

cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float2 pfx_output_size;
  float threshold;
  float knee;
  float intensity;
};
// bright_pass is a compile-time choice (the .pfx's "defines" of the passes
// that compile this file: BRIGHT_PASS, BRIGHT_PASS_soft_knee / _tonemap / _alpha_mask).

Texture2D source : register(t0);
Texture2D bloomLevel : register(t1);
SamplerState source_sampler : register(s0);
SamplerState bloomLevel_sampler : register(s1);

float4 pfx_bloom_sanitise(float4 c) {
  // isnan before min/max: GLSL.std.450 FMin/FMax leave NaN operands undefined.
  float4 x = float4(isnan(c.r) ? 0.0 : c.r, isnan(c.g) ? 0.0 : c.g, isnan(c.b) ? 0.0 : c.b, isnan(c.a) ? 0.0 : c.a);
  return min(max(x, 0.0), 65504.0);
}

// Texel q of the block [first, last) (q >= first; q outside: weight 0, the
// fetch clamped into the texture). No loops, no inout: spirv-cross's GLSL for
// either made Mesa warn "used uninitialized".
float blockMask(int2 q, int2 last) { return (q.x < last.x && q.y < last.y) ? 1.0 : 0.0; }
float4 fetch(int2 q) { return source.Load(int3(min(q, int2(pfx_input_size) - 1), 0)); }

// (b * k, k) of texel q: b its bright-pass colour, k its Karis weight (0 outside).
// The variant's weight alone is computed (compile-time choice, no branch, no loop).
float4 brightTap(int2 q, int2 last) {
  const float4 raw = fetch(q);
  // Only what the variant reads is built: a vector with an unread component
  // leaves an undefined value that SPIRV-Cross's GLSL declares uninitialised.
  const float3 rgb = min(max(float3(isnan(raw.r) ? 0.0 : raw.r, isnan(raw.g) ? 0.0 : raw.g, isnan(raw.b) ? 0.0 : raw.b),
                             0.0), 65504.0);
  const float l = pfx_dot3(PFX_REC709, rgb);
#if BRIGHT_PASS == BRIGHT_PASS_soft_knee
  const float kc = min(max(l - threshold + knee, 0.0), 2.0 * knee);
  precise float curve = kc * kc / (4.0 * knee + 1e-5);
  precise float w = max(curve, l - threshold) / max(l, 1e-5);
#elif BRIGHT_PASS == BRIGHT_PASS_tonemap
  const float e = max(l - threshold, 0.0);
  precise float w = e / (max(l, 1e-5) * (1.0 + e));
#else
  const float w = saturate(min(max(isnan(raw.a) ? 0.0 : raw.a, 0.0), 65504.0));
#endif
  precise float karis = blockMask(q, last) / (1.0 + l);
  return float4((rgb * w) * karis, karis);
}

// The exact partition of resample.hlsl's `down`; at scale 0.5 a block is 1 or
// 2 texels per axis.
void blockOf(float2 position, out int2 first, out int2 last) {
  const int2 p = int2(position);
  const int2 inSize = int2(pfx_input_size);
  const int2 outSize = int2(pfx_output_size);
  first = (p * inSize) / outSize;
  last = max(first + 1, min(((p + 1) * inSize) / outSize, inSize));
}

float4 bright(float4 position : SV_Position) : SV_Target {
  int2 first, last;
  blockOf(position.xy, first, last);
  precise float4 s = brightTap(first, last) + brightTap(first + int2(1, 0), last) +
                     brightTap(first + int2(0, 1), last) + brightTap(first + int2(1, 1), last);
  // Texels a short block lacks (odd sizes) count as black with Karis weight 1.
  const int2 inSize = int2(pfx_input_size);
  const int2 outSize = int2(pfx_output_size);
  const int2 nominal = (inSize + outSize - 1) / outSize;
  const int2 n = last - first;
  const float missing = float(nominal.x * nominal.y - n.x * n.y);
  return float4(s.rgb / (s.a + missing), 0.0);
}

// The sampling position comes from SV_Position (exact texel centres on every
// backend), not from the interpolated TEXCOORD0 (see resample.hlsl's `up`).
float4 combine(float4 position : SV_Position) : SV_Target {
  const float4 c = pfx_bloom_sanitise(source.Load(int3(int2(position.xy), 0)));
  const float3 glow = bloomLevel.SampleLevel(bloomLevel_sampler, position.xy / pfx_output_size, 0).rgb;
  precise float3 added = c.rgb + intensity * glow;
  return float4(min(added, 65504.0), c.a);
}
