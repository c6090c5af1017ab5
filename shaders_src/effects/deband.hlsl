// Dithered debanding. With p the integer pixel, q = p + 0.5 its centre,
// h(i, j) = H(j ⊕ H(i ⊕ H(p.x ⊕ H(p.y ⊕ H(seed))))) with H = pfx_hash32 and
// u = pfx_hash_unit (exact in fp32):
//   col = input(p)
//   for i = 1 .. iterations:
//     r = range · i / iterations
//     o = r · (2 u(h(i, 0)) − 1, 2 u(h(i, 1)) − 1)   (uniform in a square)
//     avg = (S(q + o) + S(q − o) + S(q + (−o.y, o.x)) + S(q + (o.y, −o.x))) / 4
//     per channel: if |col − avg| < threshold / i then col = avg
//   n = u(h(0, 2)) + u(h(0, 3)) − 1,  out.rgb = col + dither · n,  out.a = input(p).a
// S = pfx_sample_clamped (hand-made bilinear, clamp to edge). Smooth areas whose
// steps are below the threshold become the local average; edges (larger
// differences) are kept. The comparison is a hard threshold: values within
// fp32 noise of it may choose either side.
#include "postfx/lens.hlsli"

cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float threshold;
  float range;
  int iterations;
  float dither;
  int seed;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

float4 main(float4 position : SV_Position) : SV_Target {
  const uint2 p = uint2(position.xy);
  const int2 size = int2(pfx_input_size);
  const uint base = pfx_hash32(p.x ^ pfx_hash32(p.y ^ pfx_hash32(uint(seed))));
  const float4 c = source.Load(int3(position.xy, 0));
  float3 col = c.rgb;
  for (int i = 1; i <= iterations; ++i) {
    const uint hi = pfx_hash32(uint(i) ^ base);
    precise const float r = range * float(i) / float(iterations);
    precise const float2 o = r * float2(2.0 * pfx_hash_unit(pfx_hash32(0u ^ hi)) - 1.0,
                                        2.0 * pfx_hash_unit(pfx_hash32(1u ^ hi)) - 1.0);
    const float3 s0 = pfx_sample_clamped(source, position.xy + o, size).rgb;
    const float3 s1 = pfx_sample_clamped(source, position.xy - o, size).rgb;
    const float3 s2 = pfx_sample_clamped(source, position.xy + float2(-o.y, o.x), size).rgb;
    const float3 s3 = pfx_sample_clamped(source, position.xy + float2(o.y, -o.x), size).rgb;
    precise const float3 avg = ((s0 + s1) + (s2 + s3)) * 0.25;
    const float limit = threshold / float(i);
    for (int k = 0; k < 3; ++k)
      if (abs(col[k] - avg[k]) < limit) col[k] = avg[k];
  }
  const uint h0 = pfx_hash32(base);
  precise const float n = pfx_hash_unit(pfx_hash32(2u ^ h0)) + pfx_hash_unit(pfx_hash32(3u ^ h0)) - 1.0;
  precise const float3 rgb = col + dither * n;
  return float4(rgb, c.a);
}
