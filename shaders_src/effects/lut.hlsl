// lut (docs/effects.md): a colour lookup table, per pixel; alpha passes
// through. The table texture (color_lut generator; layout in color_lut.hpp):
// row 0 holds (size N, dimensions, width) and the domain mapping
// t = clamp(e * scale + offset, 0, 1) (NaN to 0); 3D entries (r, g, b) sit
// at texel (r + N b, 1 + g), 1D entries k at (k mod width, 1 + k div width).
// The grid coordinate is g = t (N - 1); cell i = min(floor(g), N - 2),
// fraction f = g - i. Every value is a Load (no sampler filtering), so the
// interpolation is the same arithmetic on every backend:
//   trilinear: lerp along red, then green, then blue over the cell's 8 entries;
//   tetrahedral: with f sorted f1 >= f2 >= f3 along axes a1, a2, a3,
//     (1 - f1) c(i) + (f1 - f2) c(i + a1) + (f2 - f3) c(i + a1 + a2) + f3 c(i + 1);
//   1D: per channel, lerp between entries i and i + 1.
// DOMAIN display: e = sRGB-encode(c) and the result is decoded back;
// linear: e = c. The result is lerp(e, lut(e), amount) (exactly lut(e) at 1).
// A per-pixel effect; helpers are macros (#undef at the end) so that two
// instances fuse into one pass.
#include "postfx/color.hlsli"

#ifndef PFX_FUSED
cbuffer Params : register(b0) {
  float amount;
};
Texture2D source : register(t0);
Texture2D table : register(t1);
SamplerState pfx_sampler : register(s0);
#endif

#define LUT_AT(x, y) table.Load(int3((x), (y), 0)).rgb
// Entry (r, g, b) of a cube of size n (int3 index).
#define LUT_CUBE(i, n) LUT_AT((i).x + (n) * (i).z, 1 + (i).y)
#define LUT_LINE(k, w) LUT_AT((k) % (w), 1 + (k) / (w))

float4 lut_pixel(float4 c) {
#if DOMAIN == DOMAIN_display
  const float3 e = pfx_linear_to_srgb(c.rgb);
#else
  const float3 e = c.rgb;
#endif
  const float4 meta = table.Load(int3(0, 0, 0));
  const int n = int(meta.x);
  precise const float3 u = e * LUT_AT(1, 0) + LUT_AT(2, 0);
  // Clamp to [0, 1]; NaN (every comparison false) goes to 0.
  const float3 t = float3(u.x > 0.0 ? min(u.x, 1.0) : 0.0, u.y > 0.0 ? min(u.y, 1.0) : 0.0,
                          u.z > 0.0 ? min(u.z, 1.0) : 0.0);
  precise const float3 g = t * float(n - 1);
  const int3 i = min(int3(floor(g)), int3(n - 2, n - 2, n - 2));
  precise const float3 f = g - float3(i);
  float3 graded;
  // Interpolation written out as a + (b - a) f in `precise` temporaries:
  // lerp() is lowered to different arithmetic by Mesa's GL and Vulkan
  // drivers (measured: 1-ulp differences on half the RGBA32F pixels).
  if (meta.y < 2.0) {
    const int w = int(meta.z);
    const float3 lo = float3(LUT_LINE(i.x, w).r, LUT_LINE(i.y, w).g, LUT_LINE(i.z, w).b);
    const float3 hi = float3(LUT_LINE(i.x + 1, w).r, LUT_LINE(i.y + 1, w).g, LUT_LINE(i.z + 1, w).b);
    precise const float3 curves = lo + (hi - lo) * f;
    graded = curves;
  } else {
#if INTERPOLATION == INTERPOLATION_trilinear
    const float3 c000 = LUT_CUBE(i, n), c100 = LUT_CUBE(i + int3(1, 0, 0), n);
    const float3 c010 = LUT_CUBE(i + int3(0, 1, 0), n), c110 = LUT_CUBE(i + int3(1, 1, 0), n);
    const float3 c001 = LUT_CUBE(i + int3(0, 0, 1), n), c101 = LUT_CUBE(i + int3(1, 0, 1), n);
    const float3 c011 = LUT_CUBE(i + int3(0, 1, 1), n), c111 = LUT_CUBE(i + int3(1, 1, 1), n);
    precise const float3 c00 = c000 + (c100 - c000) * f.x;
    precise const float3 c10 = c010 + (c110 - c010) * f.x;
    precise const float3 c01 = c001 + (c101 - c001) * f.x;
    precise const float3 c11 = c011 + (c111 - c011) * f.x;
    precise const float3 c0 = c00 + (c10 - c00) * f.y;
    precise const float3 c1 = c01 + (c11 - c01) * f.y;
    precise const float3 trilinear = c0 + (c1 - c0) * f.z;
    graded = trilinear;
#else
    int3 a1, a2;  // the tetrahedron's second and third vertices, as offsets from i
    float f1, f2, f3;
    if (f.x >= f.y) {
      if (f.y >= f.z) { a1 = int3(1, 0, 0); a2 = int3(1, 1, 0); f1 = f.x; f2 = f.y; f3 = f.z; }
      else if (f.x >= f.z) { a1 = int3(1, 0, 0); a2 = int3(1, 0, 1); f1 = f.x; f2 = f.z; f3 = f.y; }
      else { a1 = int3(0, 0, 1); a2 = int3(1, 0, 1); f1 = f.z; f2 = f.x; f3 = f.y; }
    } else {
      if (f.z >= f.y) { a1 = int3(0, 0, 1); a2 = int3(0, 1, 1); f1 = f.z; f2 = f.y; f3 = f.x; }
      else if (f.z >= f.x) { a1 = int3(0, 1, 0); a2 = int3(0, 1, 1); f1 = f.y; f2 = f.z; f3 = f.x; }
      else { a1 = int3(0, 1, 0); a2 = int3(1, 1, 0); f1 = f.y; f2 = f.x; f3 = f.z; }
    }
    precise const float3 sum = (1.0 - f1) * LUT_CUBE(i, n) + (f1 - f2) * LUT_CUBE(i + a1, n) +
                               (f2 - f3) * LUT_CUBE(i + a2, n) + f3 * LUT_CUBE(i + int3(1, 1, 1), n);
    graded = sum;
#endif
  }
  precise const float3 blend = e + (graded - e) * amount;
  const float3 mixed = amount < 1.0 ? blend : graded;
#if DOMAIN == DOMAIN_display
  return float4(pfx_srgb_to_linear(mixed), c.a);
#else
  return float4(mixed, c.a);
#endif
}

#undef LUT_AT
#undef LUT_CUBE
#undef LUT_LINE

#ifndef PFX_FUSED
float4 main(float4 position : SV_Position) : SV_Target {
  return lut_pixel(source.Load(int3(position.xy, 0)));
}
#endif
