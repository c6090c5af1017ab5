// The demo is the host: a DemoBackend owns the graphics context (a GL context
// or a Vulkan instance/device/queue, headless or on a GLFW window), renders
// the scene buffers the chain asks for into its own images, hands them to
// postfx through the public host-integration API (Vulkan: importImage +
// beginFrame(cmd) recording into the host's command buffer; GL: importTexture
// of host textures on the current context), and presents the chain's output
// when it has a window.
//
// Frame contract (both backends): frame() renders exactly the buffers in
// `buffers` (plus colour), runs `chain` on them and, windowed, presents the
// output. After frame() returns the frame has completed on the device (the
// demo waits each frame: it is deterministic, not a throughput benchmark), so
// readOutput()/readBuffer() may be called.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "postfx/chain.hpp"
#include "postfx/device.hpp"
#include "postfx/error.hpp"
#include "render/render_types.hpp"

struct GLFWwindow;

namespace postfx::demo {

enum class SceneBuffer : uint8_t { Color, Depth, Normals, Velocity, Masks };
const char* toString(SceneBuffer b);  // "color", "depth", ...

struct FrameResult {
  TextureHandle output;   // the chain's output (a postfx texture: the chain's or the colour import)
  Format outputFormat = Format::RGBA16F;
};

class DemoBackend {
 public:
  virtual ~DemoBackend() = default;
  DemoBackend() = default;
  DemoBackend(const DemoBackend&) = delete;
  DemoBackend& operator=(const DemoBackend&) = delete;

  // "vulkan" or "gl".
  virtual const char* name() const = 0;
  // The postfx device on the host's context; chains are built on it.
  virtual postfx::Device& device() = 0;

  // Uploads meshes, materials and images (replaces a previous scene).
  virtual Status setScene(const RenderScene& scene) = 0;

  // Renders one frame at width x height (host images are (re)created when the
  // size or the buffer set changes, never otherwise), then applies `chain`
  // with FrameInputs{color, time, dt, depth, normals, velocity, masks}.
  virtual Result<FrameResult> frame(const FrameDesc& frame, const BufferSet& buffers, uint32_t width,
                                    uint32_t height, Chain& chain, double time, double dt) = 0;

  // After frame(): the chain's output as RGBA8 sRGB-encoded (float outputs
  // clamped to [0,1] and encoded exactly), rows top first.
  virtual Status readOutput(const FrameResult& result, std::vector<uint8_t>& rgba8) = 0;
  // After frame(): one rendered scene buffer as float RGBA (width*height*4),
  // rows top first, exactly as stored (fp16 widened). Refused (InvalidArgument)
  // for a buffer the last frame did not render.
  virtual Status readBuffer(SceneBuffer which, std::vector<float>& rgba) = 0;

  virtual const RenderStats& stats() const = 0;

  // Every validation / KHR_debug message of severity warning or error seen so
  // far (the host's own and postfx's device's), one line each.
  virtual std::vector<std::string> debugMessages() const = 0;

  virtual bool windowed() const { return false; }
};

struct BackendOptions {
  std::string backend = "vulkan";  // "vulkan" or "gl"
  bool validation = false;          // Vulkan: VK_LAYER_KHRONOS_validation (fails if absent);
                                    // GL: KHR_debug capture. Messages: debugMessages().
  GLFWwindow* window = nullptr;     // null: headless (OSMesa / no surface); else present to it
};

Result<std::unique_ptr<DemoBackend>> createVulkanBackend(const BackendOptions& options);
Result<std::unique_ptr<DemoBackend>> createGlBackend(const BackendOptions& options);
Result<std::unique_ptr<DemoBackend>> createBackend(const BackendOptions& options);

}  // namespace postfx::demo
