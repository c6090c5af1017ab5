#include "render/gl/gl_host_context.hpp"

#include <GLFW/glfw3.h>

namespace postfx::demo::glhost {
namespace {

// glfwGetProcAddress in the GetProcAddress shape (a plain function).
void* glfwProcAddress(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

}  // namespace

Result<std::unique_ptr<HostContext>> HostContext::create(GLFWwindow* window) {
  std::unique_ptr<HostContext> context(new HostContext());
  if (window == nullptr) {
    auto osmesa = postfx::support::OsmesaContext::create();
    if (!osmesa.ok()) return osmesa.error();
    context->osmesa_ = std::move(*osmesa);
    return context;
  }
  if (glfwGetWindowAttrib(window, GLFW_CLIENT_API) != GLFW_OPENGL_API) {
    return makeError(ErrorCode::InvalidArgument,
                     "gl demo backend: the GLFW window has no OpenGL context (created with "
                     "GLFW_CLIENT_API = GLFW_NO_API?)");
  }
  context->window_ = window;
  glfwMakeContextCurrent(window);
  return context;
}

HostContext::~HostContext() = default;  // OsmesaContext releases itself; GLFW's window is the app's

void HostContext::makeCurrent() {
  if (osmesa_) {
    osmesa_->makeCurrent();
  } else if (window_ != nullptr) {
    glfwMakeContextCurrent(window_);
  }
}

postfx::gl::GetProcAddress HostContext::procAddress() const {
  return osmesa_ ? postfx::support::OsmesaContext::procAddress() : &glfwProcAddress;
}

void HostContext::framebufferSize(int& width, int& height) const {
  width = height = 0;
  if (window_ != nullptr) glfwGetFramebufferSize(window_, &width, &height);
}

void HostContext::swapBuffers() {
  if (window_ != nullptr) glfwSwapBuffers(window_);
}

}  // namespace postfx::demo::glhost
