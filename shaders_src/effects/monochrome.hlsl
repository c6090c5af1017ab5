// Monochrome (catalogue §1). Per pixel: Y = weights · rgb, then the two-tone
// mix tint_dark + (tint_light - tint_dark) * Y; alpha passes through.
// A per-pixel effect: `monochrome_pixel` is what a fused pass calls; the rest
// is hidden from fusion by PFX_FUSED (docs/effect-files.md). `weights` is a
// compile-time choice (the .pfx's "defines": WEIGHTS, WEIGHTS_rec709/_rec601).
#include "postfx/color.hlsli"

#ifndef PFX_FUSED
cbuffer Params : register(b0) {
  float3 tint_dark;
  float3 tint_light;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);
#endif

// rec709 on linear light; rec601 on display-encoded values.
float4 monochrome_pixel(float4 c) {
#if WEIGHTS == WEIGHTS_rec601
  float y = pfx_dot3(PFX_REC601, pfx_linear_to_srgb(c.rgb));
  return float4(pfx_srgb_to_linear(tint_dark + (tint_light - tint_dark) * y), c.a);
#else
  float y = pfx_dot3(PFX_REC709, c.rgb);
  return float4(tint_dark + (tint_light - tint_dark) * y, c.a);
#endif
}

#ifndef PFX_FUSED
float4 main(float4 position : SV_Position) : SV_Target {
  return monochrome_pixel(source.Load(int3(position.xy, 0)));
}
#endif
