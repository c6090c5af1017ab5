#include "plan/effect_state.hpp"

#include <algorithm>
#include <cstdlib>

namespace postfx {

bool isIdentity(const EffectState& e) {
  return !e.def->desc.identityWhen.empty() && conditionsHold(e, e.def->desc.identityWhen);
}

double numericValue(const EffectState& e, const std::string& name) {
  const auto& params = e.def->desc.params;
  const auto& values = *e.values;
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].name != name) continue;
    if (params[i].type == ParamType::Enum) return std::strtod(params[i].choices[size_t(values[i][0])].c_str(), nullptr);
    return values[i][0];
  }
  return 1.0;
}

bool planRelevant(const EffectDefinition& def, size_t param) {
  const std::string& name = def.desc.params[param].name;
  auto named = [&](const std::vector<IdentityCondition>& cs) {
    return std::any_of(cs.begin(), cs.end(), [&](const IdentityCondition& c) { return c.param == name; });
  };
  if (named(def.desc.identityWhen)) return true;
  for (const auto& p : def.desc.passes)
    if (named(p.skipWhen) || (p.size.kind == SizeRule::Kind::DivideBy && p.size.divideBy == name) ||
        p.repeat.maxParam == name || p.repeat.checkEveryParam == name)
      return true;
  return false;
}

bool conditionsHold(const EffectState& e, const std::vector<IdentityCondition>& conditions) {
  const auto& params = e.def->desc.params;
  const auto& values = *e.values;
  for (const IdentityCondition& c : conditions) {
    for (size_t i = 0; i < params.size(); ++i) {
      if (params[i].name != c.param) continue;
      const bool any = std::any_of(c.anyOf.begin(), c.anyOf.end(), [&](const ParamComponents& v) {
        for (int k = 0; k < componentCount(params[i].type); ++k)
          if (values[i][k] != v[k]) return false;
        return true;
      });
      if (!any) return false;
    }
  }
  return true;
}

}  // namespace postfx
