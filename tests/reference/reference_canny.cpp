// CPU reference of canny (see the header). Plain loops in double.
#include "reference/reference_canny.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "reference/reference_edges.hpp"
#include "reference/reference_effects.hpp"

namespace postfx::reference {

CannyResult canny(const PixelsD& in, const CannyParams& p) {
  const PixelsD blurred = p.sigma > 0 ? gaussianBlur(in, {p.sigma, p.quality}) : in;
  const SobelGradients g = sobelGradients(blurred);
  const int w = int(in.width), h = int(in.height);
  const size_t n = size_t(w) * size_t(h);
  CannyResult r;
  r.width = in.width, r.height = in.height;
  r.state.assign(n, 0);
  r.depth.assign(n, std::numeric_limits<uint32_t>::max());
  r.edge.assign(n, 0);
  r.margin.assign(n, std::numeric_limits<double>::infinity());
  std::vector<double> m(n);
  for (size_t i = 0; i < n; ++i) {
    m[i] = p.norm == "l1" ? std::fabs(g.gx[i]) + std::fabs(g.gy[i]) : std::sqrt(g.gx[i] * g.gx[i] + g.gy[i] * g.gy[i]);
    r.maxMagnitude = std::max(r.maxMagnitude, m[i]);
  }
  auto magnitude = [&](int x, int y) { return x < 0 || y < 0 || x >= w || y >= h ? 0.0 : m[size_t(y) * size_t(w) + size_t(x)]; };
  const double t1 = std::tan(std::numbers::pi / 8), t2 = std::tan(3 * std::numbers::pi / 8);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      const double gx = g.gx[i], gy = g.gy[i];
      if (gx == 0 && gy == 0) continue;  // never an edge, no direction
      const double ax = std::fabs(gx), ay = std::fabs(gy);
      int dx = 1, dy = 0;
      if (ay > t2 * ax) dx = 0, dy = 1;
      else if (ay > t1 * ax) dx = 1, dy = (gx > 0) == (gy > 0) ? 1 : -1;
      const double before = magnitude(x - dx, y - dy), after = magnitude(x + dx, y + dy);
      double& margin = r.margin[i];
      margin = std::min({std::fabs(ay - t1 * ax), std::fabs(ay - t2 * ax), std::fabs(m[i] - before),
                         std::fabs(m[i] - after)});
      if (!(m[i] > before && m[i] >= after)) continue;
      margin = std::min({margin, std::fabs(m[i] - p.high), std::fabs(m[i] - p.low)});
      r.state[i] = m[i] > p.high ? 2 : m[i] > p.low ? 1 : 0;
    }
  // Hysteresis: breadth-first from every strong pixel through weak ones.
  std::deque<size_t> queue;
  for (size_t i = 0; i < n; ++i)
    if (r.state[i] == 2) r.depth[i] = 0, queue.push_back(i);
  while (!queue.empty()) {
    const size_t i = queue.front();
    queue.pop_front();
    const int x = int(i % size_t(w)), y = int(i / size_t(w));
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        const int qx = x + ox, qy = y + oy;
        if ((ox == 0 && oy == 0) || qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
        const size_t q = size_t(qy) * size_t(w) + size_t(qx);
        if (r.state[q] != 1 || r.depth[q] != std::numeric_limits<uint32_t>::max()) continue;
        r.depth[q] = r.depth[i] + 1;
        r.runsNeeded = std::max(r.runsNeeded, r.depth[q]);
        queue.push_back(q);
      }
  }
  r.magnitude = m;
  for (size_t i = 0; i < n; ++i) r.edge[i] = r.state[i] == 2 || (r.state[i] == 1 && r.depth[i] <= p.maxIterations);
  return r;
}

uint32_t expectedRuns(uint32_t needed, uint32_t checkEvery, uint32_t bound) {
  if (checkEvery == 0) return bound;
  if (needed >= bound) return bound;  // the last run still changed something (or was the first unchanged one)
  const uint32_t firstUnchanged = needed + 1;
  const uint32_t check = (firstUnchanged + checkEvery - 1) / checkEvery * checkEvery;
  return std::min(check, bound);
}

}  // namespace postfx::reference
