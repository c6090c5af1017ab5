// CPU reference of depth_of_field (see its shader's header), double
// precision, plus the shared resampling steps it uses: the box downsample over
// an exact partition and the bilinear upsample at texel centres.
#pragma once

#include <string>

#include "postfx/image.hpp"

namespace postfx::reference {

// resample.hlsl's `down`: output texel x covers input columns
// [floor(x·in/out), floor((x+1)·in/out)) (at least one), likewise rows.
PixelsD boxDown(const PixelsD& in, uint32_t outWidth, uint32_t outHeight);
// resample.hlsl's `up`: bilinear at the output texel centre, clamp-to-edge.
PixelsD bilinearUp(const PixelsD& in, uint32_t outWidth, uint32_t outHeight);

struct DepthOfFieldParams {
  double focus = 5.0, range = 2.0, transition = 4.0, sigma = 4.0;
  std::string quality = "3sigma";
  int downsample = 2;
};
// The circle of confusion per pixel (0 sharp .. 1 blurred).
std::vector<double> depthOfFieldCoc(const PixelsD& depth, const DepthOfFieldParams& p);
PixelsD depthOfField(const PixelsD& in, const PixelsD& depth, const DepthOfFieldParams& p);

}  // namespace postfx::reference
