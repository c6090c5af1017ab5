// The smaa effect's area table ("smaa_area"), computed from its definition
// (generators.hpp, "smaa_area"): for an orthogonal edge line between two
// crossing patterns, the area of the pixel under the reconstructed edge that
// blends with the pixel across the edge; for a diagonal line (a 45° staircase
// of single steps) the same from the corner the line cuts off.
#include <algorithm>
#include <cmath>

#include "postfx/generators.hpp"

namespace postfx {
namespace {

// ∫ over [a, b] of the positive and of the negative part of the linear
// function through (t0, y0) and (t1, y1), clipped to [t0, t1].
void splitIntegral(double t0, double y0, double t1, double y1, double a, double b, double& below, double& above) {
  below = above = 0.0;
  const double lo = std::max(a, t0), hi = std::min(b, t1);
  if (!(hi > lo)) return;
  const auto y = [&](double t) { return y0 + (y1 - y0) * (t - t0) / (t1 - t0); };
  const double ya = y(lo), yb = y(hi);
  const auto add = [&](double l, double r, double yl, double yr) {  // yl, yr of one sign (or 0)
    const double area = 0.5 * (yl + yr) * (r - l);
    if (area < 0) below += -area;
    else above += area;
  };
  if ((ya < 0 && yb > 0) || (ya > 0 && yb < 0)) {
    const double tz = lo + (hi - lo) * ya / (ya - yb);  // the zero crossing
    add(lo, tz, ya, 0.0);
    add(tz, hi, 0.0, yb);
  } else {
    add(lo, hi, ya, yb);
  }
}

// The reconstructed line's offset from the edge where a crossing of this
// code meets it: the side the crossing edge lies on (down: the pixel's own
// side, −½; up: the far side, +½).
double endOffset(int code) { return code == kSmaaCrossingDown ? -0.5 : 0.5; }
bool single(int code) { return code == kSmaaCrossingDown || code == kSmaaCrossingUp; }

}  // namespace

SmaaArea smaaOrthogonalArea(int leftCode, int rightCode, int leftDistance, int rightDistance) {
  SmaaArea r;
  const double d = double(leftDistance + rightDistance + 1);  // the line's length in pixels
  const double a = double(leftDistance), b = a + 1.0;          // the pixel's span along it
  double below = 0, above = 0;
  if (single(leftCode) && single(rightCode) && leftCode == rightCode) {
    // U: down to the middle from both ends.
    const double o = endOffset(leftCode);
    splitIntegral(0.0, o, d / 2.0, 0.0, a, b, r.own, r.across);
    splitIntegral(d / 2.0, 0.0, d, o, a, b, below, above);
    r.own += below, r.across += above;
  } else if (single(leftCode) && rightCode != kSmaaCrossingNone) {
    // Z (or a single crossing against a "both" end): from the left's side
    // straight across to the opposite side at the right end.
    splitIntegral(0.0, endOffset(leftCode), d, -endOffset(leftCode), a, b, r.own, r.across);
  } else if (single(rightCode) && leftCode != kSmaaCrossingNone) {
    splitIntegral(0.0, -endOffset(rightCode), d, endOffset(rightCode), a, b, r.own, r.across);
  } else if (single(leftCode)) {
    // L: the left half only.
    splitIntegral(0.0, endOffset(leftCode), d / 2.0, 0.0, a, b, r.own, r.across);
  } else if (single(rightCode)) {
    splitIntegral(d / 2.0, 0.0, d, endOffset(rightCode), a, b, r.own, r.across);
  }
  // Otherwise no crossing, or crossings on both sides at both ends: no line.
  return r;
}

SmaaArea smaaDiagonalArea(int firstCode, int lastCode, int firstDistance, int lastDistance) {
  const auto single = [](int c) { return c == kSmaaDiagInto || c == kSmaaDiagAway; };
  const auto end = [](int c) { return c == kSmaaDiagInto ? 0.5 : -0.5; };
  const double n = double(firstDistance + lastDistance + 1), u = double(firstDistance) + 0.5;
  double o = 0.0;
  if (single(firstCode) && single(lastCode) && firstCode == lastCode) o = end(firstCode) * std::fabs(2.0 * u / n - 1.0);
  else if (single(firstCode) && single(lastCode)) o = end(firstCode) + (end(lastCode) - end(firstCode)) * u / n;
  else if (single(firstCode)) o = u < n / 2.0 ? end(firstCode) * (1.0 - 2.0 * u / n) : 0.0;
  else if (single(lastCode)) o = u > n / 2.0 ? end(lastCode) * (2.0 * u / n - 1.0) : 0.0;
  const double s = std::clamp(0.5 + o, 0.0, 1.0);
  return {s * s / 2.0, (1.0 - s) * (1.0 - s) / 2.0};
}

void smaaAreaTable(uint32_t width, uint32_t height, std::span<float> rgba) {
  std::fill(rgba.begin(), rgba.end(), 0.0f);
  for (uint32_t y = 0; y < height && y < 4 * kSmaaAreaTile; ++y)
    for (uint32_t x = 0; x < width && x < 4 * kSmaaAreaTile; ++x) {
      const SmaaArea area = smaaOrthogonalArea(int(x / kSmaaAreaTile), int(y / kSmaaAreaTile), int(x % kSmaaAreaTile),
                                               int(y % kSmaaAreaTile));
      float* t = &rgba[(size_t(y) * width + x) * 4];
      t[0] = float(area.own), t[1] = float(area.across), t[3] = 1.0f;
    }
  const uint32_t x0 = 4 * kSmaaAreaTile;
  for (uint32_t y = 0; y < height && y < 4 * kSmaaDiagTile; ++y)
    for (uint32_t x = x0; x < width && x < x0 + 4 * kSmaaDiagTile; ++x) {
      const uint32_t dx = x - x0;
      const SmaaArea area = smaaDiagonalArea(int(dx / kSmaaDiagTile), int(y / kSmaaDiagTile), int(dx % kSmaaDiagTile),
                                             int(y % kSmaaDiagTile));
      float* t = &rgba[(size_t(y) * width + x) * 4];
      t[0] = float(area.own), t[1] = float(area.across), t[3] = 1.0f;
    }
}

}  // namespace postfx
