// Sobel operator (EFFECTS.md §3.2) on Y = 0.2126 R + 0.7152 G + 0.0722 B,
// the Rec. 709 relative luminance of the colour as read (linear light; sRGB
// inputs are decoded by the hardware). With Y(x, y), row 0 on top (y down):
//   Gx = [Y(x+1,y-1) + 2 Y(x+1,y) + Y(x+1,y+1)] - [Y(x-1,y-1) + 2 Y(x-1,y) + Y(x-1,y+1)]
//   Gy = [Y(x-1,y+1) + 2 Y(x,y+1) + Y(x+1,y+1)] - [Y(x-1,y-1) + 2 Y(x,y-1) + Y(x+1,y-1)]
// i.e. [-1 0 1] ⊗ [1 2 1]ᵀ and its transpose, not normalised (a 0→1 step
// gives |G| = 4). m = sqrt(Gx² + Gy²) (norm l2) or |Gx| + |Gy| (l1), times gain.
// Outputs: magnitude (m, m, m, 1); direction (θ', m, 0, 1) with
// θ' = (atan2(Gy, Gx) + π) / (2π) in [0, 1] (θ measured with y down), and
// θ' = 0 where Gx = Gy = 0 (the branch is on Gx² + Gy², atan2(0, 0) is never
// evaluated); gradient (gain Gx, gain Gy, m, 1), signed, for float targets.
//
// Borders: clamp-to-edge (Load at clamped coordinates; OpenCV's
// BORDER_REPLICATE). OpenCV's cv::Sobel defaults to BORDER_REFLECT_101
// (…c b | a b c … mirrors about the edge pixel), which makes the gradient
// component normal to the border exactly 0 on the outermost row/column;
// clamp-to-edge gives the one-sided difference there instead. To compare
// with OpenCV, pass borderType = cv::BORDER_REPLICATE (same kernel and signs
// for ksize = 3, y down).
//
// Sums of products are written out and `precise` (never dot()/length()): the
// backends must compute the same arithmetic to stay bit-identical.
#include "postfx/color.hlsli"

cbuffer Params : register(b0) {
  float gain;
  int norm;    // 0 = l2, 1 = l1
  int output;  // 0 = magnitude, 1 = direction, 2 = gradient
};

Texture2D source : register(t0);
SamplerState source_sampler : register(s0);

static const float PFX_PI = 3.14159265358979323846;
static const float PFX_INV_TWO_PI = 0.15915494309189533577;

float luminance(int2 p, int2 last) {
  return pfx_dot3(PFX_REC709, source.Load(int3(clamp(p, int2(0, 0), last), 0)).rgb);
}

float4 main(float4 position : SV_Position) : SV_Target {
  uint width, height;
  source.GetDimensions(width, height);
  const int2 last = int2(width, height) - 1;
  const int2 p = int2(position.xy);
  const float a = luminance(p + int2(-1, -1), last);
  const float b = luminance(p + int2(0, -1), last);
  const float c = luminance(p + int2(1, -1), last);
  const float d = luminance(p + int2(-1, 0), last);
  const float f = luminance(p + int2(1, 0), last);
  const float g = luminance(p + int2(-1, 1), last);
  const float h = luminance(p + int2(0, 1), last);
  const float i = luminance(p + int2(1, 1), last);
  precise float gx = (c + 2.0 * f + i) - (a + 2.0 * d + g);
  precise float gy = (g + 2.0 * h + i) - (a + 2.0 * b + c);
  precise float m2 = gx * gx + gy * gy;
  precise float l1 = abs(gx) + abs(gy);
  precise float m = gain * (norm == 1 ? l1 : sqrt(m2));
  if (output == 1) {
    float theta = 0.0;
    if (m2 > 0.0) {
      precise float t = (atan2(gy, gx) + PFX_PI) * PFX_INV_TWO_PI;
      theta = t;
    }
    return float4(theta, m, 0.0, 1.0);
  }
  if (output == 2) {
    precise float sx = gain * gx;
    precise float sy = gain * gy;
    return float4(sx, sy, m, 1.0);
  }
  return float4(m, m, m, 1.0);
}
