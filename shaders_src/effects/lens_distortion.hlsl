// Brown–Conrady radial distortion (no tangential terms). With c = size / 2,
// n = |c| (the half diagonal) and u = (q − c) / n for the pixel centre q:
//   D(u) = u · g(|u|),  g(r) = 1 + k1 r² + k2 r⁴
//   invert false: out(q) = S(c + n · D(u)) = S(q + (q − c)(g − 1))
//   invert true:  out(q) = S(c + n · u · s / ρ), ρ = |u|, s ≈ D⁻¹ on the radius:
//                 s₀ = ρ, then 6 Newton steps s ← s − f(s) / f′(s) with
//                 f(s) = s · g(s) − ρ, f′(s) = 1 + 3 k1 s² + 5 k2 s⁴, a step
//                 taken only while f′ > 0: where the radial map folds over
//                 (strongly negative k near the corners) there is no inverse
//                 and s stays at the last step; ρ = 0 → u.
// S = pfx_sample_clamped (hand-made bilinear, positions clamped to the texel
// centres: regions the lens maps outside the image repeat its edge).
#include "postfx/lens.hlsli"

cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float k1;
  float k2;
  bool invert;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

float radial_inverse(float rho) {
  precise float s = rho;
  [unroll] for (int i = 0; i < 6; ++i) {
    precise const float s2 = s * s;
    precise const float s4 = s2 * s2;
    precise const float g = 1.0 + k1 * s2 + k2 * s4;
    precise const float f = s * g - rho;
    precise const float df = 1.0 + (3.0 * k1) * s2 + (5.0 * k2) * s4;
    // Where f' <= 0, s stays, and every later step sees the same f' <= 0.
    // (A select, unrolled: no loop-carried branch for the GLSL path to warn about.)
    precise const float step = df > 0.0 ? f / df : 0.0;
    s = s - step;
  }
  return max(s, 0.0);
}

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 size = int2(pfx_input_size);
  const float2 centre = pfx_input_size * 0.5;
  const float n = sqrt(centre.x * centre.x + centre.y * centre.y);
  precise const float2 d = position.xy - centre;
  precise const float2 u = d / n;
  precise const float r2 = u.x * u.x + u.y * u.y;
  const float rho = sqrt(r2);
  precise const float inverse_scale = rho > 0.0 ? radial_inverse(rho) / rho : 1.0;
  precise const float r4 = r2 * r2;
  precise const float forward_scale = 1.0 + k1 * r2 + k2 * r4;
  const float scale = invert ? inverse_scale : forward_scale;  // |D(u)| / |u| or |D^-1(u)| / |u|
  // q + d · (scale − 1) = c + n · u · scale, written so that scale 1 reads q exactly.
  precise const float2 at = position.xy + d * (scale - 1.0);
  return pfx_sample_clamped(source, at, size);
}
