// The validation every Device makes before it touches its API, written once
// (the GL and Vulkan backends and NullDevice all call these), so a fault gets
// the same error code on every backend:
//   unknown or destroyed handle                          InvalidHandle
//   malformed SPIR-V, missing entry point, unknown format,
//   a pass that disagrees with its pipeline              InvalidArgument
//   textureCount or uniformBytes over the device's limit Unsupported
// Nothing here allocates unless it returns an error.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "postfx/device.hpp"
#include "postfx/export.hpp"

namespace postfx {

// Texture slots a pass may bind (t0..t15, bindings 1..16), on every backend.
inline constexpr uint32_t kMaxPassTextures = 16;

struct DeviceLimits {
  uint32_t maxPassTextures = kMaxPassTextures;  // min(kMaxPassTextures, what the API offers)
  uint32_t maxUniformBytes = 16384;             // the API's uniform block limit
};

// What a draw must agree with: the facts of a live pipeline.
struct PipelineShape {
  std::string_view name;  // its debug name (or "pipeline #id")
  uint32_t textureCount = 0;
  uint32_t uniformBytes = 0;
  Format targetFormat = Format::RGBA8_UNORM;
};

// The module's header and instruction stream are well formed and it has an
// OpEntryPoint `entry` of `stage`'s execution model.
POSTFX_CORE_API Status checkSpirvModule(std::span<const uint32_t> words, bool fragment, std::string_view entry,
                        std::string_view pipelineName);
// createPipeline: both modules, the limits, the target format.
POSTFX_CORE_API Status checkPipelineDesc(const PipelineDesc& desc, const DeviceLimits& limits, std::string_view pipelineName);

// draw, in this order: the pipeline handle (nullptr: not live), the target
// (nullptr: not live) against the pipeline, the input count and uniform size;
// then per input its texture (live or not), that it is not the target, its filter.
POSTFX_CORE_API Status checkDrawPipeline(const PassDesc& pass, const PipelineShape* pipeline);
POSTFX_CORE_API Status checkDrawTarget(const PassDesc& pass, const PipelineShape& pipeline, const TextureDesc* target);
POSTFX_CORE_API Status checkDrawInput(const PassDesc& pass, const PipelineShape& pipeline, size_t input, bool live);

// createTexture: a size within 1..maxSide and a known format.
POSTFX_CORE_API Status checkTextureDesc(const TextureDesc& desc, uint32_t maxSide);

}  // namespace postfx
