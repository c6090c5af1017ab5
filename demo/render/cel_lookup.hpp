// The scene shader's cel-shading step function (catalogue §7-style cel
// shading in the renderer, beside the post-process `cartoon`): a 1D lookup
// the diffuse term N.L is read through, nearest, at texel centres, so N.L = 0
// and N.L = 1 read the first and the last entry.
#pragma once

#include <cstdint>
#include <vector>

namespace postfx::demo {

constexpr uint32_t kCelLookupWidth = 256;

// RGBA8 UNORM, kCelLookupWidth x 1: entry j holds
//   min(floor(j * steps / W), steps - 1) / (steps - 1)   (in r, g, b; a = 255)
// rounded to the nearest 8-bit code: `steps` flat levels from 0 to 1.
// steps is clamped to 2..16.
std::vector<uint8_t> celLookup(uint32_t steps);

}  // namespace postfx::demo
