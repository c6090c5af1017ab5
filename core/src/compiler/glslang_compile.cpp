// HLSL/GLSL → SPIR-V through libglslang, in-process. See compiler.hpp.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include "compiler/compile_log.hpp"
#include "compiler/spirv_checks.hpp"
#include "postfx/compiler.hpp"

namespace postfx {
namespace {

// glslang's process-wide initialisation; done once, never finalised (other
// users of glslang in the host process may still need it).
void ensureGlslangInitialised() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

std::optional<IncludedFile> readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return IncludedFile{path.lexically_normal().string(), text.str()};
}

// Default lookup: the includer's folder, then the embedded postfx/ headers.
std::optional<IncludedFile> defaultResolve(const std::string& name, const std::string& includer,
                                           const IncludeGuard& guard) {
  const std::filesystem::path candidate = std::filesystem::path(includer).parent_path() / name;
  if (guard)
    if (auto problem = guard(candidate, name)) return IncludedFile{"", "#include " + *problem};
  if (auto f = readFile(candidate)) return f;
  return builtinInclude(name);
}

class Includer final : public glslang::TShader::Includer {
 public:
  Includer(IncludeResolver resolve, IncludeGuard guard, std::vector<std::string>& deps, std::string mainPath)
      : resolve_(std::move(resolve)), guard_(std::move(guard)), deps_(deps), mainPath_(std::move(mainPath)) {}

  IncludeResult* includeLocal(const char* name, const char* includer, size_t depth) override {
    if (depth > kMaxIncludeDepth) {
      // An empty header name tells glslang the include failed; its text is the message.
      auto* held = new IncludedFile{"", "#include nested deeper than " + std::to_string(kMaxIncludeDepth) +
                                            " files (an include cycle?)"};
      return new IncludeResult("", held->text.data(), held->text.size(), held);
    }
    const std::string from = (includer && *includer) ? includer : mainPath_;
    auto file = resolve_ ? resolve_(name, from) : defaultResolve(name, from, guard_);
    if (!file) return nullptr;
    // An empty path is a refusal: glslang reports the text as the error.
    if (!file->path.empty()) deps_.push_back(file->path);
    auto* held = new IncludedFile(std::move(*file));
    return new IncludeResult(held->path, held->text.data(), held->text.size(), held);
  }
  IncludeResult* includeSystem(const char* name, const char* includer, size_t depth) override {
    return includeLocal(name, includer, depth);
  }
  void releaseInclude(IncludeResult* result) override {
    if (!result) return;
    delete static_cast<IncludedFile*>(result->userData);
    delete result;
  }

 private:
  IncludeResolver resolve_;
  IncludeGuard guard_;
  std::vector<std::string>& deps_;
  std::string mainPath_;
};

}  // namespace

Result<CompiledShader> compileShader(const ShaderSource& source, const CompileOptions& options) {
  ensureGlslangInitialised();
  const bool hlsl = source.language == ShaderLanguage::Hlsl;
  const EShLanguage stage = source.stage == ShaderStage::Vertex ? EShLangVertex : EShLangFragment;

  glslang::TShader shader(stage);
  const char* text = source.text.c_str();
  const int length = int(source.text.size());
  const char* name = source.path.c_str();
  shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
  std::string preamble;
  for (const ShaderDefine& d : options.defines) preamble += "#define " + d.name + " " + d.value + "\n";
  if (!preamble.empty()) shader.setPreamble(preamble.c_str());
  shader.setEntryPoint(source.entry.c_str());
  shader.setSourceEntryPoint(source.entry.c_str());
  shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, stage,
                     glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  shader.setTextureSamplerTransformMode(EShTexSampTransUpgradeTextureRemoveSampler);
  if (hlsl) {
    // The binding convention: b0 → 0, tN → 1+N; samplers fold into textures.
    // (GLSL states its bindings explicitly, already in convention numbers.)
    shader.setShiftBinding(glslang::EResUbo, 0);
    shader.setShiftBinding(glslang::EResTexture, 1);
    shader.setShiftBinding(glslang::EResSampler, 17);
    shader.setHlslIoMapping(true);
  }

  const EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules |
                                           (hlsl ? EShMsgReadHlsl | EShMsgHlslOffsets : 0));
  CompiledShader out;
  out.source = source.text;
  out.dependencies.push_back(source.path);
  Includer includer(options.resolveInclude, options.includeGuard, out.dependencies, source.path);
  if (!shader.parse(GetDefaultResources(), 100, false, messages, includer))
    return compileLogError(shader.getInfoLog(), source);

  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages) || !program.mapIO())
    return compileLogError(program.getInfoLog(), source);

  spv::SpvBuildLogger logger;
  glslang::SpvOptions spvOptions;
  spvOptions.validate = false;  // validated below, with a located message
  glslang::GlslangToSpv(*program.getIntermediate(stage), out.spirv, &logger, &spvOptions);
  if (out.spirv.empty())
    return makeError(ErrorCode::CompileError, "SPIR-V generation failed: " + logger.getAllMessages(),
                     {source.path, 0, 0});

  POSTFX_TRY(checkUnrollBounds(out.spirv, source.path, source.text));
  if (hlsl) POSTFX_TRY(legalizeSpirv(out.spirv, source.path));
  POSTFX_TRY(validateSpirv(out.spirv, source.path));
  auto reflection = reflectShader(out.spirv);
  if (!reflection.ok()) {
    Error e = reflection.error();
    e.where.file = source.path;
    return e;
  }
  out.reflection = std::move(reflection.value());
  POSTFX_TRY(lintSpirv(out.spirv, source.stage, source.path, options.effectInterface));
  if (options.optimize) POSTFX_TRY(optimizeSpirv(out.spirv, source.path));
  return out;
}

}  // namespace postfx
