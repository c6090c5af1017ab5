// A headless OSMesa (Mesa llvmpipe) OpenGL 4.5 core-profile context, for
// tools, tests, the demo's headless mode and CI. Library postfx::gl_osmesa,
// the only part of the project that links libOSMesa: a host linking
// postfx::gl brings its own context and never links OSMesa.
//
// It renders into a small private buffer (postfx draws into its own FBOs; the
// default framebuffer is never used). OSMesa's attribute list has no
// context-flags entry, so the debug flag cannot be set; Mesa still reports
// KHR_debug messages once DEBUG_OUTPUT is enabled, which GlDevice does for
// DeviceOptions::captureDebugOutput.
//
// Threading: create() makes the context current on the calling thread; every
// GL call on it, a GlDevice's destruction included, must be made on a thread
// where it is current (makeCurrent() restores that).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "postfx/error.hpp"
#include "postfx/gl/gl_device.hpp"

namespace postfx::support {

class OsmesaContext {
 public:
  // Creates the context and makes it current on the calling thread. Fails
  // (Unsupported) without calling OSMesa when GALLIUM_DRIVER names a driver
  // OSMesa cannot create a screen with: Mesa 22's OSMesa then crashes inside
  // OSMesaCreateContextAttribs instead of returning null.
  static Result<std::unique_ptr<OsmesaContext>> create();
  // Releases it from the calling thread if current there, then destroys it.
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Make this context current on the calling thread. (Cannot fail once
  // create() succeeded: same context, same buffer.)
  void makeCurrent();
  // OSMesaGetProcAddress in the GetProcAddress shape (a plain function).
  static gl::GetProcAddress procAddress();

 private:
  OsmesaContext() = default;
  void* context_ = nullptr;        // the OSMesaContext, kept opaque here
  std::vector<uint32_t> buffer_;   // the 4x4 RGBA buffer OSMesaMakeCurrent needs
};

}  // namespace postfx::support
