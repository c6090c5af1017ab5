// A Device that forwards to a real one and counts what passes through it:
// live textures and pipelines, creations, draws. Tests use it to check that
// the chain frees what it should and creates nothing in steady state.
#pragma once

#include <set>

#include "postfx/device.hpp"

namespace postfx::testing {

class CountingDevice final : public Device {
 public:
  explicit CountingDevice(Device& inner) : inner_(inner) {}
  const DeviceInfo& info() const override { return inner_.info(); }
  Result<TextureHandle> createTexture(const TextureDesc& d) override {
    auto t = inner_.createTexture(d);
    if (t) ++textureCreations, liveTextures.insert(t->id);
    return t;
  }
  void destroyTexture(TextureHandle t) override {
    liveTextures.erase(t.id);
    inner_.destroyTexture(t);
  }
  Result<TextureDesc> describe(TextureHandle t) const override { return inner_.describe(t); }
  Status upload(TextureHandle t, std::span<const uint8_t> b) override { return inner_.upload(t, b); }
  Status download(TextureHandle t, std::span<uint8_t> b) override { return inner_.download(t, b); }
  Result<PipelineHandle> createPipeline(const PipelineDesc& d) override {
    auto p = inner_.createPipeline(d);
    if (p) ++pipelineCreations, livePipelines.insert(p->id);
    return p;
  }
  void destroyPipeline(PipelineHandle p) override {
    livePipelines.erase(p.id);
    inner_.destroyPipeline(p);
  }
  Status draw(const PassDesc& p) override {
    ++draws;
    return inner_.draw(p);
  }
  Status submit() override { return inner_.submit(); }
  bool readsBackWithinFrame() const override { return inner_.readsBackWithinFrame(); }

  size_t textureCreations = 0, pipelineCreations = 0, draws = 0;
  std::set<uint32_t> liveTextures, livePipelines;

 private:
  Device& inner_;
};

}  // namespace postfx::testing
