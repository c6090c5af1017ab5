// postfx::gl — the OpenGL 4.5 core-profile implementation of postfx::Device.
//
// Checklist (what this backend is and promises):
// - Needs a current GL >= 4.5 core-profile context. Every GL entry point is
//   fetched through DeviceOptions::getProcAddress into a table owned by the
//   device; there is no global or static mutable state, and libGL is not
//   linked. createDevice fails with an Error naming the missing function or
//   the too-old version/profile.
// - Shaders: the same Vulkan-flavoured SPIR-V every backend gets. The backend
//   patches a private copy: fragment OriginUpperLeft -> OriginLowerLeft (so
//   gl_FragCoord.y = row + 0.5 when rendering through an FBO with no Y flip,
//   as in Vulkan), vertex BuiltIn VertexIndex/InstanceIndex -> VertexId/
//   InstanceId (ARB_gl_spirv's names; equal with glDrawArrays first = 0).
//   Then either GL_ARB_gl_spirv (glShaderBinary + glSpecializeShader) or
//   SPIRV-Cross -> "#version 450" GLSL. Both give identical pixels.
//   Bindings: cbuffer b0 -> uniform-buffer binding 0; texture tN -> texture
//   unit 1+N with a nearest or linear CLAMP_TO_EDGE sampler object.
//   Rejected at createPipeline (BindingError): push constants, separate
//   textures/samplers, storage buffers/images, bindings outside the convention,
//   a cbuffer larger than uniformBytes.
// - Formats: RGBA8 (GL_RGBA8), RGBA8_SRGB (GL_SRGB8_ALPHA8), RGBA16F, RGBA32F;
//   immutable storage, one level. upload/download are tightly packed, row 0 =
//   memory row 0 = the top row, no flip; 16F moves raw half bits.
// - GL state the backend changes, and restores before returning (as imgui's
//   GL3 backend does), so the host's context is left as it was:
//     draw():     current program, draw framebuffer, vertex array, viewport 0,
//                 active texture unit, GL_TEXTURE_2D binding and sampler
//                 binding on units 1..textureCount, uniform-buffer binding 0
//                 (indexed range and generic binding), color write mask 0,
//                 polygon mode, clip control, FRAMEBUFFER_SRGB (enabled while
//                 drawing), BLEND(0)/SCISSOR_TEST(0)/DEPTH_TEST/STENCIL_TEST/
//                 CULL_FACE/RASTERIZER_DISCARD/COLOR_LOGIC_OP/DITHER
//                 (disabled while drawing).
//     upload()/download(): pixel pack/unpack store parameters and the
//                 PIXEL_PACK/UNPACK_BUFFER bindings (textures and buffers are
//                 otherwise touched only through direct state access).
//     captureDebugOutput: enables DEBUG_OUTPUT + DEBUG_OUTPUT_SYNCHRONOUS and
//                 installs a debug callback for the device's lifetime (the
//                 previous callback is chained to, and restored with both
//                 enables by the destructor).
//   Never touched: the read framebuffer, texture unit 0.
// - Errors (DeviceOptions::checkErrors): GL's error flags are read, and so
//   cleared, once at the end of createTexture, createPipeline, upload,
//   download and submit (so a frame's draws are checked once, at its
//   submit()). Contract: the host calls postfx with the flags clear
//   (glGetError() == GL_NO_ERROR); a flag postfx finds set is reported as the
//   failure of the call that found it. GL_OUT_OF_MEMORY (or any other error)
//   -> BackendError naming it; the call's new object, if any, is deleted
//   again (GL's state is undefined after an out-of-memory: the host may
//   recreate the context). GL_CONTEXT_LOST -> DeviceLost, and from then on
//   every call that would use the context returns DeviceLost; destroy* and
//   destruction still work. KHR_debug capture, when on, also records them.
// - Threading/context contract: the device uses the context current on the
//   calling thread at createDevice; every call, destruction included, must be
//   made on a thread where that same context is current. Not thread-safe.
// - Resources: destroyTexture/destroyPipeline release at once (GL defers the
//   real release until queued work is done). draw() allocates nothing on the
//   host heap once a target's framebuffer exists (created at its first draw).
//   submit() is glFlush; download() waits implicitly (glGetTextureImage).
// - No context of its own and no libOSMesa: the host brings the context. A
//   headless one for tools, tests and CI is postfx::support::OsmesaContext
//   (support/include/postfx/support/osmesa_context.hpp, library
//   postfx::gl_osmesa; in postfx's source tree only, not installed).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "postfx/device.hpp"
#include "postfx/export.hpp"

namespace postfx::gl {

// The host's loader (glfwGetProcAddress, eglGetProcAddress,
// support::OsmesaContext::procAddress(), ...).
using GetProcAddress = void* (*)(const char* name);

// Auto: GL_ARB_gl_spirv when advertised, else SPIRV-Cross GLSL 450.
enum class ShaderPath { Auto, Spirv, Glsl };

struct DeviceOptions {
  GetProcAddress getProcAddress = nullptr;  // required
  ShaderPath shaderPath = ShaderPath::Auto;
  // Install a KHR_debug callback (the context should be a debug context)
  // collecting ERROR-type and HIGH-severity messages into debugMessages().
  bool captureDebugOutput = false;
  // Read glGetError where the checklist's "Errors" says; false leaves GL's
  // error flags to the host (errors then go unnoticed by postfx).
  bool checkErrors = true;
};

class POSTFX_GL_API GlDevice final : public postfx::Device {
 public:
  ~GlDevice() override;

  const DeviceInfo& info() const override;

  Result<TextureHandle> createTexture(const TextureDesc& desc) override;
  void destroyTexture(TextureHandle texture) override;
  Result<TextureDesc> describe(TextureHandle texture) const override;
  Status upload(TextureHandle texture, std::span<const uint8_t> bytes) override;
  Status download(TextureHandle texture, std::span<uint8_t> bytes) override;

  Result<PipelineHandle> createPipeline(const PipelineDesc& desc) override;
  void destroyPipeline(PipelineHandle pipeline) override;

  Status draw(const PassDesc& pass) override;
  Status submit() override;

  // Wrap a host-owned GL_TEXTURE_2D (its level 0 must match desc: size and
  // internal format). destroyTexture forgets it without deleting it.
  Result<TextureHandle> importTexture(uint32_t glTextureName, const TextureDesc& desc);
  // The name of the GL_TEXTURE_2D behind a live handle (InvalidHandle
  // otherwise): for a texture postfx created, valid until destroyTexture or,
  // for a chain's output, until the chain's next apply/insert/remove; for an
  // imported one, the host's own name. The host may read it (bind it for
  // sampling, attach it to a read framebuffer, glGetTextureImage) but must
  // not delete it, re-specify it or change its parameters.
  Result<uint32_t> nativeTexture(TextureHandle texture) const;
  // Captured KHR_debug messages (captureDebugOutput), oldest first, capped.
  const std::vector<std::string>& debugMessages() const;
  // Spirv or Glsl: the path chosen at creation.
  ShaderPath activeShaderPath() const;

  struct POSTFX_INTERNAL Impl;  // private (src/gl_device_impl.hpp)

 private:
  POSTFX_INTERNAL explicit GlDevice(std::unique_ptr<Impl> impl);
  friend Result<std::unique_ptr<GlDevice>> createDevice(const DeviceOptions& options);

  std::unique_ptr<Impl> impl_;
};

// Uses the GL context current on the calling thread.
POSTFX_GL_API Result<std::unique_ptr<GlDevice>> createDevice(const DeviceOptions& options);

}  // namespace postfx::gl
