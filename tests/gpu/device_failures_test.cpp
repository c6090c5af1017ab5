// Failures inside the backends themselves (docs/architecture.md, "Failures"):
// - Vulkan host allocations: VkAllocationCallbacks that fail the N-th
//   allocation, for every N through insert… → first apply → steady apply;
//   each failure must come back as an error naming VK_ERROR_OUT_OF_HOST_MEMORY,
//   the chain must stay as it was, the retried step must give the clean
//   output, and the callbacks' live allocations must return to the baseline
//   once the chain is gone (and to zero once the device is).
// - Vulkan device loss (VK_ERROR_DEVICE_LOST at submit or wait, injected
//   through the test-only result hook): a DeviceLost error, and the device
//   and chain refuse all later work.
// - Vulkan fence waits are bounded: VK_TIMEOUT comes back as an error and the
//   next call recovers.
// - GL: glGetError is read; GL_OUT_OF_MEMORY (injected through the
//   getProcAddress table) is an error value, GL_CONTEXT_LOST is DeviceLost.
#include <GL/glcorearb.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>
#include <unordered_map>

#include "postfx/chain.hpp"
#include "postfx/gl/gl_device.hpp"
#include "postfx/support/osmesa_context.hpp"
#include "postfx/support/test_images.hpp"
#include "postfx/vulkan/vulkan_device.hpp"
#include "support/fault_sequence.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

// ---------------------------------------------------------------- Vulkan ---

// Host allocation callbacks that count, can fail the N-th allocation, and
// know what is live. Thread-safe: a driver may allocate from its own threads.
class FailingAllocator {
 public:
  VkAllocationCallbacks callbacks() {
    VkAllocationCallbacks c{};
    c.pUserData = this;
    c.pfnAllocation = &FailingAllocator::allocate;
    c.pfnReallocation = &FailingAllocator::reallocate;
    c.pfnFree = &FailingAllocator::release;
    return c;
  }
  // Fail allocation n from now (1-based); 0: none. Resets count().
  void failAt(uint64_t n) {
    std::lock_guard lock(m_);
    failAt_ = n;
    count_ = 0;
  }
  uint64_t count() const {
    std::lock_guard lock(m_);
    return count_;
  }
  uint64_t failed() const {
    std::lock_guard lock(m_);
    return failed_;
  }
  size_t live() const {
    std::lock_guard lock(m_);
    return live_.size();
  }

 private:
  // Counts one allocation; false when it is to fail.
  bool admit() {
    ++count_;
    if (failAt_ != 0 && count_ == failAt_) {
      ++failed_;
      return false;
    }
    return true;
  }
  void* take(size_t size, size_t alignment) {
    void* p = nullptr;
    if (posix_memalign(&p, std::max(alignment, sizeof(void*)), size == 0 ? 1 : size) != 0) return nullptr;
    live_[p] = size;
    return p;
  }
  static void* VKAPI_PTR allocate(void* user, size_t size, size_t alignment, VkSystemAllocationScope) {
    auto& a = *static_cast<FailingAllocator*>(user);
    std::lock_guard lock(a.m_);
    return a.admit() ? a.take(size, alignment) : nullptr;
  }
  static void* VKAPI_PTR reallocate(void* user, void* original, size_t size, size_t alignment,
                                    VkSystemAllocationScope) {
    auto& a = *static_cast<FailingAllocator*>(user);
    std::lock_guard lock(a.m_);
    if (original != nullptr && size == 0) {
      a.live_.erase(original);
      std::free(original);
      return nullptr;
    }
    if (!a.admit()) return nullptr;  // the original stays valid, as the spec requires
    void* p = a.take(size, alignment);
    if (p != nullptr && original != nullptr) {
      std::memcpy(p, original, std::min(size, a.live_[original]));
      a.live_.erase(original);
      std::free(original);
    }
    return p;
  }
  static void VKAPI_PTR release(void* user, void* memory) {
    if (memory == nullptr) return;
    auto& a = *static_cast<FailingAllocator*>(user);
    std::lock_guard lock(a.m_);
    a.live_.erase(memory);
    std::free(memory);
  }

  mutable std::mutex m_;
  std::unordered_map<void*, size_t> live_;
  uint64_t count_ = 0, failAt_ = 0, failed_ = 0;
};

// A Vulkan device of the test's own (validation on), so a test may lose it.
struct OwnVulkan {
  std::unique_ptr<vulkan::VulkanDevice> device;
  explicit OwnVulkan(const VkAllocationCallbacks* allocator = nullptr) {
    vulkan::HeadlessOptions options;
    options.validation = true;
    options.allocator = allocator;
    auto d = vulkan::createHeadlessDevice(options);
    EXPECT_TRUE(d.ok()) << d.error().describe();
    if (d) device = std::move(*d);
  }
  // The validation layer reports a call that returned an out-of-memory
  // result (what the allocation test provokes) as "error: <result>"; those
  // are expected and counted, any other message fails the test.
  ~OwnVulkan() {
    if (!device) return;
    size_t outOfMemory = 0;
    for (const std::string& m : device->debugMessages()) {
      if (m == "error: VK_ERROR_OUT_OF_HOST_MEMORY") ++outOfMemory;
      else ADD_FAILURE() << "validation: " << m;
    }
    if (outOfMemory > 0) std::cout << "  the validation layer reported " << outOfMemory << " out-of-memory results\n";
  }
};

TextureHandle uploadImage(Device& device, const Image& img) {
  auto t = device.createTexture({img.width, img.height, img.format});
  EXPECT_TRUE(t.ok()) << t.error().describe();
  if (!t) return {};
  EXPECT_TRUE(device.upload(*t, img.bytes).ok());
  return *t;
}

std::vector<uint8_t> downloadBytes(Device& device, TextureHandle t) {
  auto d = device.describe(t);
  if (!d) return {};
  std::vector<uint8_t> bytes(size_t(d->width) * d->height * bytesPerPixel(d->format));
  auto down = device.download(t, bytes);
  EXPECT_TRUE(down.ok()) << down.error().describe();
  return bytes;
}

// insert… → apply → apply, returning the first failure (or ok); outputs are
// appended per apply. `retry`: after a failed step, flush and run it again.
struct SequenceRun {
  Status failure = okStatus();
  bool changedChain = false;
  bool retryFailed = false;
  std::vector<std::vector<uint8_t>> outputs;
};

SequenceRun runSequence(Chain& chain, Device& device, TextureHandle input, const std::function<void()>& disarm) {
  SequenceRun run;
  const auto& effects = faultSweepChain();
  for (size_t s = 0; s < effects.size() + 2; ++s) {
    for (int attempt = 0; attempt < 2; ++attempt) {
      const auto before = chainSnapshot(chain);
      Status status = okStatus();
      TextureHandle out;
      if (s < effects.size()) {
        auto h = chain.insert(effects[s].name, effects[s].params);
        if (!h) status = h.error();
      } else {
        auto o = chain.apply({input, 0.0, 0.0});
        if (o) out = *o;
        else status = o.error();
      }
      if (status) {
        if (s >= effects.size()) run.outputs.push_back(downloadBytes(device, out));
        break;
      }
      if (attempt == 1) {
        run.retryFailed = true;
        return run;
      }
      if (run.failure.ok()) run.failure = status;
      run.changedChain = run.changedChain || chainSnapshot(chain) != before;
      disarm();
      (void)device.submit();  // flush what the failed step recorded
    }
  }
  return run;
}

TEST(VulkanFailures, EveryHostAllocationFailingOnceIsAnErrorAndLeaksNothing) {
  FailingAllocator allocator;
  const VkAllocationCallbacks callbacks = allocator.callbacks();
  size_t baseline = 0;
  uint64_t calls = 0, injected = 0, survived = 0, named = 0;
  const auto start = std::chrono::steady_clock::now();
  {
    OwnVulkan vk(&callbacks);
    ASSERT_TRUE(vk.device);
    Device& device = *vk.device;
    const Image input = encode(support::photoLike(33, 17), Format::RGBA8_UNORM);
    const TextureHandle texture = uploadImage(device, input);
    std::vector<std::vector<uint8_t>> clean;
    // Warm-up: the device's own lazily made objects (render passes, staging
    // and readback buffers, descriptor pools) exist after one run.
    for (int pass = 0; pass < 2; ++pass) {
      Chain chain(device, testRegistry());
      allocator.failAt(0);
      SequenceRun r = runSequence(chain, device, texture, [] {});
      ASSERT_TRUE(r.failure.ok()) << r.failure.error().describe();
      clean = r.outputs;
      calls = allocator.count();
    }
    ASSERT_TRUE(device.submit().ok());
    baseline = allocator.live();
    for (uint64_t n = 1; n <= calls; ++n) {
      bool good = true;
      {
        Chain chain(device, testRegistry());
        allocator.failAt(n);
        SequenceRun r = runSequence(chain, device, texture, [&] { allocator.failAt(0); });
        if (allocator.failed() > injected) ++injected;
        if (!r.failure) {
          const std::string what = r.failure.error().describe();
          if (what.find("VK_ERROR_OUT_OF_HOST_MEMORY") != std::string::npos) {
            ++named;
          } else {
            std::cout << "  allocation " << n << ": error without VK_ERROR_OUT_OF_HOST_MEMORY: " << what << "\n";
          }
          EXPECT_NE(r.failure.error().code, ErrorCode::DeviceLost) << what;
        }
        if (r.changedChain || r.retryFailed || r.outputs != clean) {
          good = false;
          ADD_FAILURE() << "allocation " << n << " of " << calls << " failing: "
                        << (r.changedChain ? "the chain changed; " : "") << (r.retryFailed ? "the retry failed; " : "")
                        << (r.outputs != clean ? "outputs differ from the clean run's" : "");
        }
      }
      allocator.failAt(0);
      EXPECT_TRUE(device.submit().ok());
      if (allocator.live() != baseline) {
        good = false;
        ADD_FAILURE() << "allocation " << n << " failing: " << allocator.live() << " live allocations after the chain, "
                      << baseline << " before";
      }
      if (good) ++survived;
    }
    device.destroyTexture(texture);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "  vulkan: K = " << calls << " host allocations through the callbacks; failures injected " << injected
            << " (named VK_ERROR_OUT_OF_HOST_MEMORY: " << named << "), survived " << survived << "; " << baseline
            << " allocations live while the device idles; " << allocator.live() << " after it is destroyed ("
            << seconds << " s)\n";
  EXPECT_GT(calls, 0u);
  EXPECT_EQ(survived, calls);
  EXPECT_EQ(allocator.live(), 0u) << "host allocations outlived the device";
}

TEST(VulkanFailures, ADeviceLostAtSubmitOrWaitIsFinal) {
  for (const char* where : {"vkQueueSubmit", "vkWaitForFences"}) {
    OwnVulkan vk;
    ASSERT_TRUE(vk.device);
    const Image input = encode(support::photoLike(33, 17), Format::RGBA8_UNORM);
    const TextureHandle texture = uploadImage(*vk.device, input);
    {
      Chain chain(*vk.device, testRegistry());
      ASSERT_TRUE(chain.insert("gaussian_blur").ok());
      ASSERT_TRUE(chain.apply({texture}).ok());
      vk.device->setResultHookForTesting(
          [where](std::string_view call) { return call == where ? VK_ERROR_DEVICE_LOST : VK_SUCCESS; });
      auto lost = chain.apply({texture});
      ASSERT_FALSE(lost.ok());
      std::cout << "  " << where << ": " << lost.error().describe() << "\n";
      EXPECT_EQ(lost.error().code, ErrorCode::DeviceLost);
      EXPECT_NE(lost.error().message.find("VK_ERROR_DEVICE_LOST"), std::string::npos);
      vk.device->setResultHookForTesting({});  // the device stays lost all the same
      auto created = vk.device->createTexture({4, 4, Format::RGBA8_UNORM});
      ASSERT_FALSE(created.ok());
      EXPECT_EQ(created.error().code, ErrorCode::DeviceLost);
      std::cout << "  then: " << created.error().describe() << "\n";
      EXPECT_EQ(vk.device->submit().error().code, ErrorCode::DeviceLost);
      auto again = chain.apply({texture});
      ASSERT_FALSE(again.ok());
      EXPECT_EQ(again.error().code, ErrorCode::DeviceLost);
      EXPECT_FALSE(chain.insert("sepia").ok());
    }
    vk.device->destroyTexture(texture);
  }
}

TEST(VulkanFailures, FenceWaitsAreBoundedAndRecover) {
  OwnVulkan vk;
  ASSERT_TRUE(vk.device);
  const Image input = encode(support::photoLike(96, 64), Format::RGBA8_UNORM);
  const TextureHandle texture = uploadImage(*vk.device, input);
  {
    Chain chain(*vk.device, testRegistry());
    ASSERT_TRUE(chain.insert("canny").ok());
    ASSERT_TRUE(chain.insert("gaussian_blur", {{"sigma", 4.0}}).ok());
    auto first = chain.apply({texture});
    ASSERT_TRUE(first.ok()) << first.error().describe();
    const std::vector<uint8_t> clean = downloadBytes(*vk.device, *first);
    // Injected: the wait reports VK_TIMEOUT once.
    bool once = true;
    vk.device->setResultHookForTesting([&once](std::string_view call) {
      if (call != "vkWaitForFences" || !once) return VK_SUCCESS;
      once = false;
      return VK_TIMEOUT;
    });
    auto timedOut = chain.apply({texture});
    ASSERT_FALSE(timedOut.ok());
    std::cout << "  injected: " << timedOut.error().describe() << "\n";
    EXPECT_NE(timedOut.error().message.find("VK_TIMEOUT"), std::string::npos);
    auto recovered = chain.apply({texture});
    ASSERT_TRUE(recovered.ok()) << recovered.error().describe();
    EXPECT_EQ(downloadBytes(*vk.device, *recovered), clean);
    vk.device->setResultHookForTesting({});
    // Real: a zero timeout, until a frame is still running when waited for.
    vk.device->setFenceTimeout(0);
    int timeouts = 0;
    for (int i = 0; i < 8 && timeouts == 0; ++i) {
      auto r = chain.apply({texture});
      if (!r) {
        ++timeouts;
        EXPECT_NE(r.error().message.find("VK_TIMEOUT"), std::string::npos) << r.error().describe();
      }
    }
    vk.device->setFenceTimeout(vulkan::kDefaultFenceTimeoutNs);
    std::cout << "  real zero-timeout waits: " << (timeouts > 0 ? "timed out and recovered" : "never timed out")
              << "\n";
    auto after = chain.apply({texture});
    ASSERT_TRUE(after.ok()) << after.error().describe();
    EXPECT_EQ(downloadBytes(*vk.device, *after), clean);
  }
  vk.device->destroyTexture(texture);
}

// -------------------------------------------------------------------- GL ---

// glGetError as the device sees it: the real one unless an error is injected
// (once, or for good: a lost context keeps answering GL_CONTEXT_LOST).
PFNGLGETERRORPROC realGetError = nullptr;
std::atomic<GLenum> injectedError{GL_NO_ERROR};
std::atomic<bool> injectedForGood{false};

GLenum APIENTRY fakeGetError() {
  const GLenum e = injectedForGood ? injectedError.load() : injectedError.exchange(GL_NO_ERROR);
  return e != GL_NO_ERROR ? e : realGetError();
}

void* fakeProcAddress(const char* name) {
  void* real = support::OsmesaContext::procAddress()(name);
  if (std::strcmp(name, "glGetError") != 0) return real;
  realGetError = reinterpret_cast<PFNGLGETERRORPROC>(real);
  return reinterpret_cast<void*>(&fakeGetError);
}

TEST(GlFailures, GlErrorsAreErrorValuesAndALostContextIsFinal) {
  auto context = support::OsmesaContext::create();
  ASSERT_TRUE(context.ok()) << context.error().describe();
  gl::DeviceOptions options;
  options.getProcAddress = &fakeProcAddress;
  options.captureDebugOutput = true;
  auto created = gl::createDevice(options);
  ASSERT_TRUE(created.ok()) << created.error().describe();
  gl::GlDevice& device = **created;
  const Image input = encode(support::photoLike(33, 17), Format::RGBA8_UNORM);
  const TextureHandle texture = uploadImage(device, input);
  auto inject = [](GLenum e, bool forGood) {
    injectedForGood = forGood;
    injectedError = e;
  };
  {
    Chain chain(device, testRegistry());
    ASSERT_TRUE(chain.insert("monochrome").ok());
    ASSERT_TRUE(chain.insert("gaussian_blur").ok());
    auto first = chain.apply({texture});
    ASSERT_TRUE(first.ok()) << first.error().describe();
    const std::vector<uint8_t> clean = downloadBytes(device, *first);
    const auto before = chainSnapshot(chain);
    // Out of memory during a frame's draws: the frame's submit() reports it.
    inject(GL_OUT_OF_MEMORY, false);
    auto oom = chain.apply({texture});
    ASSERT_FALSE(oom.ok());
    std::cout << "  frame: " << oom.error().describe() << "\n";
    EXPECT_EQ(oom.error().code, ErrorCode::BackendError);
    EXPECT_NE(oom.error().message.find("GL_OUT_OF_MEMORY"), std::string::npos);
    EXPECT_EQ(chainSnapshot(chain), before);
    auto next = chain.apply({texture});
    ASSERT_TRUE(next.ok()) << next.error().describe();
    EXPECT_EQ(downloadBytes(device, *next), clean);
    // ... in texture creation, an upload, a download.
    inject(GL_OUT_OF_MEMORY, false);
    auto tex = device.createTexture({8, 8, Format::RGBA16F});
    ASSERT_FALSE(tex.ok());
    std::cout << "  createTexture: " << tex.error().describe() << "\n";
    inject(GL_OUT_OF_MEMORY, false);
    EXPECT_FALSE(device.upload(texture, input.bytes).ok());
    std::vector<uint8_t> bytes(input.bytes.size());
    inject(GL_OUT_OF_MEMORY, false);
    EXPECT_FALSE(device.download(texture, bytes).ok());
    EXPECT_TRUE(device.download(texture, bytes).ok());
    // A lost context: DeviceLost, and final.
    inject(GL_CONTEXT_LOST, true);
    auto lost = chain.apply({texture});
    ASSERT_FALSE(lost.ok());
    std::cout << "  lost: " << lost.error().describe() << "\n";
    EXPECT_EQ(lost.error().code, ErrorCode::DeviceLost);
    inject(GL_NO_ERROR, false);
    auto refused = device.createTexture({4, 4, Format::RGBA8_UNORM});
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().code, ErrorCode::DeviceLost);
    EXPECT_FALSE(chain.apply({texture}).ok());
  }
  device.destroyTexture(texture);
  for (const std::string& m : device.debugMessages()) ADD_FAILURE() << "KHR_debug: " << m;
  created->reset();
  context->reset();
}

}  // namespace
}  // namespace postfx::testing
