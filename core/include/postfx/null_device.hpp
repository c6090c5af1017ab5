// A Device that renders nothing (after Filament's NoopDriver): it validates
// every call exactly as the real backends do (device_checks.hpp), keeps the
// handles and descriptions it made, records what it was asked to create and
// draw, and returns zeros from download(). For planning without a GPU
// (`postfx plan`) and for tests of the chain's logic that need no pixels.
// Not thread-safe.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "postfx/device.hpp"
#include "postfx/device_checks.hpp"
#include "postfx/export.hpp"

namespace postfx {

class POSTFX_CORE_API NullDevice final : public Device {
 public:
  explicit NullDevice(DeviceLimits limits = {}, uint32_t maxTextureSize = 16384);

  const DeviceInfo& info() const override { return info_; }
  Result<TextureHandle> createTexture(const TextureDesc& desc) override;
  void destroyTexture(TextureHandle texture) override;
  Result<TextureDesc> describe(TextureHandle texture) const override;
  Status upload(TextureHandle texture, std::span<const uint8_t> bytes) override;
  Status download(TextureHandle texture, std::span<uint8_t> bytes) override;
  Result<PipelineHandle> createPipeline(const PipelineDesc& desc) override;
  void destroyPipeline(PipelineHandle pipeline) override;
  Status draw(const PassDesc& pass) override;
  Status submit() override;

  // What was asked of it (successful calls only).
  struct Counts {
    size_t textureCreations = 0, pipelineCreations = 0, uploads = 0, downloads = 0, draws = 0, submits = 0;
  };
  const Counts& counts() const { return counts_; }
  size_t liveTextures() const { return textures_.size(); }
  size_t livePipelines() const { return pipelines_.size(); }
  // The debug names of the live pipelines, in creation order.
  std::vector<std::string> pipelineNames() const;
  // Debug names of the pipelines drawn since the last submit() (cleared by it;
  // kept so tests can read what a frame drew: see lastFrame()).
  const std::vector<std::string>& lastFrame() const { return lastFrame_; }

 private:
  struct POSTFX_INTERNAL PipelineRecord {
    std::string name;
    PipelineShape shape() const { return {name, textureCount, uniformBytes, targetFormat}; }
    uint32_t textureCount = 0, uniformBytes = 0;
    Format targetFormat = Format::RGBA8_UNORM;
  };
  DeviceInfo info_;
  DeviceLimits limits_;
  std::map<uint32_t, TextureDesc> textures_;
  std::map<uint32_t, PipelineRecord> pipelines_;
  uint32_t nextTexture_ = 1, nextPipeline_ = 1;
  Counts counts_;
  std::vector<std::string> frame_, lastFrame_;
};

}  // namespace postfx
