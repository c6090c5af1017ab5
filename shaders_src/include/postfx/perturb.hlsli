// Helpers of the texture-perturbation effects (heat shimmer, fire, clouds,
// plasma glass).
#ifndef POSTFX_PERTURB_HLSLI
#define POSTFX_PERTURB_HLSLI

// Bilinear lookup of a tileable map with wrap-around addressing, done by
// hand (the Device's samplers clamp to edge): `pos` in texels (texel centres
// at k + 0.5); the four texels are Load()ed at coordinates wrapped into
// [0, size), weights are the fp32 fractions, so every backend computes the
// same thing. A periodic map sampled this way has no seam.
float4 pfx_sample_wrapped(Texture2D map, float2 pos, int2 size) {
  const float2 p = pos - 0.5;
  const float2 cell = floor(p);
  const float2 f = p - cell;
  const int2 i = int2(cell);
  const int2 i0 = ((i % size) + size) % size;
  const int2 i1 = (i0 + 1) % size;
  const float4 a = map.Load(int3(i0.x, i0.y, 0)), b = map.Load(int3(i1.x, i0.y, 0));
  const float4 c = map.Load(int3(i0.x, i1.y, 0)), d = map.Load(int3(i1.x, i1.y, 0));
  return lerp(lerp(a, b, f.x), lerp(c, d, f.x), f.y);
}

int2 pfx_map_size(Texture2D map) {
  uint w, h;
  map.GetDimensions(w, h);
  return int2(int(w), int(h));
}

// A scroll offset reduced modulo the map's period, so that large times keep
// their fp32 precision: (t · v) mod size.
float2 pfx_scroll(float t, float2 velocity, int2 size) {
  const float2 s = float2(size);
  const float2 o = t * velocity;
  return o - s * floor(o / s);
}

// The direction a sphere map (generators.hpp "sphere_env") is looked up at
// for reflection direction r: texture coordinate (s, 1 − t).
float2 pfx_sphere_map_uv(float3 r) {
  const float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
  return m > 0.0 ? float2(r.x / m + 0.5, 0.5 - r.y / m) : float2(0.5, 0.5);
}

#endif
