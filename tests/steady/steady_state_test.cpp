// Steady state: after the first frames, Chain::apply allocates nothing on the
// C++ heap (operator new is counted for the whole process: postfx, the
// backends, the standard library). Driver-internal malloc (Mesa is C) is not
// counted. Own binary, because it replaces the global operator new.
//
// Vulkan runs without the validation layer here: the layer allocates per call
// by design, which would hide what postfx does. And lavapipe builds LLVM
// modules (C++) while it executes a submission, every frame (~24 allocations
// per pass, seen in a backtrace: LLVMModuleCreateWithNameInContext under
// vkQueueSubmit); that is the driver's execution, not postfx, so counting
// pauses inside the device's submit(). Recording (every draw) is counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "postfx/chain.hpp"
#include "postfx/gl/gl_device.hpp"
#include "postfx/support/osmesa_context.hpp"
#include "postfx/support/test_images.hpp"
#include "postfx/vulkan/vulkan_device.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<size_t> allocations{0};
// Only the thread that calls apply() is counted: lavapipe runs submitted work
// on its own worker threads (and builds LLVM modules there, seen in a
// backtrace: LLVMModuleCreateWithNameInContext under start_thread), which
// the download a repeated pass's change detector does waits for.
thread_local bool countedThread = false;
}  // namespace

void* operator new(std::size_t n) {
  if (countedThread && counting.load(std::memory_order_relaxed)) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    if (std::getenv("POSTFX_TRAP_ALLOCATION")) std::abort();  // debugging aid: break here
  }
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace postfx {
namespace {

// Forwards to the real device; stops counting while the driver executes.
class ExecutionUncounted final : public Device {
 public:
  explicit ExecutionUncounted(Device& inner) : inner_(inner) {}
  const DeviceInfo& info() const override { return inner_.info(); }
  Result<TextureHandle> createTexture(const TextureDesc& d) override { return inner_.createTexture(d); }
  void destroyTexture(TextureHandle t) override { inner_.destroyTexture(t); }
  Result<TextureDesc> describe(TextureHandle t) const override { return inner_.describe(t); }
  Status upload(TextureHandle t, std::span<const uint8_t> b) override { return inner_.upload(t, b); }
  Status download(TextureHandle t, std::span<uint8_t> b) override { return inner_.download(t, b); }
  Result<PipelineHandle> createPipeline(const PipelineDesc& d) override { return inner_.createPipeline(d); }
  void destroyPipeline(PipelineHandle p) override { inner_.destroyPipeline(p); }
  Status draw(const PassDesc& p) override { return inner_.draw(p); }
  bool readsBackWithinFrame() const override { return inner_.readsBackWithinFrame(); }
  Status submit() override {
    const bool was = counting.exchange(false);
    Status s = inner_.submit();
    counting = was;
    return s;
  }

 private:
  Device& inner_;
};

// The chain every case runs: five effects with fusion (lut with its
// file-backed table among the fused ones), culling and pooled targets, then
// canny (a repeated pass whose change detector reads a 1×1
// count back every 8 runs).
size_t allocationsDuring(Device& real, Registry& registry) {
  ExecutionUncounted device(real);
  Chain chain(device, registry);
  for (const char* name : {"sepia", "monochrome", "lut", "gaussian_blur"}) EXPECT_TRUE(chain.insert(name).ok()) << name;
  EXPECT_TRUE(chain.insert(std::string(POSTFX_TEST_EFFECTS_DIR) + "/half_box.pfx").ok());
  EXPECT_TRUE(chain.insert("canny").ok());
  const Image in = encode(support::photoLike(64, 48), Format::RGBA8_UNORM);
  auto tex = device.createTexture({in.width, in.height, in.format});
  EXPECT_TRUE(tex.ok() && device.upload(*tex, in.bytes).ok());
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(chain.apply({*tex, i * 0.016, 0.016}).ok());  // warm-up
  allocations = 0;
  countedThread = true;
  counting = true;
  for (int i = 0; i < 5; ++i) {
    auto out = chain.apply({*tex, 0.1 + i * 0.016, 0.016});
    if (!out) {
      counting = false;
      ADD_FAILURE() << out.error().describe();
    }
  }
  counting = false;
  EXPECT_EQ(chain.lastIterations().size(), 1u);
  if (!chain.lastIterations().empty())
    std::cout << "  canny.hysteresis: " << chain.lastIterations()[0].iterations << " runs per frame\n";
  device.destroyTexture(*tex);
  return allocations;
}

TEST(SteadyState, VulkanApplyAllocatesNothing) {
  Registry registry = Registry::withBuiltins();
  vulkan::HeadlessOptions options;
  options.validation = false;
  auto device = vulkan::createHeadlessDevice(options);
  ASSERT_TRUE(device.ok()) << device.error().describe();
  const size_t n = allocationsDuring(**device, registry);
  std::cout << "  vulkan: " << n << " allocations in 5 steady-state frames\n";
  EXPECT_EQ(n, 0u);
}

void glCase(gl::ShaderPath path, const char* name) {
  Registry registry = Registry::withBuiltins();
  auto context = support::OsmesaContext::create();
  ASSERT_TRUE(context.ok()) << context.error().describe();
  gl::DeviceOptions options;
  options.getProcAddress = support::OsmesaContext::procAddress();
  options.shaderPath = path;
  auto device = gl::createDevice(options);
  ASSERT_TRUE(device.ok()) << device.error().describe();
  const size_t n = allocationsDuring(**device, registry);
  std::cout << "  " << name << ": " << n << " allocations in 5 steady-state frames\n";
  EXPECT_EQ(n, 0u);
  device->reset();
}

TEST(SteadyState, GlSpirvApplyAllocatesNothing) { glCase(gl::ShaderPath::Spirv, "gl-spirv"); }
TEST(SteadyState, GlGlslApplyAllocatesNothing) { glCase(gl::ShaderPath::Glsl, "gl-glsl"); }

}  // namespace
}  // namespace postfx
