// The Sobel operator shared by `sobel` and `canny` (catalogue §3.2), on
// Y = Rec. 709 relative luminance of the colour as read (linear light), row 0
// on top (y down), clamp-to-edge (Load at clamped coordinates):
//   Gx = [Y(x+1,y-1) + 2 Y(x+1,y) + Y(x+1,y+1)] - [Y(x-1,y-1) + 2 Y(x-1,y) + Y(x-1,y+1)]
//   Gy = [Y(x-1,y+1) + 2 Y(x,y+1) + Y(x+1,y+1)] - [Y(x-1,y-1) + 2 Y(x,y-1) + Y(x+1,y-1)]
// not normalised (a 0→1 step gives |G| = 4). Sums are written out and
// `precise` (never dot()/length()) so both backends compute the same bits.
#ifndef POSTFX_SOBEL_HLSLI
#define POSTFX_SOBEL_HLSLI

#include "postfx/color.hlsli"

float pfx_sobel_luminance(Texture2D t, int2 p, int2 last) {
  return pfx_dot3(PFX_REC709, t.Load(int3(clamp(p, int2(0, 0), last), 0)).rgb);
}

// (Gx, Gy) at pixel p of t.
float2 pfx_sobel(Texture2D t, int2 p) {
  uint width, height;
  t.GetDimensions(width, height);
  const int2 last = int2(width, height) - 1;
  const float a = pfx_sobel_luminance(t, p + int2(-1, -1), last);
  const float b = pfx_sobel_luminance(t, p + int2(0, -1), last);
  const float c = pfx_sobel_luminance(t, p + int2(1, -1), last);
  const float d = pfx_sobel_luminance(t, p + int2(-1, 0), last);
  const float f = pfx_sobel_luminance(t, p + int2(1, 0), last);
  const float g = pfx_sobel_luminance(t, p + int2(-1, 1), last);
  const float h = pfx_sobel_luminance(t, p + int2(0, 1), last);
  const float i = pfx_sobel_luminance(t, p + int2(1, 1), last);
  precise float gx = (c + 2.0 * f + i) - (a + 2.0 * d + g);
  precise float gy = (g + 2.0 * h + i) - (a + 2.0 * b + c);
  return float2(gx, gy);
}

#endif
