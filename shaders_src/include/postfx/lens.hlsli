// Helpers of the lens and film effects (vignette, chromatic aberration, film
// grain, CAS): hand-made bilinear sampling with clamp to edge, and an integer
// hash. Both are exact or fp32-exact on every backend (no sampler hardware,
// whose sub-texel weights have 8 bits on llvmpipe), so the double-precision
// reference reproduces them.
#ifndef POSTFX_LENS_HLSLI
#define POSTFX_LENS_HLSLI

// Bilinear lookup at `pos` in texels (texel centres at k + 0.5), the position
// clamped to the texel centres [0.5, size - 0.5] (clamp to edge); the four
// texels are Load()ed, the weights are the fp32 fractions. At a texel centre
// it returns that texel exactly.
float4 pfx_sample_clamped(Texture2D map, float2 pos, int2 size) {
  const float2 p = clamp(pos, float2(0.5, 0.5), float2(size) - 0.5) - 0.5;
  const float2 cell = floor(p);
  precise const float2 f = p - cell;
  const int2 i0 = int2(cell);
  const int2 i1 = min(i0 + 1, size - 1);
  const float4 a = map.Load(int3(i0.x, i0.y, 0)), b = map.Load(int3(i1.x, i0.y, 0));
  const float4 c = map.Load(int3(i0.x, i1.y, 0)), d = map.Load(int3(i1.x, i1.y, 0));
  precise const float4 top = a + (b - a) * f.x;
  precise const float4 bottom = c + (d - c) * f.x;
  precise const float4 r = top + (bottom - top) * f.y;
  return r;
}

// A 32-bit integer mixing function (xor-shift-multiply, the "lowbias32"
// constants of C. Wellons' hash prospector): uint arithmetic wraps modulo
// 2^32 in HLSL, SPIR-V and GLSL alike, so every backend and the C++ reference
// give the same bits.
uint pfx_hash32(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// Uniform in [0, 1) from the top 24 bits of a hash: exact in fp32.
float pfx_hash_unit(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

#endif
