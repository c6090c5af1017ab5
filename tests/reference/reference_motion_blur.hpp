// CPU references of the three motion blurs (EFFECTS.md §4), double precision,
// from the specifications in the shaders' headers: over a sequence of
// frames for the two temporal ones, per frame with a velocity field for the
// third.
#pragma once

#include <vector>

#include "postfx/image.hpp"

namespace postfx::reference {

// motion_blur_feedback: h = c + a·(h − c), snapped to c within `snap`, per
// channel; the first frame (and a non-finite history) is c. Returns every
// frame's output.
std::vector<PixelsD> motionBlurFeedback(const std::vector<PixelsD>& frames, double persistence, double snap);

// motion_blur_accumulate: Σ d^k in(t−k) / Σ d^k over k = 0..min(t, 3).
std::vector<PixelsD> motionBlurAccumulate(const std::vector<PixelsD>& frames, double decay);

// motion_blur_velocity: velocity.rgba holds (vx, vy, ·, ·) per pixel in
// pixels. Bilinear sampling with clamp-to-edge at pixel centres + offsets.
PixelsD motionBlurVelocity(const PixelsD& in, const PixelsD& velocity, int samples, double shutter, double maxLength);

// Bilinear fetch of `in` at continuous pixel coordinates (x, y) (texel
// centres at +0.5), clamp-to-edge.
void bilinear(const PixelsD& in, double x, double y, double out[4]);

}  // namespace postfx::reference
