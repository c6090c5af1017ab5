// The chain's change detector for repeated passes (RepeatRule in effect.hpp):
// how many pixels differ between two runs of a pass, as one number in a 1×1
// texture, by blocks of 8×8.
//
// count: t0 and t1 are two same-sized textures (run k and run k-1). Output
//   texel p covers the input block [8p, min(8p + 8, size)) and holds in .r
//   the number of its pixels where any channel differs (NaN ≠ anything, so a
//   NaN counts as a change) — an integer ≤ 64.
// sum:   output texel p holds the sum of .r over the block [8p, min(8p + 8,
//   size)) of t0. Repeated until 1×1.
// Counts stay exact in fp32 up to 2^24 pixels (a 4096×4096 image).
// Both are one flat loop (Mesa's GL compiler warns on nested loops from
// SPIRV-Cross).
Texture2D a : register(t0);
Texture2D b : register(t1);

static const int kBlock = 8;

// The 8×8 block output texel p covers, cut at the texture's edge.
void blockOf(float2 position, out int2 first, out int2 n) {
  uint width, height;
  a.GetDimensions(width, height);
  first = int2(position) * kBlock;
  n = min(first + kBlock, int2(width, height)) - first;
}

float4 count(float4 position : SV_Position) : SV_Target {
  int2 first, n;
  blockOf(position.xy, first, n);
  const int total = n.x * n.y;
  float changed = 0.0;
  [loop] for (int i = 0; i < total; ++i) {
    const int3 q = int3(first.x + i % n.x, first.y + i / n.x, 0);
    const float4 x = a.Load(q);
    const float4 y = b.Load(q);
    const bool same = x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
    changed += same ? 0.0 : 1.0;
  }
  return float4(changed, 0.0, 0.0, 1.0);
}

float4 sum(float4 position : SV_Position) : SV_Target {
  int2 first, n;
  blockOf(position.xy, first, n);
  const int total = n.x * n.y;
  float s = 0.0;
  [loop] for (int i = 0; i < total; ++i) s += a.Load(int3(first.x + i % n.x, first.y + i / n.x, 0)).r;
  return float4(s, 0.0, 0.0, 1.0);
}
