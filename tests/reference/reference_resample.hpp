// CPU references of the shared resampling passes (shaders_src/effects/resample.hlsl)
// used by the blur's downsample path, bloom and depth of field.
#pragma once

#include <cstdint>

#include "postfx/image.hpp"

namespace postfx::reference {

// Output texel x of `out` covers input [first, last) of `in`:
// [floor(x·in/out), floor((x+1)·in/out)), at least one texel.
void resampleBlock(uint32_t x, uint32_t in, uint32_t out, uint32_t& first, uint32_t& last);
// The nominal block width ceil(in/out) (a short block at odd sizes is narrower).
uint32_t nominalBlock(uint32_t in, uint32_t out);

// `down`: the block's average; `down_padded` (areaWeighted): the block's sum
// over the nominal block area, a short block's missing texels counting as 0.
PixelsD boxDown(const PixelsD& in, uint32_t outWidth, uint32_t outHeight, bool areaWeighted = false);
// `up`: bilinear at the output texel centre, clamp-to-edge.
PixelsD bilinearUp(const PixelsD& in, uint32_t outWidth, uint32_t outHeight);

}  // namespace postfx::reference
