// CPU reference of cartoon (see the header).
#include "reference/reference_cartoon.hpp"

#include <algorithm>
#include <cmath>

#include "reference/reference_color.hpp"
#include "reference/reference_edges.hpp"
#include "support/tolerances.hpp"

namespace postfx::reference {

CartoonResult cartoon(const PixelsD& in, const CartoonParams& p, const PixelsD* depth, const PixelsD* normals) {
  CartoonResult r{in, std::vector<uint8_t>(size_t(in.width) * in.height, 0)};
  constexpr size_t kWidth = 256;
  for (size_t i = 0; i < r.fragile.size(); ++i) {
    const double* c = &in.rgba[i * 4];
    double* o = &r.image.rgba[i * 4];
    const double y = relativeLuminance(c);
    if (!(y > 0)) {
      o[0] = o[1] = o[2] = 0;
      continue;
    }
    const double encoded = srgbEncode(y);
    const double scaled = encoded * kWidth;
    const size_t k = size_t(std::clamp(std::floor(scaled), 0.0, double(kWidth - 1)));
    const double q = celStep(k, kWidth, p.levels);
    // Fragile: within 1e-3 of a texel boundary whose two texels differ.
    const double nearest = std::round(scaled);
    if (std::fabs(scaled - nearest) < testing::tolerance::kCartoonLumaMargin && nearest >= 1 && nearest <= kWidth - 1 &&
        celStep(size_t(nearest) - 1, kWidth, p.levels) != celStep(size_t(nearest), kWidth, p.levels))
      r.fragile[i] = 1;
    for (int ch = 0; ch < 3; ++ch) o[ch] = c[ch] * (q / y);
  }
  std::vector<uint8_t> edge(r.fragile.size(), 0);
  if (p.edges == "sobel") {
    const SobelGradients g = sobelGradients(in);
    for (size_t i = 0; i < edge.size(); ++i) {
      const double m = std::sqrt(g.gx[i] * g.gx[i] + g.gy[i] * g.gy[i]);
      edge[i] = m > p.edgeThreshold;
      if (std::fabs(m - p.edgeThreshold) < testing::tolerance::kCartoonOutlineMargin) r.fragile[i] = 1;
    }
  } else if (p.edges == "depth_normal" && depth && normals) {
    const DepthNormalEdges e = edgesDepthNormal(*depth, *normals, p.depthThreshold, p.normalThreshold);
    for (size_t i = 0; i < edge.size(); ++i) {
      edge[i] = e.edge[i];
      if (e.margin[i] < testing::tolerance::kEdgesDepthNormalMargin) r.fragile[i] = 1;
    }
  }
  for (size_t i = 0; i < edge.size(); ++i)
    if (edge[i])
      for (int ch = 0; ch < 3; ++ch) r.image.rgba[i * 4 + ch] = p.line[ch];
  return r;
}

}  // namespace postfx::reference
