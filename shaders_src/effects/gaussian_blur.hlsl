// Separable Gaussian blur (catalogue §3.1): `horizontal` then `vertical`,
// each out(p) = w0·in(p) + Σ_j w_j·(in(p + o_j·axis) + in(p - o_j·axis)),
// clamp-to-edge, all four channels (alpha too). The taps (weight, offset) come
// from the generated table t1 (layout: "gaussian_taps" in generators.hpp).
//
// Compile-time choices (the .pfx's "defines" on the passes that compile this
// file): SAMPLING (SAMPLING_discrete / SAMPLING_linear) and TAP_COUNT, the
// table's entry count for the current sigma, quality and downsample (centre
// included). The plan picks the variant, so the tap loop has a constant bound
// and is unrolled (up to 64 entries; a longer kernel, σ above ~21 px at 3σ
// discrete or ~42 px linear, keeps a loop) and no branch reads a uniform. The input's size
// comes from the cbuffer (pfx_input_size), not from GetDimensions per pixel.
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
  float2 pfx_input_size;
};

Texture2D source : register(t0);
Texture2D taps : register(t1);
SamplerState source_sampler : register(s0);

#if TAP_COUNT <= 64
#define PFX_TAP_LOOP [unroll]
#else
#define PFX_TAP_LOOP [loop]
#endif

float4 blur(float2 position, int2 axis) {
  const int2 p = int2(position);
  float4 sides = float4(0, 0, 0, 0);
#if SAMPLING == SAMPLING_discrete
  const int2 last = int2(pfx_input_size) - 1;
  PFX_TAP_LOOP for (int j = 1; j < TAP_COUNT; ++j) {
    const float weight = taps.Load(int3(j, 0, 0)).r;
    const int2 d = axis * j;
    sides += weight * (source.Load(int3(clamp(p + d, int2(0, 0), last), 0)) +
                       source.Load(int3(clamp(p - d, int2(0, 0), last), 0)));
  }
#else
  PFX_TAP_LOOP for (int j = 1; j < TAP_COUNT; ++j) {
    const float4 tap = taps.Load(int3(j, 0, 0));
    const float2 d = float2(axis) * tap.g;
    sides += tap.r * (source.SampleLevel(source_sampler, (position + d) / pfx_input_size, 0) +
                      source.SampleLevel(source_sampler, (position - d) / pfx_input_size, 0));
  }
#endif
  return taps.Load(int3(0, 0, 0)).r * source.Load(int3(p, 0)) + sides;
}

float4 horizontal(float4 position : SV_Position) : SV_Target { return blur(position.xy, int2(1, 0)); }
float4 vertical(float4 position : SV_Position) : SV_Target { return blur(position.xy, int2(0, 1)); }
