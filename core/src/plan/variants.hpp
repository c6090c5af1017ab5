// Pass variants: a pass compiled with other define values than the ones its
// definition was compiled with (DefineRule in effect.hpp: code selected by
// enum, bool or small int parameters at compile time instead of by a branch
// on a uniform). Made at plan time through the registry's shader cache (so a
// variant compiled before, in this process or on disk, compiles nothing) and
// kept while the effect stays in the chain, so a parameter change back to a
// variant used before is a lookup: steady-state frames compile nothing.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "plan/effect_state.hpp"
#include "plan/fusion.hpp"

namespace postfx {

class VariantCache {
 public:
  // Pass `pass` of `effect` as its current parameter values compile it: the
  // definition's own CompiledPass when its defines are those values' (no
  // rules, or the defaults), else the variant for them (made now if new).
  // `variant` is non-null only for a variant.
  struct Choice {
    const CompiledPass* pass = nullptr;
    std::shared_ptr<const CompiledPass> variant;
  };
  Result<Choice> choose(const EffectState& effect, size_t pass, const ShaderCompiler& compile);
  // Forgets the variants of definitions none of `live` uses any more.
  void dropStale(std::span<const EffectState> live);
  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    const EffectDefinition* def = nullptr;  // identity only
    size_t pass = 0;
    std::vector<ShaderDefine> defines;
    std::shared_ptr<const CompiledPass> variant;
  };
  std::vector<Entry> entries_;
};

}  // namespace postfx
