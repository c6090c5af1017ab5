// Plasma glass. p = pixel centre, t = pfx_time · speed, P = the "perturbation"
// map (two offset fields RG and BA in [−1, 1], tileable, wrapped bilinear by
// hand), g = saturate(scene:masks .g); g = 0 returns the pixel exactly.
//   o1 = P(scale·p + t·(3, 1.3)).rg                       map 1
//   o2 = P(1.3·scale·p − t·(1.1, 2.7) + warp·o1).ba       map 2, perturbed by map 1
//   o3 = P(scale·p + t·(3, 1.3) + warp·o2).rg             map 1, perturbed by map 2
//   plasma = lerp(color_a, color_b, ½ + ¼(o3.x + o3.y))
// View vector (camera at the origin looking down −z, y up, square pixels):
//   D = normalize(((2p.x/W − 1)·W/H·τ, (1 − 2p.y/H)·τ, −1)), τ = tan(fov_y/2).
// Normal: N = scene:normals .xyz normalised (view space, facing the camera);
//   (0, 0, 1) where it is (near) 0. Bent: Nb = normalize(N + bend·(o2, 0)).
// R = D − 2(D·Nb)Nb, env = the "sphere_env" map at pfx_sphere_map_uv(R).
// Fresnel (Schlick): F = f0 + (1 − f0)(1 − saturate(Nb·(−D)))^5.
// glass = (1 − F)·plasma + F·env;  out.rgb = lerp(in.rgb, glass, g), alpha kept.
#include "postfx/color.hlsli"
#include "postfx/perturb.hlsli"

cbuffer Params : register(b0) {
  float3 color_a;
  float fov_y;
  float3 color_b;
  float f0;
  float2 pfx_input_size;
  float speed;
  float scale;
  float warp;
  float bend;
  float pfx_time;
};

Texture2D source : register(t0);
Texture2D flow : register(t1);
Texture2D env : register(t2);
SamplerState env_sampler : register(s2);
Texture2D scene_masks : register(t3);
Texture2D scene_normals : register(t4);

float4 main(float4 position : SV_Position) : SV_Target {
  const int3 pi = int3(int2(position.xy), 0);
  const float4 c = source.Load(pi);
  const float g = saturate(scene_masks.Load(pi).g);
  if (g == 0.0) return c;
  const int2 size = pfx_map_size(flow);
  const float2 p = position.xy;
  const float t = pfx_time * speed;
  const float2 q1 = scale * p + pfx_scroll(t, float2(3.0, 1.3), size);
  const float2 o1 = pfx_sample_wrapped(flow, q1, size).rg;
  const float2 o2 = pfx_sample_wrapped(flow, 1.3 * scale * p + pfx_scroll(t, float2(-1.1, -2.7), size) + warp * o1, size).ba;
  const float2 o3 = pfx_sample_wrapped(flow, q1 + warp * o2, size).rg;
  const float3 plasma = lerp(color_a, color_b, 0.5 + 0.25 * (o3.x + o3.y));
  const float tau = tan(radians(fov_y) * 0.5);
  const float3 d = pfx_normalize3(float3((2.0 * p.x / pfx_input_size.x - 1.0) * (pfx_input_size.x / pfx_input_size.y) * tau,
                                         (1.0 - 2.0 * p.y / pfx_input_size.y) * tau, -1.0));
  float3 n = scene_normals.Load(pi).xyz;
  n = pfx_dot3(n, n) > 1e-8 ? pfx_normalize3(n) : float3(0.0, 0.0, 1.0);
  const float3 nb = pfx_normalize3(n + bend * float3(o2, 0.0));
  const float3 r = d - 2.0 * pfx_dot3(d, nb) * nb;
  const float3 e = env.SampleLevel(env_sampler, pfx_sphere_map_uv(r), 0).rgb;
  const float x = 1.0 - saturate(pfx_dot3(nb, -d));
  const float x2 = x * x;
  const float f = f0 + (1.0 - f0) * (x2 * x2 * x);
  const float3 glass = (1.0 - f) * plasma + f * e;
  return float4(lerp(c.rgb, glass, g), c.a);
}
