// The worked example of docs/effect-files.md, kept loadable by a test.
#include "postfx/color.hlsli"            // built-in helpers, always available

cbuffer Params : register(b0) {          // members = parameters (+ reserved pfx_ names)
  float3 tint;                           // float3/float4 first: std140-compatible offsets
  float strength;
  float2 pfx_texel_size;                 // filled by the runtime
};
Texture2D source : register(t0);         // inputs[0]
SamplerState source_sampler : register(s0);

float4 main(float4 position : SV_Position, float2 uv : TEXCOORD0) : SV_Target {
  float4 c = source.Load(int3(position.xy, 0));
  float2 d = uv - 0.5;
  float k = saturate(1.0 - strength * 2.0 * dot(d, d));
  return float4(lerp(tint, c.rgb, k), c.a);
}
