// The scene pass's render targets: the host's own GL textures (colour plus
// exactly the buffers of the BufferSet), a GL_DEPTH_COMPONENT32F depth
// renderbuffer (the z-buffer), the framebuffer that holds them at the draw
// buffers attachmentSlots() gives, and their imports into postfx.
//
// Contract:
// - Immutable storage, one level, formats from render_types.hpp (colour
//   GL_RGBA16F, depth GL_RGBA32F, normals/velocity GL_RGBA16F, masks GL_RGBA8).
// - ensure() creates everything when the size or the BufferSet changes and
//   does nothing otherwise; a buffer not in the set has no texture and no
//   attachment. Old imports are destroyed (GlDevice::destroyTexture) before
//   their textures are deleted, and the new textures are imported.
// - RenderStats: attachmentsCreated counts every texture/renderbuffer created
//   (z-buffer included), attachmentsLive what exists now, attachments names
//   them in attachment order ("color", "depth", ..., "zbuffer").
#pragma once

#include <array>
#include <cstdint>

#include "postfx/gl/gl_device.hpp"
#include "render/demo_backend.hpp"
#include "render/gl/gl_host_functions.hpp"

namespace postfx::demo::glhost {

inline constexpr size_t kSceneBufferCount = 5;  // indexed by SceneBuffer

Format formatOf(SceneBuffer buffer);
bool inSet(const BufferSet& set, SceneBuffer buffer);  // Color: always

class SceneTargets {
 public:
  SceneTargets(const HostFunctions& gl, postfx::gl::GlDevice& device) : gl_(gl), device_(device) {}
  ~SceneTargets() { release(); }
  SceneTargets(const SceneTargets&) = delete;
  SceneTargets& operator=(const SceneTargets&) = delete;

  Status ensure(uint32_t width, uint32_t height, const BufferSet& set, RenderStats& stats);
  // Clears colour to `sky`, every other buffer to 0 and the z-buffer to 1.
  // Needs the colour masks, depth mask and scissor as the scene pass sets them.
  void clear(const glm::vec4& sky) const;

  GLuint framebuffer() const { return fbo_; }
  // The postfx handle of a buffer (empty when not in the set).
  TextureHandle imported(SceneBuffer b) const { return imported_[static_cast<size_t>(b)]; }
  GLuint texture(SceneBuffer b) const { return textures_[static_cast<size_t>(b)]; }
  const BufferSet& set() const { return set_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

 private:
  void release();
  Status create(RenderStats& stats);

  const HostFunctions& gl_;
  postfx::gl::GlDevice& device_;
  std::array<GLuint, kSceneBufferCount> textures_{};
  std::array<TextureHandle, kSceneBufferCount> imported_{};
  GLuint zbuffer_ = 0;
  GLuint fbo_ = 0;
  uint32_t width_ = 0, height_ = 0;
  BufferSet set_;
  uint32_t live_ = 0;
};

}  // namespace postfx::demo::glhost
