// Tone mapping (catalogue §8): linear light in, linear light out (the chain's
// output target does any sRGB encode). Per pixel, per channel c:
//   1. sanitise: NaN -> 0;
//   2. expose:   x = clamp(c * 2^exposure, 0, 1e9): negatives and -Inf -> 0,
//                +Inf (and anything huge) -> 1e9, where every curve below is
//                at its limit in fp32 and no product can overflow;
//   3. the operator, parameter `curve` (`operator` is an HLSL reserved word):
//      reinhard       y = x / (1 + x)                                 -> [0, 1)
//      reinhard_white L = Rec.709 luminance of x,
//                     L_d = L (1 + L / white²) / (1 + L), y = x * L_d / L,
//                     computed as x * (1 + L / white²) / (1 + L): no division by
//                     L, so L = 0 (x = 0) gives 0; capped at 65504 (the largest
//                     fp16) so burnt-out highlights stay finite in every target
//      aces           y = saturate(x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14)),
//                     the ACES filmic curve fit of K. Narkowicz, "ACES Filmic
//                     Tone Mapping Curve" (2015/16),
//                     https://knarkowicz.wordpress.com/2016/01/06/aces-filmic-tone-mapping-curve/
//      clamp          y = saturate(x)
//   alpha passes through, NaN alpha -> 0. The output is never NaN and never Inf.
// Documented outputs (at any exposure): NaN -> 0; -Inf and negatives -> 0; +Inf -> 1
// (aces, reinhard, clamp) or 65504 in that channel (reinhard_white, white <= 1e4).
// Written-out products and pfx_dot3 (never dot()) keep GL and Vulkan identical.
// A per-pixel effect (see monochrome.hlsl): everything but tonemap_pixel is
// hidden from fusion by PFX_FUSED, and it declares no helpers of its own so it
// can be fused more than once in a chain. `curve` is a compile-time choice
// (the .pfx's "defines": CURVE, CURVE_reinhard ... CURVE_clamp).
#include "postfx/color.hlsli"

#ifndef PFX_FUSED
cbuffer Params : register(b0) {
  float exposure;  // stops
  float white;     // L_white, reinhard_white only
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);
#endif

float4 tonemap_pixel(float4 c) {
  const float kMaxExposed = 1e9;
  const float kMaxOutput = 65504.0;
  // isnan before any min/max: GLSL.std.450 FMin/FMax leave NaN operands undefined.
  float3 rgb = float3(isnan(c.r) ? 0.0 : c.r, isnan(c.g) ? 0.0 : c.g, isnan(c.b) ? 0.0 : c.b);
  precise float3 scaled = rgb * exp2(exposure);
  float3 x = min(max(scaled, 0.0), kMaxExposed);
  precise float3 y;
#if CURVE == CURVE_reinhard
  y = x / (1.0 + x);
#elif CURVE == CURVE_reinhard_white
  float l = pfx_dot3(PFX_REC709, x);
  precise float ratio = (1.0 + l / (white * white)) / (1.0 + l);
  y = min(x * ratio, kMaxOutput);
#elif CURVE == CURVE_aces
  y = saturate((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14));
#else
  y = saturate(x);
#endif
  return float4(y, isnan(c.a) ? 0.0 : c.a);
}

#ifndef PFX_FUSED
float4 main(float4 position : SV_Position) : SV_Target {
  return tonemap_pixel(source.Load(int3(position.xy, 0)));
}
#endif
