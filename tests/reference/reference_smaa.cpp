#include "reference/reference_smaa.hpp"

#include <algorithm>
#include <cmath>

#include "postfx/generators.hpp"
#include "reference/reference_color.hpp"

namespace postfx::reference {
namespace {

int clampTo(int v, uint32_t n) { return std::clamp(v, 0, int(n) - 1); }

const double* texel(const PixelsD& img, int x, int y) {
  return img.at(uint32_t(clampTo(x, img.width)), uint32_t(clampTo(y, img.height)));
}

// ---- Pass 1 --------------------------------------------------------------------
struct EdgeValues {
  const PixelsD& in;
  bool colour;
  std::array<double, 3> encoded(int x, int y) const {
    const double* c = texel(in, x, y);
    std::array<double, 3> e{};
    for (int k = 0; k < 3; ++k) e[size_t(k)] = srgbEncode(std::clamp(c[k], 0.0, 1.0));
    return e;
  }
  double delta(int ax, int ay, int bx, int by) const {
    const auto a = encoded(ax, ay), b = encoded(bx, by);
    if (colour) return std::max({std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1]), std::fabs(a[2] - b[2])});
    const auto luma = [](const std::array<double, 3>& c) { return c[0] * 0.2126 + c[1] * 0.7152 + c[2] * 0.0722; };
    return std::fabs(luma(a) - luma(b));
  }
};

void noteDecision(SmaaTrace* trace, double distance) {
  if (!trace) return;
  const double d = std::fabs(distance);
  trace->closestEdgeDecision = std::min(trace->closestEdgeDecision, d);
  if (d < trace->edgeMargin) ++trace->nearEdgeDecisions;
}

// ---- Pass 2 --------------------------------------------------------------------
struct Edges {
  const PixelsD& e;
  bool left(int x, int y) const { return texel(e, x, y)[0] > 0.5; }  // R
  bool top(int x, int y) const { return texel(e, x, y)[1] > 0.5; }   // G
};

// An orthogonal line along a row of borders, in the line's own frame: texel
// s along the line (the border is the texel's "top" in that frame), row 0
// the pixel's side, row −1 the far side. lineBit(s): the border has the
// edge; crossing(s, row): an edge on texel s's border towards s − 1 in that
// row.
struct LineFrame {
  const Edges& edges;
  bool horizontal;
  int x, y;  // the pixel
  bool lineBit(int s) const { return horizontal ? edges.top(s, y) : edges.left(x, s); }
  bool crossing(int s, int row) const { return horizontal ? edges.left(s, y + row) : edges.top(x + row, s); }
  bool crossingAny(int s) const { return crossing(s, 0) || crossing(s, -1); }
};

// The end texels of the line through the pixel at s0 (step 1 of
// smaa_weights.hlsl, texel pair by texel pair).
void searchEnds(const LineFrame& f, int s0, int steps, int& first, int& last) {
  int n = s0;
  for (int k = 1;; ++k, n -= 2) {  // pairs (n − 1 far, n near)
    const bool goOn = f.lineBit(n) && f.lineBit(n - 1) && !f.crossingAny(n) && !f.crossingAny(n - 1);
    if (k >= steps || !goOn) break;
  }
  first = n + 1 - (f.lineBit(n) ? (f.lineBit(n - 1) && !f.crossingAny(n) ? 2 : 1) : 0);
  n = s0 + 1;
  for (int k = 1;; ++k, n += 2) {  // pairs (n near, n + 1 far)
    const bool goOn = f.lineBit(n) && f.lineBit(n + 1) && !f.crossingAny(n) && !f.crossingAny(n + 1);
    if (k >= steps || !goOn) break;
  }
  last = n - 1 + (f.lineBit(n) && !f.crossingAny(n) ? (f.lineBit(n + 1) && !f.crossingAny(n + 1) ? 2 : 1) : 0);
}

// (own, across) for the line on the pixel's top (horizontal) or left border.
std::array<double, 2> lineWeights(const LineFrame& f, const SmaaParams& p) {
  const int s0 = f.horizontal ? f.x : f.y;
  int first = 0, last = 0;
  searchEnds(f, s0, p.maxSearchSteps, first, last);
  const int dFirst = s0 - first, dLast = last - s0;
  const auto code = [&](int s) { return (f.crossing(s, 0) ? kSmaaCrossingDown : 0) + (f.crossing(s, -1) ? kSmaaCrossingUp : 0); };
  const SmaaArea area = smaaOrthogonalArea(code(first), code(last + 1), dFirst, dLast);
  // Corner rounding: the crossings one texel further out on either side.
  const double nearFirst = dFirst <= dLast ? 1.0 : 0.0, nearLast = dLast <= dFirst ? 1.0 : 0.0;
  const double k = (1.0 - p.cornerRounding / 100.0) / (nearFirst + nearLast);
  const auto bit = [&](int s, int row) { return f.crossing(s, row) ? 1.0 : 0.0; };
  const double own = 1.0 - k * nearFirst * bit(first, 1) - k * nearLast * bit(last + 1, 1);
  const double across = 1.0 - k * nearFirst * bit(first, -2) - k * nearLast * bit(last + 1, -2);
  return {area.own * std::clamp(own, 0.0, 1.0), area.across * std::clamp(across, 0.0, 1.0)};
}

// ---- Diagonal lines (smaa_weights.hlsl's header) ----------------------------------
struct Diagonal {
  const Edges& edges;
  bool rising;  // "/": both edges along (1, −1); else "\": top + right neighbour's left along (1, 1)
  bool on(int x, int y) const {
    return rising ? edges.left(x, y) && edges.top(x, y) : edges.top(x, y) && edges.left(x + 1, y);
  }
  // Run pixels after (x, y) along ±dir, at most `steps`; `found`: stopped at a non-run pixel.
  int walk(int x, int y, int sign, int steps, bool& found) const {
    const int dx = sign, dy = rising ? -sign : sign;
    found = false;
    for (int k = 1; k <= steps; ++k)
      if (!on(x + k * dx, y + k * dy)) {
        found = true;
        return k - 1;
      }
    return steps;
  }
  static int code(bool found, bool h, bool v, int ifH, int ifV) { return !found || h == v ? kSmaaDiagNone : h ? ifH : ifV; }
  // (own, across), or (0, 0) where (x, y) is on no run of 4 or more.
  SmaaArea weights(int x, int y, int steps) const {
    if (!on(x, y)) return {};
    bool foundFirst = false, foundLast = false;
    const int f = walk(x, y, -1, steps, foundFirst), l = walk(x, y, +1, steps, foundLast);
    if (f + l + 1 < 4) return {};
    const int dy = rising ? -1 : 1;
    const int fx = x - f, fy = y - f * dy, lx = x + l, ly = y + l * dy;
    int cf, cl;
    if (rising) {
      cf = code(foundFirst, edges.top(fx - 1, fy + 1), edges.left(fx, fy + 1), kSmaaDiagAway, kSmaaDiagInto);
      cl = code(foundLast, edges.top(lx + 1, ly), edges.left(lx + 1, ly - 1), kSmaaDiagInto, kSmaaDiagAway);
    } else {
      cf = code(foundFirst, edges.top(fx - 1, fy), edges.left(fx, fy - 1), kSmaaDiagInto, kSmaaDiagAway);
      cl = code(foundLast, edges.top(lx + 1, ly + 1), edges.left(lx + 1, ly + 1), kSmaaDiagAway, kSmaaDiagInto);
    }
    return smaaDiagonalArea(cf, cl, f, l);
  }
};

}  // namespace

PixelsD smaaEdges(const PixelsD& in, const SmaaParams& p, SmaaTrace* trace) {
  PixelsD out{in.width, in.height, std::vector<double>(in.rgba.size(), 0.0)};
  const EdgeValues v{in, p.edgeDetection == "color"};
  for (int y = 0; y < int(in.height); ++y)
    for (int x = 0; x < int(in.width); ++x) {
      const double dl = v.delta(x, y, x - 1, y), dt = v.delta(x, y, x, y - 1);
      noteDecision(trace, dl - p.threshold), noteDecision(trace, dt - p.threshold);
      const bool left = dl >= p.threshold, top = dt >= p.threshold;
      if (!left && !top) continue;
      const double m = std::max({dl, dt, v.delta(x, y, x + 1, y), v.delta(x, y, x, y + 1), v.delta(x - 1, y, x - 2, y),
                                 v.delta(x, y - 1, x, y - 2)});
      double* o = out.at(uint32_t(x), uint32_t(y));
      if (left) noteDecision(trace, p.contrastAdaptation * dl - m), o[0] = p.contrastAdaptation * dl >= m ? 1.0 : 0.0;
      if (top) noteDecision(trace, p.contrastAdaptation * dt - m), o[1] = p.contrastAdaptation * dt >= m ? 1.0 : 0.0;
      if (trace && (o[0] > 0 || o[1] > 0)) ++trace->edgePixels;
    }
  return out;
}

PixelsD smaaWeights(const PixelsD& edgeImage, const SmaaParams& p) {
  PixelsD out{edgeImage.width, edgeImage.height, std::vector<double>(edgeImage.rgba.size(), 0.0)};
  const Edges edges{edgeImage};
  for (int y = 0; y < int(out.height); ++y)
    for (int x = 0; x < int(out.width); ++x) {
      double* o = out.at(uint32_t(x), uint32_t(y));
      if (edges.top(x, y) && p.maxSearchStepsDiag > 0) {
        const SmaaArea a = Diagonal{edges, true}.weights(x, y, p.maxSearchStepsDiag);
        const SmaaArea b = Diagonal{edges, false}.weights(x, y, p.maxSearchStepsDiag);
        if (a.own + a.across + b.own + b.across > 0) {
          o[0] = a.own + b.own, o[1] = a.across + b.across;
          continue;
        }
      }
      if (edges.top(x, y)) {
        const auto w = lineWeights(LineFrame{edges, true, x, y}, p);
        o[0] = w[0], o[1] = w[1];
      }
      if (edges.left(x, y)) {
        const auto w = lineWeights(LineFrame{edges, false, x, y}, p);
        o[2] = w[0], o[3] = w[1];
      }
    }
  return out;
}

PixelsD smaaBlend(const PixelsD& in, const PixelsD& weights, SmaaTrace* trace) {
  PixelsD out = in;
  const double margin = trace ? trace->blendMargin : 0.0;
  for (int y = 0; y < int(in.height); ++y)
    for (int x = 0; x < int(in.width); ++x) {
      const double* w = texel(weights, x, y);
      const double right = texel(weights, x + 1, y)[3], bottom = texel(weights, x, y + 1)[1];
      const double left = w[2], top = w[0];
      const double* c = texel(in, x, y);
      const double sum = right + bottom + left + top;
      // One way of the axis decision (or no blend at all).
      const auto blended = [&](bool horizontal) {
        std::array<double, 4> r{};
        const double a = horizontal ? right : bottom, b = horizontal ? left : top;
        const double* plus = horizontal ? texel(in, x + 1, y) : texel(in, x, y + 1);
        const double* minus = horizontal ? texel(in, x - 1, y) : texel(in, x, y - 1);
        for (int k = 0; k < 4; ++k)
          r[size_t(k)] = (a * (c[k] + (plus[k] - c[k]) * a) + b * (c[k] + (minus[k] - c[k]) * b)) / (a + b);
        return r;
      };
      const size_t index = size_t(y) * in.width + size_t(x);
      if (sum < 1e-5) {
        if (trace && sum > 0 && 1e-5 - sum < margin) trace->alternatives.push_back({index, blended(right + left > 0)});
        continue;
      }
      const double h = std::max(right, left), v = std::max(bottom, top);
      const auto r = blended(h > v);
      std::copy(r.begin(), r.end(), out.at(uint32_t(x), uint32_t(y)));
      if (!trace) continue;
      ++trace->blendedPixels;
      if (std::fabs(h - v) < margin * std::max(h, v) && h + v > 0) trace->alternatives.push_back({index, blended(!(h > v))});
      if (sum - 1e-5 < margin) {
        std::array<double, 4> unchanged{c[0], c[1], c[2], c[3]};
        trace->alternatives.push_back({index, unchanged});
      }
    }
  return out;
}

PixelsD smaa(const PixelsD& in, const SmaaParams& p, SmaaTrace* trace) {
  return smaaBlend(in, smaaWeights(smaaEdges(in, p, trace), p), trace);
}

}  // namespace postfx::reference
