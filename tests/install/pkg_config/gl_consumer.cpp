// A host of the installed postfx, built with only
// `pkg-config --cflags --libs postfx-gl osmesa` (build_and_run.sh): it makes
// its own headless OpenGL 4.5 core context with OSMesa, hands its loader to
// postfx::gl::createDevice (KHR_debug captured: any message fails), runs the
// built-in monochrome on an 8x8 image on both shader paths and checks the
// pixels. Exit 0 only if all holds.
#include <GL/osmesa.h>

#include <cstdio>
#include <string>
#include <vector>

#include "../monochrome_check.hpp"
#include "postfx/chain.hpp"
#include "postfx/gl/gl_device.hpp"
#include "postfx/registry.hpp"

namespace {

int fail(const std::string& what) {
  std::fprintf(stderr, "gl consumer: %s\n", what.c_str());
  return 1;
}

void* procAddress(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

// Runs monochrome on the current context; "" or what failed.
std::string run(postfx::gl::ShaderPath path, const std::vector<uint8_t>& in, std::vector<uint8_t>& out) {
  postfx::gl::DeviceOptions options;
  options.getProcAddress = &procAddress;
  options.shaderPath = path;
  options.captureDebugOutput = true;
  auto device = postfx::gl::createDevice(options);
  if (!device) return device.error().describe();
  postfx::Registry registry = postfx::Registry::withBuiltins();
  postfx::Chain chain(**device, registry);
  auto effect = chain.insert("monochrome");
  if (!effect) return effect.error().describe();
  auto input = (*device)->createTexture({consumer::kSize, consumer::kSize, postfx::Format::RGBA8_UNORM});
  if (!input) return input.error().describe();
  if (auto s = (*device)->upload(*input, in); !s) return s.error().describe();
  postfx::FrameInputs frame;
  frame.color = *input;
  auto output = chain.apply(frame);
  if (!output) return output.error().describe();
  if (auto s = (*device)->download(*output, out); !s) return s.error().describe();
  for (const std::string& m : (*device)->debugMessages()) std::fprintf(stderr, "gl consumer: KHR_debug: %s\n", m.c_str());
  if (!(*device)->debugMessages().empty()) return "KHR_debug reported messages";
  return "";
}

}  // namespace

int main() {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                         OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context) return fail("OSMesaCreateContextAttribs(4.5 core) failed");
  std::vector<unsigned char> framebuffer(4 * 4 * 4);  // never drawn to: postfx renders into its own textures
  if (!OSMesaMakeCurrent(context, framebuffer.data(), GL_UNSIGNED_BYTE, 4, 4)) return fail("OSMesaMakeCurrent failed");

  const std::vector<uint8_t> in = consumer::inputImage();
  bool ok = true;
  for (auto [path, name] : {std::pair{postfx::gl::ShaderPath::Spirv, "gl consumer (spirv)"},
                            std::pair{postfx::gl::ShaderPath::Glsl, "gl consumer (glsl)"}}) {
    std::vector<uint8_t> out(in.size());
    if (std::string e = run(path, in, out); !e.empty()) {
      std::fprintf(stderr, "%s: %s\n", name, e.c_str());
      ok = false;
    } else {
      ok = consumer::checkMonochrome(name, in, out) && ok;
    }
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context);
  return ok ? 0 : 1;
}
