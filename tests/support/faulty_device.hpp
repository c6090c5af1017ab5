// A Device decorator for fault injection: it forwards to any Device, counts
// every fallible call of the interface (createTexture, describe, upload,
// download, createPipeline, draw, submit) and makes the N-th one fail without
// reaching the device underneath, returning the error value a real backend
// would (BackendError "injected fault ..." or, in lost mode, DeviceLost for
// that call and every later one). It also keeps the live textures and
// pipelines made through it, so a test can see what a failed step left
// behind. destroy*, info() and readsBackWithinFrame() cannot fail and are not
// counted.
#pragma once

#include <cstdint>
#include <set>
#include <string>

#include "postfx/device.hpp"

namespace postfx::testing {

class FaultyDevice final : public Device {
 public:
  enum class Mode : uint8_t {
    Once,  // only call N fails (BackendError, as an out-of-memory would)
    Lost,  // call N and every later one fail with DeviceLost
  };

  explicit FaultyDevice(Device& inner) : inner_(inner) {}

  // Fail the n-th counted call from now (1-based); 0 disarms. Resets calls().
  void failCall(uint64_t n, Mode mode = Mode::Once);
  // Counted calls since the last failCall (or creation).
  uint64_t calls() const { return calls_; }
  // Faults injected so far, and the call the last one hit ("draw #12").
  uint64_t injected() const { return injected_; }
  const std::string& lastFault() const { return lastFault_; }

  const std::set<uint32_t>& liveTextures() const { return liveTextures_; }
  const std::set<uint32_t>& livePipelines() const { return livePipelines_; }

  const DeviceInfo& info() const override { return inner_.info(); }
  Result<TextureHandle> createTexture(const TextureDesc& desc) override;
  void destroyTexture(TextureHandle texture) override;
  Result<TextureDesc> describe(TextureHandle texture) const override;
  Status upload(TextureHandle texture, std::span<const uint8_t> bytes) override;
  Status download(TextureHandle texture, std::span<uint8_t> bytes) override;
  Result<PipelineHandle> createPipeline(const PipelineDesc& desc) override;
  void destroyPipeline(PipelineHandle pipeline) override;
  Status draw(const PassDesc& pass) override;
  Status submit() override;
  bool readsBackWithinFrame() const override { return inner_.readsBackWithinFrame(); }

 private:
  // Counts a call; the injected error when this call is to fail.
  const Error* fault(const char* call) const;

  Device& inner_;
  mutable uint64_t calls_ = 0;
  mutable uint64_t injected_ = 0;
  mutable std::string lastFault_;
  mutable Error error_;
  uint64_t failAt_ = 0;
  Mode mode_ = Mode::Once;
  std::set<uint32_t> liveTextures_, livePipelines_;
};

}  // namespace postfx::testing
