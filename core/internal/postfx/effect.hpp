// What an effect is: data. A description (parameters, generated resources,
// passes with their shaders, inputs and outputs) read from an effect file
// (.pfx, JSON; format in docs/effect-files.md), plus the shaders it names.
// Built-in effects use the same format, embedded at build time.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "postfx/compiler.hpp"
#include "postfx/device.hpp"
#include "postfx/error.hpp"
#include "postfx/file_stamp.hpp"
#include "postfx/params.hpp"
#include "postfx/registry.hpp"

namespace postfx {

inline constexpr const char* kEffectFileExtension = ".pfx";

// A texture the library generates for an effect from its parameters (e.g. the
// sepia tone lookup). `generator` names a function in generators.hpp.
// The texture is width × height texels (height 1 for the 1D lookups; 2D only
// for the map generators) of `format`: RGBA16F (the default) or RGBA32F
// (optional .pfx key "format": "rgba32f", for data that needs fp32, e.g. blur
// tap weights and sub-texel offsets). The generator always writes floats; the
// chain converts them to the format on upload. period / octaves / seed are
// the noise generators' settings (generators.hpp), checked at load.
// A file-backed resource (a generator with `load`, e.g. color_lut) names a
// `file` parameter in `fileParam` and takes its size from the file it reads
// (width/height here: those of the generator's default table, for the plan's
// estimates); its format is RGBA32F.
struct ResourceDesc {
  std::string name;
  std::string generator;
  std::string fileParam;  // file-backed: the `file` parameter giving the path
  uint32_t width = 256;
  uint32_t height = 1;
  Format format = Format::RGBA16F;  // RGBA16F or RGBA32F only
  uint32_t period = 4;   // lattice cells across the map at the first octave
  uint32_t octaves = 1;  // octave o has period · 2^o cells, amplitude 2^-o
  uint32_t seed = 0;
};

struct PassInputDesc {
  // "input" (the effect's input image), the name of an earlier pass of this
  // effect, the name of a resource, a scene buffer the renderer supplies
  // ("scene:depth", "scene:normals", "scene:velocity", "scene:masks"), or "previous" /
  // "previous:<pass>": what the effect's last pass / the named pass (any
  // pass of the effect, itself included) wrote in the previous frame (zero
  // before the first frame; the reserved uniform pfx_history_valid says which).
  std::string source = "input";
  Filter filter = Filter::Nearest;
};

// The effect is the identity when every listed parameter has one of its
// listed values (e.g. blur with sigma 0): the chain's plan culls it. In the
// file a scalar parameter (float, int, bool, enum) may list alternatives as
// an array: {"levels": ["3", "4"]} holds when levels is 3 or 4.
struct IdentityCondition {
  std::string param;
  std::vector<ParamComponents> anyOf;  // at least one value
};

// A pass is the identity when every listed parameter has the listed value:
// the plan skips it and its readers read its first input instead.
using SkipCondition = IdentityCondition;

// The size of a pass's target. Rounding is ceil, never below 1 pixel, so a
// chain of halvings of a 3×517 image goes 2×259, 1×130, 1×65, ... 1×1.
struct SizeRule {
  enum class Kind : uint8_t { Input, Scale, SameAs, Fixed, DivideBy, ScaleBy } kind = Kind::Input;
  double scale = 1.0;   // Scale: relative to the pass's first input
  std::string divideBy; // DivideBy: the first input's size over this parameter's value
                        // (an int, or an enum whose choices are numbers)
  std::string scaleBy;  // ScaleBy: the first input's size times this parameter's value
                        // (an enum whose choices are numbers in (0, 16])
  std::string sameAs;   // SameAs: an earlier pass's name ("input": the effect's input)
  uint32_t width = 1, height = 1;  // Fixed
};

// A pass run repeatedly within one frame (e.g. Canny's hysteresis): run 1
// reads the pass's inputs as declared; run k > 1 reads run k-1's output in
// place of its first input (the others stay). With check_every = c >= 1 the
// chain counts, after every c-th run and after the last, the pixels whose
// value changed in that run (a reduction to 1×1 read back: one GPU→CPU sync
// per check) and stops at the first run that changed none — the fixed point —
// or after `max` runs, whichever comes first; Chain::lastIterations() says
// which. check_every = 0 runs exactly `max` times, no readback. Either number
// is a literal or the name of an int parameter (changing it replans).
// A repeated pass is not the effect's last pass and is not read as "previous".
struct RepeatRule {
  bool enabled = false;
  uint32_t max = 1;
  std::string maxParam;         // non-empty: an int parameter (min >= 1) gives max
  uint32_t checkEvery = 0;
  std::string checkEveryParam;  // non-empty: an int parameter (min >= 0) gives check_every
};

// A preprocessor define a pass's shader is compiled with, its value taken
// from the effect's parameters when the chain plans ("defines" in the .pfx):
// one compiled variant per set of values, so code the values select costs no
// branch in the shader. Param: an enum (value: the choice's index; the
// shader also sees NAME_<choice> = that choice's index for every choice made
// of letters, digits and '_'), a bool (0 or 1) or an int whose range holds at
// most kMaxDefineValues values (its value). Entries: the number of entries a
// generated table holds for the current parameters (a generator that says
// so, e.g. gaussian_taps: the taps, centre included).
struct DefineRule {
  enum class Kind : uint8_t { Param, Entries } kind = Kind::Param;
  std::string name;    // [A-Z][A-Z0-9_]*, not starting with PFX_
  std::string source;  // the parameter (Param) or the resource (Entries)
};
inline constexpr int kMaxDefineValues = 256;

struct PassDescription {
  std::string name;
  std::string shader;   // path relative to the effect file (as written in the file)
  std::string entry = "main";
  ShaderLanguage language = ShaderLanguage::Hlsl;  // from the shader's extension
  std::vector<PassInputDesc> inputs;               // inputs[i] binds at register(t i)
  std::optional<Format> format;  // intermediate passes only; default: the chain's intermediate format
  std::string formatParam;       // {"param": p}: p's choice (an enum of format names) gives the
                                 // format, `format` holds its default's
  SizeRule size;                 // default: the effect's input size
  std::vector<SkipCondition> skipWhen;  // all hold: the pass is skipped
  RepeatRule repeat;             // "repeat": {"max": ..., "check_every": ...}
  std::vector<DefineRule> defines;  // the effect's "defines", then the pass's own
  SourceLocation where;          // of the pass in the effect file
};



struct EffectDescription {
  std::string name;
  std::string description;
  std::vector<ParamDesc> params;
  std::vector<ResourceDesc> resources;
  std::vector<PassDescription> passes;  // the last pass writes the effect's output
  std::vector<IdentityCondition> identityWhen;  // all must hold; empty: never the identity
  // "ordered": [["a", "b"], ...]: value(a) <= value(b) for each pair of scalar
  // float/int parameters (e.g. canny's low_threshold <= high_threshold), held
  // by the defaults and checked on every insert and setParam.
  struct ParamOrder {
    size_t lower = 0;  // indices into params
    size_t upper = 0;
  };
  std::vector<ParamOrder> ordered;
  // Per-pixel effects (one pass reading only "input" at its own pixel, plus
  // resources) name the HLSL function `float4 f(float4 colour)` their shader
  // defines, guarded by `#ifndef PFX_FUSED` around everything else, so the
  // chain can fuse consecutive ones into one pass. Empty: not per-pixel.
  std::string perPixelFunction;
  std::string path;                     // the effect file ("<built-in>/name.pfx" for built-ins)
};

// Checks `values` (indexed like desc.params) against desc.ordered: OutOfRange
// naming the effect, both parameters and their values.
Status checkParamOrder(const EffectDescription& desc, const std::vector<ParamComponents>& values);

// Limits on an effect file, checked before anything is built from it: an
// effect file is untrusted input (docs/effect-files.md).
inline constexpr size_t kMaxEffectFileBytes = size_t(1) << 20;  // the .pfx text
inline constexpr int kMaxEffectJsonDepth = 32;                  // nesting of [ and {
inline constexpr size_t kMaxEffectNameLength = 64;              // effect, parameter and per_pixel names
inline constexpr size_t kMaxShaderFileBytes = size_t(4) << 20;  // a pass's shader file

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
    {"pfx_history_valid", UniformType::Float}, // 1 when "previous" holds an earlier frame, else 0
};

// Where a parameter lives in a pass's cbuffer (absent when the pass does not use it).
struct UniformSlot {
  int32_t offset = -1;  // -1: not in this pass
  UniformType type = UniformType::Other;
  bool matrixRowsContiguous = false;  // Float4x4: see UniformMember
};

// Where a pass input comes from, resolved at link time.
struct InputSource {
  // Previous: what pass `index` of this effect wrote in the previous frame.
  enum class Kind : uint8_t { EffectInput, Pass, Resource, Scene, Previous } kind = Kind::EffectInput;
  uint32_t index = 0;  // Pass: pass index; Resource: resource index; Scene: SceneBuffer
};
enum class SceneBuffer : uint8_t { Depth = 0, Normals = 1, Velocity = 2, Masks = 3 };
inline constexpr const char* kSceneSources[] = {"scene:depth", "scene:normals", "scene:velocity", "scene:masks"};

struct CompiledPass {
  PassDescription desc;
  // The defines `spirv` was compiled with (passDefines at the effect's
  // defaults for a loaded effect; another variant's values for the plan's).
  std::vector<ShaderDefine> defines;
  std::string sourcePath;   // the shader as read (fusion recompiles per-pixel effects)
  std::string sourceText;
  std::vector<uint32_t> spirv;
  ShaderReflection reflection;
  std::vector<UniformSlot> paramSlots;     // indexed like EffectDescription::params
  std::vector<UniformSlot> reservedSlots;  // indexed like kReservedUniforms
  std::vector<InputSource> inputSources;   // per input, resolved from the description
};

// An effect ready to instantiate: its description, its passes compiled and
// checked against the binding convention. Immutable and shareable.
struct EffectDefinition {
  EffectDescription desc;
  std::vector<CompiledPass> passes;
  std::vector<std::string> dependencies;  // files read (effect file, shaders, includes)
  std::vector<FileStamp> stamps;  // those on disk, one per path, as loaded; empty for built-ins
};

// The defines pass `pass` of `desc` compiles with when its parameters hold
// `values` (indexed like desc.params): per DefineRule in order, NAME = value,
// then an enum's NAME_<choice> constants. Empty for a pass without rules.
std::vector<ShaderDefine> passDefines(const EffectDescription& desc, const PassDescription& pass,
                                      std::span<const ParamComponents> values);
// Every parameter's default, indexed like desc.params.
std::vector<ParamComponents> defaultValues(const EffectDescription& desc);

// Binds one shader, compiled with `defines`, to pass `pass` of `desc` (the
// per-pass half of linkEffect; the plan's variants use it alone): reflection
// against parameters, reserved uniforms and inputs. `paramUsed` (optional,
// indexed like desc.params) gets the parameters the shader's cbuffer holds.
Result<CompiledPass> linkPass(const EffectDescription& desc, size_t pass, CompiledShader shader,
                              std::vector<ShaderDefine> defines, std::vector<bool>* paramUsed = nullptr);

// Binds compiled shaders (each compiled with its pass's passDefines at the
// defaults) to a description: checks every cbuffer member is a
// parameter or reserved name of a matching type, that parameters are used by
// some pass, and that each pass's texture slots match its declared inputs.
Result<std::shared_ptr<const EffectDefinition>> linkEffect(EffectDescription desc,
                                                           std::vector<CompiledShader> shaders);

}  // namespace postfx
