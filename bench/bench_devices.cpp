#include "bench_devices.hpp"

#include <cstdlib>
#include <map>
#include <memory>
#include <string>

#if POSTFX_BENCH_HAVE_EGL
#include "bench_egl.hpp"
#include "postfx/gl/gl_device.hpp"
#endif
#include "postfx/vulkan/vulkan_device.hpp"

namespace postfx::bench {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? std::string() : std::string(v);
}

// A Vulkan device chosen by name (POSTFX_BENCH_VULKAN_DEVICE, tools/bench_gpu.sh).
class NamedVulkan final : public Backend {
 public:
  explicit NamedVulkan(std::unique_ptr<vulkan::VulkanDevice> d) : Backend("vulkan"), device_(std::move(d)) {}
  Device& device() override { return *device_; }
  std::vector<std::string> debugMessages() const override { return {}; }

 private:
  std::unique_ptr<vulkan::VulkanDevice> device_;
};

#if POSTFX_BENCH_HAVE_EGL
// GL on an EGL device context (POSTFX_BENCH_GL=egl: a real GPU's driver with
// no window system; the default is the headless module's OSMesa).
class EglGl final : public Backend {
 public:
  EglGl(std::string name, std::unique_ptr<EglContext> c, std::unique_ptr<gl::GlDevice> d)
      : Backend(std::move(name)), context_(std::move(c)), device_(std::move(d)) {}
  ~EglGl() override {
    context_->makeCurrent();
    device_.reset();
  }
  Device& device() override {
    context_->makeCurrent();
    return *device_;
  }
  std::vector<std::string> debugMessages() const override { return {}; }

 private:
  std::unique_ptr<EglContext> context_;
  std::unique_ptr<gl::GlDevice> device_;
};
#endif

Result<std::unique_ptr<Backend>> create(const std::string& name) {
  const std::string glKind = env("POSTFX_BENCH_GL");
  if (name.rfind("gl-", 0) == 0 && glKind == "egl") {
#if POSTFX_BENCH_HAVE_EGL
    auto c = EglContext::create(env("POSTFX_BENCH_EGL_DEVICE"));
    if (!c) return c.error();
    gl::DeviceOptions options;
    options.getProcAddress = EglContext::procAddress();
    options.shaderPath = name == "gl-spirv" ? gl::ShaderPath::Spirv : gl::ShaderPath::Glsl;
    auto d = gl::createDevice(options);
    if (!d) return d.error();
    return std::unique_ptr<Backend>(new EglGl(name, std::move(*c), std::move(*d)));
#else
    return makeError(ErrorCode::Unsupported, "POSTFX_BENCH_GL=egl, but postfx_bench was built without EGL (libegl-dev)");
#endif
  }
  if (!glKind.empty() && glKind != "egl" && glKind != "osmesa")
    return makeError(ErrorCode::InvalidArgument, "POSTFX_BENCH_GL='" + glKind + "': expected osmesa or egl");
  if (name == "vulkan" && !env("POSTFX_BENCH_VULKAN_DEVICE").empty()) {
    vulkan::HeadlessOptions options;
    options.validation = false;
    options.deviceNameSubstring = env("POSTFX_BENCH_VULKAN_DEVICE");
    auto d = vulkan::createHeadlessDevice(options);
    if (!d) return d.error();
    return std::unique_ptr<Backend>(new NamedVulkan(std::move(*d)));
  }
  headless::Options options;
  options.validation = false;  // a benchmark measures postfx, not the layer
  options.program = "postfx_bench";
  return headless::create(name, options);
}

std::map<std::string, std::unique_ptr<Backend>>& backends() {
  static std::map<std::string, std::unique_ptr<Backend>> all;
  return all;
}

}  // namespace

std::vector<std::string> backendNames() { return headless::backendNames(); }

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
