// Vignette, in linear light (the chain's textures are linear; sRGB targets
// decode and encode in hardware). With p the pixel centre, c = size / 2 the
// image centre and d = p - c in pixels:
//   natural:  f = 1 / (1 + |d|² / F²)²  (= cos⁴ θ with tan θ = |d| / F),
//             F = (height / 2) / tan(fov_y / 2), the focal length in pixels
//   artistic: r = |d| / |c| (1 at the corners), t = saturate((r − radius) / softness)
//             (softness 0: t = r > radius ? 1 : 0), f = 1 − t² (3 − 2 t)
//   out.rgb = in.rgb · (1 − strength · (1 − f)), out.a = in.a.
// No neighbours are read, so there are no borders; non-finite input stays
// non-finite (a factor in [0, 1] times it). Not `per_pixel`: the fused
// per-pixel signature float4 f(float4 c) carries no pixel position.
cbuffer Params : register(b0) {
  float2 pfx_input_size;
  int mode;  // 0 natural, 1 artistic
  float strength;
  float fov_y;
  float radius;
  float softness;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

float vignette_factor(float2 d, float2 half_size) {
  if (mode == 0) {
    const float focal = half_size.y / tan(radians(fov_y) * 0.5);
    precise const float q = (d.x * d.x + d.y * d.y) / (focal * focal);
    precise const float s = 1.0 + q;
    return 1.0 / (s * s);
  }
  precise const float r = sqrt(d.x * d.x + d.y * d.y) / sqrt(half_size.x * half_size.x + half_size.y * half_size.y);
  precise float t;
  if (softness > 0.0) t = saturate((r - radius) / softness);
  else t = r > radius ? 1.0 : 0.0;
  precise const float s = t * t * (3.0 - 2.0 * t);
  return 1.0 - s;
}

float4 main(float4 position : SV_Position) : SV_Target {
  const float4 c = source.Load(int3(position.xy, 0));
  const float2 half_size = pfx_input_size * 0.5;
  const float f = vignette_factor(position.xy - half_size, half_size);
  precise const float k = 1.0 - strength * (1.0 - f);
  return float4(c.rgb * k, c.a);
}
