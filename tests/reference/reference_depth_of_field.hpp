// CPU reference of depth_of_field (see its shader's header), double
// precision, built on the resampling references (reference_resample.hpp).
#pragma once

#include <string>

#include "postfx/image.hpp"

namespace postfx::reference {

struct DepthOfFieldParams {
  double focus = 5.0, range = 2.0, transition = 4.0, sigma = 4.0;
  std::string quality = "3sigma";
  int downsample = 2;
};
// The circle of confusion per pixel (0 sharp .. 1 blurred).
std::vector<double> depthOfFieldCoc(const PixelsD& depth, const DepthOfFieldParams& p);
PixelsD depthOfField(const PixelsD& in, const PixelsD& depth, const DepthOfFieldParams& p);

}  // namespace postfx::reference
