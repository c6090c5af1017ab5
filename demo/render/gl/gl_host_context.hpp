// The GL context the demo's GL host renders on: either a headless OSMesa 4.5
// core context (postfx::support::OsmesaContext) or the context of the GLFW window
// the application created (it must be a 4.5 core context; the window should
// be sRGB-capable so presenting encodes linear output, see gl_backend.cpp).
//
// Threading: create() makes the context current on the calling thread; every
// later call of the backend, destruction included, must be made on a thread
// where it is current (makeCurrent() restores that).
#pragma once

#include <memory>

#include "postfx/error.hpp"
#include "postfx/gl/gl_device.hpp"
#include "postfx/support/osmesa_context.hpp"

struct GLFWwindow;

namespace postfx::demo::glhost {

class HostContext {
 public:
  // window == nullptr: headless (OSMesa).
  static Result<std::unique_ptr<HostContext>> create(GLFWwindow* window);
  ~HostContext();
  HostContext(const HostContext&) = delete;
  HostContext& operator=(const HostContext&) = delete;

  void makeCurrent();
  postfx::gl::GetProcAddress procAddress() const;
  bool windowed() const { return window_ != nullptr; }
  GLFWwindow* window() const { return window_; }
  // The window's framebuffer size in pixels (0x0 headless).
  void framebufferSize(int& width, int& height) const;
  // glfwSwapBuffers (nothing headless).
  void swapBuffers();

 private:
  HostContext() = default;
  std::unique_ptr<postfx::support::OsmesaContext> osmesa_;
  GLFWwindow* window_ = nullptr;
};

}  // namespace postfx::demo::glhost
