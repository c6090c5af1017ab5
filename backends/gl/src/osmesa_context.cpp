// The headless OSMesa context. Only this file sees GL/osmesa.h.
#include "postfx/gl/gl_device.hpp"

#include <GL/osmesa.h>

namespace postfx::gl {
namespace {

constexpr GLsizei kBufferSize = 4;  // the default framebuffer is never drawn to

void* osmesaProcAddress(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

}  // namespace

Result<std::unique_ptr<OsmesaContext>> OsmesaContext::create() {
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

GetProcAddress OsmesaContext::procAddress() { return &osmesaProcAddress; }

}  // namespace postfx::gl
