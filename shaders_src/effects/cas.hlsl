// Contrast-adaptive sharpening, the FidelityFX CAS filter without
// CAS_BETTER_DIAGONALS, with per-channel weights (its CAS_SLOW form).
// UPSCALE (the `upscale` parameter's index) 0: the scale-1 path. Per channel, with the cross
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
#if UPSCALE != 0
  float2 pfx_output_size;
#endif
  float sharpness;
};
Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

float3 cas_load(int2 p, int2 last) { return saturate(source.Load(int3(clamp(p, int2(0, 0), last), 0)).rgb); }

float cas_peak() { return -1.0 / (8.0 + (5.0 - 8.0) * sharpness); }

// amp = sqrt(saturate(min(mn, 1 - mx) / mx)), 0 where mx = 0.
float3 cas_amp(float3 mn, float3 mx) {
  precise float3 amp;
  for (int k = 0; k < 3; ++k) amp[k] = mx[k] > 0.0 ? sqrt(saturate(min(mn[k], 1.0 - mx[k]) / mx[k])) : 0.0;
  return amp;
}

#if UPSCALE == 0
float4 main(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const int2 last = int2(pfx_input_size) - 1;
  const float4 centre = source.Load(int3(p, 0));
  const float3 e = saturate(centre.rgb);
  const float3 b = cas_load(p + int2(0, -1), last), h = cas_load(p + int2(0, 1), last);
  const float3 d = cas_load(p + int2(-1, 0), last), f = cas_load(p + int2(1, 0), last);
  const float3 mn = min(min(min(b, d), min(f, h)), e);
  const float3 mx = max(max(max(b, d), max(f, h)), e);
  precise const float3 w = cas_amp(mn, mx) * cas_peak();
  precise const float3 sum = ((b + d) + (f + h)) * w + e;
  precise const float3 result = saturate(sum / (1.0 + 4.0 * w));
  return float4(result, centre.a);
}
#else
// The upscale path (output larger than the input; the pass's size is the
// input's times `upscale`). The output pixel's centre maps to input position
// pp = (x + 0.5) · input / output − 0.5 (fp32, as written); f is the texel at
// floor(pp), and the four texels f g / j k around pp each get their scale-1
// cross filter:
//     b c
//   e f g h
//   i j k l
//     n o
// The four results are blended in one normalisation with bilinear weights
// s t / u v of frac(pp), each divided by (1/32 + the green range mx − mn of its
// cross) to thin edges: out = saturate(Σ q·tap / Σ q) with
//   q_b = q_e = w_f s, q_c = q_h = w_g t, q_i = q_n = w_j u, q_l = q_o = w_k v,
//   q_f = s + w_g t + w_j u, q_g = t + w_f s + w_k v,
//   q_j = u + w_f s + w_k v, q_k = v + w_g t + w_j u
// (per channel; w = amp · peak of that texel's cross). Alpha: the bilinear
// blend of the four texels' alpha with the unthinned weights.
float4 cas_texel(int2 p, int2 last) { return source.Load(int3(clamp(p, int2(0, 0), last), 0)); }

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 last = int2(pfx_input_size) - 1;
  precise const float2 pp = position.xy * (pfx_input_size / pfx_output_size) - 0.5;
  const float2 fp = floor(pp);
  precise const float2 t = pp - fp;
  const int2 q = int2(fp);
  const float3 b = cas_load(q + int2(0, -1), last), c = cas_load(q + int2(1, -1), last);
  const float3 e = cas_load(q + int2(-1, 0), last), h = cas_load(q + int2(2, 0), last);
  const float3 i = cas_load(q + int2(-1, 1), last), l = cas_load(q + int2(2, 1), last);
  const float3 n = cas_load(q + int2(0, 2), last), o = cas_load(q + int2(1, 2), last);
  const float4 F = cas_texel(q, last), G = cas_texel(q + int2(1, 0), last);
  const float4 J = cas_texel(q + int2(0, 1), last), K = cas_texel(q + int2(1, 1), last);
  const float3 f = saturate(F.rgb), g = saturate(G.rgb), j = saturate(J.rgb), k = saturate(K.rgb);
  const float3 mnf = min(min(min(b, e), min(g, j)), f), mxf = max(max(max(b, e), max(g, j)), f);
  const float3 mng = min(min(min(c, f), min(h, k)), g), mxg = max(max(max(c, f), max(h, k)), g);
  const float3 mnj = min(min(min(f, i), min(k, n)), j), mxj = max(max(max(f, i), max(k, n)), j);
  const float3 mnk = min(min(min(g, j), min(l, o)), k), mxk = max(max(max(g, j), max(l, o)), k);
  const float peak = cas_peak();
  precise const float3 wf = cas_amp(mnf, mxf) * peak, wg = cas_amp(mng, mxg) * peak;
  precise const float3 wj = cas_amp(mnj, mxj) * peak, wk = cas_amp(mnk, mxk) * peak;
  precise const float s0 = (1.0 - t.x) * (1.0 - t.y), t0 = t.x * (1.0 - t.y), u0 = (1.0 - t.x) * t.y, v0 = t.x * t.y;
  const float thin = 1.0 / 32.0;
  precise const float s = s0 / (thin + (mxf.g - mnf.g)), tt = t0 / (thin + (mxg.g - mng.g));
  precise const float u = u0 / (thin + (mxj.g - mnj.g)), v = v0 / (thin + (mxk.g - mnk.g));
  precise const float3 qbe = wf * s, qch = wg * tt, qin = wj * u, qlo = wk * v;
  precise const float3 qf = (wg * tt + wj * u) + s, qg = (wf * s + wk * v) + tt;
  precise const float3 qj = (wf * s + wk * v) + u, qk = (wg * tt + wj * u) + v;
  precise const float3 sum = ((b + e) * qbe + (c + h) * qch) + ((i + n) * qin + (l + o) * qlo) +
                             ((f * qf + g * qg) + (j * qj + k * qk));
  precise const float3 weight = (2.0 * (qbe + qch) + 2.0 * (qin + qlo)) + ((qf + qg) + (qj + qk));
  precise const float alpha = (F.a * s0 + G.a * t0) + (J.a * u0 + K.a * v0);
  return float4(saturate(sum / weight), alpha);
}
#endif
