// Depth + normal edges (Hertzmann 1999; EFFECTS.md §3). Scene buffers (the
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
//   never dot(), for backend bit-identity).
// Output: overlay → line_color where an edge, the input elsewhere (alpha
// kept); mask → (e, e, e, 1).
cbuffer Params : register(b0) {
  float depth_threshold;
  float normal_threshold;
  int output;  // 0 overlay, 1 mask
  float3 line_color;
};

Texture2D source : register(t0);
Texture2D depth : register(t1);
Texture2D normals : register(t2);

bool background(float z) { return !(z > 0.0) || isinf(z) || isnan(z); }

float creaseAt(float3 n, int2 q) {
  const float3 m = normals.Load(int3(q, 0)).xyz;
  precise float d = n.x * m.x + n.y * m.y + n.z * m.z;
  return 1.0 - d;
}

float4 main(float4 position : SV_Position) : SV_Target {
  uint width, height;
  depth.GetDimensions(width, height);
  const int2 last = int2(width, height) - 1;
  const int2 p = int2(position.xy);
  const int2 l = clamp(p + int2(-1, 0), int2(0, 0), last);
  const int2 r = clamp(p + int2(1, 0), int2(0, 0), last);
  const int2 u = clamp(p + int2(0, -1), int2(0, 0), last);
  const int2 d = clamp(p + int2(0, 1), int2(0, 0), last);
  const float zp = depth.Load(int3(p, 0)).r;
  const float zl = depth.Load(int3(l, 0)).r;
  const float zr = depth.Load(int3(r, 0)).r;
  const float zu = depth.Load(int3(u, 0)).r;
  const float zd = depth.Load(int3(d, 0)).r;
  bool edge = false;
  if (!background(zp)) {
    if (background(zl) || background(zr) || background(zu) || background(zd)) {
      edge = true;
    } else {
      const float wp = 1.0 / zp;
      // Second differences per axis; an axis whose neighbour is clamped at
      // the image border contributes 0 (no information there, and clamping
      // would make every tilted plane an edge along the border).
      precise float ddx = (p.x > 0 && p.x < last.x) ? 2.0 * wp - (1.0 / zl + 1.0 / zr) : 0.0;
      precise float ddy = (p.y > 0 && p.y < last.y) ? 2.0 * wp - (1.0 / zu + 1.0 / zd) : 0.0;
      precise float lap = ddx + ddy;
      precise float relative = abs(lap) * zp;
      const float3 n = normals.Load(int3(p, 0)).xyz;
      const float crease = max(max(creaseAt(n, l), creaseAt(n, r)), max(creaseAt(n, u), creaseAt(n, d)));
      edge = relative > depth_threshold || crease > normal_threshold;
    }
  }
  const float e = edge ? 1.0 : 0.0;
  if (output == 1) return float4(e, e, e, 1.0);
  const float4 c = source.Load(int3(p, 0));
  return edge ? float4(line_color, c.a) : c;
}
