// Wispy clouds. p = pixel centre, t = pfx_time, N = the "noise" map (four
// independent tileable channels, wrapped bilinear by hand):
//   a = N(scale · (p + t·wind))                       layer 1
//   w = warp · (2·a.rg − 1)                           its red/green: a perturbation in pixels
//   b = N(1.9·scale · (p − t·wind + w))               layer 2, scrolled the other way
//   d = saturate((½(a.a + b.a) − cover) / (1 − cover)) density from alpha
//   g = lerp(horizon, zenith, 1 − p.y / height)       vertical gradient background
//   sky = lerp(g, cloud_color, d)
//   out.rgb = lerp(in.rgb, sky, opacity · m), alpha kept,
// m = 1 (main: where = everywhere) or, in `sky`, 1 where scene:depth .r is
// not > 0 (background, NaN included) and 0 elsewhere; opacity · m = 0
// returns the pixel exactly.
#include "postfx/perturb.hlsli"

cbuffer Params : register(b0) {
  float3 zenith;
  float opacity;
  float3 horizon;
  float scale;
  float3 cloud_color;
  float warp;
  float2 wind;
  float2 pfx_input_size;
  float cover;
  float pfx_time;
};

Texture2D source : register(t0);
Texture2D noise : register(t1);
Texture2D scene_depth : register(t2);  // sky only

// The sky is computed for every pixel and chosen at the end: with an early
// `return c` for k = 0 before the noise loads, lavapipe (Mesa 22.3) leaks
// about 820 KB per process that compiles the pass (LeakSanitizer, driver
// frames only; the same shader with the select instead does not).
float4 over(float2 p, float4 c, float m) {
  const float k = opacity * m;
  const int2 size = pfx_map_size(noise);
  const float4 a = pfx_sample_wrapped(noise, scale * p + pfx_scroll(pfx_time, scale * wind, size), size);
  const float2 w = warp * (2.0 * a.rg - 1.0);
  const float s2 = 1.9 * scale;
  const float4 b = pfx_sample_wrapped(noise, s2 * (p + w) + pfx_scroll(pfx_time, -s2 * wind, size), size);
  const float d = saturate((0.5 * (a.a + b.a) - cover) / (1.0 - cover));
  const float3 g = lerp(horizon, zenith, 1.0 - p.y / pfx_input_size.y);
  const float3 sky = lerp(g, cloud_color, d);
  return k == 0.0 ? c : float4(lerp(c.rgb, sky, k), c.a);  // k = 0: the input exactly
}

float4 main(float4 position : SV_Position) : SV_Target {
  return over(position.xy, source.Load(int3(int2(position.xy), 0)), 1.0);
}

float4 sky(float4 position : SV_Position) : SV_Target {
  const int3 p = int3(int2(position.xy), 0);
  const float z = scene_depth.Load(p).r;
  return over(position.xy, source.Load(p), z > 0.0 ? 0.0 : 1.0);
}
