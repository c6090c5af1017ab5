#include "support/faulty_device.hpp"

namespace postfx::testing {

void FaultyDevice::failCall(uint64_t n, Mode mode) {
  failAt_ = n;
  mode_ = mode;
  calls_ = 0;
}

const Error* FaultyDevice::fault(const char* call) const {
  ++calls_;
  const bool hit = failAt_ != 0 && (calls_ == failAt_ || (mode_ == Mode::Lost && calls_ > failAt_));
  if (!hit) return nullptr;
  ++injected_;
  lastFault_ = std::string(call) + " #" + std::to_string(calls_);
  error_ = mode_ == Mode::Lost
               ? makeError(ErrorCode::DeviceLost, std::string(call) + ": injected fault: the device was lost")
               : makeError(ErrorCode::BackendError, std::string(call) + ": injected fault (call " +
                                                        std::to_string(calls_) + "): out of memory");
  return &error_;
}

Result<TextureHandle> FaultyDevice::createTexture(const TextureDesc& desc) {
  if (const Error* e = fault("createTexture")) return *e;
  auto t = inner_.createTexture(desc);
  if (t) liveTextures_.insert(t->id);
  return t;
}

void FaultyDevice::destroyTexture(TextureHandle texture) {
  liveTextures_.erase(texture.id);
  inner_.destroyTexture(texture);
}

Result<TextureDesc> FaultyDevice::describe(TextureHandle texture) const {
  if (const Error* e = fault("describe")) return *e;
  return inner_.describe(texture);
}

Status FaultyDevice::upload(TextureHandle texture, std::span<const uint8_t> bytes) {
  if (const Error* e = fault("upload")) return *e;
  return inner_.upload(texture, bytes);
}

Status FaultyDevice::download(TextureHandle texture, std::span<uint8_t> bytes) {
  if (const Error* e = fault("download")) return *e;
  return inner_.download(texture, bytes);
}

Result<PipelineHandle> FaultyDevice::createPipeline(const PipelineDesc& desc) {
  if (const Error* e = fault("createPipeline")) return *e;
  auto p = inner_.createPipeline(desc);
  if (p) livePipelines_.insert(p->id);
  return p;
}

void FaultyDevice::destroyPipeline(PipelineHandle pipeline) {
  livePipelines_.erase(pipeline.id);
  inner_.destroyPipeline(pipeline);
}

Status FaultyDevice::draw(const PassDesc& pass) {
  if (const Error* e = fault("draw")) return *e;
  return inner_.draw(pass);
}

Status FaultyDevice::submit() {
  if (const Error* e = fault("submit")) return *e;
  return inner_.submit();
}

}  // namespace postfx::testing
