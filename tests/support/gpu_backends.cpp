#include "support/gpu_backends.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <map>

#include "postfx/gl/gl_device.hpp"
#include "postfx/vulkan/vulkan_device.hpp"

namespace postfx::testing {
namespace {

class VulkanBackend final : public TestBackend {
 public:
  explicit VulkanBackend(std::unique_ptr<vulkan::VulkanDevice> d) : device_(std::move(d)) {}
  Device& device() override { return *device_; }
  std::vector<std::string> debugMessages() const override { return device_->debugMessages(); }

 private:
  std::unique_ptr<vulkan::VulkanDevice> device_;
};

class GlBackend final : public TestBackend {
 public:
  GlBackend(std::unique_ptr<gl::OsmesaContext> c, std::unique_ptr<gl::GlDevice> d)
      : context_(std::move(c)), device_(std::move(d)) {}
  ~GlBackend() override {
    context_->makeCurrent();
    device_.reset();
  }
  Device& device() override {
    context_->makeCurrent();
    return *device_;
  }
  std::vector<std::string> debugMessages() const override { return device_->debugMessages(); }

 private:
  std::unique_ptr<gl::OsmesaContext> context_;
  std::unique_ptr<gl::GlDevice> device_;
};

}  // namespace

std::unique_ptr<TestBackend> createTestBackend(const std::string& name, std::string& error) {
  if (name == "vulkan") {
    vulkan::HeadlessOptions options;
    options.validation = true;
    auto d = vulkan::createHeadlessDevice(options);
    if (!d) {
      error = d.error().describe();
      return nullptr;
    }
    return std::make_unique<VulkanBackend>(std::move(*d));
  }
  if (name == "glspirv" || name == "glglsl") {
    auto context = gl::OsmesaContext::create();
    if (!context) {
      error = context.error().describe();
      return nullptr;
    }
    gl::DeviceOptions options;
    options.getProcAddress = gl::OsmesaContext::procAddress();
    options.shaderPath = name == "glspirv" ? gl::ShaderPath::Spirv : gl::ShaderPath::Glsl;
    options.captureDebugOutput = true;
    auto d = gl::createDevice(options);
    if (!d) {
      error = d.error().describe();
      return nullptr;
    }
    return std::make_unique<GlBackend>(std::move(*context), std::move(*d));
  }
  error = "unknown backend '" + name + "'";
  return nullptr;
}

namespace {

std::map<std::string, std::unique_ptr<TestBackend>>& sharedBackends() {
  static std::map<std::string, std::unique_ptr<TestBackend>> backends;
  return backends;
}

// Releases the shared backends when the tests end, before exit handlers run:
// Mesa tears its own state down at exit, after which OSMesa calls crash.
class ReleaseBackends final : public ::testing::Environment {
 public:
  void TearDown() override { sharedBackends().clear(); }
};
[[maybe_unused]] ::testing::Environment* const kReleaseBackends =
    ::testing::AddGlobalTestEnvironment(new ReleaseBackends);

}  // namespace

TestBackend& sharedBackend(const std::string& name) {
  auto& slot = sharedBackends()[name];
  if (!slot) {
    std::string error;
    slot = createTestBackend(name, error);
    if (!slot) {
      ADD_FAILURE() << "cannot create backend " << name << ": " << error;
      std::abort();
    }
  }
  return *slot;
}

}  // namespace postfx::testing
