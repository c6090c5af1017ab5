// Fusion: consecutive per-pixel effects become one generated HLSL pass.
//
// Each per-pixel effect's shader defines `float4 <per_pixel>(float4 c)` and
// wraps its cbuffer, textures, samplers and main in `#ifndef PFX_FUSED`. The
// generated pass declares one cbuffer holding every effect's members renamed
// f<k>_<name> (reserved pfx_ members once), the input at t0 and each effect's
// resources after it (renamed the same way), includes each effect's shader
// with #defines mapping its names to the renamed ones, and calls the
// functions in chain order; an effect's variant defines (DefineRule) are set
// around its include and undefined after it. The result equals running the effects apart up to
// the fp16 intermediate they no longer round through.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "plan/effect_state.hpp"
#include "postfx/compiler.hpp"
#include "postfx/device.hpp"

namespace postfx {

// The compile path fused passes go through (the registry's shader cache, so
// a fused pass compiled before, in memory or on disk, compiles nothing).
using ShaderCompiler = std::function<Result<CompiledShader>(const ShaderSource&, const CompileOptions&)>;

// One effect of a fused run: its definition and its pass as the plan chose
// it (the definition's own, or a variant: plan/variants.hpp), whose defines
// the generated source sets around the effect's code.
// Limits of one fused pass (kFusionLimits); the planner starts a new fused
// pass before a run would pass one. Textures: kMaxPassTextures, the input
// included. Uniforms: 16 KiB, the cbuffer size every Vulkan device and GL 4.x
// context must accept (a sum of 16-byte-rounded member blocks). Effects:
// 32, which bounds the generated source (glslang's preprocessor failed on 93
// fused monochromes, "End of line in string" inside the shared header).
inline constexpr size_t kMaxFusedEffects = 32;
inline constexpr uint32_t kMaxFusedUniformBytes = 16384;

struct FusionPart {
  const EffectDefinition* def = nullptr;
  const CompiledPass* pass = nullptr;
};

// A compiled fused pass: its shader and where its uniforms and textures come from.
struct FusedShader {
  std::vector<const EffectDefinition*> defs;  // in order (identity only: never read after a plan)
  std::vector<std::vector<ShaderDefine>> defines;  // per effect, the variant fused
  CompiledShader shader;
  // Per cbuffer member of the fused shader: which effect (position in the
  // group) and parameter it carries, or a reserved uniform.
  struct Member {
    int32_t groupIndex = -1;  // -1: reserved
    uint32_t index = 0;       // param index, or reserved index
    UniformSlot slot;
  };
  std::vector<Member> members;
  // Texture slots after t0: (position in the group, resource index, filter).
  struct Resource {
    uint32_t groupIndex;
    uint32_t resource;
    Filter filter;
  };
  std::vector<Resource> resources;
};

// The generated HLSL and the include resolver it compiles with.
struct FusionSource {
  std::string text;
  IncludeResolver resolve;
};
Result<FusionSource> fusedSource(const std::vector<FusionPart>& parts);

// The fused shaders a chain made, kept across plans (a replan after a
// parameter change reuses them).
class FusionCache {
 public:
  // The fused shader for `parts` (in order): the one made before for the
  // same definitions and variants, or compiled now.
  Result<std::shared_ptr<const FusedShader>> get(const std::vector<FusionPart>& parts, const ShaderCompiler& compile);
  // Forgets the shaders of definitions none of `live` uses any more.
  void dropStale(std::span<const EffectState> live);

 private:
  std::vector<std::shared_ptr<const FusedShader>> shaders_;
};

}  // namespace postfx
