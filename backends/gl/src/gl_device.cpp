// Device creation and teardown: load the function table, pick the shader path,
// create the objects every draw shares (empty VAO, two sampler objects).
#include <algorithm>
#include <string>

#include "gl_device_impl.hpp"

namespace postfx::gl {
namespace {

GLuint createSampler(const GlFunctions& gl, GLint filter) {
  GLuint s = 0;
  gl.CreateSamplers(1, &s);
  gl.SamplerParameteri(s, GL_TEXTURE_MIN_FILTER, filter);  // no mipmaps
  gl.SamplerParameteri(s, GL_TEXTURE_MAG_FILTER, filter);
  gl.SamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.SamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.SamplerParameteri(s, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  return s;
}

}  // namespace

const char* glErrorName(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_CONTEXT_LOST: return "GL_CONTEXT_LOST";
    default: return "an unknown GL error";
  }
}

Status GlDevice::Impl::takeErrors(std::string_view what) {
  if (!checkErrors) return okStatus();
  GLenum first = GL_NO_ERROR;
  // An implementation may hold several flags; each read clears one. Bounded,
  // since a lost context may keep answering GL_CONTEXT_LOST.
  for (int i = 0; i < 8; ++i) {
    const GLenum e = gl.GetError();
    if (e == GL_NO_ERROR) break;
    if (first == GL_NO_ERROR || e == GL_CONTEXT_LOST) first = e;
    if (e == GL_CONTEXT_LOST) break;
  }
  if (first == GL_NO_ERROR) return okStatus();
  if (first == GL_CONTEXT_LOST) {
    if (lost.empty()) lost = std::string(what);
    return usable(what);
  }
  return makeError(ErrorCode::BackendError,
                   std::string(what) + ": GL reported " + glErrorName(first) +
                       (first == GL_OUT_OF_MEMORY ? " (the GL's state is undefined after it; the host may recreate "
                                                    "the context)"
                                                  : ""));
}

Status GlDevice::Impl::usable(std::string_view what) const {
  if (lost.empty()) return okStatus();
  return makeError(ErrorCode::DeviceLost, std::string(what) + ": the GL context was lost (GL_CONTEXT_LOST during " +
                                              lost + "); the device refuses all work: destroy the chains and the "
                                              "device, then create a new context");
}

std::string quoteName(const std::string& name) {
  return "'" + (name.empty() ? std::string("(unnamed)") : name) + "'";
}

Result<std::unique_ptr<GlDevice>> createDevice(const DeviceOptions& options) {
  auto impl = std::make_unique<GlDevice::Impl>();
  impl->checkErrors = options.checkErrors;
  POSTFX_TRY(loadGlFunctions(options.getProcAddress, impl->gl));
  const GlFunctions& gl = impl->gl;

  const bool spirvAvailable = gl.SpecializeShader != nullptr;
  switch (options.shaderPath) {
    case ShaderPath::Auto:
      impl->path = spirvAvailable ? ShaderPath::Spirv : ShaderPath::Glsl;
      break;
    case ShaderPath::Spirv:
      if (!spirvAvailable) {
        return makeError(ErrorCode::Unsupported,
                         "gl::createDevice: ShaderPath::Spirv requested but the context does "
                         "not advertise GL_ARB_gl_spirv");
      }
      impl->path = ShaderPath::Spirv;
      break;
    case ShaderPath::Glsl:
      impl->path = ShaderPath::Glsl;
      break;
    default:
      return makeError(ErrorCode::InvalidArgument, "gl::createDevice: unknown ShaderPath value");
  }

  GLint fragmentUnits = 0;
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &impl->maxTextureSize);
  gl.GetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &impl->maxUniformBlockSize);
  gl.GetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &fragmentUnits);
  // Unit 0 is left to the host; inputs use units 1..n.
  impl->maxPassInputs =
      fragmentUnits > 1 ? std::min<uint32_t>(kMaxPassInputs, static_cast<uint32_t>(fragmentUnits - 1)) : 0;

  if (options.captureDebugOutput) installDebugCapture(gl, impl->debug);

  gl.CreateVertexArrays(1, &impl->vao);
  impl->samplers[static_cast<int>(Filter::Nearest)] = createSampler(gl, GL_NEAREST);
  impl->samplers[static_cast<int>(Filter::Linear)] = createSampler(gl, GL_LINEAR);
  if (impl->vao == 0 || impl->samplers[0] == 0 || impl->samplers[1] == 0) {
    auto error = makeError(ErrorCode::BackendError,
                           "gl::createDevice: glCreateVertexArrays/glCreateSamplers returned 0");
    GlDevice cleanup(std::move(impl));  // its destructor releases what exists
    return error;
  }

  const auto* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  impl->info.backend = impl->path == ShaderPath::Spirv ? "gl-spirv" : "gl-glsl";
  impl->info.deviceName = renderer != nullptr ? renderer : "unknown GL renderer";
  impl->info.maxTextureSize = static_cast<uint32_t>(impl->maxTextureSize);
  return std::unique_ptr<GlDevice>(new GlDevice(std::move(impl)));
}

GlDevice::GlDevice(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

GlDevice::~GlDevice() {
  if (!impl_) return;
  Impl& s = *impl_;
  const GlFunctions& gl = s.gl;
  for (auto& [id, p] : s.pipelines) s.deletePipeline(p);
  for (auto& [id, t] : s.textures) s.deleteTexture(t);
  s.pipelines.clear();
  s.textures.clear();
  if (s.samplers[0] != 0 || s.samplers[1] != 0) gl.DeleteSamplers(2, s.samplers);
  if (s.vao != 0) gl.DeleteVertexArrays(1, &s.vao);
  removeDebugCapture(gl, s.debug);
}

void GlDevice::Impl::deleteTexture(TextureRecord& t) {
  if (t.fbo != 0) gl.DeleteFramebuffers(1, &t.fbo);
  if (t.owned && t.name != 0) gl.DeleteTextures(1, &t.name);
  t.fbo = 0;
  t.name = 0;
}

void GlDevice::Impl::deletePipeline(PipelineRecord& p) {
  if (p.ubo != 0) gl.DeleteBuffers(1, &p.ubo);
  if (p.program != 0) gl.DeleteProgram(p.program);
  p.ubo = 0;
  p.program = 0;
}

const DeviceInfo& GlDevice::info() const { return impl_->info; }

Status GlDevice::submit() {
  POSTFX_TRY(impl_->usable("submit"));
  impl_->gl.Flush();
  // Once per frame: what the frame's draws (and anything since the last
  // check) reported, e.g. GL_OUT_OF_MEMORY.
  return impl_->takeErrors("submit");
}

const std::vector<std::string>& GlDevice::debugMessages() const { return impl_->debug.messages; }

ShaderPath GlDevice::activeShaderPath() const { return impl_->path; }

}  // namespace postfx::gl
