#include "render/gl/gl_scene_targets.hpp"

#include <string>

#include "render/scene_shaders.hpp"

namespace postfx::demo::glhost {
namespace {

constexpr SceneBuffer kBuffers[kSceneBufferCount] = {SceneBuffer::Color, SceneBuffer::Depth, SceneBuffer::Normals,
                                                     SceneBuffer::Velocity, SceneBuffer::Masks};

GLenum internalFormatOf(Format f) {
  switch (f) {
    case Format::RGBA8_UNORM: return GL_RGBA8;
    case Format::RGBA8_SRGB: return GL_SRGB8_ALPHA8;
    case Format::RGBA16F: return GL_RGBA16F;
    case Format::RGBA32F: return GL_RGBA32F;
  }
  return GL_RGBA8;
}

// The draw buffer (colour attachment index) of a buffer in a pass of `set`.
int slotOf(const AttachmentSlots& slots, SceneBuffer b) {
  switch (b) {
    case SceneBuffer::Color: return 0;
    case SceneBuffer::Depth: return slots.depth;
    case SceneBuffer::Normals: return slots.normals;
    case SceneBuffer::Velocity: return slots.velocity;
    case SceneBuffer::Masks: return slots.masks;
  }
  return -1;
}

}  // namespace

Format formatOf(SceneBuffer b) {
  switch (b) {
    case SceneBuffer::Color: return kColorFormat;
    case SceneBuffer::Depth: return kDepthFormat;
    case SceneBuffer::Normals: return kNormalsFormat;
    case SceneBuffer::Velocity: return kVelocityFormat;
    case SceneBuffer::Masks: return kMasksFormat;
  }
  return kColorFormat;
}

bool inSet(const BufferSet& set, SceneBuffer b) {
  switch (b) {
    case SceneBuffer::Color: return true;
    case SceneBuffer::Depth: return set.depth;
    case SceneBuffer::Normals: return set.normals;
    case SceneBuffer::Velocity: return set.velocity;
    case SceneBuffer::Masks: return set.masks;
  }
  return false;
}

Status SceneTargets::ensure(uint32_t width, uint32_t height, const BufferSet& set, RenderStats& stats) {
  if (width == 0 || height == 0) {
    return makeError(ErrorCode::InvalidArgument, "gl demo backend: frame size " + std::to_string(width) + "x" +
                                                     std::to_string(height) + " (must be >= 1x1)");
  }
  if (fbo_ != 0 && width == width_ && height == height_ && set == set_) return okStatus();
  release();
  width_ = width;
  height_ = height;
  set_ = set;
  Status created = create(stats);
  if (!created.ok()) release();
  stats.attachmentsLive = live_;
  return created;
}

Status SceneTargets::create(RenderStats& stats) {
  const AttachmentSlots slots = attachmentSlots(set_);
  const auto w = static_cast<GLsizei>(width_), h = static_cast<GLsizei>(height_);
  stats.attachments.clear();
  gl_.CreateFramebuffers(1, &fbo_);
  GLenum drawBuffers[kSceneBufferCount] = {GL_NONE, GL_NONE, GL_NONE, GL_NONE, GL_NONE};
  for (SceneBuffer b : kBuffers) {
    if (!inSet(set_, b)) continue;
    const size_t i = static_cast<size_t>(b);
    const int slot = slotOf(slots, b);
    gl_.CreateTextures(GL_TEXTURE_2D, 1, &textures_[i]);
    gl_.TextureStorage2D(textures_[i], 1, internalFormatOf(formatOf(b)), w, h);
    ++stats.attachmentsCreated;
    ++live_;
    gl_.NamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(slot), textures_[i], 0);
    drawBuffers[slot] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(slot);
    stats.attachments.emplace_back(toString(b));
  }
  gl_.CreateRenderbuffers(1, &zbuffer_);
  gl_.NamedRenderbufferStorage(zbuffer_, GL_DEPTH_COMPONENT32F, w, h);
  ++stats.attachmentsCreated;
  ++live_;
  gl_.NamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, zbuffer_);
  stats.attachments.emplace_back("zbuffer");
  gl_.NamedFramebufferDrawBuffers(fbo_, static_cast<GLsizei>(slots.colorCount), drawBuffers);

  const GLenum status = gl_.CheckNamedFramebufferStatus(fbo_, GL_DRAW_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return makeError(ErrorCode::BackendError, "gl demo backend: the scene framebuffer (" + std::to_string(width_) +
                                                  "x" + std::to_string(height_) + ") is incomplete, status " +
                                                  std::to_string(status));
  }
  for (SceneBuffer b : kBuffers) {
    if (!inSet(set_, b)) continue;
    const size_t i = static_cast<size_t>(b);
    auto handle = device_.importTexture(textures_[i], {width_, height_, formatOf(b)});
    if (!handle.ok()) return handle.error();
    imported_[i] = *handle;
  }
  return okStatus();
}

void SceneTargets::clear(const glm::vec4& sky) const {
  const AttachmentSlots slots = attachmentSlots(set_);
  const GLfloat skyColor[4] = {sky.r, sky.g, sky.b, sky.a};
  const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const GLfloat far = 1.0f;
  gl_.ClearNamedFramebufferfv(fbo_, GL_COLOR, 0, skyColor);
  for (GLint slot = 1; slot < static_cast<GLint>(slots.colorCount); ++slot) {
    gl_.ClearNamedFramebufferfv(fbo_, GL_COLOR, slot, zero);
  }
  gl_.ClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &far);
}

void SceneTargets::release() {
  for (TextureHandle& h : imported_) {
    if (h) device_.destroyTexture(h);
    h = {};
  }
  if (fbo_ != 0) gl_.DeleteFramebuffers(1, &fbo_);
  if (zbuffer_ != 0) gl_.DeleteRenderbuffers(1, &zbuffer_);
  for (GLuint& t : textures_) {
    if (t != 0) gl_.DeleteTextures(1, &t);
    t = 0;
  }
  fbo_ = zbuffer_ = 0;
  live_ = 0;
}

}  // namespace postfx::demo::glhost
