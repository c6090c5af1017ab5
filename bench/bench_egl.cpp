#include "bench_egl.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace postfx::bench {
namespace {

void* procAddressOf(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

template <typename F>
F eglFunction(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

Error eglError(const std::string& what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", unsigned(eglGetError()));
  return Error{ErrorCode::Unsupported, "EGL: " + what + " failed (error " + code + ")", {}};
}

}  // namespace

Result<std::unique_ptr<EglContext>> EglContext::create(const std::string& choice) {
  auto queryDevices = eglFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto queryDeviceString = eglFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  auto platformDisplay = eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!queryDevices || !queryDeviceString || !platformDisplay)
    return makeError(ErrorCode::Unsupported, "EGL: no EGL_EXT_device_enumeration / EGL_EXT_platform_device");
  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count) || count <= 0) return eglError("eglQueryDevicesEXT");
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count), EGL_NO_DEVICE_EXT);
  if (!queryDevices(count, devices.data(), &count)) return eglError("eglQueryDevicesEXT");
  EGLDeviceEXT chosen = EGL_NO_DEVICE_EXT;
  std::string seen, chosenName;
  for (EGLint i = 0; i < count; ++i) {
    const char* ext = queryDeviceString(devices[size_t(i)], EGL_EXTENSIONS);
    const char* file = queryDeviceString(devices[size_t(i)], EGL_DRM_DEVICE_FILE_EXT);
    const bool software = ext != nullptr && std::strstr(ext, "EGL_MESA_device_software") != nullptr;
    const std::string name = software ? "software (Mesa)" : file ? file : "device " + std::to_string(i);
    seen += (seen.empty() ? "" : ", ") + name;
    if (chosen != EGL_NO_DEVICE_EXT) continue;
    const bool wanted = choice == "software" ? software
                        : choice.empty()    ? !software
                                            : (file != nullptr && std::strstr(file, choice.c_str()) != nullptr);
    if (wanted) chosen = devices[size_t(i)], chosenName = name;
  }
  if (chosen == EGL_NO_DEVICE_EXT)
    return makeError(ErrorCode::Unsupported,
                     "EGL: no " + (choice.empty() ? std::string("hardware") : "'" + choice + "'") +
                         " device; devices found: " + (seen.empty() ? std::string("none") : seen));
  std::unique_ptr<EglContext> c(new EglContext());
  c->description_ = "EGL " + chosenName;
  EGLDisplay display = platformDisplay(EGL_PLATFORM_DEVICE_EXT, chosen, nullptr);
  if (display == EGL_NO_DISPLAY) return eglError("eglGetPlatformDisplayEXT");
  c->display_ = display;
  if (!eglInitialize(display, nullptr, nullptr)) return eglError("eglInitialize");
  if (!eglBindAPI(EGL_OPENGL_API)) return eglError("eglBindAPI(EGL_OPENGL_API)");
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  const bool pbuffer = eglChooseConfig(display, configAttribs, &config, 1, &configs) && configs > 0;
  if (!pbuffer) {
    const EGLint any[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    if (!eglChooseConfig(display, any, &config, 1, &configs) || configs == 0) return eglError("eglChooseConfig");
  }
  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
  if (context == EGL_NO_CONTEXT) return eglError("eglCreateContext (OpenGL 4.5 core)");
  c->context_ = context;
  if (pbuffer) {
    const EGLint surfaceAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    EGLSurface surface = eglCreatePbufferSurface(display, config, surfaceAttribs);
    if (surface != EGL_NO_SURFACE) c->surface_ = surface;
  }
  if (!eglMakeCurrent(display, c->surface_, c->surface_, context)) return eglError("eglMakeCurrent");
  return c;
}

EglContext::~EglContext() {
  if (display_ == nullptr) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface_ != nullptr) eglDestroySurface(display_, surface_);
  if (context_ != nullptr) eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

void EglContext::makeCurrent() { eglMakeCurrent(display_, surface_, surface_, context_); }

gl::GetProcAddress EglContext::procAddress() { return &procAddressOf; }

}  // namespace postfx::bench
