// smaa, pass 3 of 3: neighbourhood blending (Jimenez et al. 2012). Inputs:
// the effect's input and the weights pass. With W(q) the weights of pixel q
// and every read clamped to the image:
//   right = W(p + x).A, bottom = W(p + y).G, left = W(p).B, top = W(p).R
//   (how far this pixel moves towards each neighbour). Below 1e-5 in all:
//   the pixel as read. Otherwise the larger axis wins (horizontal when
//   max(right, left) > max(bottom, top)), and with its two weights a, b
//   towards the neighbours N+ and N−:
//   out = (a·lerp(C, N+, a) + b·lerp(C, N−, b)) / (a + b)
//   (each lerp is a bilinear read at the pixel moved by the weight), on all
//   four channels.
// By hand from Loads, in fp32, written out: GL and Vulkan compute the same
// bits; the double reference is tests/reference/reference_smaa.*.
Texture2D source : register(t0);
Texture2D weights : register(t1);
cbuffer Params : register(b0) {
  float2 pfx_input_size;
};

float4 smaa_texel(Texture2D t, int2 q, int2 size) { return t.Load(int3(clamp(q, int2(0, 0), size - 1), 0)); }

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 size = int2(pfx_input_size);  // t0's size, from the cbuffer (no per-pixel query)
  const int2 p = int2(position.xy);
  const float4 w = smaa_texel(weights, p, size);
  const float right = smaa_texel(weights, p + int2(1, 0), size).a, bottom = smaa_texel(weights, p + int2(0, 1), size).g;
  const float left = w.b, top = w.r;
  const float4 c = smaa_texel(source, p, size);
  precise const float sum = (right + bottom) + (left + top);
  if (!(sum >= 1e-5)) return c;
  const bool horizontal = max(right, left) > max(bottom, top);
  const float a = horizontal ? right : bottom, b = horizontal ? left : top;
  const int2 axis = horizontal ? int2(1, 0) : int2(0, 1);
  const float4 cPlus = smaa_texel(source, p + axis, size), cMinus = smaa_texel(source, p - axis, size);
  precise const float4 towardsPlus = c + (cPlus - c) * a;
  precise const float4 towardsMinus = c + (cMinus - c) * b;
  precise const float4 blended = (towardsPlus * a + towardsMinus * b) / (a + b);
  return blended;
}
