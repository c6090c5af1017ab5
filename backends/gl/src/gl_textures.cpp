// Textures: immutable 2D storage with one level, created and moved through
// direct state access (no texture binding changes). Rows move in memory order
// with tight packing: memory row 0 is GL's row 0, which an FBO draw reaches at
// window y 0 = clip y -1 — the top row of the postfx convention, as in Vulkan.
#include <cstdio>
#include <string>

#include "gl_device_impl.hpp"
#include "gl_state_guard.hpp"

namespace postfx::gl {
namespace {

Status checkDesc(const GlDevice::Impl& s, const TextureDesc& desc, const char* what) {
  if (desc.width == 0 || desc.height == 0) {
    return makeError(ErrorCode::InvalidArgument,
                     std::string(what) + ": texture size " + std::to_string(desc.width) + "x" +
                         std::to_string(desc.height) + " (width and height must be >= 1)");
  }
  const auto max = static_cast<uint32_t>(s.maxTextureSize);
  if (desc.width > max || desc.height > max) {
    return makeError(ErrorCode::Unsupported,
                     std::string(what) + ": texture size " + std::to_string(desc.width) + "x" +
                         std::to_string(desc.height) + " exceeds GL_MAX_TEXTURE_SIZE " +
                         std::to_string(max));
  }
  switch (desc.format) {
    case Format::RGBA8_UNORM:
    case Format::RGBA8_SRGB:
    case Format::RGBA16F:
    case Format::RGBA32F:
      return okStatus();
  }
  return makeError(ErrorCode::InvalidArgument, std::string(what) + ": unknown texture format");
}

std::string hexEnum(GLint value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(value));
  return buf;
}

size_t byteSize(const TextureDesc& d) {
  return static_cast<size_t>(d.width) * d.height * bytesPerPixel(d.format);
}

Result<const TextureRecord*> find(const GlDevice::Impl& s, TextureHandle h, const char* what) {
  auto it = s.textures.find(h.id);
  if (it == s.textures.end()) {
    return makeError(ErrorCode::InvalidHandle,
                     std::string(what) + ": unknown texture handle " + std::to_string(h.id));
  }
  return &it->second;
}

}  // namespace

GlFormat glFormatOf(Format f) {
  switch (f) {
    case Format::RGBA8_UNORM: return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
    case Format::RGBA8_SRGB: return {GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE};
    case Format::RGBA16F: return {GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT};
    case Format::RGBA32F: return {GL_RGBA32F, GL_RGBA, GL_FLOAT};
  }
  return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
}

Result<TextureHandle> GlDevice::createTexture(const TextureDesc& desc) {
  Impl& s = *impl_;
  POSTFX_TRY(s.usable("createTexture"));
  POSTFX_TRY(checkDesc(s, desc, "createTexture"));
  const GlFormat f = glFormatOf(desc.format);
  TextureRecord t;
  t.desc = desc;
  s.gl.CreateTextures(GL_TEXTURE_2D, 1, &t.name);
  if (t.name == 0) return makeError(ErrorCode::BackendError, "createTexture: glCreateTextures returned 0");
  s.gl.TextureStorage2D(t.name, 1, f.internalFormat, static_cast<GLsizei>(desc.width),
                        static_cast<GLsizei>(desc.height));
  // A failed glTextureStorage2D (e.g. out of memory) leaves the texture
  // mutable; checking that keeps the host's glGetError flag untouched.
  GLint immutable = GL_FALSE;
  s.gl.GetTextureParameteriv(t.name, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
  if (immutable != GL_TRUE) {
    s.gl.DeleteTextures(1, &t.name);
    return makeError(ErrorCode::BackendError,
                     "createTexture: glTextureStorage2D failed for " + std::to_string(desc.width) +
                         "x" + std::to_string(desc.height) + " " + std::string(toString(desc.format)));
  }
  // Contents zero (transparent black) until uploaded or drawn, as on Vulkan:
  // GL leaves fresh storage undefined.
  s.gl.ClearTexImage(t.name, 0, f.format, f.type, nullptr);
  if (Status st = s.takeErrors("createTexture " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                               " " + std::string(toString(desc.format)));
      !st) {
    s.gl.DeleteTextures(1, &t.name);
    return st.error();
  }
  const uint32_t id = s.nextTexture++;
  s.textures.emplace(id, t);
  return TextureHandle{id};
}

Result<TextureHandle> GlDevice::importTexture(uint32_t glTextureName, const TextureDesc& desc) {
  Impl& s = *impl_;
  POSTFX_TRY(checkDesc(s, desc, "importTexture"));
  const std::string what = "importTexture(" + std::to_string(glTextureName) + ")";
  if (glTextureName == 0 || s.gl.IsTexture(glTextureName) != GL_TRUE) {
    return makeError(ErrorCode::InvalidArgument, what + ": not a GL texture object (or never bound)");
  }
  GLint target = 0, width = 0, height = 0, internalFormat = 0;
  s.gl.GetTextureParameteriv(glTextureName, GL_TEXTURE_TARGET, &target);
  if (target != GL_TEXTURE_2D) {
    return makeError(ErrorCode::InvalidArgument, what + ": not a GL_TEXTURE_2D texture");
  }
  s.gl.GetTextureLevelParameteriv(glTextureName, 0, GL_TEXTURE_WIDTH, &width);
  s.gl.GetTextureLevelParameteriv(glTextureName, 0, GL_TEXTURE_HEIGHT, &height);
  s.gl.GetTextureLevelParameteriv(glTextureName, 0, GL_TEXTURE_INTERNAL_FORMAT, &internalFormat);
  if (static_cast<uint32_t>(width) != desc.width || static_cast<uint32_t>(height) != desc.height) {
    return makeError(ErrorCode::InvalidArgument,
                     what + ": level 0 is " + std::to_string(width) + "x" + std::to_string(height) +
                         ", the description says " + std::to_string(desc.width) + "x" +
                         std::to_string(desc.height));
  }
  if (static_cast<GLenum>(internalFormat) != glFormatOf(desc.format).internalFormat) {
    return makeError(ErrorCode::InvalidArgument,
                     what + ": internal format " + hexEnum(internalFormat) + " does not match " +
                         std::string(toString(desc.format)));
  }
  TextureRecord t;
  t.desc = desc;
  t.name = glTextureName;
  t.owned = false;
  const uint32_t id = s.nextTexture++;
  s.textures.emplace(id, t);
  return TextureHandle{id};
}

void GlDevice::destroyTexture(TextureHandle texture) {
  Impl& s = *impl_;
  auto it = s.textures.find(texture.id);
  if (it == s.textures.end()) return;
  // GL keeps the storage alive until queued draws that use it are done.
  s.deleteTexture(it->second);
  s.textures.erase(it);
}

Result<TextureDesc> GlDevice::describe(TextureHandle texture) const {
  auto t = find(*impl_, texture, "describe");
  if (!t.ok()) return t.error();
  return (*t)->desc;
}

Result<uint32_t> GlDevice::nativeTexture(TextureHandle texture) const {
  auto t = find(*impl_, texture, "nativeTexture");
  if (!t.ok()) return t.error();
  return static_cast<uint32_t>((*t)->name);
}

Status GlDevice::upload(TextureHandle texture, std::span<const uint8_t> bytes) {
  Impl& s = *impl_;
  POSTFX_TRY(s.usable("upload"));
  auto found = find(s, texture, "upload");
  if (!found.ok()) return found.error();
  const TextureRecord& t = **found;
  if (bytes.size() != byteSize(t.desc)) {
    return makeError(ErrorCode::InvalidArgument,
                     "upload: " + std::to_string(bytes.size()) + " bytes for a " +
                         std::to_string(t.desc.width) + "x" + std::to_string(t.desc.height) + " " +
                         std::string(toString(t.desc.format)) + " texture, which needs " +
                         std::to_string(byteSize(t.desc)));
  }
  const GlFormat f = glFormatOf(t.desc.format);
  PixelStoreGuard guard(s.gl);
  s.gl.TextureSubImage2D(t.name, 0, 0, 0, static_cast<GLsizei>(t.desc.width),
                         static_cast<GLsizei>(t.desc.height), f.format, f.type, bytes.data());
  return s.takeErrors("upload");
}

Status GlDevice::download(TextureHandle texture, std::span<uint8_t> bytes) {
  Impl& s = *impl_;
  POSTFX_TRY(s.usable("download"));
  auto found = find(s, texture, "download");
  if (!found.ok()) return found.error();
  const TextureRecord& t = **found;
  if (bytes.size() != byteSize(t.desc)) {
    return makeError(ErrorCode::InvalidArgument,
                     "download: " + std::to_string(bytes.size()) + " bytes for a " +
                         std::to_string(t.desc.width) + "x" + std::to_string(t.desc.height) + " " +
                         std::string(toString(t.desc.format)) + " texture, which needs " +
                         std::to_string(byteSize(t.desc)));
  }
  const GlFormat f = glFormatOf(t.desc.format);
  PixelStoreGuard guard(s.gl);
  // Synchronous: waits for the draws that wrote the texture (so submit() is implied).
  s.gl.GetTextureImage(t.name, 0, f.format, f.type, static_cast<GLsizei>(bytes.size()), bytes.data());
  return s.takeErrors("download");  // also what earlier draws reported
}

}  // namespace postfx::gl
