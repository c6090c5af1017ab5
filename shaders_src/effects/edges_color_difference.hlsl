// Colour-difference edge filter (catalogue §3.2; the DirectX SDK sample the
// thesis cites). Per pixel p with colour c (RGB as read: linear light, sRGB
// inputs decoded by the hardware) and its four neighbours n (left, right, up,
// down, coordinates clamped to the image: clamp-to-edge):
//   e = gain * Σ_n (|c.r - n.r| + |c.g - n.g| + |c.b - n.b|)
// output (e, e, e, 1): bright edges on black. Summed over RGB (not per
// channel, not on luminance), so edges between colours of equal luminance
// still show. Alpha is ignored. A step from black to white contributes 3 per
// neighbour across it; UNORM targets clamp at 1.
//
// Every sum is written out in a fixed order and `precise` (no contraction,
// no reassociation), so GL and Vulkan compute the same arithmetic.
cbuffer Params : register(b0) {
  float gain;
};

Texture2D source : register(t0);
SamplerState source_sampler : register(s0);

float3 fetch(int2 p, int2 last) { return source.Load(int3(clamp(p, int2(0, 0), last), 0)).rgb; }

float absDiff3(float3 a, float3 b) {
  precise float s = abs(a.x - b.x) + abs(a.y - b.y) + abs(a.z - b.z);
  return s;
}

float4 main(float4 position : SV_Position) : SV_Target {
  uint width, height;
  source.GetDimensions(width, height);
  const int2 last = int2(width, height) - 1;
  const int2 p = int2(position.xy);
  const float3 c = fetch(p, last);
  precise float sum = absDiff3(c, fetch(p + int2(-1, 0), last)) + absDiff3(c, fetch(p + int2(1, 0), last)) +
                      absDiff3(c, fetch(p + int2(0, -1), last)) + absDiff3(c, fetch(p + int2(0, 1), last));
  precise float e = gain * sum;
  return float4(e, e, e, 1.0);
}
