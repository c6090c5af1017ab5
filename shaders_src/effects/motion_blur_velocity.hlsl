// Velocity-buffer motion blur (EFFECTS.md §4c). scene:velocity holds, in .xy,
// each pixel's screen motion from the previous frame to this one in pixels
// (x right, y down), written by the scene renderer (object and camera
// motion). With m = shutter · v clamped to length max_length (direction kept):
//   out = (1/N) Σ_{i=0..N-1} bilinear(input, p + m·(t_i − 1/2)),
//   t_i = i/(N−1) (t_0 = 1/2 when N = 1),
// p the pixel centre, clamp-to-edge. m = 0 (either component exactly 0 and
// the other too) returns the pixel as read: the identity exactly, not an
// average of N equal bilinear fetches. A non-finite velocity is treated as 0.
// Camera motion reconstructed from depth and the previous view-projection
// (the rest of §4c) needs matrix parameters; not done yet.
cbuffer Params : register(b0) {
  int samples;
  float shutter;
  float max_length;
  float2 pfx_input_size;
};

Texture2D source : register(t0);
Texture2D velocity : register(t1);
SamplerState pfx_sampler : register(s0);

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const float2 v = velocity.Load(int3(p, 0)).xy;
  const bool finite = !(isnan(v.x) || isnan(v.y) || isinf(v.x) || isinf(v.y));
  float2 m = finite ? shutter * v : float2(0.0, 0.0);
  precise float len2 = m.x * m.x + m.y * m.y;
  if (!(len2 > 0.0)) return source.Load(int3(p, 0));
  const float len = sqrt(len2);
  if (len > max_length) m = m * (max_length / len);
  const float step = samples > 1 ? 1.0 / float(samples - 1) : 0.0;
  const float first = samples > 1 ? -0.5 : 0.0;
  float4 sum = float4(0.0, 0.0, 0.0, 0.0);
  [loop] for (int i = 0; i < samples; ++i) {
    const float2 at = position.xy + m * (first + float(i) * step);
    sum += source.SampleLevel(pfx_sampler, at / pfx_input_size, 0);
  }
  return sum / float(samples);
}
