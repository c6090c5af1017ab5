// Heat shimmer (catalogue §6). With p the pixel centre, t = pfx_time and
// m the mask (input alpha, saturated, or 1; entry scene_mask: scene:masks .r,
// saturated; the pass `main` is then skipped and scene_mask reads the input):
//   o = amount · m · (sin(f·p.y + s·t), cos(0.7·f·p.x + 1.3·s·t))
//   out.rgb = bilinear(input, clamp(p + o, 0.5, size − 0.5)).rgb, out.a = input alpha,
// so the mask itself is not smeared. o = 0 (mask 0) returns the pixel as
// read, exactly. The perturbation is smooth, so a soft mask gives soft
// edges and no seams; coordinates are clamped to the image's texel centres.
cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float amount;
  float frequency;
  float speed;
  int mask;  // 0 alpha, 1 none, 2 scene (the entry scene_mask)
  float pfx_time;
};

Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);
Texture2D scene_masks : register(t1);  // scene_mask only

float4 shimmer(float4 position, float4 c, float m) {
  const float phase = speed * pfx_time;
  const float2 o = amount * m * float2(sin(frequency * position.y + phase), cos(0.7 * frequency * position.x + 1.3 * phase));
  if (o.x == 0.0 && o.y == 0.0) return c;
  const float2 at = clamp(position.xy + o, float2(0.5, 0.5), pfx_input_size - 0.5);
  return float4(source.SampleLevel(pfx_sampler, at / pfx_input_size, 0).rgb, c.a);
}

float4 main(float4 position : SV_Position) : SV_Target {
  const float4 c = source.Load(int3(int2(position.xy), 0));
  return shimmer(position, c, mask == 0 ? saturate(c.a) : 1.0);
}

float4 scene_mask(float4 position : SV_Position) : SV_Target {
  const int3 p = int3(int2(position.xy), 0);
  return shimmer(position, source.Load(p), saturate(scene_masks.Load(p).r));
}
