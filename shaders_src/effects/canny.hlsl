// Canny edge detector (catalogue §3.2, thesis 2.3), complete; passes in
// canny.pfx:
//   horizontal, vertical  gaussian_blur.hlsl's pre-blur (σ = 0: both skipped)
//   gradient   (Gx, Gy, m, 1), rgba32f: postfx/sobel.hlsli on the blurred
//              colour's Rec. 709 luminance; m = sqrt(Gx² + Gy²) (l2) or |Gx| + |Gy| (l1)
//   suppress   non-maximum suppression + double threshold → state (rgba8):
//              r = 1 strong, 0.5 weak, 0 not an edge
//   hysteresis repeated (the chain's "repeat"): a weak pixel with a strong
//              8-neighbour becomes strong; until no pixel changes or the bound
//   output     strong → (1, 1, 1, 1), everything else → (0, 0, 0, 1)
//
// suppress, per pixel:
// 1. Gx = Gy = 0 (m² = 0) → not an edge, decided first: no direction is
//    ever computed for it (no atan2 here at all).
// 2. Direction quantised to four sectors by comparing |Gy| with
//    tan(22.5°)·|Gx| and tan(67.5°)·|Gx| — the same as rounding
//    atan2(Gy, Gx) to the nearest 45° — giving the neighbour step d:
//      0°: (1, 0)    90°: (0, 1)    45° (Gx·Gy > 0): (1, 1)    135°: (1, -1)
//    (y down; a boundary angle goes to the axis sector).
// 3. Keep the pixel when m > m(p - d) and m >= m(p + d): "not smaller than
//    both neighbours along the gradient", with ties broken toward p - d so
//    a two-pixel plateau (a sharp step's magnitude is equal on both sides)
//    gives a one-pixel-wide edge. Neighbours outside the image have m = 0.
// 4. Double threshold on the kept magnitude: m > high → strong, else
//    m > low → weak (strict, so with low = 0 a zero gradient is still not an
//    edge; with low > high there are no weak pixels).
// Magnitudes are in gradient units: a luminance step of height h gives
// m = 4h before the pre-blur.
#include "postfx/sobel.hlsli"

cbuffer Params : register(b0) {
  int norm;  // 0 = l2, 1 = l1
  float low_threshold;
  float high_threshold;
};

Texture2D source : register(t0);

static const float PFX_TAN_22_5 = 0.41421356237309504880;  // √2 − 1
static const float PFX_TAN_67_5 = 2.41421356237309504880;  // √2 + 1

float4 gradient(float4 position : SV_Position) : SV_Target {
  const float2 g = pfx_sobel(source, int2(position.xy));
  precise float m2 = g.x * g.x + g.y * g.y;
  precise float l1 = abs(g.x) + abs(g.y);
  precise float m = norm == 1 ? l1 : sqrt(m2);
  return float4(g.x, g.y, m, 1.0);
}

// Magnitude at q, 0 outside the image.
float magnitudeAt(int2 q, int2 size) {
  const bool inside = q.x >= 0 && q.y >= 0 && q.x < size.x && q.y < size.y;
  return inside ? source.Load(int3(q, 0)).b : 0.0;
}

float4 suppress(float4 position : SV_Position) : SV_Target {
  uint width, height;
  source.GetDimensions(width, height);
  const int2 size = int2(width, height);
  const int2 p = int2(position.xy);
  const float4 g = source.Load(int3(p, 0));
  precise float m2 = g.x * g.x + g.y * g.y;
  if (!(m2 > 0.0)) return float4(0.0, 0.0, 0.0, 1.0);
  const float ax = abs(g.x);
  const float ay = abs(g.y);
  precise float lowerBound = PFX_TAN_22_5 * ax;
  precise float upperBound = PFX_TAN_67_5 * ax;
  int2 d = int2(1, 0);
  if (ay > upperBound) d = int2(0, 1);
  else if (ay > lowerBound) d = (g.x > 0.0) == (g.y > 0.0) ? int2(1, 1) : int2(1, -1);
  const float m = g.z;
  const bool kept = m > magnitudeAt(p - d, size) && m >= magnitudeAt(p + d, size);
  const float state = !kept ? 0.0 : m > high_threshold ? 1.0 : m > low_threshold ? 0.5 : 0.0;
  return float4(state, 0.0, 0.0, 1.0);
}

bool strongAt(int2 q, int2 last) { return source.Load(int3(clamp(q, int2(0, 0), last), 0)).r > 0.75; }

float4 hysteresis(float4 position : SV_Position) : SV_Target {
  uint width, height;
  source.GetDimensions(width, height);
  const int2 last = int2(width, height) - 1;
  const int2 p = int2(position.xy);
  const float s = source.Load(int3(p, 0)).r;
  const bool weak = s > 0.25 && s < 0.75;
  const bool reached = strongAt(p + int2(-1, -1), last) || strongAt(p + int2(0, -1), last) ||
                       strongAt(p + int2(1, -1), last) || strongAt(p + int2(-1, 0), last) ||
                       strongAt(p + int2(1, 0), last) || strongAt(p + int2(-1, 1), last) ||
                       strongAt(p + int2(0, 1), last) || strongAt(p + int2(1, 1), last);
  return float4(weak && reached ? 1.0 : s, 0.0, 0.0, 1.0);
}

float4 output(float4 position : SV_Position) : SV_Target {
  const float e = source.Load(int3(int2(position.xy), 0)).r > 0.75 ? 1.0 : 0.0;
  return float4(e, e, e, 1.0);
}
