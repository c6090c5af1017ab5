// Sobel operator (catalogue §3.2): Gx, Gy from postfx/sobel.hlsli (Rec. 709
// luminance of the colour as read, linear light; sRGB inputs are decoded by
// the hardware; [-1 0 1] ⊗ [1 2 1]ᵀ and its transpose, y down, not
// normalised: a 0→1 step gives |G| = 4; the same code as canny's gradient).
// m = sqrt(Gx² + Gy²) (norm l2) or |Gx| + |Gy| (l1), times gain.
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
// `norm` and `output` are compile-time choices (the .pfx's "defines": NORM,
// OUTPUT); the code below selects with #if, never a branch on a uniform.
//
// Sums of products are written out and `precise` (never dot()/length()): the
// backends must compute the same arithmetic to stay bit-identical.
#include "postfx/sobel.hlsli"

cbuffer Params : register(b0) {
  float gain;
};

Texture2D source : register(t0);
SamplerState source_sampler : register(s0);

static const float PFX_PI = 3.14159265358979323846;
static const float PFX_INV_TWO_PI = 0.15915494309189533577;

float4 main(float4 position : SV_Position) : SV_Target {
  const float2 grad = pfx_sobel(source, int2(position.xy));
  precise float gx = grad.x;
  precise float gy = grad.y;
  precise float m2 = gx * gx + gy * gy;
#if NORM == NORM_l1
  precise float m = gain * (abs(gx) + abs(gy));
#else
  precise float m = gain * sqrt(m2);
#endif
#if OUTPUT == OUTPUT_direction
  float theta = 0.0;
  if (m2 > 0.0) {
    precise float t = (atan2(gy, gx) + PFX_PI) * PFX_INV_TWO_PI;
    theta = t;
  }
  return float4(theta, m, 0.0, 1.0);
#elif OUTPUT == OUTPUT_gradient
  precise float sx = gain * gx;
  precise float sy = gain * gy;
  return float4(sx, sy, m, 1.0);
#else
  return float4(m, m, m, 1.0);
#endif
}
