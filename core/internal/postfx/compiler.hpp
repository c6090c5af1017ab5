// The one shader compiler path of postfx: HLSL (or Vulkan-flavoured GLSL 450)
// → glslang → SPIR-V → validate → lint → optimise. Used at build time for the
// built-in effects (shaders_src/, through the postfx-shaderc tool) and at run
// time for user effect files; both produce the same words for the same source.
//
// Output SPIR-V follows the binding convention of device.hpp:
//   register(b0) → binding 0 (the one cbuffer), register(tN) → binding 1+N as a
//   combined image sampler (HLSL samplers are folded into their textures),
//   descriptor set 0, no push constants.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "postfx/error.hpp"

namespace postfx {

enum class ShaderStage : uint8_t { Vertex, Fragment };
enum class ShaderLanguage : uint8_t { Hlsl, Glsl };

// How deep #include may nest (a cycle or a self-include stops here with a
// located CompileError instead of recursing until memory runs out).
inline constexpr size_t kMaxIncludeDepth = 32;

// Resolves #include "name" from `includer` (the path of the including file).
// Returns the file's path and text, or nullopt when not found.
struct IncludedFile {
  std::string path;
  std::string text;
};
using IncludeResolver =
    std::function<std::optional<IncludedFile>(const std::string& name, const std::string& includer)>;
// Why the default lookup may not read `candidate` (the includer's folder /
// `written`), or nullopt when it may; a refusal is the include's error.
using IncludeGuard =
    std::function<std::optional<std::string>(const std::filesystem::path& candidate, const std::string& written)>;

struct ShaderSource {
  std::string path;   // shown in errors; also the base for relative includes
  std::string text;
  ShaderLanguage language = ShaderLanguage::Hlsl;
  ShaderStage stage = ShaderStage::Fragment;
  std::string entry = "main";  // the entry function; also the SPIR-V entry point's name
};

// `#define name value`, seen by the shader before its first line (a glslang
// preamble: the source's line numbers are unchanged).
struct ShaderDefine {
  std::string name;
  std::string value;
  bool operator==(const ShaderDefine&) const = default;
};

struct CompileOptions {
  bool optimize = true;          // spirv-opt performance passes
  std::vector<ShaderDefine> defines;  // in this order; part of the shader cache's key
  IncludeResolver resolveInclude;  // null: includes resolve against the includer's
                                   // folder, then the built-in postfx/ headers
  IncludeGuard includeGuard;  // null: the default lookup reads any file
  // true: the module is an effect pass (or the full-screen vertex shader) and
  // must fit the chain's pass interface: one float4 SV_Target0, fragment
  // inputs the full-screen vertex shader provides, cbuffer members scalars or
  // vectors (they are parameters). false: a host's own shader (the demo's
  // scene renderer): any stage I/O, matrices in the cbuffer; the binding
  // convention and the GL traps (push constants, separate samplers, storage
  // resources, sets other than 0) are still refused.
  bool effectInterface = true;
};

// One member of the binding-0 cbuffer, as laid out by the HLSL packing rules.
enum class UniformType : uint8_t { Float, Float2, Float3, Float4, Int, Uint, Bool, Float4x4, Other };
struct UniformMember {
  std::string name;
  UniformType type = UniformType::Other;
  uint32_t offset = 0;  // bytes from the start of the cbuffer
  uint32_t size = 0;    // bytes
  // Float4x4 only. Let m be the matrix the shader's maths means (HLSL: mul(m, v)
  // is m·v, m[r] row r; GLSL: M * v). true: the 4 bytes at offset + 16·r + 4·c
  // hold m[r][c] (rows contiguous); false: at offset + 16·c + 4·r (columns
  // contiguous). Derived from the SPIR-V RowMajor/ColMajor decoration and the
  // source language (glslang gives HLSL matrices transposed: HLSL's default
  // column_major is SPIR-V RowMajor of the transpose).
  bool matrixRowsContiguous = false;
};

struct ShaderReflection {
  uint32_t uniformBytes = 0;            // declared size of the cbuffer, 0 if none
  std::vector<UniformMember> uniforms;  // members in declaration order
  uint32_t textureSlots = 0;            // 1 + highest tN used (0 if none)
  std::vector<std::string> textureNames;  // by slot; "" where unused
  bool readsTexcoord = false;             // fragment: declares the TEXCOORD0 input
};

struct CompiledShader {
  std::string source;  // the main source text it was compiled from
  std::vector<uint32_t> spirv;
  ShaderReflection reflection;
  std::vector<std::string> dependencies;  // every file read, main source first
};

// Compile, validate, lint and (optionally) optimise one shader stage.
// Errors: CompileError with the shader's file:line:col, LintError /
// BindingError for SPIR-V that a backend could not run.
Result<CompiledShader> compileShader(const ShaderSource& source, const CompileOptions& options = {});

// Reflection of an already compiled module (used for embedded built-ins).
Result<ShaderReflection> reflectShader(const std::vector<uint32_t>& spirv);

// The built-in shader headers that user HLSL may #include as "postfx/<name>".
std::optional<IncludedFile> builtinInclude(const std::string& name);

}  // namespace postfx
