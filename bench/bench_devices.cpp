#include "bench_devices.hpp"

#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#if POSTFX_HAVE_GL
#include "postfx/gl/gl_device.hpp"
#endif
#if POSTFX_BENCH_HAVE_EGL
#include "bench_egl.hpp"
#endif
#if POSTFX_HAVE_VULKAN
#include "postfx/vulkan/vulkan_device.hpp"
#endif

namespace postfx::bench {
namespace {

#if POSTFX_HAVE_VULKAN
class VulkanBackend final : public Backend {
 public:
  explicit VulkanBackend(std::unique_ptr<vulkan::VulkanDevice> d) : Backend("vulkan"), device_(std::move(d)) {}
  Device& device() override { return *device_; }

 private:
  std::unique_ptr<vulkan::VulkanDevice> device_;
};
#endif

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? std::string() : std::string(v);
}

#if POSTFX_HAVE_GL
// The GL context a backend keeps current: OSMesa (the default, Mesa's
// software rasteriser) or, with POSTFX_BENCH_GL=egl, an EGL device context
// (a real GPU: tools/bench_gpu.sh).
class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void makeCurrent() = 0;
};
class OsmesaGl final : public GlContext {
 public:
  explicit OsmesaGl(std::unique_ptr<gl::OsmesaContext> c) : c_(std::move(c)) {}
  void makeCurrent() override { c_->makeCurrent(); }

 private:
  std::unique_ptr<gl::OsmesaContext> c_;
};
#if POSTFX_BENCH_HAVE_EGL
class EglGl final : public GlContext {
 public:
  explicit EglGl(std::unique_ptr<EglContext> c) : c_(std::move(c)) {}
  void makeCurrent() override { c_->makeCurrent(); }

 private:
  std::unique_ptr<EglContext> c_;
};
#endif

Result<std::pair<std::unique_ptr<GlContext>, gl::GetProcAddress>> createGlContext() {
  const std::string kind = env("POSTFX_BENCH_GL");
  if (kind == "egl") {
#if POSTFX_BENCH_HAVE_EGL
    auto c = EglContext::create(env("POSTFX_BENCH_EGL_DEVICE"));
    if (!c) return c.error();
    return std::pair{std::unique_ptr<GlContext>(new EglGl(std::move(*c))), EglContext::procAddress()};
#else
    return makeError(ErrorCode::Unsupported, "POSTFX_BENCH_GL=egl, but postfx_bench was built without EGL (libegl-dev)");
#endif
  }
  if (!kind.empty() && kind != "osmesa")
    return makeError(ErrorCode::InvalidArgument, "POSTFX_BENCH_GL='" + kind + "': expected osmesa or egl");
  auto c = gl::OsmesaContext::create();
  if (!c) return c.error();
  return std::pair{std::unique_ptr<GlContext>(new OsmesaGl(std::move(*c))), gl::OsmesaContext::procAddress()};
}

class GlBackend final : public Backend {
 public:
  GlBackend(std::string name, std::unique_ptr<GlContext> c, std::unique_ptr<gl::GlDevice> d)
      : Backend(std::move(name)), context_(std::move(c)), device_(std::move(d)) {}
  ~GlBackend() override {
    context_->makeCurrent();
    device_.reset();
  }
  Device& device() override {
    context_->makeCurrent();
    return *device_;
  }

 private:
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<gl::GlDevice> device_;
};
#endif

Result<std::unique_ptr<Backend>> create(const std::string& name) {
#if POSTFX_HAVE_VULKAN
  if (name == "vulkan") {
    vulkan::HeadlessOptions options;
    options.validation = false;  // a benchmark measures postfx, not the layer
    options.deviceNameSubstring = env("POSTFX_BENCH_VULKAN_DEVICE");  // else the highest-ranked type (discrete first)
    auto d = vulkan::createHeadlessDevice(options);
    if (!d) return d.error();
    return std::unique_ptr<Backend>(new VulkanBackend(std::move(*d)));
  }
#endif
#if POSTFX_HAVE_GL
  if (name == "gl-spirv" || name == "gl-glsl") {
    auto context = createGlContext();
    if (!context) return context.error();
    gl::DeviceOptions options;
    options.getProcAddress = context->second;
    options.shaderPath = name == "gl-spirv" ? gl::ShaderPath::Spirv : gl::ShaderPath::Glsl;
    auto d = gl::createDevice(options);
    if (!d) return d.error();
    return std::unique_ptr<Backend>(new GlBackend(name, std::move(context->first), std::move(*d)));
  }
#endif
  return makeError(ErrorCode::Unsupported, "backend '" + name + "' is not built into this postfx_bench");
}

std::map<std::string, std::unique_ptr<Backend>>& backends() {
  static std::map<std::string, std::unique_ptr<Backend>> all;
  return all;
}

}  // namespace

std::vector<std::string> backendNames() {
  std::vector<std::string> names;
#if POSTFX_HAVE_VULKAN
  names.push_back("vulkan");
#endif
#if POSTFX_HAVE_GL
  names.push_back("gl-spirv");
  names.push_back("gl-glsl");
#endif
  return names;
}

Result<Backend*> backend(const std::string& name) {
  auto& slot = backends()[name];
  if (!slot) {
    auto created = create(name);
    if (!created) {
      backends().erase(name);
      return created.error();
    }
    slot = std::move(*created);
  }
  return slot.get();
}

void releaseBackends() { backends().clear(); }

}  // namespace postfx::bench
