// "defines" rules: parsing (define_rules.hpp) and the values a pass compiles
// with (passDefines, effect.hpp).
#include "effects/define_rules.hpp"

#include <algorithm>
#include <regex>

#include "postfx/generators.hpp"

namespace postfx {
namespace {

using json = nlohmann::ordered_json;

bool identifierTail(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// A parameter a Param rule may name: enum, bool, or an int of a small range.
bool selectsCode(const ParamDesc& p) {
  if (p.type == ParamType::Enum || p.type == ParamType::Bool) return true;
  return p.type == ParamType::Int && p.max[0] - p.min[0] < double(kMaxDefineValues);
}

}  // namespace

Status parseDefineRules(const json& value, const std::string& pointer, const EffectDescription& effect,
                        std::vector<DefineRule>& rules, const LocatedError& error) {
  if (!value.is_object())
    return error(pointer, "'defines' maps macro names to a parameter name or {\"entries\": \"resource\"}");
  static const std::regex macro("[A-Z][A-Z0-9_]*");
  for (const auto& [name, source] : value.items()) {
    const std::string at = pointer + "/" + name;
    if (!std::regex_match(name, macro) || name.rfind("PFX_", 0) == 0)
      return error(at, "define '" + name + "': macro names are upper case ([A-Z][A-Z0-9_]*) and do not start with PFX_");
    if (std::any_of(rules.begin(), rules.end(), [&name = name](const DefineRule& r) { return r.name == name; }))
      return error(at, "define '" + name + "' is already given (by the effect or this pass)");
    DefineRule rule;
    rule.name = name;
    if (source.is_string()) {
      rule.source = source.get<std::string>();
      auto p = std::find_if(effect.params.begin(), effect.params.end(),
                            [&](const ParamDesc& d) { return d.name == rule.source; });
      if (p == effect.params.end()) return error(at, "define '" + name + "' names '" + rule.source + "', which is not a parameter");
      if (!selectsCode(*p))
        return error(at, "define '" + name + "' names '" + rule.source + "': a define's parameter is an enum, a bool or an int "
                         "whose range holds at most " + std::to_string(kMaxDefineValues) + " values");
    } else if (source.is_object() && source.size() == 1 && source.contains("entries") && source["entries"].is_string()) {
      rule.kind = DefineRule::Kind::Entries;
      rule.source = source["entries"].get<std::string>();
      auto r = std::find_if(effect.resources.begin(), effect.resources.end(),
                            [&](const ResourceDesc& d) { return d.name == rule.source; });
      const Generator* g = r == effect.resources.end() ? nullptr : findGenerator(r->generator);
      if (!g || !g->entries)
        return error(at + "/entries", "define '" + name + "': '" + rule.source +
                                          "' is not a resource whose generator counts its entries (gaussian_taps)");
    } else {
      return error(at, "define '" + name + "': the value is a parameter's name or {\"entries\": \"resource\"}");
    }
    rules.push_back(std::move(rule));
  }
  return okStatus();
}

std::vector<ShaderDefine> passDefines(const EffectDescription& desc, const PassDescription& pass,
                                      std::span<const ParamComponents> values) {
  std::vector<ShaderDefine> out;
  for (const DefineRule& rule : pass.defines) {
    if (rule.kind == DefineRule::Kind::Entries) {
      for (const ResourceDesc& r : desc.resources)
        if (r.name == rule.source)
          out.push_back({rule.name, std::to_string(findGenerator(r.generator)->entries(desc, r, values))});
      continue;
    }
    for (size_t i = 0; i < desc.params.size(); ++i) {
      if (desc.params[i].name != rule.source) continue;
      out.push_back({rule.name, std::to_string(int64_t(values[i][0]))});
      const auto& choices = desc.params[i].choices;
      for (size_t c = 0; c < choices.size(); ++c)
        if (identifierTail(choices[c])) out.push_back({rule.name + "_" + choices[c], std::to_string(c)});
    }
  }
  return out;
}

std::vector<ParamComponents> defaultValues(const EffectDescription& desc) {
  std::vector<ParamComponents> out;
  for (const ParamDesc& p : desc.params) out.push_back(p.defaultValue);
  return out;
}

}  // namespace postfx
