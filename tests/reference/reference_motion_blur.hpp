// CPU references of the three motion blurs (catalogue §4), double precision,
// from the specifications in the shaders' headers: over a sequence of
// frames for the two temporal ones, per frame with a velocity field for the
// third.
#pragma once

#include <array>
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

// 4×4 matrices m[row][col] at 4·row + col, as float4x4 parameters hold them.
using Mat4 = std::array<double, 16>;
using Vec4 = std::array<double, 4>;
Mat4 multiply(const Mat4& a, const Mat4& b);
Vec4 transform(const Mat4& m, const Vec4& v);  // m·v
Mat4 inverse(const Mat4& m);                   // Gauss-Jordan, partial pivoting

// motion_blur_velocity source depth: camera motion per pixel from linear view
// depth (.r) with the shader's formula (motion_blur_velocity.hlsl,
// cameraVelocity) in double: out .xy velocity in pixels, .z 0, .w 1.
PixelsD cameraVelocityFromDepth(const PixelsD& depth, const Mat4& invViewProj, const Mat4& prevViewProj);

// source depth_and_buffer: the buffer's .xy (and .z = 1) where buffer .z > 0,
// else fromDepth's .xy (.z = 0).
PixelsD velocityDepthAndBuffer(const PixelsD& fromDepth, const PixelsD& buffer);

}  // namespace postfx::reference
