// smaa, pass 1 of 3: edge detection (Jimenez et al. 2012, "SMAA: Enhanced
// Subpixel Morphological Antialiasing", luma or colour edges with local
// contrast adaptation). Writes R = an edge on the pixel's left border, G = on
// its top border (0 or 1).
//
// With v(q) the value of texel q (every read clamped to the image) and
// Δ(a, b) its difference (luma: |L(a) − L(b)|, L = Rec.709 weights of the
// sRGB-encoded colour clamped to [0, 1]; colour: the largest of the three
// channel differences of the encoded colours):
//   left = Δ(p, p − x) ≥ threshold, top = Δ(p, p − y) ≥ threshold;
//   none: (0, 0, 0, 0) at once. Otherwise
//   M = the largest of Δ(p, p − x), Δ(p, p − y), Δ(p, p + x), Δ(p, p + y),
//       Δ(p − x, p − 2x), Δ(p − y, p − 2y),
//   and an edge stays only where contrast_adaptation · its Δ ≥ M (an edge
//   next to a much stronger one is dropped).
// Every difference is written out in fp32 in a fixed order, so GL and Vulkan
// compute the same bits; the double reference is tests/reference/reference_smaa.*.
#include "postfx/color.hlsli"

cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float threshold;
  float contrast_adaptation;
};
Texture2D source : register(t0);

float3 smaa_encoded_at(int2 q, int2 size) {
  const float4 c = source.Load(int3(clamp(q, int2(0, 0), size - 1), 0));
  return pfx_linear_to_srgb(saturate(c.rgb));
}

float smaa_delta(float3 a, float3 b) {
#if EDGE_DETECTION == EDGE_DETECTION_color
  precise const float3 t = abs(a - b);
  return max(max(t.r, t.g), t.b);
#else
  precise const float la = pfx_dot3(a, PFX_REC709);
  precise const float lb = pfx_dot3(b, PFX_REC709);
  precise const float d = abs(la - lb);
  return d;
#endif
}

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 size = int2(pfx_input_size);  // t0's size, from the cbuffer (no per-pixel query)
  const int2 p = int2(position.xy);
  const float3 c = smaa_encoded_at(p, size);
  const float3 cLeft = smaa_encoded_at(p - int2(1, 0), size), cTop = smaa_encoded_at(p - int2(0, 1), size);
  const float2 delta = float2(smaa_delta(c, cLeft), smaa_delta(c, cTop));
  const bool2 edge = bool2(delta.x >= threshold, delta.y >= threshold);
  if (!edge.x && !edge.y) return float4(0.0, 0.0, 0.0, 0.0);

  const float3 cRight = smaa_encoded_at(p + int2(1, 0), size), cBottom = smaa_encoded_at(p + int2(0, 1), size);
  const float3 cLeftLeft = smaa_encoded_at(p - int2(2, 0), size), cTopTop = smaa_encoded_at(p - int2(0, 2), size);
  const float m = max(max(max(delta.x, delta.y), max(smaa_delta(c, cRight), smaa_delta(c, cBottom))),
                      max(smaa_delta(cLeft, cLeftLeft), smaa_delta(cTop, cTopTop)));
  precise const float2 adapted = contrast_adaptation * delta;
  const bool keepLeft = edge.x && adapted.x >= m, keepTop = edge.y && adapted.y >= m;
  return float4(keepLeft ? 1.0 : 0.0, keepTop ? 1.0 : 0.0, 0.0, 0.0);
}
