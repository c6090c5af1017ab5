// Chromatic aberration (radial, lateral). With p the pixel centre, c = size / 2,
// d = p − c and k = amount / |c| (|c| the half diagonal: the shift is `amount`
// pixels at the corners, proportionally less inwards):
//   out.r = bilinear(input, c + d · (1 − k)).r   (red image magnified: moves out)
//   out.g = input(p).g, out.a = input(p).a
//   out.b = bilinear(input, c + d · (1 + k)).b   (blue image shrunk: moves in)
// bilinear = pfx_sample_clamped (four Loads, fp32 weights, positions clamped
// to the texel centres: clamp to edge). At the centre nothing moves.
#include "postfx/lens.hlsli"

cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float amount;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 size = int2(pfx_input_size);
  const float2 centre = pfx_input_size * 0.5;
  precise const float2 d = position.xy - centre;
  const float k = amount / sqrt(centre.x * centre.x + centre.y * centre.y);
  const float4 c = source.Load(int3(position.xy, 0));
  precise const float2 at_red = centre + d * (1.0 - k);
  precise const float2 at_blue = centre + d * (1.0 + k);
  const float red = pfx_sample_clamped(source, at_red, size).r;
  const float blue = pfx_sample_clamped(source, at_blue, size).b;
  return float4(red, c.g, blue, c.a);
}
