#include "render/gl/gl_host_functions.hpp"

#include <cstring>
#include <string>

namespace postfx::demo::glhost {
namespace {

template <typename Fn>
bool load(postfx::gl::GetProcAddress getProcAddress, const char* name, Fn& out) {
  out = reinterpret_cast<Fn>(getProcAddress(name));
  return out != nullptr;
}

bool advertises(const HostFunctions& gl, const char* extension) {
  GLint count = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* ext = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (ext != nullptr && std::strcmp(ext, extension) == 0) return true;
  }
  return false;
}

}  // namespace

Status loadHostFunctions(postfx::gl::GetProcAddress getProcAddress, HostFunctions& gl) {
  if (getProcAddress == nullptr) {
    return makeError(ErrorCode::InvalidArgument, "gl demo backend: no getProcAddress");
  }
#define POSTFX_DEMO_GL_LOAD(name, upper)                                                      \
  if (!load(getProcAddress, "gl" #name, gl.name)) {                                           \
    return makeError(ErrorCode::Unsupported,                                                  \
                     "gl demo backend: getProcAddress returned null for gl" #name              \
                     " (GL 4.5 core function)");                                              \
  }
  POSTFX_DEMO_GL_FUNCTIONS(POSTFX_DEMO_GL_LOAD)
#undef POSTFX_DEMO_GL_LOAD
  // Loaders return stubs for any name: the extension list decides.
  if (!advertises(gl, "GL_ARB_gl_spirv")) {
    const auto* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
    return makeError(ErrorCode::Unsupported,
                     std::string("gl demo backend: the context (") + (renderer ? renderer : "unknown renderer") +
                         ") does not advertise GL_ARB_gl_spirv, which the scene shaders (SPIR-V) need");
  }
  if (!load(getProcAddress, "glSpecializeShader", gl.SpecializeShader) &&
      !load(getProcAddress, "glSpecializeShaderARB", gl.SpecializeShader)) {
    return makeError(ErrorCode::Unsupported,
                     "gl demo backend: GL_ARB_gl_spirv is advertised but glSpecializeShader(ARB) is null");
  }
  return okStatus();
}

}  // namespace postfx::demo::glhost
