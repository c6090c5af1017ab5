// insertEffectSpecs: the part of effect specs that needs a chain and a registry
// (kept apart so the parsing can be built and fuzzed with the core's basics
// only).
#include <algorithm>

#include "postfx/effect.hpp"  // EffectDefinition (internal)
#include "postfx/support/effect_spec.hpp"

namespace postfx::support {

Status insertEffectSpecs(Chain& chain, Registry& registry, const std::vector<EffectSpec>& specs) {
  for (const EffectSpec& e : specs) {
    auto def = registry.load(e.name);
    if (!def) return def.error();
    ParamOverrides overrides;
    for (const auto& [key, text] : e.params) {
      const auto& params = (*def)->desc.params;
      auto it = std::find_if(params.begin(), params.end(), [&](const ParamDesc& p) { return p.name == key; });
      if (it == params.end())
        return makeError(ErrorCode::UnknownParameter, "effect '" + e.name + "' has no parameter '" + key + "'");
      auto v = parseParamText(*it, text);
      if (!v) return v.error();
      overrides.emplace_back(key, *v);
    }
    auto h = chain.insert(e.name, overrides);
    if (!h) return h.error();
  }
  return okStatus();
}

}  // namespace postfx::support
