// smaa, pass 2 of 3: blending weights of the orthogonal and diagonal edge
// lines (Jimenez et al. 2012). Input: the edge pass (R = left border, G = top border),
// filtered linearly; the "smaa_area" and "smaa_search" tables (their
// definitions: core/internal/postfx/generators.hpp). Writes, for the edge on
// the pixel's top border, R = the share of this pixel that takes the colour
// of the pixel above and G = the share of the pixel above that takes this
// one's; B and A the same for the left border (B: this pixel, A: the pixel to
// the left).
//
// For a top edge at p = (x, y) (the left edge is the same transposed):
//  1. Search towards −x for the line's end: one bilinear read per two
//     texels, at (n + ¼, y + ⅜) for the pair (n − 1, n) starting at n = x
//     (weights ¾ near, ¼ far; ⅞ row y, ⅛ row y − 1), so each channel is
//     code/32 (generators.hpp). The search goes on (n −= 2) while both
//     texels of the pair have the edge and no crossing edge (R) lies on
//     either's left border in either row, for at most max_search_steps reads;
//     the end texel is then xl = n + 1 − search(codes).R. Towards +x the same
//     from the pair (n, n + 1), n = x + 1, read at (n + ¾, y + ⅜): xr =
//     n − 1 + search(codes).G. Every read is clamped to the image, as the
//     sampler clamps.
//  2. Crossings at the ends: code = down + 2·up with down = R(xl, y), up =
//     R(xl, y − 1) at the left, R(xr + 1, y) and R(xr + 1, y − 1) at the
//     right. (R, G) = area(code_l, code_r, x − xl, xr − x) (the table).
//  3. Corner rounding: with nl = (x − xl ≤ xr − x), nr = (xr − x ≤ x − xl)
//     and k = (1 − corner_rounding / 100) / (nl + nr), R is scaled by
//     sat(1 − k·nl·R(xl, y + 1) − k·nr·R(xr + 1, y + 1)) and G by
//     sat(1 − k·nl·R(xl, y − 2) − k·nr·R(xr + 1, y − 2)): a crossing edge that
//     goes on past the next pixel marks a real corner, which keeps more of
//     its shape.
// Diagonal lines (MAX_SEARCH_STEPS_DIAG > 0), looked for first at a pixel
// with a top edge; when one is found its weights replace both orthogonal
// ones. A pixel p of a staircase "/" has both edges and so do p + k·(1, −1);
// of a staircase "\" the top edge with the left edge of its right
// neighbour, and so do p + k·(1, 1). Each kind is walked both ways, at most
// max_search_steps_diag pixels, to f pixels before p (the first end, the
// smaller x) and l after it; a run of n = f + l + 1 ≥ 4 is a line. At each end
// where the walk found a pixel that is not part of the run (not where it ran
// out of steps), the edges at the corner the staircase leaves by tell how
// the line goes on: horizontally (h) or vertically (v), one of the two (else
// nothing). "/": first end (xf, yf): h = top(xf − 1, yf + 1), v =
// left(xf, yf + 1); last (xl, yl): h = top(xl + 1, yl), v = left(xl + 1, yl − 1);
// h bends the line away at the first end and into the pixels at the last,
// v the other way. "\": first: h = top(xf − 1, yf), v = left(xf, yf − 1);
// last: h = top(xl + 1, yl + 1), v = left(xl + 1, yl + 1); h into at the
// first, away at the last, v the other way. (R, G) = the diagonal area of
// (code_first, code_last, f, l), summed over the two kinds.
// GL and Vulkan read the same values (the bilinear reads combine 0/1 texels
// with weights exact in 8 bits, and only their rounded codes are used); the
// double reference is tests/reference/reference_smaa.*.
cbuffer Params : register(b0) {
  float2 pfx_input_size;
  float corner_rounding;
};
Texture2D edges : register(t0);
SamplerState edges_sampler : register(s0);
Texture2D area_table : register(t1);
Texture2D search_table : register(t2);

static const int kAreaTile = 65;  // kSmaaAreaTile: distances 0..64
static const int kDiagTile = 21;  // kSmaaDiagTile: distances 0..20

float2 smaa_edge(int2 q, int2 size) { return edges.Load(int3(clamp(q, int2(0, 0), size - 1), 0)).rg; }

// The codes of one bilinear pair read at `pos` (texels): round(32 · value).
int2 smaa_pair_codes(float2 pos, float2 size) {
  const float2 e = edges.SampleLevel(edges_sampler, pos / size, 0).rg;
  return int2(round(e * 32.0));
}

// (towards −, towards +) of the search table for a line and a crossing code.
float2 smaa_search_step(int lineCode, int crossingCode) {
  return search_table.Load(int3(crossingCode, lineCode, 0)).rg;
}

int smaa_crossing_code(float down, float up) { return (down > 0.5 ? 1 : 0) + (up > 0.5 ? 2 : 0); }

// k·(nl, nr) of step 3.
float2 smaa_rounding(int dl, int dr) {
  const float2 nearer = float2(dl <= dr ? 1.0 : 0.0, dr <= dl ? 1.0 : 0.0);
  precise const float k = (1.0 - corner_rounding / 100.0) / (nearer.x + nearer.y);
  precise const float2 r = k * nearer;
  return r;
}

float2 smaa_scale(float2 w, float2 rounding, float2 ownSide, float2 farSide) {
  precise const float fOwn = 1.0 - rounding.x * ownSide.x - rounding.y * ownSide.y;
  precise const float fFar = 1.0 - rounding.x * farSide.x - rounding.y * farSide.y;
  precise const float2 scaled = w * saturate(float2(fOwn, fFar));
  return scaled;
}

float2 smaa_horizontal(int2 p, int2 size) {
  const float2 fsize = float2(size);
  int n = p.x;
  int2 codes = int2(0, 0);
  [loop] for (int k = 1;; ++k) {
    codes = smaa_pair_codes(float2(float(n) + 0.25, float(p.y) + 0.375), fsize);
    if (k >= MAX_SEARCH_STEPS || !(codes.y >= 28 && codes.x == 0)) break;
    n -= 2;
  }
  const int xl = n + 1 - int(smaa_search_step(codes.y, codes.x).r);
  n = p.x + 1;
  [loop] for (int k = 1;; ++k) {
    codes = smaa_pair_codes(float2(float(n) + 0.75, float(p.y) + 0.375), fsize);
    if (k >= MAX_SEARCH_STEPS || !(codes.y >= 28 && codes.x == 0)) break;
    n += 2;
  }
  const int xr = n - 1 + int(smaa_search_step(codes.y, codes.x).g);
  const int dl = p.x - xl, dr = xr - p.x;
  const int cl = smaa_crossing_code(smaa_edge(int2(xl, p.y), size).r, smaa_edge(int2(xl, p.y - 1), size).r);
  const int cr = smaa_crossing_code(smaa_edge(int2(xr + 1, p.y), size).r, smaa_edge(int2(xr + 1, p.y - 1), size).r);
  const float2 w = area_table.Load(int3(cl * kAreaTile + dl, cr * kAreaTile + dr, 0)).rg;
  const float2 own = float2(smaa_edge(int2(xl, p.y + 1), size).r, smaa_edge(int2(xr + 1, p.y + 1), size).r);
  const float2 beyond = float2(smaa_edge(int2(xl, p.y - 2), size).r, smaa_edge(int2(xr + 1, p.y - 2), size).r);
  return smaa_scale(w, smaa_rounding(dl, dr), own, beyond);
}

float2 smaa_vertical(int2 p, int2 size) {
  const float2 fsize = float2(size);
  int n = p.y;
  int2 codes = int2(0, 0);
  [loop] for (int k = 1;; ++k) {
    codes = smaa_pair_codes(float2(float(p.x) + 0.375, float(n) + 0.25), fsize);
    if (k >= MAX_SEARCH_STEPS || !(codes.x >= 28 && codes.y == 0)) break;
    n -= 2;
  }
  const int yt = n + 1 - int(smaa_search_step(codes.x, codes.y).r);
  n = p.y + 1;
  [loop] for (int k = 1;; ++k) {
    codes = smaa_pair_codes(float2(float(p.x) + 0.375, float(n) + 0.75), fsize);
    if (k >= MAX_SEARCH_STEPS || !(codes.x >= 28 && codes.y == 0)) break;
    n += 2;
  }
  const int yb = n - 1 + int(smaa_search_step(codes.x, codes.y).g);
  const int dt = p.y - yt, db = yb - p.y;
  const int ct = smaa_crossing_code(smaa_edge(int2(p.x, yt), size).g, smaa_edge(int2(p.x - 1, yt), size).g);
  const int cb = smaa_crossing_code(smaa_edge(int2(p.x, yb + 1), size).g, smaa_edge(int2(p.x - 1, yb + 1), size).g);
  const float2 w = area_table.Load(int3(ct * kAreaTile + dt, cb * kAreaTile + db, 0)).rg;
  const float2 own = float2(smaa_edge(int2(p.x + 1, yt), size).g, smaa_edge(int2(p.x + 1, yb + 1), size).g);
  const float2 beyond = float2(smaa_edge(int2(p.x - 2, yt), size).g, smaa_edge(int2(p.x - 2, yb + 1), size).g);
  return smaa_scale(w, smaa_rounding(dt, db), own, beyond);
}

#if MAX_SEARCH_STEPS_DIAG > 0
// q belongs to a "/" run (both edges) or a "\" run (top edge, and the left
// edge of its right neighbour).
bool smaa_on_diagonal(int2 q, bool rising, int2 size) {
  const float2 e = smaa_edge(q, size);
  return rising ? (e.r > 0.5 && e.g > 0.5) : (e.g > 0.5 && smaa_edge(q + int2(1, 0), size).r > 0.5);
}

// How many run pixels follow p along dir; `found`: the walk met one that is not.
int smaa_diagonal_walk(int2 p, int2 dir, bool rising, int2 size, out bool found) {
  found = false;
  int n = 0;
  [loop] for (int k = 1; k <= MAX_SEARCH_STEPS_DIAG; ++k) {
    if (!smaa_on_diagonal(p + dir * k, rising, size)) {
      found = true;
      break;
    }
    n = k;
  }
  return n;
}

// 1: into the pixels, 2: away, 0: nothing (also when both edges are set).
int smaa_diagonal_code(bool found, float h, float v, int ifH, int ifV) {
  if (!found || (h > 0.5) == (v > 0.5)) return 0;
  return h > 0.5 ? ifH : ifV;
}

float2 smaa_diagonal_kind(int2 p, bool rising, int2 size) {
  if (!smaa_on_diagonal(p, rising, size)) return float2(0.0, 0.0);
  const int2 dir = rising ? int2(1, -1) : int2(1, 1);
  bool foundFirst, foundLast;
  const int f = smaa_diagonal_walk(p, -dir, rising, size, foundFirst);
  const int l = smaa_diagonal_walk(p, dir, rising, size, foundLast);
  if (f + l + 1 < 4) return float2(0.0, 0.0);
  const int2 first = p - dir * f, last = p + dir * l;
  int cf, cl;
  if (rising) {
    cf = smaa_diagonal_code(foundFirst, smaa_edge(first + int2(-1, 1), size).g, smaa_edge(first + int2(0, 1), size).r, 2, 1);
    cl = smaa_diagonal_code(foundLast, smaa_edge(last + int2(1, 0), size).g, smaa_edge(last + int2(1, -1), size).r, 1, 2);
  } else {
    cf = smaa_diagonal_code(foundFirst, smaa_edge(first + int2(-1, 0), size).g, smaa_edge(first + int2(0, -1), size).r, 1, 2);
    cl = smaa_diagonal_code(foundLast, smaa_edge(last + int2(1, 1), size).g, smaa_edge(last + int2(1, 1), size).r, 2, 1);
  }
  return area_table.Load(int3(4 * kAreaTile + cf * kDiagTile + f, cl * kDiagTile + l, 0)).rg;
}
#endif

float4 main(float4 position : SV_Position) : SV_Target {
  const int2 size = int2(pfx_input_size);  // t0's size, from the cbuffer (no per-pixel query)
  const int2 p = int2(position.xy);
  const float2 e = smaa_edge(p, size);
  float4 weights = float4(0.0, 0.0, 0.0, 0.0);
#if MAX_SEARCH_STEPS_DIAG > 0
  if (e.g > 0.5) {
    precise const float2 diagonal = smaa_diagonal_kind(p, true, size) + smaa_diagonal_kind(p, false, size);
    if (diagonal.x + diagonal.y > 0.0) return float4(diagonal, 0.0, 0.0);
  }
#endif
  if (e.g > 0.5) weights.rg = smaa_horizontal(p, size);
  if (e.r > 0.5) weights.ba = smaa_vertical(p, size);
  return weights;
}
