#include "gl_state_guard.hpp"

namespace postfx::gl {
namespace {

struct PixelParam {
  GLenum name;
  GLint wanted;
};
// Tight rows, in memory order: alignment 1, everything else at its default.
constexpr PixelParam kPixelTable[PixelStoreGuard::kParams] = {
    {GL_UNPACK_ALIGNMENT, 1},   {GL_UNPACK_ROW_LENGTH, 0},  {GL_UNPACK_SKIP_ROWS, 0},
    {GL_UNPACK_SKIP_PIXELS, 0}, {GL_UNPACK_IMAGE_HEIGHT, 0}, {GL_UNPACK_SKIP_IMAGES, 0},
    {GL_UNPACK_SWAP_BYTES, 0},  {GL_UNPACK_LSB_FIRST, 0},   {GL_PACK_ALIGNMENT, 1},
    {GL_PACK_ROW_LENGTH, 0},    {GL_PACK_SKIP_ROWS, 0},     {GL_PACK_SKIP_PIXELS, 0},
    {GL_PACK_IMAGE_HEIGHT, 0},  {GL_PACK_SKIP_IMAGES, 0},   {GL_PACK_SWAP_BYTES, 0},
    {GL_PACK_LSB_FIRST, 0},
};

struct Cap {
  GLenum name;
  bool indexed;  // per-draw-buffer state: only index 0 (our one attachment) is touched
  bool wanted;
};
constexpr Cap kCapTable[DrawStateGuard::kCaps] = {
    // Encode on write to sRGB targets, as Vulkan does (no effect on UNORM/float).
    {GL_FRAMEBUFFER_SRGB, false, true},
    {GL_BLEND, true, false},
    {GL_SCISSOR_TEST, true, false},
    {GL_DEPTH_TEST, false, false},
    {GL_STENCIL_TEST, false, false},
    {GL_CULL_FACE, false, false},
    {GL_RASTERIZER_DISCARD, false, false},
    {GL_COLOR_LOGIC_OP, false, false},
    {GL_DITHER, false, false},
};

void setCap(const GlFunctions& gl, const Cap& cap, bool on) {
  if (cap.indexed) {
    on ? gl.Enablei(cap.name, 0) : gl.Disablei(cap.name, 0);
  } else {
    on ? gl.Enable(cap.name) : gl.Disable(cap.name);
  }
}

}  // namespace

PixelStoreGuard::PixelStoreGuard(const GlFunctions& gl) : gl_(gl) {
  for (int i = 0; i < kParams; ++i) {
    gl_.GetIntegerv(kPixelTable[i].name, &saved_[i]);
    if (saved_[i] != kPixelTable[i].wanted) gl_.PixelStorei(kPixelTable[i].name, kPixelTable[i].wanted);
  }
  gl_.GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &packBuffer_);
  gl_.GetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpackBuffer_);
  if (packBuffer_ != 0) gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  if (unpackBuffer_ != 0) gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
}

PixelStoreGuard::~PixelStoreGuard() {
  for (int i = 0; i < kParams; ++i) {
    if (saved_[i] != kPixelTable[i].wanted) gl_.PixelStorei(kPixelTable[i].name, saved_[i]);
  }
  if (packBuffer_ != 0) gl_.BindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(packBuffer_));
  if (unpackBuffer_ != 0) gl_.BindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(unpackBuffer_));
}

DrawStateGuard::DrawStateGuard(const GlFunctions& gl, uint32_t unitCount, bool usesUniformBuffer)
    : gl_(gl), unitCount_(unitCount < kMaxPassInputs ? unitCount : kMaxPassInputs),
      usesUniformBuffer_(usesUniformBuffer) {
  gl_.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
  gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer_);
  gl_.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
  gl_.GetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
  gl_.GetFloati_v(GL_VIEWPORT, 0, viewport_);
  gl_.GetBooleani_v(GL_COLOR_WRITEMASK, 0, colorMask_);
  gl_.GetIntegerv(GL_POLYGON_MODE, polygonMode_);
  gl_.GetIntegerv(GL_CLIP_ORIGIN, &clipOrigin_);
  gl_.GetIntegerv(GL_CLIP_DEPTH_MODE, &clipDepthMode_);

  for (int i = 0; i < kCaps; ++i) {
    caps_[i] = kCapTable[i].indexed ? gl_.IsEnabledi(kCapTable[i].name, 0) : gl_.IsEnabled(kCapTable[i].name);
    if ((caps_[i] == GL_TRUE) != kCapTable[i].wanted) setCap(gl_, kCapTable[i], kCapTable[i].wanted);
  }
  if (!colorMask_[0] || !colorMask_[1] || !colorMask_[2] || !colorMask_[3]) {
    gl_.ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  }
  if (polygonMode_[0] != GL_FILL || polygonMode_[1] != GL_FILL) gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  // Clip y = -1 must land on window y 0 = memory row 0 (see the header).
  if (clipOrigin_ != GL_LOWER_LEFT || clipDepthMode_ != GL_NEGATIVE_ONE_TO_ONE) {
    gl_.ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
  }

  for (uint32_t u = 0; u < unitCount_; ++u) {
    gl_.ActiveTexture(GL_TEXTURE1 + u);
    gl_.GetIntegerv(GL_TEXTURE_BINDING_2D, &unitTexture_[u]);
    gl_.GetIntegerv(GL_SAMPLER_BINDING, &unitSampler_[u]);
  }
  if (usesUniformBuffer_) {
    gl_.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, 0, &uniformBuffer0_);
    gl_.GetInteger64i_v(GL_UNIFORM_BUFFER_START, 0, &uniformBuffer0Start_);
    gl_.GetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, 0, &uniformBuffer0Size_);
    gl_.GetIntegerv(GL_UNIFORM_BUFFER_BINDING, &uniformBufferGeneric_);
  }
}

DrawStateGuard::~DrawStateGuard() {
  if (usesUniformBuffer_) {
    const auto buffer = static_cast<GLuint>(uniformBuffer0_);
    if (buffer != 0 && uniformBuffer0Size_ > 0) {
      gl_.BindBufferRange(GL_UNIFORM_BUFFER, 0, buffer, static_cast<GLintptr>(uniformBuffer0Start_),
                          static_cast<GLsizeiptr>(uniformBuffer0Size_));
    } else {
      gl_.BindBufferBase(GL_UNIFORM_BUFFER, 0, buffer);
    }
    gl_.BindBuffer(GL_UNIFORM_BUFFER, static_cast<GLuint>(uniformBufferGeneric_));
  }
  for (uint32_t u = 0; u < unitCount_; ++u) {
    gl_.ActiveTexture(GL_TEXTURE1 + u);
    gl_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(unitTexture_[u]));
    gl_.BindSampler(1 + u, static_cast<GLuint>(unitSampler_[u]));
  }
  gl_.ActiveTexture(static_cast<GLenum>(activeTexture_));

  if (clipOrigin_ != GL_LOWER_LEFT || clipDepthMode_ != GL_NEGATIVE_ONE_TO_ONE) {
    gl_.ClipControl(static_cast<GLenum>(clipOrigin_), static_cast<GLenum>(clipDepthMode_));
  }
  if (polygonMode_[0] != GL_FILL || polygonMode_[1] != GL_FILL) {
    // Core profile has one mode for both faces.
    gl_.PolygonMode(GL_FRONT_AND_BACK, static_cast<GLenum>(polygonMode_[0]));
  }
  if (!colorMask_[0] || !colorMask_[1] || !colorMask_[2] || !colorMask_[3]) {
    gl_.ColorMaski(0, colorMask_[0], colorMask_[1], colorMask_[2], colorMask_[3]);
  }
  for (int i = 0; i < kCaps; ++i) {
    if ((caps_[i] == GL_TRUE) != kCapTable[i].wanted) setCap(gl_, kCapTable[i], caps_[i] == GL_TRUE);
  }
  gl_.ViewportIndexedf(0, viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  gl_.BindVertexArray(static_cast<GLuint>(vertexArray_));
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawFramebuffer_));
  gl_.UseProgram(static_cast<GLuint>(program_));
}

}  // namespace postfx::gl
