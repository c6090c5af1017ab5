// Monochrome (catalogue §1). Per pixel: Y = weights · rgb, then the two-tone
// mix tint_dark + (tint_light - tint_dark) * Y; alpha passes through.
// A per-pixel effect: `monochrome_pixel` is what a fused pass calls; the rest
// is hidden from fusion by PFX_FUSED (docs/effect-files.md).
#include "postfx/color.hlsli"

#ifndef PFX_FUSED
cbuffer Params : register(b0) {
  float3 tint_dark;
  int weights;        // 0 = rec709 on linear light, 1 = rec601 on display-encoded values
  float3 tint_light;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);
#endif

float4 monochrome_pixel(float4 c) {
  float3 rgb = weights == 1 ? pfx_linear_to_srgb(c.rgb) : c.rgb;
  float y = pfx_dot3(weights == 1 ? PFX_REC601 : PFX_REC709, rgb);
  float3 toned = tint_dark + (tint_light - tint_dark) * y;
  return float4(weights == 1 ? pfx_srgb_to_linear(toned) : toned, c.a);
}

#ifndef PFX_FUSED
float4 main(float4 position : SV_Position) : SV_Target {
  return monochrome_pixel(source.Load(int3(position.xy, 0)));
}
#endif
