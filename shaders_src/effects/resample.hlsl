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
//       the input bound linear-filtered in the .pfx. The centre is
//       SV_Position / output size, never the interpolated TEXCOORD0: SV_Position
//       is the exact texel centre on both backends, while llvmpipe interpolates
//       TEXCOORD0 differently for GL and Vulkan (1 fp32 ulp apart on ~6 % of
//       pixels at 451x300, enough to move the sampler's sub-texel weight and
//       flip 1-11 8-bit codes per image).
cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float2 pfx_output_size;
};

Texture2D source : register(t0);
SamplerState pfx_sampler : register(s0);

// The block of input texels output texel p covers: [first, first + n).
void blockOf(int2 p, out int2 first, out int2 n) {
  const int2 inSize = int2(pfx_input_size);
  const int2 outSize = int2(pfx_output_size);
  first = (p * inSize) / outSize;
  n = max(first + 1, min(((p + 1) * inSize) / outSize, inSize)) - first;
}

// One flat loop: nested loops make the GLSL SPIRV-Cross writes carry a
// variable Mesa's GL compiler reports as "used uninitialized".
float4 blockSum(int2 first, int2 n) {
  const int count = n.x * n.y;
  float4 sum = float4(0, 0, 0, 0);
  [loop] for (int i = 0; i < count; ++i) sum += source.Load(int3(first.x + i % n.x, first.y + i / n.x, 0));
  return sum;
}

float4 down(float4 position : SV_Position) : SV_Target {
  int2 first, n;
  blockOf(int2(position.xy), first, n);
  return blockSum(first, n) / float(n.x * n.y);
}

float4 down_padded(float4 position : SV_Position) : SV_Target {
  int2 first, n;
  blockOf(int2(position.xy), first, n);
  const int2 nominal = (int2(pfx_input_size) + int2(pfx_output_size) - 1) / int2(pfx_output_size);
  return blockSum(first, n) / float(nominal.x * nominal.y);
}

float4 up(float4 position : SV_Position) : SV_Target {
  return source.SampleLevel(pfx_sampler, position.xy / pfx_output_size, 0);
}
