#include "render/gl/gl_scene_pass.hpp"

#include <cstring>
#include <string>

#include "render/scene_uniforms.hpp"
#include "render/scene_shaders.hpp"

namespace postfx::demo::glhost {
namespace {

std::string infoLog(const HostFunctions& gl, GLuint object, bool program) {
  GLint length = 0;
  (program ? gl.GetProgramiv : gl.GetShaderiv)(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) (program ? gl.GetProgramInfoLog : gl.GetShaderInfoLog)(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  for (char& c : log) c = c == '\n' ? ' ' : c;
  return log.empty() ? "(empty info log)" : log;
}

Result<GLuint> specialize(const HostFunctions& gl, GLenum type, std::span<const uint32_t> words, const char* entry,
                          const std::string& what) {
  const GLuint shader = gl.CreateShader(type);
  if (shader == 0) return makeError(ErrorCode::BackendError, "gl demo backend: glCreateShader failed for " + what);
  gl.ShaderBinary(1, &shader, GL_SHADER_BINARY_FORMAT_SPIR_V_ARB, words.data(),
                  static_cast<GLsizei>(words.size() * sizeof(uint32_t)));
  gl.SpecializeShader(shader, entry, 0, nullptr, nullptr);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    Error e = makeError(ErrorCode::CompileError, "gl demo backend: glSpecializeShader(" + what + ", '" + entry +
                                                     "') failed: " + infoLog(gl, shader, false));
    gl.DeleteShader(shader);
    return e;
  }
  return shader;
}

unsigned variantIndex(const BufferSet& b) {
  return (b.depth ? 1u : 0u) | (b.normals ? 2u : 0u) | (b.velocity ? 4u : 0u) | (b.masks ? 8u : 0u);
}

}  // namespace

ScenePass::ScenePass(const HostFunctions& gl) : gl_(gl) {}

ScenePass::~ScenePass() {
  for (GLuint p : programs_) {
    if (p != 0) gl_.DeleteProgram(p);
  }
  if (ring_ != 0) gl_.DeleteBuffers(1, &ring_);
}

Result<GLuint> ScenePass::programFor(const BufferSet& set) {
  const unsigned index = variantIndex(set);
  if (programs_[index] != 0) return programs_[index];
  const std::string variant = "scene fragment variant " + std::to_string(index);
  auto vs = specialize(gl_, GL_VERTEX_SHADER, sceneVertexShader(set), "VSMain", "scene vertex shader");
  if (!vs.ok()) return vs.error();
  auto fs = specialize(gl_, GL_FRAGMENT_SHADER, sceneFragmentShader(set), "PSMain", variant);
  if (!fs.ok()) {
    gl_.DeleteShader(*vs);
    return fs.error();
  }
  const GLuint program = gl_.CreateProgram();
  gl_.AttachShader(program, *vs);
  gl_.AttachShader(program, *fs);
  gl_.LinkProgram(program);
  gl_.DetachShader(program, *vs);
  gl_.DetachShader(program, *fs);
  gl_.DeleteShader(*vs);
  gl_.DeleteShader(*fs);
  GLint linked = GL_FALSE;
  gl_.GetProgramiv(program, GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    Error e = makeError(ErrorCode::CompileError,
                        "gl demo backend: linking the scene program (" + variant + ") failed: " +
                            infoLog(gl_, program, true));
    gl_.DeleteProgram(program);
    return e;
  }
  programs_[index] = program;
  return program;
}

Status ScenePass::reserveRing(size_t draws) {
  if (stride_ == 0) {
    GLint alignment = 0;
    gl_.GetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
    const size_t a = alignment > 0 ? static_cast<size_t>(alignment) : 256;
    stride_ = (sizeof(DrawUniforms) + a - 1) / a * a;
  }
  if (draws <= ringCapacity_ && ring_ != 0) return okStatus();
  size_t capacity = ringCapacity_ == 0 ? 64 : ringCapacity_;
  while (capacity < draws) capacity *= 2;
  if (ring_ != 0) gl_.DeleteBuffers(1, &ring_);
  ring_ = 0;
  gl_.CreateBuffers(1, &ring_);
  gl_.NamedBufferStorage(ring_, static_cast<GLsizeiptr>(capacity * stride_), nullptr, GL_DYNAMIC_STORAGE_BIT);
  if (ring_ == 0) return makeError(ErrorCode::BackendError, "gl demo backend: glCreateBuffers returned 0");
  ringCapacity_ = capacity;
  staging_.assign(capacity * stride_, 0);
  return okStatus();
}

void ScenePass::setFixedState(const SceneTargets& targets) {
  const AttachmentSlots slots = attachmentSlots(targets.set());
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, targets.framebuffer());
  gl_.Viewport(0, 0, static_cast<GLsizei>(targets.width()), static_cast<GLsizei>(targets.height()));
  gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.DepthMask(GL_TRUE);
  gl_.FrontFace(GL_CW);  // glTF's CCW front after the y-flipping projection (see the header)
  gl_.CullFace(GL_BACK);
  gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  for (GLenum cap : {GL_BLEND, GL_FRAMEBUFFER_SRGB, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_DITHER, GL_DEPTH_CLAMP,
                     GL_POLYGON_OFFSET_FILL, GL_RASTERIZER_DISCARD, GL_COLOR_LOGIC_OP, GL_SAMPLE_ALPHA_TO_COVERAGE,
                     GL_PRIMITIVE_RESTART, GL_MULTISAMPLE}) {
    gl_.Disable(cap);
  }
  for (GLuint i = 0; i < slots.colorCount; ++i) gl_.ColorMaski(i, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

Status ScenePass::draw(const FrameDesc& frame, const SceneAssets& assets, const SceneTargets& targets,
                       RenderStats& stats) {
  const auto& meshes = assets.meshes();
  for (size_t i = 0; i < frame.draws.size(); ++i) {
    if (frame.draws[i].mesh >= meshes.size()) {
      return makeError(ErrorCode::InvalidArgument, "gl demo backend: frame: draw " + std::to_string(i) +
                                                       " uses mesh " + std::to_string(frame.draws[i].mesh) +
                                                       ", the scene has " + std::to_string(meshes.size()));
    }
  }
  auto program = programFor(targets.set());
  if (!program.ok()) return program.error();
  POSTFX_TRY(reserveRing(frame.draws.size()));

  for (size_t i = 0; i < frame.draws.size(); ++i) {
    const DrawCall& d = frame.draws[i];
    const DrawUniforms u =
        drawUniforms(frame, d, assets.materials()[meshes[d.mesh].material], targets.width(), targets.height());
    std::memcpy(staging_.data() + i * stride_, &u, sizeof u);
  }
  if (!frame.draws.empty()) {
    gl_.NamedBufferSubData(ring_, 0, static_cast<GLsizeiptr>(frame.draws.size() * stride_), staging_.data());
  }

  setFixedState(targets);
  targets.clear(frame.sky);
  gl_.UseProgram(*program);
  gl_.BindSampler(1, assets.materialSampler());
  gl_.BindSampler(2, assets.materialSampler());
  gl_.BindSampler(3, assets.celSampler());
  gl_.BindTextureUnit(3, assets.celLookup());
  for (size_t i = 0; i < frame.draws.size(); ++i) {
    const MeshBuffers& mesh = meshes[frame.draws[i].mesh];
    const RenderMaterial& material = assets.materials()[mesh.material];
    if (material.doubleSided) {
      gl_.Disable(GL_CULL_FACE);
    } else {
      gl_.Enable(GL_CULL_FACE);
    }
    gl_.BindTextureUnit(1, assets.imageTexture(material.baseTexture));
    gl_.BindTextureUnit(2, assets.imageTexture(material.emissiveTexture));
    gl_.BindBufferRange(GL_UNIFORM_BUFFER, 0, ring_, static_cast<GLintptr>(i * stride_),
                        static_cast<GLsizeiptr>(sizeof(DrawUniforms)));
    gl_.BindVertexArray(mesh.vao);
    gl_.DrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  gl_.BindVertexArray(0);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  stats.scenePasses = 1;
  stats.drawCalls = static_cast<uint32_t>(frame.draws.size());
  return okStatus();
}

}  // namespace postfx::demo::glhost
