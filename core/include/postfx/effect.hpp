// What an effect is: data. A description (parameters, generated resources,
// passes with their shaders, inputs and outputs) read from an effect file
// (.pfx, JSON; format in docs/effect-files.md), plus the shaders it names.
// Built-in effects use the same format, embedded at build time.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "postfx/compiler.hpp"
#include "postfx/device.hpp"
#include "postfx/error.hpp"
#include "postfx/params.hpp"

namespace postfx {

inline constexpr const char* kEffectFileExtension = ".pfx";

// A texture the library generates for an effect from its parameters (e.g. the
// sepia tone lookup). `generator` names a function in generators.hpp.
// The texture is width × 1 texels of `format`: RGBA16F (the default) or
// RGBA32F (optional .pfx key "format": "rgba32f", for data that needs fp32,
// e.g. blur tap weights and sub-texel offsets). The generator always writes
// floats; the chain converts them to the format on upload.
struct ResourceDesc {
  std::string name;
  std::string generator;
  uint32_t width = 256;
  Format format = Format::RGBA16F;  // RGBA16F or RGBA32F only
};

struct PassInputDesc {
  // "input" (the effect's input image), the name of an earlier pass of this
  // effect, or the name of a resource.
  std::string source = "input";
  Filter filter = Filter::Nearest;
};

struct PassDescription {
  std::string name;
  std::string shader;   // path relative to the effect file (as written in the file)
  std::string entry = "main";
  ShaderLanguage language = ShaderLanguage::Hlsl;  // from the shader's extension
  std::vector<PassInputDesc> inputs;               // inputs[i] binds at register(t i)
  std::optional<Format> format;  // intermediate passes only; default: the chain's intermediate format
  SourceLocation where;          // of the pass in the effect file
};

struct EffectDescription {
  std::string name;
  std::string description;
  std::vector<ParamDesc> params;
  std::vector<ResourceDesc> resources;
  std::vector<PassDescription> passes;  // the last pass writes the effect's output
  std::string path;                     // the effect file ("<built-in>/name.pfx" for built-ins)
};

// Parses an effect file's text. Errors carry path:line:col of the offending
// JSON value: syntax, unknown keys, wrong types, bad ranges/defaults, shader
// files with an extension other than .hlsl/.glsl, inputs naming nothing.
Result<EffectDescription> parseEffectDescription(const std::string& path, const std::string& text);

// Parameters the runtime fills in every pass's cbuffer when the shader
// declares them (and which an effect may not declare as parameters).
struct ReservedUniform {
  const char* name;
  UniformType type;
};
inline constexpr ReservedUniform kReservedUniforms[] = {
    {"pfx_output_size", UniformType::Float2},  // target size in pixels
    {"pfx_texel_size", UniformType::Float2},   // 1 / target size
    {"pfx_input_size", UniformType::Float2},   // size of the texture at t0
    {"pfx_time", UniformType::Float},          // FrameInputs::time, seconds
    {"pfx_dt", UniformType::Float},            // FrameInputs::dt, seconds (may be 0)
};

// Where a parameter lives in a pass's cbuffer (absent when the pass does not use it).
struct UniformSlot {
  int32_t offset = -1;  // -1: not in this pass
  UniformType type = UniformType::Other;
};

struct CompiledPass {
  PassDescription desc;
  std::vector<uint32_t> spirv;
  ShaderReflection reflection;
  std::vector<UniformSlot> paramSlots;     // indexed like EffectDescription::params
  std::vector<UniformSlot> reservedSlots;  // indexed like kReservedUniforms
  std::vector<int32_t> inputSources;       // per input: -1 effect input, >= 0 pass index,
                                           // <= -2 resource (-2 - index)
};

// An effect ready to instantiate: its description, its passes compiled and
// checked against the binding convention. Immutable and shareable.
struct EffectDefinition {
  EffectDescription desc;
  std::vector<CompiledPass> passes;
  std::vector<std::string> dependencies;  // files read (effect file, shaders, includes)
};

// Binds compiled shaders to a description: checks every cbuffer member is a
// parameter or reserved name of a matching type, that parameters are used by
// some pass, and that each pass's texture slots match its declared inputs.
Result<std::shared_ptr<const EffectDefinition>> linkEffect(EffectDescription desc,
                                                           std::vector<CompiledShader> shaders);

}  // namespace postfx
