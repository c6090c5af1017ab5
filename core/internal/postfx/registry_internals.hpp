// What the chain, the executor and the built-in catalogue use of a Registry
// and a host does not: the registry's shader cache and cached definitions,
// the full-screen vertex shaders, and the chain's own shaders (the change
// detector of repeated passes). Internal: not part of the installed API.
#pragma once

#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "postfx/compiler.hpp"
#include "postfx/effect.hpp"
#include "postfx/file_stamp.hpp"
#include "postfx/registry.hpp"
#include "postfx/shader_cache.hpp"

namespace postfx {

// Fragment shaders the chain runs itself rather than an effect: the change
// detector of repeated passes (shaders_src/common/changed_pixels.hlsl).
// Empty spans: repeated passes with check_every >= 1 cannot be planned.
struct ChainShaders {
  std::span<const uint32_t> countChanged;  // t0, t1 → per 8×8 block, pixels that differ
  std::span<const uint32_t> sumBlocks;     // t0 → per 8×8 block, sum of .r
};

struct Registry::Internals {
  std::span<const uint32_t> vertexSpirv;
  std::span<const uint32_t> positionOnlySpirv;
  ChainShaders chainShaders;
  // Per resolved effect file (or "<built-in>/name.pfx"): the definition and
  // the stamps it is validated against (refreshed after a touch, unlike the
  // definition's own copy).
  struct CachedDefinition {
    std::shared_ptr<const EffectDefinition> definition;
    std::vector<FileStamp> stamps;
  };
  std::map<std::string, CachedDefinition> cache;
  ShaderCache shaders;
};

struct RegistryAccess {
  static void setChainShaders(Registry& registry, ChainShaders shaders) { registry.in_->chainShaders = shaders; }
  static const ChainShaders& chainShaders(const Registry& registry) { return registry.in_->chainShaders; }
  // The full-screen vertex shader for a pass (see the Registry constructor).
  static std::span<const uint32_t> vertexShader(const Registry& registry, bool writesTexcoord) {
    return writesTexcoord ? registry.in_->vertexSpirv : registry.in_->positionOnlySpirv;
  }
  // A shader compiled through the registry's cache (memory, then disk), as
  // effect shaders are; the chain compiles its fused passes this way.
  static Result<CompiledShader> compileShader(Registry& registry, const ShaderSource& source,
                                              const CompileOptions& options = {});
};

}  // namespace postfx
