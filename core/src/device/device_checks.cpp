#include "postfx/device_checks.hpp"

#include <cstring>
#include <string>

namespace postfx {
namespace {

constexpr uint32_t kSpirvMagic = 0x07230203u;
constexpr size_t kHeaderWords = 5;
constexpr uint32_t kOpEntryPoint = 15;
constexpr uint32_t kModelVertex = 0, kModelFragment = 4;

std::string str(std::string_view s) { return std::string(s); }

Error pipelineError(ErrorCode code, std::string_view name, const std::string& what) {
  return makeError(code, "createPipeline '" + str(name) + "': " + what);
}
Error drawError(ErrorCode code, const PipelineShape* p, const std::string& what) {
  return makeError(code, "draw" + (p != nullptr ? " '" + str(p->name) + "'" : std::string()) + ": " + what);
}

bool knownFormat(Format f) {
  switch (f) {
    case Format::RGBA8_UNORM:
    case Format::RGBA8_SRGB:
    case Format::RGBA16F:
    case Format::RGBA32F: return true;
  }
  return false;
}

}  // namespace

Status checkSpirvModule(std::span<const uint32_t> words, bool fragment, std::string_view entry,
                        std::string_view name) {
  const std::string stage = fragment ? "fragment" : "vertex";
  if (words.size() < kHeaderWords || words[0] != kSpirvMagic)
    return pipelineError(ErrorCode::InvalidArgument, name,
                         stage + " SPIR-V is " + (words.empty() ? "empty" : "not a SPIR-V module (bad magic or header)"));
  bool found = false;
  for (size_t i = kHeaderWords; i < words.size();) {
    const uint32_t count = words[i] >> 16;
    if (count == 0 || i + count > words.size())
      return pipelineError(ErrorCode::InvalidArgument, name,
                           stage + " SPIR-V is malformed: bad instruction length at word " + std::to_string(i));
    if ((words[i] & 0xFFFFu) == kOpEntryPoint && count >= 4 &&
        words[i + 1] == (fragment ? kModelFragment : kModelVertex)) {
      const char* literal = reinterpret_cast<const char*>(&words[i + 3]);
      const size_t maxLen = (count - 3) * sizeof(uint32_t);
      const void* nul = std::memchr(literal, 0, maxLen);
      const size_t len = nul != nullptr ? size_t(static_cast<const char*>(nul) - literal) : maxLen;
      found = found || std::string_view(literal, len) == entry;
    }
    i += count;
  }
  if (!found)
    return pipelineError(ErrorCode::InvalidArgument, name,
                         "the " + stage + " SPIR-V has no " + stage + " entry point named '" + str(entry) + "'");
  return okStatus();
}

Status checkPipelineDesc(const PipelineDesc& d, const DeviceLimits& limits, std::string_view name) {
  POSTFX_TRY(checkSpirvModule(d.vertexSpirv, false, d.vertexEntry, name));
  POSTFX_TRY(checkSpirvModule(d.fragmentSpirv, true, d.fragmentEntry, name));
  const uint32_t maxTextures = limits.maxPassTextures < kMaxPassTextures ? limits.maxPassTextures : kMaxPassTextures;
  if (d.textureCount > maxTextures)
    return pipelineError(ErrorCode::Unsupported, name,
                         "textureCount " + std::to_string(d.textureCount) + " exceeds this device's limit of " +
                             std::to_string(maxTextures));
  if (d.uniformBytes > limits.maxUniformBytes)
    return pipelineError(ErrorCode::Unsupported, name,
                         "uniformBytes " + std::to_string(d.uniformBytes) + " exceeds this device's limit of " +
                             std::to_string(limits.maxUniformBytes));
  if (!knownFormat(d.targetFormat)) return pipelineError(ErrorCode::InvalidArgument, name, "unknown targetFormat");
  return okStatus();
}

Status checkDrawPipeline(const PassDesc& pass, const PipelineShape* pipeline) {
  if (pipeline == nullptr)
    return drawError(ErrorCode::InvalidHandle, nullptr,
                     "pipeline #" + std::to_string(pass.pipeline.id) + " is not a live pipeline of this device");
  return okStatus();
}

Status checkDrawTarget(const PassDesc& pass, const PipelineShape& p, const TextureDesc* target) {
  if (target == nullptr)
    return drawError(ErrorCode::InvalidHandle, &p,
                     "target texture #" + std::to_string(pass.target.id) + " is not a live texture of this device");
  if (target->format != p.targetFormat)
    return drawError(ErrorCode::InvalidArgument, &p,
                     "target texture #" + std::to_string(pass.target.id) + " is " + str(toString(target->format)) +
                         " but the pipeline renders " + str(toString(p.targetFormat)));
  if (pass.inputs.size() != p.textureCount)
    return drawError(ErrorCode::InvalidArgument, &p,
                     std::to_string(pass.inputs.size()) + " inputs bound, the pipeline takes " +
                         std::to_string(p.textureCount));
  if (pass.uniforms.size() != p.uniformBytes)
    return drawError(ErrorCode::InvalidArgument, &p,
                     std::to_string(pass.uniforms.size()) + " uniform bytes given, the pipeline's cbuffer has " +
                         std::to_string(p.uniformBytes));
  return okStatus();
}

Status checkDrawInput(const PassDesc& pass, const PipelineShape& p, size_t i, bool live) {
  const PassInput& in = pass.inputs[i];
  if (!live)
    return drawError(ErrorCode::InvalidHandle, &p,
                     "input t" + std::to_string(i) + " (texture #" + std::to_string(in.texture.id) +
                         ") is not a live texture of this device");
  if (in.texture == pass.target)
    return drawError(ErrorCode::InvalidArgument, &p,
                     "texture #" + std::to_string(in.texture.id) + " is both the target and input t" + std::to_string(i));
  if (in.filter != Filter::Nearest && in.filter != Filter::Linear)
    return drawError(ErrorCode::InvalidArgument, &p, "input t" + std::to_string(i) + " has an unknown filter");
  return okStatus();
}

Status checkTextureDesc(const TextureDesc& d, uint32_t maxSide) {
  if (d.width == 0 || d.height == 0 || d.width > maxSide || d.height > maxSide)
    return makeError(ErrorCode::InvalidArgument, "createTexture: size " + std::to_string(d.width) + "x" +
                                                     std::to_string(d.height) + " is outside 1.." +
                                                     std::to_string(maxSide));
  if (!knownFormat(d.format)) return makeError(ErrorCode::InvalidArgument, "createTexture: unknown postfx::Format value");
  return okStatus();
}

}  // namespace postfx
