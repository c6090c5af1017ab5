// Sepia (catalogue §2), both methods, per pixel; alpha passes through.
// yiq: Y = rec601 · rgb', I := i, Q := q, back to RGB, negatives clamped to 0.
// lut: the same Y read through the generated tone texture (width W) at the
//      texel-centre coordinate (Y * (W - 1) + 0.5) / W, so Y = 0 and Y = 1 hit
//      the end entries exactly; linear filtering between entries.
// A per-pixel effect (see monochrome.hlsl). `method` and `domain` are
// compile-time choices (the .pfx's "defines": METHOD, DOMAIN).
#include "postfx/color.hlsli"

#ifndef PFX_FUSED
cbuffer Params : register(b0) {
  float i;
  float q;
};
Texture2D source : register(t0);
Texture2D tone : register(t1);
SamplerState pfx_sampler : register(s0);
#endif

float4 sepia_pixel(float4 c) {
#if DOMAIN == DOMAIN_display
  float y = pfx_dot3(PFX_REC601, pfx_linear_to_srgb(c.rgb));
#else
  float y = pfx_dot3(PFX_REC601, c.rgb);
#endif
#if METHOD == METHOD_yiq
  float3 toned = max(y + float3(0.956 * i + 0.620 * q, -0.272 * i - 0.647 * q, -1.108 * i + 1.705 * q), 0.0);
#else
  uint width, height;
  tone.GetDimensions(width, height);
  float u = (y * (width - 1) + 0.5) / width;
  float3 toned = tone.SampleLevel(pfx_sampler, float2(u, 0.5), 0).rgb;
#endif
#if DOMAIN == DOMAIN_display
  return float4(pfx_srgb_to_linear(toned), c.a);
#else
  return float4(toned, c.a);
#endif
}

#ifndef PFX_FUSED
float4 main(float4 position : SV_Position) : SV_Target {
  return sepia_pixel(source.Load(int3(position.xy, 0)));
}
#endif
