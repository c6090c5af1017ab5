// The Device interface: everything postfx asks of a graphics API, and nothing
// more. Core talks only to this; backends/gl and backends/vulkan implement it.
//
// Contracts that hold for every backend:
// - Textures are 2D, one mip level, RGBA (see format.hpp), usable as sampled
//   input, render target and transfer source/destination.
// - Memory rows are top row first for upload() and download(). A pass's
//   TEXCOORD0 (0,0) and SV_Position (0.5,0.5) address memory row 0, column 0.
// - Sampling always clamps to edge; the filter is chosen per pass input.
// - Binding convention (all pipelines, both backends; see docs/architecture.md):
//     cbuffer at register(b0)   -> binding 0 (uniform block), optional
//     texture at register(tN)   -> binding 1+N, combined image sampler
//   No push constants; descriptor set 0 only.
// - draw() renders a full-screen triangle into the whole target. Work is
//   recorded in order; submit() makes it visible to download() and to the host.
// - Handles are plain ids, 0 is "none". Destroying a handle that is in use by
//   recorded-but-unsubmitted work is allowed: the backend defers the release.
// - Nothing here allocates on the host heap in steady state once the textures
//   and pipelines exist (draw/submit reuse what earlier frames created).
// - Threading: a device is not thread-safe; one thread at a time calls it
//   (GL: a thread where its context is current). Devices are independent: no
//   global state, so several may live on different threads.
// - Lifetime: a device must outlive every chain made on it (a chain destroys
//   its textures and pipelines through it) and every handle it returned.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "postfx/error.hpp"
#include "postfx/export.hpp"
#include "postfx/format.hpp"

namespace postfx {

// A plain id naming an object of kind Tag (a texture, a pipeline, a chain's
// effect); 0 is "none". Handles of different kinds do not convert.
template <typename Tag>
struct Handle {
  uint32_t id = 0;
  explicit operator bool() const { return id != 0; }
  friend bool operator==(Handle a, Handle b) { return a.id == b.id; }
};
using TextureHandle = Handle<struct TextureTag>;
using PipelineHandle = Handle<struct PipelineTag>;

struct TextureDesc {
  uint32_t width = 0;   // >= 1
  uint32_t height = 0;  // >= 1
  Format format = Format::RGBA8_UNORM;
};

enum class Filter : uint8_t { Nearest, Linear };

struct PipelineDesc {
  // postfx SPIR-V: Vulkan-client modules (glslang -V semantics) with combined
  // image samplers, following the binding convention above. Every backend
  // takes the same words; a backend adapts them to its API privately (the GL
  // backend, e.g., switches the fragment origin so row 0 stays the top row).
  std::span<const uint32_t> vertexSpirv;
  std::span<const uint32_t> fragmentSpirv;
  std::string vertexEntry = "main";
  std::string fragmentEntry = "main";
  uint32_t textureCount = 0;    // bindings 1..textureCount, combined image samplers
  uint32_t uniformBytes = 0;    // size of the binding-0 cbuffer; 0 = the shader has none
  Format targetFormat = Format::RGBA8_UNORM;  // the format draws will render to
  std::string debugName;        // shows up in backend debug messages
};

struct PassInput {
  TextureHandle texture;
  Filter filter = Filter::Nearest;
};

struct PassDesc {
  PipelineHandle pipeline;
  std::span<const PassInput> inputs;   // inputs[i] binds at register(t i)
  std::span<const uint8_t> uniforms;   // copied at record time; size == uniformBytes
  TextureHandle target;                // format == pipeline's targetFormat
};

struct DeviceInfo {
  std::string backend;       // "vulkan", "gl-spirv", "gl-glsl"
  std::string deviceName;    // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  uint32_t maxTextureSize = 0;
};

class POSTFX_CORE_API Device {
 public:
  virtual ~Device() = default;
  Device() = default;
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  virtual const DeviceInfo& info() const = 0;

  // A new texture reads as zero (transparent black) until uploaded or drawn.
  virtual Result<TextureHandle> createTexture(const TextureDesc& desc) = 0;
  virtual void destroyTexture(TextureHandle texture) = 0;
  // The description a live handle was created with; InvalidHandle otherwise.
  virtual Result<TextureDesc> describe(TextureHandle texture) const = 0;
  // Replace the whole texture; bytes.size() must equal w*h*bytesPerPixel.
  virtual Status upload(TextureHandle texture, std::span<const uint8_t> bytes) = 0;
  // Submit pending work, wait for it, and read the whole texture back.
  virtual Status download(TextureHandle texture, std::span<uint8_t> bytes) = 0;

  virtual Result<PipelineHandle> createPipeline(const PipelineDesc& desc) = 0;
  virtual void destroyPipeline(PipelineHandle pipeline) = 0;

  virtual Status draw(const PassDesc& pass) = 0;
  // Flush recorded work to the API (and, for devices that own their queue,
  // wait for it). After submit() the host may read the outputs.
  virtual Status submit() = 0;
  // Whether download() sees the work drawn so far in the current frame.
  // False while draws go into work the host submits later (a Vulkan host
  // frame): a chain then runs its repeated passes without change checks.
  virtual bool readsBackWithinFrame() const { return true; }
};

}  // namespace postfx
