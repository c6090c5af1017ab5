// Contrast-adaptive sharpening, the FidelityFX CAS filter at scale 1 (its
// default form, without CAS_BETTER_DIAGONALS). Per channel, with the cross
//     b
//   d e f
//     h
// read with clamp-to-edge coordinates and clamped to [0, 1] (CAS is defined on
// [0, 1]; HDR input is clipped):
//   mn = min(b, d, e, f, h), mx = max(b, d, e, f, h)
//   amp = sqrt(saturate(min(mn, 1 − mx) / mx))     (0 where mx = 0)
//   w = amp · peak, peak = −1 / lerp(8, 5, sharpness)
//   out = saturate((w · (b + d + f + h) + e) / (1 + 4 w))
// Flat areas (mn = mx) and areas at the range limits (mn = 0 or mx = 1) get
// amp = 0 or small weights; sharpness 0 still sharpens (peak −1/8), so "off"
// means removing the effect. Alpha passes through (e's alpha, unclamped).
cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float sharpness;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

float3 cas_load(int2 p, int2 last) { return saturate(source.Load(int3(clamp(p, int2(0, 0), last), 0)).rgb); }

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const int2 last = int2(pfx_input_size) - 1;
  const float4 centre = source.Load(int3(p, 0));
  const float3 e = saturate(centre.rgb);
  const float3 b = cas_load(p + int2(0, -1), last), h = cas_load(p + int2(0, 1), last);
  const float3 d = cas_load(p + int2(-1, 0), last), f = cas_load(p + int2(1, 0), last);
  const float3 mn = min(min(min(b, d), min(f, h)), e);
  const float3 mx = max(max(max(b, d), max(f, h)), e);
  precise float3 amp;
  for (int k = 0; k < 3; ++k) amp[k] = mx[k] > 0.0 ? sqrt(saturate(min(mn[k], 1.0 - mx[k]) / mx[k])) : 0.0;
  const float peak = -1.0 / (8.0 + (5.0 - 8.0) * sharpness);
  precise const float3 w = amp * peak;
  precise const float3 sum = ((b + d) + (f + h)) * w + e;
  precise const float3 result = saturate(sum / (1.0 + 4.0 * w));
  return float4(result, centre.a);
}
