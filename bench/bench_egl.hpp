// A headless OpenGL 4.5 core context on an EGL device (EGL_EXT_device_base +
// EGL_EXT_platform_device): how postfx_bench reaches a real GPU's GL driver
// with no window system (OSMesa, the tests' context, is Mesa's software
// rasteriser only). Used when POSTFX_BENCH_GL=egl (tools/bench_gpu.sh).
//
// Device choice: the first EGL device that is not Mesa's software device
// (EGL_MESA_device_software), unless POSTFX_BENCH_EGL_DEVICE says
// "software" (take it: how this is tested without a GPU) or names a
// substring of the device's DRM file (e.g. "renderD129"). No hardware
// device: an Unsupported error listing what was found.
#pragma once

#include <memory>
#include <string>

#include "postfx/error.hpp"
#include "postfx/gl/gl_device.hpp"

namespace postfx::bench {

class EglContext {
 public:
  // Creates the context (a 1×1 pbuffer, or no surface where the device has
  // no pbuffer configs) and makes it current on the calling thread.
  static Result<std::unique_ptr<EglContext>> create(const std::string& choice);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void makeCurrent();
  static gl::GetProcAddress procAddress();
  const std::string& deviceDescription() const { return description_; }

 private:
  EglContext() = default;
  void* display_ = nullptr;
  void* surface_ = nullptr;
  void* context_ = nullptr;
  std::string description_;
};

}  // namespace postfx::bench
