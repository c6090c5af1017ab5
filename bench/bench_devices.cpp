#include "bench_devices.hpp"

#include <map>
#include <memory>

#if POSTFX_HAVE_GL
#include "postfx/gl/gl_device.hpp"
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

#if POSTFX_HAVE_GL
class GlBackend final : public Backend {
 public:
  GlBackend(std::string name, std::unique_ptr<gl::OsmesaContext> c, std::unique_ptr<gl::GlDevice> d)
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
  std::unique_ptr<gl::OsmesaContext> context_;
  std::unique_ptr<gl::GlDevice> device_;
};
#endif

Result<std::unique_ptr<Backend>> create(const std::string& name) {
#if POSTFX_HAVE_VULKAN
  if (name == "vulkan") {
    vulkan::HeadlessOptions options;
    options.validation = false;  // a benchmark measures postfx, not the layer
    auto d = vulkan::createHeadlessDevice(options);
    if (!d) return d.error();
    return std::unique_ptr<Backend>(new VulkanBackend(std::move(*d)));
  }
#endif
#if POSTFX_HAVE_GL
  if (name == "gl-spirv" || name == "gl-glsl") {
    auto context = gl::OsmesaContext::create();
    if (!context) return context.error();
    gl::DeviceOptions options;
    options.getProcAddress = gl::OsmesaContext::procAddress();
    options.shaderPath = name == "gl-spirv" ? gl::ShaderPath::Spirv : gl::ShaderPath::Glsl;
    auto d = gl::createDevice(options);
    if (!d) return d.error();
    return std::unique_ptr<Backend>(new GlBackend(name, std::move(*context), std::move(*d)));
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
