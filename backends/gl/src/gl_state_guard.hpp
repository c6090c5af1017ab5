// Save-and-restore of every piece of GL state the backend changes, so the
// host's context is untouched (the approach of imgui's GL3 backend). Both
// guards save in the constructor, set what the backend needs, and restore in
// the destructor. Neither allocates.
#pragma once

#include <cstdint>

#include "gl_device_impl.hpp"

namespace postfx::gl {

// upload()/download(): tight packing, no pixel buffer objects bound.
class PixelStoreGuard {
 public:
  explicit PixelStoreGuard(const GlFunctions& gl);
  ~PixelStoreGuard();
  PixelStoreGuard(const PixelStoreGuard&) = delete;
  PixelStoreGuard& operator=(const PixelStoreGuard&) = delete;

  static constexpr int kParams = 16;

 private:
  const GlFunctions& gl_;
  GLint saved_[kParams] = {};
  GLint packBuffer_ = 0;
  GLint unpackBuffer_ = 0;
};

// draw(): the fixed state of a full-screen pass. The caller then binds the
// program, framebuffer, VAO, UBO and texture units 1..unitCount itself.
class DrawStateGuard {
 public:
  DrawStateGuard(const GlFunctions& gl, uint32_t unitCount, bool usesUniformBuffer);
  ~DrawStateGuard();
  DrawStateGuard(const DrawStateGuard&) = delete;
  DrawStateGuard& operator=(const DrawStateGuard&) = delete;

  static constexpr int kCaps = 9;

 private:
  const GlFunctions& gl_;
  uint32_t unitCount_;
  bool usesUniformBuffer_;
  GLint program_ = 0;
  GLint drawFramebuffer_ = 0;
  GLint vertexArray_ = 0;
  GLint activeTexture_ = GL_TEXTURE0;
  GLfloat viewport_[4] = {};
  GLboolean colorMask_[4] = {};
  GLint polygonMode_[2] = {GL_FILL, GL_FILL};
  GLint clipOrigin_ = GL_LOWER_LEFT;
  GLint clipDepthMode_ = GL_NEGATIVE_ONE_TO_ONE;
  GLboolean caps_[kCaps] = {};
  GLint unitTexture_[kMaxPassInputs] = {};
  GLint unitSampler_[kMaxPassInputs] = {};
  GLint uniformBuffer0_ = 0;        // indexed binding 0
  GLint64 uniformBuffer0Start_ = 0;
  GLint64 uniformBuffer0Size_ = 0;
  GLint uniformBufferGeneric_ = 0;  // GL_UNIFORM_BUFFER (glBindBufferBase sets it too)
};

}  // namespace postfx::gl
