// Auto-exposure (catalogue §8): linear light in and out; put it before
// `tonemap`. Everything is in stops (base 2): the exposure EV multiplies the
// image by 2^EV, and the "log-average" is the mean of log2(max(L, eps)).
//   log_luma  (64x64, rgba32f): texel (i, j) covers input columns
//             [floor(i*W/64), floor((i+1)*W/64)) and rows likewise (integer
//             arithmetic), so the blocks cover every input pixel exactly once
//             for any size (some are empty when W or H < 64). It writes
//             r = mean of log2(max(L, eps)) over its block's finite-L pixels,
//             g = how many pixels that mean is over (0: empty block, r = 0).
//             L = Rec.709 luminance (pfx_dot3). eps = 1e-6, fixed. A pixel whose
//             L is NaN or +-Inf (NaN/Inf channels, or an fp32 overflow of the
//             sum) is excluded; a negative L counts as eps.
//   reduce    (1x1, rgba32f): r = sum(mean * count) / sum(count), the log-average
//             of the image (log2(eps), a black frame, when no pixel counted);
//             g = sum(count). Both passes sum in one flat row-major loop.
//   adapt     (1x1, rgba32f): target = log2(key) - logAverage;
//             adapted = history ? prev + (target - prev) * (1 - exp(-dt * speed))
//                               : target,  with dt <= 0 giving exactly prev;
//             r = clamp(adapted, min_ev, max_ev); g = target; b = logAverage.
//   apply     output = input * 2^adapted per colour channel, alpha unchanged
//             (a plain multiply: non-finite values stay non-finite; tonemap
//             sanitises them).
// Written-out sums, pfx_dot3 and `precise` keep GL and Vulkan bit-identical.
#include "postfx/color.hlsli"

cbuffer Params : register(b0) {
  float2 pfx_input_size;   // size of the texture at t0
  float2 pfx_output_size;
  float key;               // the log-average is mapped to this (middle grey)
  float speed;             // adaptation rate, 1/s
  float min_ev;            // stops
  float max_ev;
  float pfx_dt;
  float pfx_history_valid;
};
Texture2D source : register(t0);
Texture2D history : register(t1);

static const float kEpsilon = 1e-6;

float4 log_luma(float4 position : SV_Position) : SV_Target {
  const int2 inSize = int2(pfx_input_size);
  const int2 outSize = int2(pfx_output_size);
  const int2 texel = int2(position.xy);
  const int2 lo = (texel * inSize) / outSize;
  const int2 hi = ((texel + 1) * inSize) / outSize;
  // One flat loop (nested loops make SPIRV-Cross's GLSL trip Mesa's
  // "used uninitialized" warning), row-major over the block; selects, no branches.
  const int blockWidth = hi.x - lo.x;
  const int n = blockWidth * (hi.y - lo.y);
  precise float total = 0.0;
  float count = 0.0;
  [loop] for (int k = 0; k < n; ++k) {
    const int y = lo.y + k / blockWidth;
    const int x = lo.x + (k - (k / blockWidth) * blockWidth);
    const float3 c = source.Load(int3(x, y, 0)).rgb;
    const float l = pfx_dot3(PFX_REC709, c);
    const bool finite = !isnan(l) && !isinf(l);
    total += finite ? log2(max(l, kEpsilon)) : 0.0;
    count += finite ? 1.0 : 0.0;
  }
  precise float mean = count > 0.0 ? total / count : 0.0;
  return float4(mean, count, 0.0, 1.0);
}

float4 reduce(float4 position : SV_Position) : SV_Target {
  const int2 size = int2(pfx_input_size);
  const int n = size.x * size.y;
  precise float total = 0.0;
  precise float count = 0.0;
  [loop] for (int k = 0; k < n; ++k) {
    const float2 mc = source.Load(int3(k - (k / size.x) * size.x, k / size.x, 0)).rg;
    total += mc.x * mc.y;
    count += mc.y;
  }
  precise float logAverage = count > 0.0 ? total / count : log2(kEpsilon);
  return float4(logAverage, count, 0.0, 1.0);
}

float4 adapt(float4 position : SV_Position) : SV_Target {
  const float logAverage = source.Load(int3(0, 0, 0)).r;
  precise float target = log2(key) - logAverage;
  precise float adapted = target;
  if (pfx_history_valid > 0.5) {
    const float previous = history.Load(int3(0, 0, 0)).r;
    precise float rate = pfx_dt > 0.0 ? 1.0 - exp(-(pfx_dt * speed)) : 0.0;
    adapted = previous + (target - previous) * rate;
  }
  return float4(min(max(adapted, min_ev), max_ev), target, logAverage, 1.0);
}

float4 apply(float4 position : SV_Position) : SV_Target {
  const float4 c = source.Load(int3(position.xy, 0));
  const float scale = exp2(history.Load(int3(0, 0, 0)).r);
  precise float3 rgb = c.rgb * scale;
  return float4(rgb, c.a);
}
