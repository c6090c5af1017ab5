// Pipelines: validate and patch the SPIR-V (gl_spirv.cpp), build a GL program
// on the active path, and create the pipeline's uniform buffer.
//   Spirv path: glShaderBinary(GL_SHADER_BINARY_FORMAT_SPIR_V) +
//               glSpecializeShader(entry), then glLinkProgram.
//   Glsl path:  SPIRV-Cross of the same patched words -> #version 450 ->
//               glShaderSource/glCompileShader, then glLinkProgram.
#include <string>
#include <vector>

#include "gl_device_impl.hpp"
#include "gl_spirv.hpp"

namespace postfx::gl {
namespace {

std::string shaderLog(const GlFunctions& gl, GLuint shader) {
  GLint length = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) gl.GetShaderInfoLog(shader, length, nullptr, log.data());
  return oneLine(std::move(log));
}

std::string programLog(const GlFunctions& gl, GLuint program) {
  GLint length = 0;
  gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) gl.GetProgramInfoLog(program, length, nullptr, log.data());
  return oneLine(std::move(log));
}

// One compiled shader object, or an Error naming the stage and pipeline.
Result<GLuint> compileStage(const GlFunctions& gl, ShaderPath path, Stage stage,
                            const std::vector<uint32_t>& words, const std::string& glsl,
                            const std::string& entry, const std::string& label) {
  const GLenum type = stage == Stage::Vertex ? GL_VERTEX_SHADER : GL_FRAGMENT_SHADER;
  const GLuint shader = gl.CreateShader(type);
  if (shader == 0) {
    return makeError(ErrorCode::BackendError, std::string("glCreateShader(") + stageName(stage) +
                                                  ") returned 0 for " + label);
  }
  const char* step = nullptr;
  if (path == ShaderPath::Spirv) {
    gl.ShaderBinary(1, &shader, GL_SHADER_BINARY_FORMAT_SPIR_V, words.data(),
                    static_cast<GLsizei>(words.size() * sizeof(uint32_t)));
    gl.SpecializeShader(shader, entry.c_str(), 0, nullptr, nullptr);
    step = "glSpecializeShader";
  } else {
    const char* source = glsl.c_str();
    const auto length = static_cast<GLint>(glsl.size());
    gl.ShaderSource(shader, 1, &source, &length);
    gl.CompileShader(shader);
    step = "glCompileShader";
  }
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    auto error = makeError(ErrorCode::BackendError, std::string(step) + " failed for " + label + " (" +
                                                        stageName(stage) + "): " + shaderLog(gl, shader));
    gl.DeleteShader(shader);
    return error;
  }
  return shader;
}

Result<GLuint> linkProgram(const GlFunctions& gl, GLuint vs, GLuint fs, const std::string& label,
                           const std::string& debugName) {
  const GLuint program = gl.CreateProgram();
  if (program == 0) return makeError(ErrorCode::BackendError, "glCreateProgram returned 0 for " + label);
  gl.AttachShader(program, vs);
  gl.AttachShader(program, fs);
  gl.LinkProgram(program);
  gl.DetachShader(program, vs);
  gl.DetachShader(program, fs);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    auto error = makeError(ErrorCode::BackendError,
                           "glLinkProgram failed for " + label + ": " + programLog(gl, program));
    gl.DeleteProgram(program);
    return error;
  }
  if (!debugName.empty()) {
    gl.ObjectLabel(GL_PROGRAM, program, static_cast<GLsizei>(debugName.size()), debugName.data());
  }
  return program;
}

Status checkDesc(const GlDevice::Impl& s, const PipelineDesc& d, const std::string& name) {
  return checkPipelineDesc(d, {s.maxPassInputs, static_cast<uint32_t>(s.maxUniformBlockSize)}, name);
}

}  // namespace

Result<PipelineHandle> GlDevice::createPipeline(const PipelineDesc& desc) {
  Impl& s = *impl_;
  POSTFX_TRY(s.usable("createPipeline"));
  const GlFunctions& gl = s.gl;
  PipelineRecord p;
  p.name = desc.debugName.empty() ? std::string("(unnamed)") : desc.debugName;
  p.label = quoteName(desc.debugName);
  p.drawScope = "draw " + p.label;
  p.textureCount = desc.textureCount;
  p.uniformBytes = desc.uniformBytes;
  p.targetFormat = desc.targetFormat;
  POSTFX_TRY(checkDesc(s, desc, p.name));

  const std::vector<uint32_t> vsWords = patchForGl(desc.vertexSpirv, Stage::Vertex);
  const std::vector<uint32_t> fsWords = patchForGl(desc.fragmentSpirv, Stage::Fragment);
  const bool glsl = s.path == ShaderPath::Glsl;
  auto vsSource = inspectModule(
      vsWords, {Stage::Vertex, desc.vertexEntry, desc.textureCount, desc.uniformBytes, p.label}, glsl);
  if (!vsSource.ok()) return vsSource.error();
  auto fsSource = inspectModule(
      fsWords, {Stage::Fragment, desc.fragmentEntry, desc.textureCount, desc.uniformBytes, p.label}, glsl);
  if (!fsSource.ok()) return fsSource.error();

  // Debug messages raised while building carry the pipeline's name.
  const std::string scope = "createPipeline " + p.label;
  s.debug.scope = scope.c_str();
  struct ScopeReset {
    DebugCapture& d;
    ~ScopeReset() { d.scope = nullptr; }
  } scopeReset{s.debug};

  auto vs = compileStage(gl, s.path, Stage::Vertex, vsWords, *vsSource, desc.vertexEntry, p.label);
  if (!vs.ok()) return vs.error();
  auto fs = compileStage(gl, s.path, Stage::Fragment, fsWords, *fsSource, desc.fragmentEntry, p.label);
  if (!fs.ok()) {
    gl.DeleteShader(*vs);
    return fs.error();
  }
  auto program = linkProgram(gl, *vs, *fs, p.label, desc.debugName);
  gl.DeleteShader(*vs);
  gl.DeleteShader(*fs);
  if (!program.ok()) return program.error();
  p.program = *program;

  if (desc.uniformBytes > 0) {
    gl.CreateBuffers(1, &p.ubo);
    gl.NamedBufferStorage(p.ubo, desc.uniformBytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
    GLint immutable = GL_FALSE;
    if (p.ubo != 0) gl.GetNamedBufferParameteriv(p.ubo, GL_BUFFER_IMMUTABLE_STORAGE, &immutable);
    if (immutable != GL_TRUE) {
      s.deletePipeline(p);
      return makeError(ErrorCode::BackendError, "createPipeline " + p.label + ": glNamedBufferStorage(" +
                                                    std::to_string(desc.uniformBytes) +
                                                    " bytes) failed for the uniform buffer");
    }
  }
  if (Status st = s.takeErrors(scope); !st) {
    s.deletePipeline(p);
    return st.error();
  }
  const uint32_t id = s.nextPipeline++;
  s.pipelines.emplace(id, std::move(p));
  return PipelineHandle{id};
}

void GlDevice::destroyPipeline(PipelineHandle pipeline) {
  Impl& s = *impl_;
  auto it = s.pipelines.find(pipeline.id);
  if (it == s.pipelines.end()) return;
  s.deletePipeline(it->second);  // GL defers the release past queued draws
  s.pipelines.erase(it);
}

}  // namespace postfx::gl
