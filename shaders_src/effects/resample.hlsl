// Resampling passes shared by the effects that work at reduced resolution
// (gaussian_blur's downsample path; bloom and depth of field next).
//
// down: a box filter over the exact partition of the input into the output's
//       texels: output texel x covers input columns [floor(x·in/out),
//       floor((x+1)·in/out)) (at least one), likewise rows, so every input
//       texel is counted exactly once whatever the sizes (ceil rounding of
//       the output size included).
// down_padded: the same blocks, but the sum is divided by the nominal block
//       area ceil(in/out) per axis (4 for a halving) instead of the block's
//       own: a block cut short by an odd size counts its missing texels as 0.
//       Area-weighted, so energy is conserved level to level (bloom: a texel
//       that covers one input pixel is not upsampled as if it covered four);
//       wrong for images, whose border rows would darken (use `down`).
// up:   bilinear reconstruction at the output texel's centre (clamp-to-edge),
//       the input bound linear-filtered in the .pfx.
cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float2 pfx_output_size;
};

Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

float4 down(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const int2 inSize = int2(pfx_input_size);
  const int2 outSize = int2(pfx_output_size);
  const int2 first = (p * inSize) / outSize;
  const int2 last = max(first + 1, min(((p + 1) * inSize) / outSize, inSize));
  // One flat loop: nested loops make the GLSL SPIRV-Cross writes carry a
  // variable Mesa's GL compiler reports as "used uninitialized".
  const int2 n = last - first;
  const int count = n.x * n.y;
  float4 sum = float4(0, 0, 0, 0);
  [loop] for (int i = 0; i < count; ++i) sum += source.Load(int3(first.x + i % n.x, first.y + i / n.x, 0));
  return sum / float(count);
}

float4 down_padded(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const int2 inSize = int2(pfx_input_size);
  const int2 outSize = int2(pfx_output_size);
  const int2 first = (p * inSize) / outSize;
  const int2 last = max(first + 1, min(((p + 1) * inSize) / outSize, inSize));
  const int2 n = last - first;
  const int2 nominal = (inSize + outSize - 1) / outSize;
  const int count = n.x * n.y;
  float4 sum = float4(0, 0, 0, 0);
  [loop] for (int i = 0; i < count; ++i) sum += source.Load(int3(first.x + i % n.x, first.y + i / n.x, 0));
  return sum / float(nominal.x * nominal.y);
}

float4 up(float4 position : SV_Position, float2 uv : TEXCOORD0) : SV_Target {
  return source.SampleLevel(pfx_sampler, uv, 0);
}
