// Flickering fire (Isidoro, ShaderX). p = pixel centre, t = pfx_time,
// N = the "noise" map (R channel, tileable, wrapped bilinear by hand),
// F = the "fire_base" flame shape (row 0 = top of the flame, clamped bilinear).
// Fire-local coordinates (u, v), v = 0 at the base and 1 at the top:
//   main (mask = region, rectangle l, t, r, b in image fractions, q = p / size):
//     outside [l, r] x [t, b] (or an empty rectangle) the pixel is unchanged;
//     u = (q.x − l) / (r − l), v = (b − q.y) / (b − t), e = 1.
//   scene_emitters (mask = scene): the first k in [0, height) such that the
//     pixel k rows below (same column, inside the image) has scene:masks
//     .b > 0; none: unchanged. u = ½ (each emitter column burns along the
//     flame's centre line), v = k / height, e = saturate(that .b).
//     So a flame rises `height` pixels above the top of an emitter and the
//     emitter pixels themselves are the base of the fire.
// Noise: layers j = 0, 1, 2 at scale s_j = noise_scale·(1, 2, 3) texels per
//   pixel, scrolled up at speed·(1, 1.6, 2.3) pixels per second:
//   n = Σ_j (2·N(s_j·(p.x, p.y + rate_j·t)) − 1) / 3   in [−1, 1].
// Perturbation attenuated toward the base: o = distortion · n · v.
// out.rgb = in.rgb + intensity · e · F(u + o, v + o).rgb (additive, HDR), alpha kept.
#include "postfx/perturb.hlsli"

cbuffer Params : register(b0) {
  float4 region;
  float2 pfx_input_size;
  int mask;  // 0 region (main), 1 scene (scene_emitters)
  int height;
  float intensity;
  float speed;
  float distortion;
  float noise_scale;
  float pfx_time;
};

Texture2D source : register(t0);
Texture2D noise : register(t1);
Texture2D flame : register(t2);
SamplerState flame_sampler : register(s2);
Texture2D scene_masks : register(t3);  // scene_emitters only

float4 burn(float2 p, float4 c, float u, float v, float e) {
  const int2 size = pfx_map_size(noise);
  const float rates[3] = {1.0, 1.6, 2.3};
  float n = 0.0;
  [unroll] for (int j = 0; j < 3; ++j) {
    const float s = noise_scale * float(j + 1);
    const float2 q = s * p + pfx_scroll(pfx_time, float2(0.0, s * speed * rates[j]), size);
    n += 2.0 * pfx_sample_wrapped(noise, q, size).r - 1.0;
  }
  const float o = distortion * (n / 3.0) * v;
  const float3 f = flame.SampleLevel(flame_sampler, float2(u + o, 1.0 - (v + o)), 0).rgb;
  return float4(c.rgb + intensity * e * f, c.a);
}

float4 main(float4 position : SV_Position) : SV_Target {
  const float4 c = source.Load(int3(int2(position.xy), 0));
  const float2 q = position.xy / pfx_input_size;
  if (!(region.z > region.x && region.w > region.y)) return c;
  if (q.x < region.x || q.x > region.z || q.y < region.y || q.y > region.w) return c;
  return burn(position.xy, c, (q.x - region.x) / (region.z - region.x), (region.w - q.y) / (region.w - region.y), 1.0);
}

float4 scene_emitters(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const float4 c = source.Load(int3(p, 0));
  // The nearest emitter below (k = -1: none). No return inside the loop:
  // the GLSL path warns about what it generates for one.
  const int steps = min(height, int(pfx_input_size.y) - p.y);
  int found = -1;
  float e = 0.0;
  [loop] for (int k = 0; k < steps && found < 0; ++k) {
    e = scene_masks.Load(int3(p.x, p.y + k, 0)).b;
    if (e > 0.0) found = k;
  }
  return found < 0 ? c : burn(position.xy, c, 0.5, float(found) / float(height), saturate(e));
}
