// Separable Gaussian blur (catalogue §3.1): `horizontal` then `vertical`,
// each out(p) = w0·in(p) + Σ_j w_j·(in(p + o_j·axis) + in(p - o_j·axis)),
// clamp-to-edge, all four channels (alpha too). The taps (weight, offset) come
// from the generated table t1 (layout: "gaussian_taps" in generators.hpp);
// texel 0's B channel holds the entry count, the same for every pixel, so the
// loop bound is uniform.
//
// Intermediate (the horizontal pass's target, set in the .pfx): rgba32f. The
// vertical pass reads it back, so an rgba16f intermediate would add one fp16
// rounding (2^-11 relative, ~0.12 LSB of 8 bits at 1.0 and a full fp16 ulp on
// rgba16f outputs) to every result; fp32 keeps the final write the only
// significant rounding, so the 1-LSB / fp16-ulp tolerances hold.
//
// sampling = discrete: Load at integer offsets, coordinates clamped (exact
// clamp-to-edge). sampling = linear: one SampleLevel per tap pair at the
// pair's fractional offset with the input bound linear-filtered; clamp-to-edge
// applies per bilinear texel, which is the same border as the discrete path.
// The fraction is quantised by the sampler (8 bits on llvmpipe).
cbuffer Params : register(b0) {
  int sampling;  // 0 = discrete, 1 = linear
};

Texture2D source : register(t0);
Texture2D taps : register(t1);
SamplerState source_sampler : register(s0);

// One loop per sampling mode, the branch outside them: a branch inside the
// loop makes the GLSL that spirv-cross emits carry a loop variable that Mesa
// reports as "used uninitialized" (a KHR_debug message the tests reject).
float4 discreteTaps(int2 p, int2 axis, int count) {
  uint width, height;
  source.GetDimensions(width, height);
  const int2 last = int2(width, height) - 1;
  float4 sum = float4(0, 0, 0, 0);
  [loop] for (int j = 1; j < count; ++j) {
    const float weight = taps.Load(int3(j, 0, 0)).r;
    const int2 d = axis * j;
    sum += weight * (source.Load(int3(clamp(p + d, int2(0, 0), last), 0)) +
                     source.Load(int3(clamp(p - d, int2(0, 0), last), 0)));
  }
  return sum;
}

float4 linearTaps(float2 position, float2 axis, int count) {
  uint width, height;
  source.GetDimensions(width, height);
  const float2 size = float2(width, height);
  float4 sum = float4(0, 0, 0, 0);
  [loop] for (int j = 1; j < count; ++j) {
    const float4 tap = taps.Load(int3(j, 0, 0));
    const float2 d = axis * tap.g;
    sum += tap.r * (source.SampleLevel(source_sampler, (position + d) / size, 0) +
                    source.SampleLevel(source_sampler, (position - d) / size, 0));
  }
  return sum;
}

float4 blur(float2 position, int2 axis) {
  const int2 p = int2(position);
  const float4 centre = taps.Load(int3(0, 0, 0));
  const int count = int(centre.b);
  const float4 sides = sampling == 0 ? discreteTaps(p, axis, count) : linearTaps(position, float2(axis), count);
  return centre.r * source.Load(int3(p, 0)) + sides;
}

float4 horizontal(float4 position : SV_Position) : SV_Target { return blur(position.xy, int2(1, 0)); }
float4 vertical(float4 position : SV_Position) : SV_Target { return blur(position.xy, int2(0, 1)); }
