// GlDevice's private state, shared by the backend's source files. Each .cpp
// implements one concept: textures, programs, passes, state guard, debug.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "gl_functions.hpp"
#include "postfx/device_checks.hpp"
#include "postfx/gl/gl_device.hpp"

namespace postfx::gl {

// The most pass inputs a pipeline may declare (texture units 1..16); the
// state guard saves that many units without allocating.
inline constexpr uint32_t kMaxPassInputs = kMaxPassTextures;
// Cap on captured debug messages; later ones are counted, not stored.
inline constexpr size_t kMaxDebugMessages = 256;

struct TextureRecord {
  TextureDesc desc;
  GLuint name = 0;
  GLuint fbo = 0;      // render-target framebuffer, created at the first draw into it
  bool owned = true;   // false for importTexture: never deleted by the device
};

struct PipelineRecord {
  GLuint program = 0;
  GLuint ubo = 0;              // 0 when uniformBytes == 0
  uint32_t textureCount = 0;
  uint32_t uniformBytes = 0;
  Format targetFormat = Format::RGBA8_UNORM;
  std::string name;            // debugName, or "(unnamed)" (for the shared checks)
  std::string label;           // "'debugName'" for messages (built at creation)
  std::string drawScope;       // "draw 'debugName'": names captured debug messages
};

struct DebugCapture {
  bool installed = false;
  GLboolean prevOutput = GL_FALSE;
  GLboolean prevSynchronous = GL_FALSE;
  GLDEBUGPROC prevCallback = nullptr;
  const void* prevUserParam = nullptr;
  const char* scope = nullptr;  // what the device is doing, e.g. "draw 'sepia.main'"
  std::vector<std::string> messages;
  size_t dropped = 0;
};

struct GlDevice::Impl {
  GlFunctions gl;
  DeviceInfo info;
  ShaderPath path = ShaderPath::Glsl;
  GLint maxTextureSize = 0;
  GLint maxUniformBlockSize = 0;
  uint32_t maxPassInputs = 0;  // min(kMaxPassInputs, fragment units - 1)

  GLuint vao = 0;           // the one empty vertex array every draw uses
  GLuint samplers[2] = {};  // indexed by Filter: nearest, linear

  std::unordered_map<uint32_t, TextureRecord> textures;
  uint32_t nextTexture = 1;
  std::unordered_map<uint32_t, PipelineRecord> pipelines;
  uint32_t nextPipeline = 1;

  DebugCapture debug;
  bool checkErrors = true;  // DeviceOptions::checkErrors
  std::string lost;         // non-empty once GL reported GL_CONTEXT_LOST: during what

  // Reads (and so clears) GL's error flags: GL_NO_ERROR -> ok; GL_CONTEXT_LOST
  // -> DeviceLost (and `lost` set); any other (GL_OUT_OF_MEMORY, ...) ->
  // BackendError naming it and `what`.
  Status takeErrors(std::string_view what);
  // DeviceLost once the context was lost.
  Status usable(std::string_view what) const;
  void deleteTexture(TextureRecord& t);
  void deletePipeline(PipelineRecord& p);
};

// gl_debug.cpp: install/remove the KHR_debug capture (restoring the host's
// callback and enables on removal).
void installDebugCapture(const GlFunctions& gl, DebugCapture& capture);
void removeDebugCapture(const GlFunctions& gl, DebugCapture& capture);

// gl_textures.cpp: GL internal format / transfer format and type.
struct GlFormat {
  GLenum internalFormat;
  GLenum format;
  GLenum type;
};
GlFormat glFormatOf(Format f);

// "'name'", or "'(unnamed)'" when empty.
std::string quoteName(const std::string& name);

}  // namespace postfx::gl
