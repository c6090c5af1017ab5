// Fault injection at every device call, on every backend: the sweep of
// tests/support/fault_sequence.hpp (a chain with fused per-pixel effects, a
// generated lookup, a multi-pass effect with intermediates and a repeated
// pass, a history) on a 33×17 image. Each of the K calls of insert… → first
// apply → steady apply fails once in turn; the step must return the error,
// leave the chain as it was and leak nothing, and the retried step's output
// must be bit-identical to the clean run's. The validation layer / KHR_debug
// must stay silent throughout (a failure must not leave the device in a state
// that misuses the API later).
#include <gtest/gtest.h>

#include <iostream>

#include "postfx/support/test_images.hpp"
#include "support/fault_sequence.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

class FaultInjection : public BackendTest {};

TEST_P(FaultInjection, EveryDeviceCallFailingOnceLeavesTheChainAsItWas) {
  const Image input = encode(support::photoLike(33, 17), Format::RGBA8_UNORM);
  const TextureHandle texture = upload(input);
  const ReadOutput read = [this](TextureHandle out) { return download(out).bytes; };
  const FaultSweepReport report = runFaultSweep(device(), testRegistry(), texture, faultSweepChain(), read);
  std::cout << "  " << GetParam() << ": K = " << report.calls << " device calls; faults injected " << report.injected
            << ", survived " << report.survived << " (" << report.seconds << " s)\n";
  EXPECT_GT(report.calls, 20u);
  EXPECT_EQ(report.injected, report.calls);
  EXPECT_EQ(report.survived, report.calls);
  device().destroyTexture(texture);
}

INSTANTIATE_TEST_SUITE_P(Backends, FaultInjection, ::testing::ValuesIn(backendNames()), backendParamName);

}  // namespace
}  // namespace postfx::testing
