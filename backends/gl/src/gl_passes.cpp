// draw(): one full-screen triangle into the whole target, through the target's
// cached FBO with no Y flip. Validation happens before any GL call, so an
// invalid pass draws nothing. Steady state allocates nothing on the host heap
// (errors, and a target's first FBO, are the only allocating paths).
#include <string>

#include "gl_device_impl.hpp"
#include "gl_state_guard.hpp"

namespace postfx::gl {
namespace {

Error passError(ErrorCode code, const PipelineRecord* p, const std::string& what) {
  return makeError(code, "draw" + (p != nullptr ? " " + p->label : std::string()) + ": " + what);
}

Status ensureFramebuffer(const GlFunctions& gl, TextureRecord& t, const PipelineRecord& p) {
  if (t.fbo != 0) return okStatus();
  gl.CreateFramebuffers(1, &t.fbo);
  gl.NamedFramebufferTexture(t.fbo, GL_COLOR_ATTACHMENT0, t.name, 0);
  gl.NamedFramebufferDrawBuffer(t.fbo, GL_COLOR_ATTACHMENT0);
  const GLenum status = gl.CheckNamedFramebufferStatus(t.fbo, GL_DRAW_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    gl.DeleteFramebuffers(1, &t.fbo);
    t.fbo = 0;
    return passError(ErrorCode::BackendError, &p,
                     "the target's framebuffer is incomplete (status " + std::to_string(status) + ")");
  }
  return okStatus();
}

}  // namespace

Status GlDevice::draw(const PassDesc& pass) {
  Impl& s = *impl_;
  const GlFunctions& gl = s.gl;
  POSTFX_TRY(s.usable("draw"));  // GL errors of draws are read at submit()/download()

  auto pit = s.pipelines.find(pass.pipeline.id);
  if (pit == s.pipelines.end()) return checkDrawPipeline(pass, nullptr);
  const PipelineRecord& p = pit->second;
  const PipelineShape shape{p.name, p.textureCount, p.uniformBytes, p.targetFormat};
  auto tit = s.textures.find(pass.target.id);
  POSTFX_TRY(checkDrawTarget(pass, shape, tit == s.textures.end() ? nullptr : &tit->second.desc));
  TextureRecord& target = tit->second;
  GLuint inputNames[kMaxPassInputs] = {};
  GLuint inputSamplers[kMaxPassInputs] = {};
  for (size_t i = 0; i < pass.inputs.size(); ++i) {
    const PassInput& in = pass.inputs[i];
    auto it = s.textures.find(in.texture.id);
    POSTFX_TRY(checkDrawInput(pass, shape, i, it != s.textures.end()));
    inputNames[i] = it->second.name;
    inputSamplers[i] = s.samplers[static_cast<int>(in.filter)];
  }
  POSTFX_TRY(ensureFramebuffer(gl, target, p));

  s.debug.scope = p.drawScope.c_str();
  {
    DrawStateGuard guard(gl, p.textureCount, p.ubo != 0);
    gl.UseProgram(p.program);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target.fbo);
    gl.BindVertexArray(s.vao);
    gl.ViewportIndexedf(0, 0.0f, 0.0f, static_cast<GLfloat>(target.desc.width),
                        static_cast<GLfloat>(target.desc.height));
    if (p.ubo != 0) {
      // Ordered after earlier draws that read the old contents (GL semantics).
      gl.NamedBufferSubData(p.ubo, 0, static_cast<GLsizeiptr>(pass.uniforms.size()), pass.uniforms.data());
      gl.BindBufferBase(GL_UNIFORM_BUFFER, 0, p.ubo);
    }
    for (uint32_t i = 0; i < p.textureCount; ++i) {
      gl.ActiveTexture(GL_TEXTURE1 + i);  // register(t i) = binding 1+i = unit 1+i
      gl.BindTexture(GL_TEXTURE_2D, inputNames[i]);
      gl.BindSampler(1 + i, inputSamplers[i]);
    }
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
  }
  s.debug.scope = nullptr;
  return okStatus();
}

}  // namespace postfx::gl
