// Colour helpers shared by every effect; the CPU references in
// tests/reference/ implement the same formulas in double precision.
// User effects may #include "postfx/color.hlsli".
#ifndef POSTFX_COLOR_HLSLI
#define POSTFX_COLOR_HLSLI

// IEC 61966-2-1 sRGB transfer functions, per channel.
float3 pfx_srgb_to_linear(float3 c) {
  float3 lo = c / 12.92;
  float3 hi = pow((c + 0.055) / 1.055, 2.4);
  return float3(c.x <= 0.04045 ? lo.x : hi.x, c.y <= 0.04045 ? lo.y : hi.y,
                c.z <= 0.04045 ? lo.z : hi.z);
}
float3 pfx_linear_to_srgb(float3 l) {
  float3 lo = l * 12.92;
  float3 hi = 1.055 * pow(max(l, 0.0), 1.0 / 2.4) - 0.055;
  return float3(l.x <= 0.0031308 ? lo.x : hi.x, l.y <= 0.0031308 ? lo.y : hi.y,
                l.z <= 0.0031308 ? lo.z : hi.z);
}

// a.x*b.x + a.y*b.y + a.z*b.z in that order. Use this, not dot(): Mesa lowers
// dot() differently for GL and for Vulkan (1-ulp differences on ~20% of
// pixels, enough to flip 8-bit codes), while a written-out sum of products
// compiles to the same arithmetic on both.
float pfx_dot3(float3 a, float3 b) {
  precise float s = a.x * b.x + a.y * b.y + a.z * b.z;
  return s;
}

// v / |v| through pfx_dot3 (normalize() contains a dot(), lowered apart by
// the two drivers like dot() itself).
float3 pfx_normalize3(float3 v) {
  precise float3 n = v / sqrt(pfx_dot3(v, v));
  return n;
}

// Relative luminance (Rec. 709 / sRGB primaries), for linear-light RGB.
static const float3 PFX_REC709 = float3(0.2126, 0.7152, 0.0722);
// Luma (Rec. 601), for display-encoded R'G'B'.
static const float3 PFX_REC601 = float3(0.299, 0.587, 0.114);

#endif
