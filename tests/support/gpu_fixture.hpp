// Shared pieces of the GPU tests: a fixture that fails on any debug-layer
// message, and helpers that run a chain on a CPU image.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "postfx/chain.hpp"
#include "postfx/image.hpp"
#include "support/gpu_backends.hpp"

namespace postfx::testing {

// Fails the current test if the backend reported validation / KHR_debug
// messages while it ran.
class DebugMessageGuard {
 public:
  explicit DebugMessageGuard(TestBackend& backend) : backend_(backend), seen_(backend.debugMessages().size()) {}
  ~DebugMessageGuard() {
    const auto messages = backend_.debugMessages();
    for (size_t i = seen_; i < messages.size(); ++i) ADD_FAILURE() << "debug message: " << messages[i];
  }

 private:
  TestBackend& backend_;
  size_t seen_;
};

// The per-backend test fixture: GetParam() names the backend (backendNames());
// the guard fails the test on any debug message seen while it ran.
class BackendTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    backend_ = &sharedBackend(GetParam());
    guard_.emplace(*backend_);
  }
  void TearDown() override { guard_.reset(); }
  Device& device() { return backend_->device(); }

  // A texture holding `img` (the test fails if that is impossible).
  TextureHandle upload(const Image& img);
  // The whole texture read back, in its own size and format.
  Image download(TextureHandle texture);

  TestBackend* backend_ = nullptr;
  std::optional<DebugMessageGuard> guard_;
};
// Test-name suffix for INSTANTIATE_TEST_SUITE_P over backendNames().
inline std::string backendParamName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

struct EffectStep {
  std::string name;
  ParamOverrides params;
};

// Uploads `input`, applies the chain of `steps`, downloads the output.
// Any error fails the test and returns an empty image.
Image runChain(Device& device, Registry& registry, const Image& input, const std::vector<EffectStep>& steps,
               std::optional<Format> outputFormat = std::nullopt);
// The same with every chain option given.
Image runChainWith(Device& device, Registry& registry, const Image& input, const std::vector<EffectStep>& steps,
                   const ChainOptions& options);

// Upload then download, no pass.
Image roundTrip(Device& device, const Image& input);

// The registry every GPU test uses: built-ins plus tests/effects/.
Registry& testRegistry();

}  // namespace postfx::testing
