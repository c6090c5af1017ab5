// OSMesa's own leak, without any postfx code: create a GL 4.5 core context,
// make it current on a caller-owned buffer, unbind it and destroy it, exactly
// as support/src/headless/osmesa_context.cpp does. Under LeakSanitizer this
// reports the blocks OSMesaMakeCurrent allocates and OSMesaDestroyContext
// never frees; tools/sanitizers/lsan.supp suppresses them (leak:libOSMesa)
// with this program as the evidence (tools/sanitize.sh runs it first).
#include <GL/osmesa.h>

#include <cstdio>
#include <vector>

int main() {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx == nullptr) return std::fprintf(stderr, "osmesa_leak_probe: no context\n"), 1;
  std::vector<unsigned> buffer(16 * 16);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) return 1;
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  std::printf("osmesa_leak_probe: context created, made current, destroyed\n");
  std::fflush(stdout);  // LeakSanitizer ends the process with _exit, which does not flush
  return 0;
}
