#include "postfx/support/headless.hpp"

#if POSTFX_HAVE_GL
#include "postfx/gl/gl_device.hpp"
#include "postfx/support/osmesa_context.hpp"
#endif
#if POSTFX_HAVE_VULKAN
#include "postfx/vulkan/vulkan_device.hpp"
#endif

namespace postfx::headless {
namespace {

// The error, its message prefixed with the backend's name.
Error named(std::string_view name, Error e) {
  e.message = "backend '" + std::string(name) + "': " + e.message;
  return e;
}

#if POSTFX_HAVE_VULKAN
class VulkanHeadless final : public HeadlessDevice {
 public:
  VulkanHeadless(std::string name, std::unique_ptr<vulkan::VulkanDevice> d)
      : HeadlessDevice(std::move(name)), device_(std::move(d)) {}
  Device& device() override { return *device_; }
  std::vector<std::string> debugMessages() const override { return device_->debugMessages(); }

 private:
  std::unique_ptr<vulkan::VulkanDevice> device_;
};

Result<std::unique_ptr<HeadlessDevice>> createVulkan(std::string_view name, const Options& options) {
  vulkan::HeadlessOptions vk;
  vk.validation = options.validation;
  auto d = vulkan::createHeadlessDevice(vk);
  if (!d) return named(name, d.error());
  return std::unique_ptr<HeadlessDevice>(new VulkanHeadless(std::string(name), std::move(*d)));
}
#endif

#if POSTFX_HAVE_GL
class GlHeadless final : public HeadlessDevice {
 public:
  GlHeadless(std::string name, std::unique_ptr<support::OsmesaContext> c, std::unique_ptr<gl::GlDevice> d)
      : HeadlessDevice(std::move(name)), context_(std::move(c)), device_(std::move(d)) {}
  // The device goes first, with its context current; then the context.
  ~GlHeadless() override {
    context_->makeCurrent();
    device_.reset();
  }
  Device& device() override {
    context_->makeCurrent();
    return *device_;
  }
  std::vector<std::string> debugMessages() const override { return device_->debugMessages(); }

 private:
  std::unique_ptr<support::OsmesaContext> context_;
  std::unique_ptr<gl::GlDevice> device_;
};

Result<std::unique_ptr<HeadlessDevice>> createGl(std::string_view name, gl::ShaderPath path,
                                                 const Options& options) {
  auto context = support::OsmesaContext::create();
  if (!context) return named(name, context.error());
  gl::DeviceOptions gl;
  gl.getProcAddress = support::OsmesaContext::procAddress();
  gl.shaderPath = path;
  gl.captureDebugOutput = options.validation;
  auto d = gl::createDevice(gl);
  if (!d) return named(name, d.error());
  return std::unique_ptr<HeadlessDevice>(new GlHeadless(std::string(name), std::move(*context), std::move(*d)));
}
#endif

}  // namespace

const std::vector<std::string>& backendNames() {
  static const std::vector<std::string> names = {
#if POSTFX_HAVE_VULKAN
      "vulkan",
#endif
#if POSTFX_HAVE_GL
      "gl-spirv", "gl-glsl",
#endif
  };
  return names;
}

std::string identifier(std::string_view name) {
  std::string id;
  for (char c : name)
    if (c != '-') id += c;
  return id;
}

Result<std::unique_ptr<HeadlessDevice>> create(std::string_view name, const Options& options) {
#if POSTFX_HAVE_VULKAN
  if (name == "vulkan") return createVulkan(name, options);
#endif
#if POSTFX_HAVE_GL
  if (name == "gl-spirv") return createGl(name, gl::ShaderPath::Spirv, options);
  if (name == "gl-glsl") return createGl(name, gl::ShaderPath::Glsl, options);
  if (name == "gl") return createGl(name, gl::ShaderPath::Auto, options);
#endif
  return makeError(ErrorCode::Unsupported,
                   "backend '" + std::string(name) + "' is not built into this " + options.program);
}

}  // namespace postfx::headless
