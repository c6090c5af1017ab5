#include "plan/effect_state.hpp"

#include "postfx/generators.hpp"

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

std::optional<Format> passFormat(const EffectState& e, const PassDescription& pass) {
  if (pass.formatParam.empty()) return pass.format;
  const auto& params = e.def->desc.params;
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == pass.formatParam) return parseFormat(params[i].choices[size_t((*e.values)[i][0])]);
  return pass.format;
}

bool planRelevant(const EffectDefinition& def, size_t param) {
  const std::string& name = def.desc.params[param].name;
  auto named = [&](const std::vector<IdentityCondition>& cs) {
    return std::any_of(cs.begin(), cs.end(), [&](const IdentityCondition& c) { return c.param == name; });
  };
  if (named(def.desc.identityWhen)) return true;
  for (const auto& p : def.desc.passes)
    if (named(p.skipWhen) || (p.size.kind == SizeRule::Kind::DivideBy && p.size.divideBy == name) ||
        (p.size.kind == SizeRule::Kind::ScaleBy && p.size.scaleBy == name) ||
        p.repeat.maxParam == name || p.repeat.checkEveryParam == name || p.formatParam == name ||
        std::any_of(p.defines.begin(), p.defines.end(),
                    [&](const DefineRule& d) { return d.kind == DefineRule::Kind::Param && d.source == name; }))
      return true;
  return false;
}

bool shapesCountedTable(const EffectDefinition& def, size_t param) {
  const std::string& name = def.desc.params[param].name;
  for (const PassDescription& p : def.desc.passes)
    for (const DefineRule& d : p.defines)
      for (const ResourceDesc& r : def.desc.resources)
        if (d.kind == DefineRule::Kind::Entries && r.name == d.source) {
          const auto& reads = findGenerator(r.generator)->params;
          if (std::any_of(reads.begin(), reads.end(), [&](const char* n) { return name == n; })) return true;
        }
  return false;
}

bool variantChanged(const EffectDefinition& def, std::span<const ParamComponents> before,
                    std::span<const ParamComponents> after) {
  for (const PassDescription& p : def.desc.passes)
    if (!p.defines.empty() && passDefines(def.desc, p, before) != passDefines(def.desc, p, after)) return true;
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
