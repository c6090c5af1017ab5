// CPU reference of cartoon (see its shader's header), double precision:
// cel quantisation through the step table written again from its definition
// (reference_color.hpp: celStep, never core's generator), outlines from reference sobelGradients or edgesDepthNormal.
#pragma once

#include <string>
#include <vector>

#include "postfx/image.hpp"

namespace postfx::reference {

struct CartoonParams {
  int levels = 4;
  std::string edges = "sobel";  // sobel | depth_normal | none
  double edgeThreshold = 0.4, depthThreshold = 0.02, normalThreshold = 0.2;
  double line[3] = {0, 0, 0};
};
struct CartoonResult {
  PixelsD image;
  std::vector<uint8_t> fragile;  // a decision within 1e-3 (luma step) / 1e-4 (outline) of flipping
};
// depth/normals are used only when edges = depth_normal.
CartoonResult cartoon(const PixelsD& in, const CartoonParams& p, const PixelsD* depth = nullptr,
                      const PixelsD* normals = nullptr);

}  // namespace postfx::reference
