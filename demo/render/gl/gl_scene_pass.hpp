// The scene pass: one framebuffer pass per frame drawing every DrawCall of
// the FrameDesc into the SceneTargets, with the program of the BufferSet's
// fragment variant.
//
// Pipeline state (identical to the Vulkan host's, so both give the same
// pixels): depth test GL_LESS with writes, cleared to 1; blending off;
// FRAMEBUFFER_SRGB off (every target is float or UNORM); no scissor, stencil,
// dither, depth clamp, polygon offset; fill; all colour channels written;
// back faces culled unless the material is doubleSided. Clip conventions:
// glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) into the FBO with no y flip,
// so clip y = -1 lands on memory row 0 as in Vulkan; the projection already
// flips y, so glTF's counter-clockwise front faces are clockwise in GL's
// window space (GL's area sign is the opposite of Vulkan's with the same
// coordinates): glFrontFace(GL_CW) here <-> VK_FRONT_FACE_COUNTER_CLOCKWISE.
//
// The pass sets all of this before it draws (it never assumes state from a
// previous frame) and leaves it set; postfx restores whatever it changes.
// Bindings: the uniform block at binding 0 (a range of one ring buffer, offsets
// aligned to GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT); texture units 1..3 = base
// colour, emissive, cel lookup (unit 0 is never touched).
//
// Programs: one per BufferSet variant, linked from the embedded SPIR-V via
// GL_ARB_gl_spirv on first use and cached. A steady-state frame creates no GL
// objects and allocates nothing (the ring grows only when a frame has more
// draws than any before).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "postfx/error.hpp"
#include "render/gl/gl_host_functions.hpp"
#include "render/gl/gl_scene_assets.hpp"
#include "render/gl/gl_scene_targets.hpp"

namespace postfx::demo::glhost {

class ScenePass {
 public:
  explicit ScenePass(const HostFunctions& gl);
  ~ScenePass();
  ScenePass(const ScenePass&) = delete;
  ScenePass& operator=(const ScenePass&) = delete;

  // Draws `frame` into `targets` (already ensured for this frame's size and set).
  Status draw(const FrameDesc& frame, const SceneAssets& assets, const SceneTargets& targets, RenderStats& stats);

 private:
  Result<GLuint> programFor(const BufferSet& set);
  Status reserveRing(size_t draws);
  void setFixedState(const SceneTargets& targets);

  const HostFunctions& gl_;
  std::array<GLuint, 16> programs_{};
  GLuint ring_ = 0;
  size_t ringCapacity_ = 0;  // draws
  size_t stride_ = 0;        // bytes between draws in the ring
  std::vector<uint8_t> staging_;
};

}  // namespace postfx::demo::glhost
