// Silhouettes and creases from scene depth and normals (Hertzmann 1999), the
// rules of edges_depth_normal (its shader's header documents them), shared
// with cartoon's outlines. Depth .r = linear view depth (not > 0 or
// non-finite: background); normals .xyz unit.
#ifndef POSTFX_SCENE_EDGES_HLSLI
#define POSTFX_SCENE_EDGES_HLSLI

bool pfx_background_depth(float z) { return !(z > 0.0) || isinf(z) || isnan(z); }

float pfx_crease(Texture2D normals, float3 n, int2 q) {
  const float3 m = normals.Load(int3(q, 0)).xyz;
  precise float d = n.x * m.x + n.y * m.y + n.z * m.z;
  return 1.0 - d;
}

bool pfx_scene_edge(Texture2D depth, Texture2D normals, int2 p, float depthThreshold, float normalThreshold) {
  uint width, height;
  depth.GetDimensions(width, height);
  const int2 last = int2(width, height) - 1;
  const int2 l = clamp(p + int2(-1, 0), int2(0, 0), last);
  const int2 r = clamp(p + int2(1, 0), int2(0, 0), last);
  const int2 u = clamp(p + int2(0, -1), int2(0, 0), last);
  const int2 d = clamp(p + int2(0, 1), int2(0, 0), last);
  const float zp = depth.Load(int3(p, 0)).r;
  const float zl = depth.Load(int3(l, 0)).r;
  const float zr = depth.Load(int3(r, 0)).r;
  const float zu = depth.Load(int3(u, 0)).r;
  const float zd = depth.Load(int3(d, 0)).r;
  if (pfx_background_depth(zp)) return false;
  if (pfx_background_depth(zl) || pfx_background_depth(zr) || pfx_background_depth(zu) || pfx_background_depth(zd))
    return true;
  const float wp = 1.0 / zp;
  // Per-axis second differences of 1/z; 0 along an axis at the image border.
  precise float ddx = (p.x > 0 && p.x < last.x) ? 2.0 * wp - (1.0 / zl + 1.0 / zr) : 0.0;
  precise float ddy = (p.y > 0 && p.y < last.y) ? 2.0 * wp - (1.0 / zu + 1.0 / zd) : 0.0;
  precise float lap = ddx + ddy;
  precise float relative = abs(lap) * zp;
  const float3 n = normals.Load(int3(p, 0)).xyz;
  const float crease = max(max(pfx_crease(normals, n, l), pfx_crease(normals, n, r)),
                           max(pfx_crease(normals, n, u), pfx_crease(normals, n, d)));
  return relative > depthThreshold || crease > normalThreshold;
}

#endif
