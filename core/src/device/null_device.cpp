#include "postfx/null_device.hpp"

#include <cstring>

#include "plan/texture_desc.hpp"

namespace postfx {

NullDevice::NullDevice(DeviceLimits limits, uint32_t maxTextureSize) : limits_(limits) {
  info_.backend = "null";
  info_.deviceName = "postfx null device (renders nothing)";
  info_.maxTextureSize = maxTextureSize;
}

Result<TextureHandle> NullDevice::createTexture(const TextureDesc& desc) {
  POSTFX_TRY(checkTextureDesc(desc, info_.maxTextureSize));
  const TextureHandle h{nextTexture_++};
  textures_[h.id] = desc;
  ++counts_.textureCreations;
  return h;
}

void NullDevice::destroyTexture(TextureHandle texture) { textures_.erase(texture.id); }

Result<TextureDesc> NullDevice::describe(TextureHandle texture) const {
  auto it = textures_.find(texture.id);
  if (it == textures_.end())
    return makeError(ErrorCode::InvalidHandle, "describe: texture #" + std::to_string(texture.id) +
                                                   " is not a live texture of this device");
  return it->second;
}

Status NullDevice::upload(TextureHandle texture, std::span<const uint8_t> bytes) {
  auto desc = describe(texture);
  if (!desc) return desc.error();
  if (bytes.size() != textureBytes(*desc))
    return makeError(ErrorCode::InvalidArgument, "upload: " + std::to_string(bytes.size()) + " bytes given, texture #" +
                                                     std::to_string(texture.id) + " holds " +
                                                     std::to_string(textureBytes(*desc)));
  ++counts_.uploads;
  return okStatus();
}

Status NullDevice::download(TextureHandle texture, std::span<uint8_t> bytes) {
  auto desc = describe(texture);
  if (!desc) return desc.error();
  if (bytes.size() != textureBytes(*desc))
    return makeError(ErrorCode::InvalidArgument, "download: " + std::to_string(bytes.size()) +
                                                     " bytes given, texture #" + std::to_string(texture.id) +
                                                     " holds " + std::to_string(textureBytes(*desc)));
  std::memset(bytes.data(), 0, bytes.size());
  ++counts_.downloads;
  return okStatus();
}

Result<PipelineHandle> NullDevice::createPipeline(const PipelineDesc& desc) {
  const PipelineHandle h{nextPipeline_};
  const std::string name = desc.debugName.empty() ? "pipeline #" + std::to_string(h.id) : desc.debugName;
  POSTFX_TRY(checkPipelineDesc(desc, limits_, name));
  ++nextPipeline_;
  pipelines_[h.id] = {name, desc.textureCount, desc.uniformBytes, desc.targetFormat};
  ++counts_.pipelineCreations;
  return h;
}

void NullDevice::destroyPipeline(PipelineHandle pipeline) { pipelines_.erase(pipeline.id); }

Status NullDevice::draw(const PassDesc& pass) {
  auto pit = pipelines_.find(pass.pipeline.id);
  if (pit == pipelines_.end()) return checkDrawPipeline(pass, nullptr);
  const PipelineShape shape = pit->second.shape();
  auto tit = textures_.find(pass.target.id);
  POSTFX_TRY(checkDrawTarget(pass, shape, tit == textures_.end() ? nullptr : &tit->second));
  for (size_t i = 0; i < pass.inputs.size(); ++i)
    POSTFX_TRY(checkDrawInput(pass, shape, i, textures_.count(pass.inputs[i].texture.id) != 0));
  ++counts_.draws;
  frame_.push_back(pit->second.name);
  return okStatus();
}

Status NullDevice::submit() {
  ++counts_.submits;
  lastFrame_.swap(frame_);
  frame_.clear();
  return okStatus();
}

std::vector<std::string> NullDevice::pipelineNames() const {
  std::vector<std::string> out;
  for (const auto& [id, p] : pipelines_) out.push_back(p.name);
  return out;
}

}  // namespace postfx
