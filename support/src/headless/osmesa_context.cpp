// The headless OSMesa context. Only this file sees GL/osmesa.h.
#include "postfx/support/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <cstdlib>
#include <string>

namespace postfx::support {
namespace {

constexpr GLsizei kBufferSize = 4;  // the default framebuffer is never drawn to

void* osmesaProcAddress(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

// Mesa's OSMesa picks its gallium driver by GALLIUM_DRIVER (unset or empty:
// the first it has, llvmpipe). When the variable names a driver that yields no
// screen (unknown, not built in, or one that needs hardware: zink, d3d12),
// Mesa 22.3's OSMesaCreateContextAttribs dereferences the null screen and the
// process dies. The drivers below create a screen from OSMesa's software
// winsys; softpipe lacks GL 4.5 and is then refused cleanly by Mesa itself.
Status checkGalliumDriver() {
  const char* driver = std::getenv("GALLIUM_DRIVER");
  if (driver == nullptr || *driver == '\0') return okStatus();
  const std::string name = driver;
  if (name == "llvmpipe" || name == "softpipe") return okStatus();
  return makeError(ErrorCode::Unsupported,
                   "OsmesaContext: GALLIUM_DRIVER='" + name +
                       "' names no driver OSMesa can render with (it has llvmpipe, and softpipe without GL 4.5); "
                       "unset GALLIUM_DRIVER or set it to llvmpipe");
}

}  // namespace

Result<std::unique_ptr<OsmesaContext>> OsmesaContext::create() {
  if (auto s = checkGalliumDriver(); !s) return s.error();
  // OSMesa's attribute list has no context-flags entry (a debug flag cannot
  // be requested); Mesa reports KHR_debug messages once DEBUG_OUTPUT is on.
  const int attribs[] = {OSMESA_FORMAT,                OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,            0,
                         OSMESA_STENCIL_BITS,          0,
                         OSMESA_ACCUM_BITS,            0,
                         OSMESA_PROFILE,               OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4,
                         OSMESA_CONTEXT_MINOR_VERSION, 5,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx == nullptr) {
    return makeError(ErrorCode::Unsupported,
                     "OsmesaContext: OSMesaCreateContextAttribs(4.5 core) failed");
  }
  std::unique_ptr<OsmesaContext> context(new OsmesaContext());
  context->context_ = ctx;
  context->buffer_.assign(static_cast<size_t>(kBufferSize) * kBufferSize, 0u);
  if (OSMesaMakeCurrent(ctx, context->buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize) !=
      GL_TRUE) {
    return makeError(ErrorCode::BackendError, "OsmesaContext: OSMesaMakeCurrent failed");
  }
  return context;
}

OsmesaContext::~OsmesaContext() {
  auto ctx = static_cast<OSMesaContext>(context_);
  if (ctx == nullptr) return;
  if (OSMesaGetCurrentContext() == ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

void OsmesaContext::makeCurrent() {
  OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize,
                    kBufferSize);
}

gl::GetProcAddress OsmesaContext::procAddress() { return &osmesaProcAddress; }

}  // namespace postfx::support
