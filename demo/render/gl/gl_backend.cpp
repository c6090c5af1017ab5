// The GL DemoBackend: a postfx host on a GL 4.5 core context (headless OSMesa
// or the application's GLFW window). Per frame: the scene pass into the host's
// own textures (gl_scene_pass.hpp), chain.apply on the same context with those
// textures imported into the postfx GlDevice, then, windowed, a vertically
// flipped blit of the chain's output to the window (memory row 0 is the
// image's top, the window's origin is bottom-left) and glfwSwapBuffers, and
// finally glFinish so frame() returns a completed frame.
//
// Presenting: the blit runs with FRAMEBUFFER_SRGB enabled, so on an
// sRGB-capable default framebuffer (GLFW_SRGB_CAPABLE) linear output is
// encoded (an RGBA8_SRGB output is decoded and re-encoded: unchanged).
//
// KHR_debug: the GlDevice is created with captureDebugOutput =
// BackendOptions::validation; its callback sees every message of the context,
// the host's own calls included, so debugMessages() is the device's list.
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "postfx/color.hpp"
#include "postfx/image.hpp"
#include "render/demo_backend.hpp"
#include "render/gl/gl_host_context.hpp"
#include "render/gl/gl_host_functions.hpp"
#include "render/gl/gl_scene_assets.hpp"
#include "render/gl/gl_scene_pass.hpp"
#include "render/gl/gl_scene_targets.hpp"

namespace postfx::demo {
namespace {

using namespace glhost;

Error backendError(ErrorCode code, const std::string& what) { return makeError(code, "gl demo backend: " + what); }

class GlBackend final : public DemoBackend {
 public:
  GlBackend(std::unique_ptr<HostContext> context, std::unique_ptr<postfx::gl::GlDevice> device,
            std::unique_ptr<HostFunctions> functions)
      : context_(std::move(context)),
        device_(std::move(device)),
        gl_(std::move(functions)),
        assets_(std::make_unique<SceneAssets>(*gl_)),
        pass_(std::make_unique<ScenePass>(*gl_)),
        targets_(std::make_unique<SceneTargets>(*gl_, *device_)) {}

  ~GlBackend() override {
    context_->makeCurrent();  // every GL object goes on its own context
    if (presentFbo_ != 0) gl_->DeleteFramebuffers(1, &presentFbo_);
    targets_.reset();  // destroys the imports while the device lives
    pass_.reset();
    assets_.reset();
    device_.reset();
  }

  Status init() { return assets_->createShared(); }

  const char* name() const override { return "gl"; }
  postfx::Device& device() override { return *device_; }
  Status setScene(const RenderScene& scene) override { return assets_->upload(scene); }

  Result<FrameResult> frame(const FrameDesc& frame, const BufferSet& buffers, uint32_t width, uint32_t height,
                            Chain& chain, double time, double dt) override {
    framed_ = false;
    POSTFX_TRY(targets_->ensure(width, height, buffers, stats_));
    POSTFX_TRY(assets_->updateDynamic(frame.dynamicVertices));
    assets_->setCelSteps(frame.shading.celSteps);
    POSTFX_TRY(pass_->draw(frame, *assets_, *targets_, stats_));

    FrameInputs inputs;
    inputs.color = targets_->imported(SceneBuffer::Color);
    inputs.time = time;
    inputs.dt = dt;
    inputs.depth = targets_->imported(SceneBuffer::Depth);
    inputs.normals = targets_->imported(SceneBuffer::Normals);
    inputs.velocity = targets_->imported(SceneBuffer::Velocity);
    inputs.masks = targets_->imported(SceneBuffer::Masks);
    auto output = chain.apply(inputs);
    if (!output.ok()) return output.error();
    auto desc = device_->describe(*output);
    if (!desc.ok()) return desc.error();
    if (context_->windowed()) POSTFX_TRY(present(*output, *desc));
    gl_->Finish();
    framed_ = true;
    return FrameResult{*output, desc->format};
  }

  Status readOutput(const FrameResult& result, std::vector<uint8_t>& rgba8) override {
    auto desc = device_->describe(result.output);
    if (!desc.ok()) return desc.error();
    Image image(desc->width, desc->height, desc->format);
    POSTFX_TRY(device_->download(result.output, image.bytes));
    if (desc->format == Format::RGBA8_SRGB) {
      rgba8 = std::move(image.bytes);  // already what is asked for, as stored
    } else {
      rgba8 = encode(decode(image), Format::RGBA8_SRGB).bytes;  // clamp, exact sRGB curve, round to nearest
    }
    return okStatus();
  }

  Status readBuffer(SceneBuffer which, std::vector<float>& rgba) override {
    if (!framed_ || !inSet(targets_->set(), which)) {
      return backendError(ErrorCode::InvalidArgument, std::string("readBuffer: the last frame did not render '") +
                                                          toString(which) + "'");
    }
    const TextureHandle handle = targets_->imported(which);
    Image image(targets_->width(), targets_->height(), formatOf(which));
    POSTFX_TRY(device_->download(handle, image.bytes));
    const size_t values = image.pixelCount() * 4;
    rgba.resize(values);
    switch (image.format) {
      case Format::RGBA32F:
        std::memcpy(rgba.data(), image.bytes.data(), values * sizeof(float));
        break;
      case Format::RGBA16F:
        for (size_t i = 0; i < values; ++i) {
          uint16_t bits = 0;
          std::memcpy(&bits, image.bytes.data() + 2 * i, 2);
          rgba[i] = halfToFloat(bits);
        }
        break;
      case Format::RGBA8_UNORM:
      case Format::RGBA8_SRGB:  // not a scene buffer format; stored codes / 255
        for (size_t i = 0; i < values; ++i) rgba[i] = static_cast<float>(image.bytes[i]) / 255.0f;
        break;
    }
    return okStatus();
  }

  const RenderStats& stats() const override { return stats_; }
  std::vector<std::string> debugMessages() const override { return device_->debugMessages(); }
  bool windowed() const override { return context_->windowed(); }

 private:
  Status present(TextureHandle output, const TextureDesc& desc) {
    int windowWidth = 0, windowHeight = 0;
    context_->framebufferSize(windowWidth, windowHeight);
    if (windowWidth <= 0 || windowHeight <= 0) return okStatus();  // minimised
    auto texture = device_->nativeTexture(output);
    if (!texture.ok()) return texture.error();
    if (presentFbo_ == 0) gl_->CreateFramebuffers(1, &presentFbo_);
    gl_->NamedFramebufferTexture(presentFbo_, GL_COLOR_ATTACHMENT0, *texture, 0);
    gl_->NamedFramebufferReadBuffer(presentFbo_, GL_COLOR_ATTACHMENT0);
    const auto w = static_cast<GLint>(desc.width), h = static_cast<GLint>(desc.height);
    const bool sameSize = w == windowWidth && h == windowHeight;
    gl_->Disable(GL_SCISSOR_TEST);
    gl_->Enable(GL_FRAMEBUFFER_SRGB);
    // Source row 0 (the image's top) goes to the window's top row.
    gl_->BlitNamedFramebuffer(presentFbo_, 0, 0, 0, w, h, 0, windowHeight, windowWidth, 0, GL_COLOR_BUFFER_BIT,
                              sameSize ? GL_NEAREST : GL_LINEAR);
    gl_->Disable(GL_FRAMEBUFFER_SRGB);
    // The chain's texture may be released before the next frame: detach it.
    gl_->NamedFramebufferTexture(presentFbo_, GL_COLOR_ATTACHMENT0, 0, 0);
    context_->swapBuffers();
    return okStatus();
  }

  std::unique_ptr<HostContext> context_;
  std::unique_ptr<postfx::gl::GlDevice> device_;
  std::unique_ptr<HostFunctions> gl_;
  std::unique_ptr<SceneAssets> assets_;
  std::unique_ptr<ScenePass> pass_;
  std::unique_ptr<SceneTargets> targets_;
  GLuint presentFbo_ = 0;
  RenderStats stats_;
  bool framed_ = false;
};

}  // namespace

Result<std::unique_ptr<DemoBackend>> createGlBackend(const BackendOptions& options) {
  auto context = HostContext::create(options.window);
  if (!context.ok()) return context.error();
  postfx::gl::DeviceOptions deviceOptions;
  deviceOptions.getProcAddress = (*context)->procAddress();
  deviceOptions.shaderPath = postfx::gl::ShaderPath::Auto;
  deviceOptions.captureDebugOutput = options.validation;
  // createDevice checks the version (4.5) and the core profile first.
  auto device = postfx::gl::createDevice(deviceOptions);
  if (!device.ok()) return device.error();
  auto functions = std::make_unique<HostFunctions>();
  POSTFX_TRY(loadHostFunctions((*context)->procAddress(), *functions));
  auto backend = std::make_unique<GlBackend>(std::move(*context), std::move(*device), std::move(functions));
  POSTFX_TRY(backend->init());
  return std::unique_ptr<DemoBackend>(std::move(backend));
}

}  // namespace postfx::demo
