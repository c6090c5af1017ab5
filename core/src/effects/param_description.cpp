// One "parameters" entry of an effect file: type, default, range, choices,
// every value checked with the entry's location.
#include "effects/param_description.hpp"

#include <cstdint>
#include <regex>
#include <set>

namespace postfx {
namespace {

using json = nlohmann::ordered_json;

Status onlyKeys(const json& object, const std::string& pointer, std::initializer_list<const char*> allowed,
                const LocatedError& error) {
  for (const auto& [key, value] : object.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (known) continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    return error(pointer + "/" + key, "unknown key '" + key + "' (allowed: " + list + ")");
  }
  return okStatus();
}

Result<std::string> optionalString(const json& object, const std::string& pointer, const char* key, bool required,
                                   const LocatedError& error) {
  if (!object.contains(key)) {
    if (required) return error(pointer, std::string("missing required key '") + key + "'");
    return std::string();
  }
  const json& v = object[key];
  if (!v.is_string()) return error(pointer + "/" + key, std::string("'") + key + "' must be a string");
  return v.get<std::string>();
}

}  // namespace

Result<ParamComponents> parseParamComponents(const LocatedError& error, const json& v, const std::string& pointer, int n, const std::string& what) {
  ParamComponents c{};
  if (v.is_number() && n >= 1) {
    for (int i = 0; i < n; ++i) c[i] = v.get<double>();
    return c;
  }
  if (v.is_array() && int(v.size()) == n) {
    for (int i = 0; i < n; ++i) {
      if (!v[i].is_number()) return error(pointer + "/" + std::to_string(i), what + " components must be numbers");
      c[i] = v[i].get<double>();
    }
    return c;
  }
  if (n == 16 && v.is_array() && v.size() == 4) {  // float4x4 as 4 rows of 4
    for (size_t r = 0; r < 4; ++r) {
      const std::string rp = pointer + "/" + std::to_string(r);
      if (!v[r].is_array() || v[r].size() != 4) return error(rp, what + ": a matrix row is an array of 4 numbers");
      for (size_t k = 0; k < 4; ++k) {
        if (!v[r][k].is_number()) return error(rp + "/" + std::to_string(k), what + " components must be numbers");
        c[4 * r + k] = v[r][k].get<double>();
      }
    }
    return c;
  }
  if (n == 16)
    return error(pointer, what + " must be a number, an array of 16 numbers (row by row) or 4 rows of 4 numbers");
  return error(pointer, what + " must be a number or an array of " + std::to_string(n) + " numbers");
}

Result<ParamDesc> parseParam(const std::string& name, const json& v, const std::string& pointer,
                             const LocatedError& error) {
  static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
  if (name.size() > kMaxEffectNameLength)
    return error(pointer, "parameter name of " + std::to_string(name.size()) + " characters (at most " +
                              std::to_string(kMaxEffectNameLength) + ")");
  if (!std::regex_match(name, identifier))
    return error(pointer, "parameter name '" + name + "' is not an HLSL identifier");
  if (name.rfind("pfx_", 0) == 0)
    return error(pointer, "parameter '" + name + "': names starting with 'pfx_' are reserved for the runtime's uniforms");
  if (!v.is_object()) return error(pointer, "parameter '" + name + "' must be an object");
  POSTFX_TRY(onlyKeys(v, pointer, {"type", "default", "min", "max", "choices", "description"}, error));
  ParamDesc d;
  d.name = name;
  auto typeName = optionalString(v, pointer, "type", true, error);
  if (!typeName) return typeName.error();
  static const std::pair<const char*, ParamType> types[] = {
      {"float", ParamType::Float}, {"float2", ParamType::Float2}, {"float3", ParamType::Float3},
      {"float4", ParamType::Float4}, {"int", ParamType::Int}, {"bool", ParamType::Bool},
      {"enum", ParamType::Enum}, {"float4x4", ParamType::Float4x4}, {"file", ParamType::File}};
  bool known = false;
  for (const auto& [n, t] : types)
    if (*typeName == n) { d.type = t; known = true; }
  if (!known)
    return error(pointer + "/type", "unknown parameter type '" + *typeName +
                                        "' (float, float2, float3, float4, float4x4, int, bool, enum, file)");
  auto descr = optionalString(v, pointer, "description", false, error);
  if (!descr) return descr.error();
  d.description = *descr;
  const int n = componentCount(d.type);
  // A float4x4 without a default is the identity.
  static const json identity = json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  if (!v.contains("default") && d.type != ParamType::Float4x4)
    return error(pointer, "parameter '" + name + "' needs a 'default'");
  const json& def = v.contains("default") ? v["default"] : identity;
  if (d.type == ParamType::Enum) {
    if (!v.contains("choices") || !v["choices"].is_array() || v["choices"].empty())
      return error(pointer, "enum parameter '" + name + "' needs a non-empty 'choices' array");
    for (size_t i = 0; i < v["choices"].size(); ++i) {
      const json& ch = v["choices"][i];
      if (!ch.is_string()) return error(pointer + "/choices/" + std::to_string(i), "choices must be strings");
      d.choices.push_back(ch.get<std::string>());
    }
    if (!def.is_string()) return error(pointer + "/default", "the default of an enum is one of its choices");
    auto it = std::find(d.choices.begin(), d.choices.end(), def.get<std::string>());
    if (it == d.choices.end()) return error(pointer + "/default", "default '" + def.get<std::string>() + "' is not a choice");
    d.defaultValue[0] = double(it - d.choices.begin());
    d.min[0] = 0;
    d.max[0] = double(d.choices.size() - 1);
    if (v.contains("min") || v.contains("max")) return error(pointer, "an enum has no min/max");
    return d;
  }
  if (v.contains("choices")) return error(pointer + "/choices", "only enum parameters have choices");
  if (d.type == ParamType::File) {  // a path: no range
    // The default is "" (the built-in table): an effect file names no file
    // for postfx to read; the host or the user sets one (docs/security.md).
    if (!def.is_string() || !def.get<std::string>().empty() || v.contains("min") || v.contains("max"))
      return error(pointer, "a file parameter's default is \"\" (the built-in table; the host or user sets a path); "
                            "it has no min/max");
    d.defaultPath.clear();
    return d;
  }
  if (d.type == ParamType::Bool) {
    if (!def.is_boolean()) return error(pointer + "/default", "the default of a bool is true or false");
    d.defaultValue[0] = def.get<bool>() ? 1 : 0;
    if (v.contains("min") || v.contains("max")) return error(pointer, "a bool has no min/max");
    return d;
  }
  if (d.type == ParamType::Int) {
    // An int reaches the shader as a 32-bit int: default, min and max are
    // integers in its range (2^64 - 1 would print and upload as -2^63).
    d.min[0] = double(INT32_MIN);
    d.max[0] = double(INT32_MAX);
    for (const char* key : {"default", "min", "max"}) {
      if (!v.contains(key)) continue;
      const json& k = v[key];
      const bool inRange = k.is_number_integer() &&
                           (k.is_number_unsigned() ? k.get<uint64_t>() <= uint64_t(INT32_MAX)
                                                   : k.get<int64_t>() >= INT32_MIN && k.get<int64_t>() <= INT32_MAX);
      if (!inRange)
        return error(pointer + "/" + key, std::string("the ") + key + " of an int must be an integer in [" +
                                              std::to_string(INT32_MIN) + ", " + std::to_string(INT32_MAX) + "]");
    }
  }
  auto dv = parseParamComponents(error, def, pointer + "/default", n, "default");
  if (!dv) return dv.error();
  d.defaultValue = *dv;
  if (v.contains("min")) {
    auto m = parseParamComponents(error, v["min"], pointer + "/min", n, "min");
    if (!m) return m.error();
    d.min = *m;
  }
  if (v.contains("max")) {
    auto m = parseParamComponents(error, v["max"], pointer + "/max", n, "max");
    if (!m) return m.error();
    d.max = *m;
  }
  for (int i = 0; i < n; ++i) {
    if (d.min[i] > d.max[i]) return error(pointer, "parameter '" + name + "': min > max");
    if (!(d.defaultValue[i] >= d.min[i] && d.defaultValue[i] <= d.max[i]))
      return error(v.contains("default") ? pointer + "/default" : pointer,
                   "default of '" + name + "' is outside [min, max]" +
                       (n == 16 ? " in element [" + std::to_string(i / 4) + "][" + std::to_string(i % 4) + "]"
                                : n > 1 ? " in component " + std::to_string(i) : ""));
  }
  return d;
}

}  // namespace postfx
