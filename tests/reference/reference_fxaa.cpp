#include "reference/reference_fxaa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/reference_lens.hpp"

namespace postfx::reference {
namespace {

struct Luma {
  const PixelsD& in;
  bool alpha;
  double of(const double* c) const {
    if (alpha) return c[3];
    const auto sat = [](double v) { return std::clamp(v, 0.0, 1.0); };
    return std::sqrt(sat(c[0]) * 0.2126 + sat(c[1]) * 0.7152 + sat(c[2]) * 0.0722);
  }
  // Texel (x, y) clamped to the image.
  double at(int x, int y) const {
    x = std::clamp(x, 0, int(in.width) - 1), y = std::clamp(y, 0, int(in.height) - 1);
    return of(in.at(uint32_t(x), uint32_t(y)));
  }
  // Bilinear luma at (x, y) in texels, clamped to the texel centres.
  double bilinear(double x, double y) const {
    const double px = std::clamp(x, 0.5, in.width - 0.5) - 0.5, py = std::clamp(y, 0.5, in.height - 0.5) - 0.5;
    const double cx = std::floor(px), cy = std::floor(py), fx = px - cx, fy = py - cy;
    const int x0 = int(cx), y0 = int(cy);
    const double a = at(x0, y0), b = at(x0 + 1, y0), c = at(x0, y0 + 1), d = at(x0 + 1, y0 + 1);
    const double top = a + (b - a) * fx, bottom = c + (d - c) * fx;
    return top + (bottom - top) * fy;
  }
};

// Takes each hard decision: the reference's own outcome, except that the
// near ones (|distance| < margin) follow `path` (true: flipped) in the order
// they are met; records the closest one.
struct Decider {
  double margin = 0.0;
  std::vector<bool> path;
  size_t next = 0;
  double closest = std::numeric_limits<double>::infinity();
  bool operator()(bool outcome, double distance) {
    closest = std::min(closest, std::fabs(distance));
    if (!(std::fabs(distance) < margin)) return outcome;
    if (next == path.size()) path.push_back(false);
    return path[next++] ? !outcome : outcome;
  }
  // The next combination of the near decisions met (odometer over the path
  // actually taken); false when every one has been tried.
  bool advance() {
    path.resize(next);
    while (!path.empty() && path.back()) path.pop_back();
    if (path.empty()) return false;
    path.back() = true;
    next = 0;
    closest = std::numeric_limits<double>::infinity();
    return true;
  }
};

struct Settings {
  std::vector<double> steps;
  double threshold, thresholdMin, subpix;
};

// One output pixel; returns its RGB (alpha is the input's).
Rgba fxaaPixel(const PixelsD& in, const Luma& L, const Settings& st, int x, int y, Decider& decide,
               FxaaPixelTrace& t) {
  const double* self = in.at(uint32_t(x), uint32_t(y));
  Rgba out = {self[0], self[1], self[2], self[3]};
  const double m = L.at(x, y), n = L.at(x, y - 1), s = L.at(x, y + 1), w = L.at(x - 1, y), e = L.at(x + 1, y);
  const double hi = std::max({m, n, s, w, e}), lo = std::min({m, n, s, w, e});
  const double range = hi - lo, limit = std::max(st.thresholdMin, hi * st.threshold);
  t = {};
  const bool proceed = decide(range >= limit, range - limit) && range > 0.0;
  t.closestDecision = decide.closest;
  if (!proceed) return out;
  t.earlyExit = false;
  const double nw = L.at(x - 1, y - 1), ne = L.at(x + 1, y - 1), sw = L.at(x - 1, y + 1), se = L.at(x + 1, y + 1);
  const double edgeHorz = std::fabs(nw - 2 * w + sw) + std::fabs(ne - 2 * e + se) + 2 * std::fabs(n - 2 * m + s);
  const double edgeVert = std::fabs(nw - 2 * n + ne) + std::fabs(sw - 2 * s + se) + 2 * std::fabs(w - 2 * m + e);
  const bool transposeSymmetric = n == w && s == e && ne == sw;
  const bool horizontal =
      transposeSymmetric ? edgeHorz >= edgeVert : decide(edgeHorz >= edgeVert, edgeHorz - edgeVert);
  t.horizontal = horizontal;

  const double lowpass = (2 * (n + s + w + e) + (nw + sw + ne + se)) / 12.0;
  const double subpixC = std::clamp(std::fabs(lowpass - m) / range, 0.0, 1.0);

  const double n1 = horizontal ? n : w, n2 = horizontal ? s : e;
  const double g1 = std::fabs(n1 - m), g2 = std::fabs(n2 - m);
  const bool pair1 = n1 == n2 ? true : decide(g1 >= g2, g1 - g2);
  const double across = pair1 ? -1.0 : 1.0;
  const double average = ((pair1 ? n1 : n2) + m) / 2;
  const double gradientScaled = std::max(g1, g2) / 4;
  const double lumaMM = m - average;

  // Distances from B (the pixel centre moved half a texel across) along the
  // edge; the search positions are exact multiples of 0.5.
  const double cx = x + 0.5, cy = y + 0.5;
  const double bx = horizontal ? cx : cx + 0.5 * across, by = horizontal ? cy + 0.5 * across : cy;
  const auto endAt = [&](double d) {
    return (horizontal ? L.bilinear(bx + d, by) : L.bilinear(bx, by + d)) - average;
  };
  // |end| >= 0 always holds: a zero gradient decides nothing.
  const auto done = [&](double end) {
    const bool outcome = std::fabs(end) >= gradientScaled;
    return gradientScaled > 0 ? decide(outcome, std::fabs(end) - gradientScaled) : outcome;
  };
  const std::vector<double>& steps = st.steps;
  double dN = steps[0], dP = steps[0];
  double endN = endAt(-dN), endP = endAt(dP);
  bool doneN = done(endN), doneP = done(endP);
  for (size_t k = 1; k < steps.size(); ++k) {
    if (!doneN) dN += steps[k];
    if (!doneP) dP += steps[k];
    if (k + 1 < steps.size()) {
      if (!doneN) endN = endAt(-dN), doneN = done(endN);
      if (!doneP) endP = endAt(dP), doneP = done(endP);
    }
  }
  const double nearerEnd = dN < dP ? endN : endP;
  const double spanOffset = 0.5 - std::min(dN, dP) / (dN + dP);
  // The signs matter only where the span's offset is not 0.
  bool goodSpan = false;
  if (spanOffset != 0.0) {
    const bool endNegative = decide(nearerEnd < 0.0, nearerEnd);
    goodSpan = endNegative != decide(lumaMM < 0.0, lumaMM);
  }
  const double edgeOffset = goodSpan ? spanOffset : 0.0;
  const double subpixF = (3 - 2 * subpixC) * subpixC * subpixC;
  const double offset = std::max(edgeOffset, subpixF * subpixF * st.subpix) * across;
  t.offset = offset;
  t.closestDecision = decide.closest;
  const double ax = horizontal ? cx : cx + offset, ay = horizontal ? cy + offset : cy;
  for (int k = 0; k < 3; ++k) out[k] = sampleClamped(in, ax, ay, k);
  return out;
}

Settings settingsOf(const FxaaParams& p) {
  // The shader's cbuffer holds the parameters as fp32: decide against those.
  return {fxaaSteps(p.preset), double(float(p.edgeThreshold)), double(float(p.edgeThresholdMin)),
          double(float(p.subpix))};
}

}  // namespace

std::vector<double> fxaaSteps(const std::string& preset) {
  if (preset == "10") return {1.5, 3.0, 12.0};
  if (preset == "12") return {1.0, 1.5, 2.0, 4.0, 12.0};
  if (preset == "15") return {1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 12.0};
  if (preset == "20") return {1.5, 2.0, 8.0};
  if (preset == "29") return {1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0};
  if (preset == "39") return {1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0};
  return {};
}

PixelsD fxaa(const PixelsD& in, const FxaaParams& p, std::vector<FxaaPixelTrace>* trace) {
  PixelsD out = in;
  const Luma L{in, p.luma == "alpha"};
  const Settings st = settingsOf(p);
  if (trace) trace->assign(size_t(in.width) * in.height, {});
  for (int y = 0; y < int(in.height); ++y)
    for (int x = 0; x < int(in.width); ++x) {
      Decider own;  // margin 0: never flips
      FxaaPixelTrace t;
      const Rgba v = fxaaPixel(in, L, st, x, y, own, t);
      std::copy(v.begin(), v.end(), out.at(uint32_t(x), uint32_t(y)));
      if (trace) (*trace)[size_t(y) * in.width + x] = t;
    }
  return out;
}

std::vector<FxaaOutcomes> fxaaOutcomes(const PixelsD& in, const FxaaParams& p, double margin, size_t cap) {
  std::vector<FxaaOutcomes> out(size_t(in.width) * in.height);
  const Luma L{in, p.luma == "alpha"};
  const Settings st = settingsOf(p);
  for (int y = 0; y < int(in.height); ++y)
    for (int x = 0; x < int(in.width); ++x) {
      FxaaOutcomes& o = out[size_t(y) * in.width + x];
      Decider decide;
      decide.margin = margin;
      FxaaPixelTrace t;
      do {
        if (o.values.size() == cap) {
          o.truncated = true;
          break;
        }
        o.values.push_back(fxaaPixel(in, L, st, x, y, decide, t));
      } while (decide.advance());
    }
  return out;
}

}  // namespace postfx::reference
