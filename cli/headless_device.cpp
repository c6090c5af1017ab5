#include "headless_device.hpp"

#if POSTFX_HAVE_GL
#include "postfx/gl/gl_device.hpp"
#endif
#if POSTFX_HAVE_VULKAN
#include "postfx/vulkan/vulkan_device.hpp"
#endif

namespace postfx::cli {
namespace {

#if POSTFX_HAVE_VULKAN
class VulkanHeadless final : public HeadlessDevice {
 public:
  explicit VulkanHeadless(std::unique_ptr<vulkan::VulkanDevice> d) : device_(std::move(d)) {}
  Device& device() override { return *device_; }

 private:
  std::unique_ptr<vulkan::VulkanDevice> device_;
};
#endif

#if POSTFX_HAVE_GL
class GlHeadless final : public HeadlessDevice {
 public:
  GlHeadless(std::unique_ptr<gl::OsmesaContext> c, std::unique_ptr<gl::GlDevice> d)
      : context_(std::move(c)), device_(std::move(d)) {}
  ~GlHeadless() override { device_.reset(); }
  Device& device() override { return *device_; }

 private:
  std::unique_ptr<gl::OsmesaContext> context_;
  std::unique_ptr<gl::GlDevice> device_;
};
#endif

}  // namespace

Result<std::unique_ptr<HeadlessDevice>> createHeadless(const std::string& backend) {
#if POSTFX_HAVE_VULKAN
  if (backend == "vulkan") {
    vulkan::HeadlessOptions options;
    options.validation = false;
    auto d = vulkan::createHeadlessDevice(options);
    if (!d) return d.error();
    return std::unique_ptr<HeadlessDevice>(new VulkanHeadless(std::move(*d)));
  }
#endif
#if POSTFX_HAVE_GL
  if (backend == "gl") {
    auto context = gl::OsmesaContext::create();
    if (!context) return context.error();
    gl::DeviceOptions options;
    options.getProcAddress = gl::OsmesaContext::procAddress();
    auto d = gl::createDevice(options);
    if (!d) return d.error();
    return std::unique_ptr<HeadlessDevice>(new GlHeadless(std::move(*context), std::move(*d)));
  }
#endif
  return makeError(ErrorCode::Unsupported, "backend '" + backend + "' is not built into this postfx");
}

}  // namespace postfx::cli
