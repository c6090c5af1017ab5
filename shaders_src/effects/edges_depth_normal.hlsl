// Depth + normal edges (Hertzmann 1999; catalogue §3). Scene buffers (the
// conventions of docs/architecture.md): scene:depth .r = linear view depth z
// (> 0, world units; 0, negative, NaN or ±Inf = background, e.g. sky);
// scene:normals .xyz = unit normal (any space, the same for all pixels).
//
// Per pixel p with 4-neighbours q (clamp-to-edge):
// - background p: never an edge (a silhouette is drawn on the object side);
// - an object pixel with a background neighbour: edge (the silhouette);
// - else, with w = 1/z: depth edge when |4 w_p − Σ w_q| / w_p > depth_threshold
//   (per axis the second difference 2 w_p − w_− − w_+, taken as 0 on the
//   image border where a neighbour is missing);
//   1/z is an affine function of screen position on any plane under a
//   perspective (or orthographic) projection, so its Laplacian is 0 on
//   planes — tilted floors give no edges, unlike a depth gradient test —
//   and large across depth discontinuities and at creases between planes;
// - crease when 1 − n_p·n_q > normal_threshold for some q (written-out dot,
//   never dot(), for backend bit-identity). The code is postfx/scene_edges.hlsli.
// Output: overlay → line_color where an edge, the input elsewhere (alpha
// kept); mask → (e, e, e, 1).
#include "postfx/scene_edges.hlsli"

cbuffer Params : register(b0) {
  float depth_threshold;
  float normal_threshold;
  int output;  // 0 overlay, 1 mask
  float3 line_color;
};

Texture2D source : register(t0);
Texture2D depth : register(t1);
Texture2D normals : register(t2);

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 p = int2(position.xy);
  const bool edge = pfx_scene_edge(depth, normals, p, depth_threshold, normal_threshold);
  const float e = edge ? 1.0 : 0.0;
  if (output == 1) return float4(e, e, e, 1.0);
  const float4 c = source.Load(int3(p, 0));
  return edge ? float4(line_color, c.a) : c;
}
