// Velocity motion blur (catalogue §4c; GPU Gems 3 ch. 27).
//
// Velocity v, in pixels from the previous frame to this one (x right, y down):
// - source buffer: scene:velocity .xy (object and camera motion, written by
//   the renderer); pass `main` reads it directly.
// - source depth: camera motion only, pass `from_depth` (below), from
//   scene:depth and the two matrices; `reconstructed` blurs with it. The
//   skipped `main` forwards the effect's input to it (docs/effect-files.md).
// - source depth_and_buffer: `from_both` takes the buffer's .xy where its .z
//   > 0 (the renderer drew geometry) and from_depth's elsewhere (sky).
// Blur (main and reconstructed, the same entry): with m = shutter · v clamped
// to length max_length (direction kept):
//   out = (1/N) Σ_{i=0..N-1} bilinear(input, p + m·(t_i − 1/2)),
//   t_i = i/(N−1) (t_0 = 1/2 when N = 1),
// p the pixel centre, clamp-to-edge. m = 0 (either component exactly 0 and
// the other too) returns the pixel as read: the identity exactly, not an
// average of N equal bilinear fetches. A non-finite velocity is treated as 0.
// output velocity: (v.xy, 1 from the buffer / 0 from depth, 1) instead.
// samples, source and output are compile-time choices (the .pfx's "defines":
// SAMPLES, SOURCE, OUTPUT): the sample loop is unrolled, no branch reads a
// uniform.
cbuffer Params : register(b0) {
  float4x4 inv_view_proj;   // inverse of this frame's world -> clip
  float4x4 prev_view_proj;  // previous frame's world -> clip
  float2 pfx_input_size;
  float2 pfx_output_size;
  float shutter;
  float max_length;
};

Texture2D image : register(t0);     // main, reconstructed: the colour; from_depth: scene:depth;
                                    // from_both: from_depth's velocity
Texture2D velocity : register(t1);  // main: scene:velocity; reconstructed: the velocity used;
                                    // from_both: scene:velocity
SamplerState pfx_sampler : register(s0);

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const float4 read = velocity.Load(int3(p, 0));
  const float2 v = read.xy;
#if OUTPUT == OUTPUT_velocity
  return float4(v, SOURCE == SOURCE_buffer ? 1.0 : read.z, 1.0);
#else
  const bool finite = !(isnan(v.x) || isnan(v.y) || isinf(v.x) || isinf(v.y));
  float2 m = finite ? shutter * v : float2(0.0, 0.0);
  precise float len2 = m.x * m.x + m.y * m.y;
  if (!(len2 > 0.0)) return image.Load(int3(p, 0));
  const float len = sqrt(len2);
  if (len > max_length) m = m * (max_length / len);
  const float step = SAMPLES > 1 ? 1.0 / float(SAMPLES - 1) : 0.0;
  const float first = SAMPLES > 1 ? -0.5 : 0.0;
  float4 sum = float4(0.0, 0.0, 0.0, 0.0);
  [unroll] for (int i = 0; i < SAMPLES; ++i) {
    const float2 at = position.xy + m * (first + float(i) * step);
    sum += image.SampleLevel(pfx_sampler, at / pfx_input_size, 0);
  }
  return sum / float(SAMPLES);
#endif
}

// Camera motion from depth. Valid for any perspective projection whose clip w
// is the linear view depth d. At the pixel centre, ndc = 2·(p + 0.5)/size − 1
// (y down: ndc.y = −1 is row 0). h(z) = inv_view_proj · (ndc, z, 1) is linear
// in z, h(z) = h0 + z·h1, and the world point's homogeneous w is 1/d, so
// z = (1/d − h0.w)/h1.w and h(z) = (world/d, 1/d). w is then set to 1/d
// exactly (h0.w + z·h1.w cancels at large d). Background (d not > 0 or not
// finite) uses 1/d = 0: h is the view ray's direction at infinity (w = 0),
// which the previous matrix moves by the camera's rotation only.
// prev = prev_view_proj · h (a positive multiple of (world, 1));
// v = (ndc − prev.xy/prev.w) · size/2; prev.w ≤ 0 (behind the previous
// camera, or a NaN) gives v = 0.
float2 cameraVelocity(float2 pixelCentre, float d) {
  const float2 ndc = 2.0 * pixelCentre / pfx_output_size - 1.0;
  const bool background = !(d > 0.0) || isinf(d);
  const float inv_d = background ? 0.0 : 1.0 / d;
  const float4 h0 = mul(inv_view_proj, float4(ndc, 0.0, 1.0));
  const float4 h1 = float4(inv_view_proj[0][2], inv_view_proj[1][2], inv_view_proj[2][2], inv_view_proj[3][2]);
  const float z = (inv_d - h0.w) / h1.w;
  float4 h = h0 + z * h1;
  h.w = inv_d;
  const float4 prev = mul(prev_view_proj, h);
  if (!(prev.w > 0.0)) return float2(0.0, 0.0);
  return (ndc - prev.xy / prev.w) * (0.5 * pfx_output_size);
}

float4 from_depth(float4 position : SV_Position) : SV_Target {
  const float d = image.Load(int3(position.xy, 0)).r;
  return float4(cameraVelocity(position.xy, d), 0.0, 1.0);
}

float4 from_both(float4 position : SV_Position) : SV_Target {
  const int3 p = int3(position.xy, 0);
  const float4 buffer = velocity.Load(p);
  if (buffer.z > 0.0) return float4(buffer.xy, 1.0, 1.0);
  return float4(image.Load(p).xy, 0.0, 1.0);
}
