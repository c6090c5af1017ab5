// Running a chain with scene buffers (depth, normals) on CPU images, and a
// synthetic scene of any size for the effects that read them.
#pragma once

#include <vector>

#include "postfx/image.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {

struct SceneBuffers {
  PixelsD depth;    // .r = linear view depth; +Inf = sky
  PixelsD normals;  // unit view-space normals in .rgb (uploaded as RGBA16F)
};
// A scene scaled to width × height: a floor whose 1/z is affine in screen
// position (tilted both ways), sky on the top sixth, a fronto-parallel box,
// a roof of two planes meeting in a crease, and a depth ramp through the
// depth-of-field defaults' focus band (z 1..12 across the image).
SceneBuffers syntheticScene(uint32_t width, uint32_t height);

// Uploads colour (its own format), depth (RGBA32F) and normals (RGBA16F),
// applies `steps`, downloads the output (same format as `color`). Any error
// fails the test and returns an empty image.
Image runWithScene(Device& device, const Image& color, const SceneBuffers& scene, const std::vector<EffectStep>& steps);

}  // namespace postfx::testing
