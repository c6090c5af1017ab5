// Fault injection on the null device (fast; the GPU backends run the same
// sweep in tests/gpu/fault_injection_test.cpp): every device call of a
// chain's insert → first apply → steady-state apply fails once in turn, and
// the chain returns the error, stays as it was, leaks nothing and, retried,
// draws exactly the clean run's frames. Device loss at every call: the step
// returns DeviceLost and the chain refuses all later work.
#include <gtest/gtest.h>

#include <iostream>

#include "postfx/chain.hpp"
#include "postfx/null_device.hpp"
#include "support/fault_sequence.hpp"
#include "unit/unit_registry.hpp"

namespace postfx {
namespace {

using testing::FaultyDevice;

// The null device renders nothing: a frame's "output" is the list of
// pipelines it drew, in order, and the output texture's size.
testing::ReadOutput frameOf(NullDevice& device) {
  return [&device](TextureHandle out) {
    std::vector<uint8_t> bytes;
    for (const std::string& name : device.lastFrame()) {
      bytes.insert(bytes.end(), name.begin(), name.end());
      bytes.push_back('\n');
    }
    auto d = device.describe(out);
    const std::string size = d ? std::to_string(d->width) + "x" + std::to_string(d->height) : "?";
    bytes.insert(bytes.end(), size.begin(), size.end());
    return bytes;
  };
}

TEST(FaultInjectionNull, EveryCallFailingOnceLeavesTheChainAsItWas) {
  NullDevice device;
  auto input = device.createTexture({33, 17, Format::RGBA8_UNORM});
  ASSERT_TRUE(input.ok());
  const auto report = testing::runFaultSweep(device, unitRegistry(), *input, testing::faultSweepChain(), frameOf(device));
  std::cout << "  null: K = " << report.calls << " device calls; faults injected " << report.injected
            << ", survived " << report.survived << " (" << report.seconds << " s)\n";
  EXPECT_GT(report.calls, 20u);
  EXPECT_EQ(report.injected, report.calls);
  EXPECT_EQ(report.survived, report.calls);
  device.destroyTexture(*input);
  EXPECT_EQ(device.liveTextures(), 0u);
  EXPECT_EQ(device.livePipelines(), 0u);
}

// Runs insert… → apply → apply with the device lost from call n on.
TEST(FaultInjectionNull, ADeviceLostAtAnyCallIsFinalForTheChain) {
  NullDevice device;
  auto input = device.createTexture({33, 17, Format::RGBA8_UNORM});
  ASSERT_TRUE(input.ok());
  const auto& effects = testing::faultSweepChain();
  uint64_t calls = 0;
  {
    FaultyDevice counting(device);
    Chain chain(counting, unitRegistry());
    for (const auto& e : effects) ASSERT_TRUE(chain.insert(e.name, e.params).ok());
    ASSERT_TRUE(chain.apply({*input}).ok());
    ASSERT_TRUE(chain.apply({*input}).ok());
    calls = counting.calls();
  }
  size_t refused = 0;
  for (uint64_t n = 1; n <= calls; ++n) {
    FaultyDevice faulty(device);
    {
      Chain chain(faulty, unitRegistry());
      faulty.failCall(n, FaultyDevice::Mode::Lost);
      bool lost = false;
      auto step = [&](Status s) {
        if (s) {
          EXPECT_FALSE(lost) << "call " << n << ": a step succeeded after the device was lost";
          return;
        }
        EXPECT_EQ(s.error().code, ErrorCode::DeviceLost) << "call " << n << ": " << s.error().describe();
        lost = true;
      };
      for (const auto& e : effects) {
        auto h = chain.insert(e.name, e.params);
        step(h ? okStatus() : Status(h.error()));
      }
      for (int i = 0; i < 2; ++i) {
        auto out = chain.apply({*input});
        step(out ? okStatus() : Status(out.error()));
      }
      ASSERT_TRUE(lost) << "call " << n;
      // The device works again, the chain does not: loss is final.
      faulty.failCall(0);
      auto again = chain.apply({*input});
      ASSERT_FALSE(again.ok()) << "call " << n << ": the chain worked again after a device loss";
      EXPECT_EQ(again.error().code, ErrorCode::DeviceLost);
      EXPECT_NE(again.error().message.find("refuses all work"), std::string::npos) << again.error().describe();
      auto inserted = chain.insert("sepia");
      EXPECT_FALSE(inserted.ok());
      if (n == calls) std::cout << "  refused: " << again.error().describe() << "\n";
      ++refused;
    }
    EXPECT_TRUE(faulty.liveTextures().empty() && faulty.livePipelines().empty()) << "call " << n;
  }
  std::cout << "  null: device lost at each of " << calls << " calls; " << refused << " chains refused work after\n";
  device.destroyTexture(*input);
}

}  // namespace
}  // namespace postfx
