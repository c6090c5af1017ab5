// Film grain. With (x, y) the integer pixel, frame = seed + floor(pfx_time · rate)
// (as uint), h1 = H(x ⊕ H(y ⊕ H(frame))) with H = pfx_hash32, h2 = H(h1):
//   n = u(h1) + u(h2) − 1 ∈ (−1, 1), triangular, u = top 24 bits / 2²⁴
//   L = Rec. 709 luminance of saturate(in.rgb), w = 1 − response + response · 4 L (1 − L)
//   out.rgb = in.rgb + amount · w · n, out.a = in.a.
// The hash is integer arithmetic and u is exact in fp32, so the pattern is
// the same bits on every backend. Per pixel (no neighbours, no borders), but
// not `per_pixel`: the fused signature carries no pixel position.
#include "postfx/color.hlsli"
#include "postfx/lens.hlsli"

cbuffer Params : register(b0) {
  float amount;
  float response;
  int seed;
  float rate;
  float pfx_time;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

float4 main(float4 position : SV_Position) : SV_Target {
  const uint2 p = uint2(position.xy);
  const uint frame = uint(seed) + uint(floor(pfx_time * rate));
  const uint h1 = pfx_hash32(p.x ^ pfx_hash32(p.y ^ pfx_hash32(frame)));
  const uint h2 = pfx_hash32(h1);
  precise const float n = pfx_hash_unit(h1) + pfx_hash_unit(h2) - 1.0;
  const float4 c = source.Load(int3(position.xy, 0));
  const float l = pfx_dot3(PFX_REC709, saturate(c.rgb));
  precise const float w = 1.0 - response + response * 4.0 * l * (1.0 - l);
  precise const float3 rgb = c.rgb + amount * w * n;
  return float4(rgb, c.a);
}
