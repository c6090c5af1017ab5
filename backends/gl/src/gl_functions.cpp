#include "gl_functions.hpp"

#include <cstring>
#include <string>

namespace postfx::gl {
namespace {

template <typename Fn>
bool load(GetProcAddress getProcAddress, const char* name, Fn& out) {
  out = reinterpret_cast<Fn>(getProcAddress(name));
  return out != nullptr;
}

}  // namespace

Status loadGlFunctions(GetProcAddress getProcAddress, GlFunctions& gl) {
  if (getProcAddress == nullptr) {
    return makeError(ErrorCode::InvalidArgument,
                     "gl::createDevice: DeviceOptions::getProcAddress is null");
  }
  // Version and profile first: with no context current, or an old one, the
  // rest of the table is meaningless.
  if (!load(getProcAddress, "glGetString", gl.GetString) ||
      !load(getProcAddress, "glGetIntegerv", gl.GetIntegerv)) {
    return makeError(ErrorCode::Unsupported,
                     "gl::createDevice: getProcAddress returned null for glGetString/glGetIntegerv");
  }
  const auto* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  if (version == nullptr) {
    return makeError(ErrorCode::BackendError,
                     "gl::createDevice: glGetString(GL_VERSION) returned null "
                     "(is a GL context current on this thread?)");
  }
  GLint major = 0, minor = 0, profile = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  if (major < 4 || (major == 4 && minor < 5) || std::strncmp(version, "OpenGL ES", 9) == 0) {
    return makeError(ErrorCode::Unsupported,
                     std::string("gl::createDevice: needs OpenGL 4.5 core, the context is '") +
                         version + "'");
  }
  if ((profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0) {
    return makeError(ErrorCode::Unsupported,
                     std::string("gl::createDevice: needs a core-profile context, '") + version +
                         "' is a compatibility profile");
  }

#define POSTFX_GL_LOAD(name, upper)                                                     \
  if (!load(getProcAddress, "gl" #name, gl.name)) {                                     \
    return makeError(ErrorCode::Unsupported,                                            \
                     std::string("gl::createDevice: getProcAddress returned null for gl" #name \
                                 " (GL 4.5 core function) on '") +                       \
                         version + "'");                                                \
  }
  POSTFX_GL_FUNCTIONS(POSTFX_GL_LOAD)
#undef POSTFX_GL_LOAD

  // Loaders hand out stubs for any name, so ARB_gl_spirv counts only when
  // the extension is advertised.
  gl.SpecializeShader = nullptr;
  if (hasExtension(gl, "GL_ARB_gl_spirv")) {
    if (!load(getProcAddress, "glSpecializeShader", gl.SpecializeShader)) {
      (void)load(getProcAddress, "glSpecializeShaderARB", gl.SpecializeShader);
    }
  }
  return okStatus();
}

bool hasExtension(const GlFunctions& gl, const char* name) {
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* ext = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (ext != nullptr && std::strcmp(ext, name) == 0) return true;
  }
  return false;
}

std::string oneLine(std::string log) {
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r' || log.back() == ' ' ||
                          log.back() == '\0')) {
    log.pop_back();
  }
  std::string out;
  out.reserve(log.size());
  for (char c : log) {
    if (c == '\n') {
      out += "; ";
    } else if (c != '\r') {
      out += c;
    }
  }
  return out.empty() ? std::string("(empty info log)") : out;
}

}  // namespace postfx::gl
