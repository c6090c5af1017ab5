// Effect file (.pfx) parsing: JSON → EffectDescription, every schema error
// located at path:line:col. The format is documented in docs/effect-files.md.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <regex>
#include <set>

#include "effects/define_rules.hpp"
#include "effects/json_locations.hpp"
#include "effects/effect_json.hpp"
#include "effects/param_description.hpp"
#include "effects/param_order.hpp"
#include "effects/resource_description.hpp"
#include "postfx/effect.hpp"

namespace postfx {
namespace {

using json = nlohmann::ordered_json;

class Parser {
 public:
  Parser(const std::string& path, const std::string& text) : path_(path), locations_(text) {}

  Error error(const std::string& pointer, const std::string& message) const {
    return makeError(ErrorCode::ParseError, message, locations_.at(path_, pointer));
  }

  // Fails on keys other than `allowed`.
  Status onlyKeys(const json& object, const std::string& pointer, const std::set<std::string>& allowed) const {
    for (const auto& [key, value] : object.items()) {
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
        return error(pointer + "/" + key, "unknown key '" + key + "' (allowed: " + list + ")");
      }
    }
    return okStatus();
  }

  Result<std::string> string(const json& object, const std::string& pointer, const char* key,
                             bool required, std::string fallback = {}) const {
    if (!object.contains(key)) {
      if (required) return error(pointer, std::string("missing required key '") + key + "'");
      return fallback;
    }
    const json& v = object[key];
    if (!v.is_string()) return error(pointer + "/" + key, std::string("'") + key + "' must be a string");
    return v.get<std::string>();
  }

  // "input" | {"scale": s} | {"same_as": "pass"} | {"fixed": [w, h]}
  Result<SizeRule> sizeRule(const json& v, const std::string& pointer) const {
    SizeRule r;
    if (v.is_string() && v.get<std::string>() == "input") return r;
    if (!v.is_object() || v.size() != 1)
      return error(pointer, "size is \"input\", {\"scale\": s}, {\"same_as\": pass} or {\"fixed\": [w, h]}");
    if (v.contains("scale") && v["scale"].is_string()) {
      r.kind = SizeRule::Kind::ScaleBy;
      r.scaleBy = v["scale"].get<std::string>();
    } else if (v.contains("scale")) {
      const json& s = v["scale"];
      if (!s.is_number() || !(s.get<double>() > 0.0) || s.get<double>() > 16.0)
        return error(pointer + "/scale", "scale must be a number in (0, 16] or name an enum parameter");
      r.kind = SizeRule::Kind::Scale;
      r.scale = s.get<double>();
    } else if (v.contains("same_as")) {
      if (!v["same_as"].is_string()) return error(pointer + "/same_as", "same_as names a pass or \"input\"");
      r.kind = SizeRule::Kind::SameAs;
      r.sameAs = v["same_as"].get<std::string>();
    } else if (v.contains("divide_by")) {
      if (!v["divide_by"].is_string()) return error(pointer + "/divide_by", "divide_by names a parameter");
      r.kind = SizeRule::Kind::DivideBy;
      r.divideBy = v["divide_by"].get<std::string>();
    } else if (v.contains("fixed")) {
      const json& f = v["fixed"];
      if (!f.is_array() || f.size() != 2 || !f[0].is_number_integer() || !f[1].is_number_integer() ||
          f[0].get<int64_t>() < 1 || f[1].get<int64_t>() < 1 || f[0].get<int64_t>() > 16384 || f[1].get<int64_t>() > 16384)
        return error(pointer + "/fixed", "fixed is [width, height], integers in [1, 16384]");
      r.kind = SizeRule::Kind::Fixed;
      r.width = uint32_t(f[0].get<int64_t>());
      r.height = uint32_t(f[1].get<int64_t>());
    } else {
      return error(pointer, "unknown size rule (scale, divide_by, same_as, fixed)");
    }
    return r;
  }

  Result<PassDescription> pass(const json& v, const std::string& pointer) const {
    if (!v.is_object()) return error(pointer, "a pass must be an object");
    POSTFX_TRY(onlyKeys(v, pointer, {"name", "shader", "entry", "inputs", "format", "size", "skip_when", "repeat", "defines"}));
    PassDescription p;
    p.where = locations_.at(path_, pointer);
    auto name = string(v, pointer, "name", true);
    if (!name) return name.error();
    p.name = *name;
    auto shader = string(v, pointer, "shader", true);
    if (!shader) return shader.error();
    p.shader = *shader;
    const auto dot = p.shader.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : p.shader.substr(dot);
    if (ext == ".hlsl") p.language = ShaderLanguage::Hlsl;
    else if (ext == ".glsl") p.language = ShaderLanguage::Glsl;
    else
      return makeError(ErrorCode::WrongExtension,
                       "shader '" + p.shader + "' must end in .hlsl (HLSL) or .glsl (GLSL 450)",
                       locations_.at(path_, pointer + "/shader"));
    auto entry = string(v, pointer, "entry", false, "main");
    if (!entry) return entry.error();
    p.entry = *entry;
    if (v.contains("format") && v["format"].is_object()) {  // {"param": enum of format names}, checked in effect()
      POSTFX_TRY(onlyKeys(v["format"], pointer + "/format", {"param"}));
      auto f = string(v["format"], pointer + "/format", "param", true);
      if (!f) return f.error();
      p.formatParam = *f;
    } else if (v.contains("format")) {
      auto f = string(v, pointer, "format", true);
      if (!f) return f.error();
      p.format = parseFormat(*f);
      if (!p.format) return error(pointer + "/format", "unknown format '" + *f + "' (rgba8, rgba8_srgb, rgba16f, rgba32f)");
    }
    if (v.contains("size")) {
      auto s = sizeRule(v["size"], pointer + "/size");
      if (!s) return s.error();
      p.size = *s;
    }
    if (v.contains("inputs")) {
      const json& inputs = v["inputs"];
      if (!inputs.is_array()) return error(pointer + "/inputs", "'inputs' must be an array");
      for (size_t i = 0; i < inputs.size(); ++i) {
        const std::string ip = pointer + "/inputs/" + std::to_string(i);
        PassInputDesc in;
        if (inputs[i].is_string()) {
          in.source = inputs[i].get<std::string>();
        } else if (inputs[i].is_object()) {
          POSTFX_TRY(onlyKeys(inputs[i], ip, {"source", "filter"}));
          auto s = string(inputs[i], ip, "source", true);
          if (!s) return s.error();
          in.source = *s;
          auto f = string(inputs[i], ip, "filter", false, "nearest");
          if (!f) return f.error();
          if (*f == "linear") in.filter = Filter::Linear;
          else if (*f != "nearest") return error(ip + "/filter", "filter is 'nearest' or 'linear'");
        } else {
          return error(ip, "an input is a source name or {\"source\": ..., \"filter\": ...}");
        }
        p.inputs.push_back(in);
      }
    }
    return p;
  }

  // {"param": value, ...} over the effect's parameters (enum values by choice name);
  // a scalar parameter may list alternatives: {"param": [v1, v2]}.
  Result<std::vector<IdentityCondition>> conditions(const json& iw, const std::string& pointer,
                                                    const EffectDescription& e) const {
    if (!iw.is_object()) return error(pointer, "a condition maps parameter names to values");
    std::vector<IdentityCondition> out;
    for (const auto& [key, value] : iw.items()) {
      const std::string ip = pointer + "/" + key;
      auto it = std::find_if(e.params.begin(), e.params.end(), [&key = key](const ParamDesc& d) { return d.name == key; });
      if (it == e.params.end()) return error(ip, "the condition names '" + key + "', which is not a parameter");
      IdentityCondition c;
      c.param = key;
      const bool scalar = componentCount(it->type) == 1;
      const bool alternatives = scalar && value.is_array();
      if (alternatives && value.empty()) return error(ip, "a list of alternative values must not be empty");
      const json single = json::array({value});
      const json& values = alternatives ? value : single;
      for (size_t n = 0; n < values.size(); ++n) {
        const json& one = values[n];
        const std::string vp = alternatives ? ip + "/" + std::to_string(n) : ip;
        ParamComponents v{};
        if (it->type == ParamType::Enum) {
          auto ch = std::find(it->choices.begin(), it->choices.end(), one.is_string() ? one.get<std::string>() : "");
          if (ch == it->choices.end()) return error(vp, "the condition's value must be one of the choices");
          v[0] = double(ch - it->choices.begin());
        } else if (it->type == ParamType::Bool) {
          if (!one.is_boolean()) return error(vp, "the condition's value must be true or false");
          v[0] = one.get<bool>() ? 1 : 0;
        } else {
          auto comps = parseParamComponents([this](const std::string& ptr, const std::string& m) { return error(ptr, m); },
                                            one, vp, componentCount(it->type), "the condition's value");
          if (!comps) return comps.error();
          v = *comps;
        }
        c.anyOf.push_back(v);
      }
      out.push_back(c);
    }
    return out;
  }

  // "repeat": {"max": N | "param", "check_every": N | "param"}; see RepeatRule.
  Result<RepeatRule> repeatRule(const json& v, const std::string& pointer, const EffectDescription& e) const {
    if (!v.is_object()) return error(pointer, "'repeat' is {\"max\": ..., \"check_every\": ...}");
    POSTFX_TRY(onlyKeys(v, pointer, {"max", "check_every"}));
    if (!v.contains("max")) return error(pointer, "'repeat' needs 'max' (a bound on the runs per frame)");
    RepeatRule r;
    r.enabled = true;
    auto count = [&](const char* key, int64_t lowest, uint32_t& literal, std::string& param) -> Status {
      const std::string kp = pointer + "/" + key;
      const json& c = v[key];
      if (c.is_number_integer()) {
        if (c.get<int64_t>() < lowest || c.get<int64_t>() > 65536)
          return error(kp, std::string(key) + " must be an integer in [" + std::to_string(lowest) + ", 65536]");
        literal = uint32_t(c.get<int64_t>());
        return okStatus();
      }
      if (!c.is_string()) return error(kp, std::string(key) + " is an integer or the name of an int parameter");
      auto it = std::find_if(e.params.begin(), e.params.end(), [&](const ParamDesc& d) { return d.name == c.get<std::string>(); });
      if (it == e.params.end() || it->type != ParamType::Int || it->min[0] < double(lowest) || it->max[0] > 65536)
        return error(kp, std::string(key) + " names '" + c.get<std::string>() + "', which is not an int parameter in [" +
                             std::to_string(lowest) + ", 65536]");
      param = c.get<std::string>();
      return okStatus();
    };
    POSTFX_TRY(count("max", 1, r.max, r.maxParam));
    if (v.contains("check_every")) POSTFX_TRY(count("check_every", 0, r.checkEvery, r.checkEveryParam));
    return r;
  }

  // The rules of pass i that need the whole effect (parameters, other passes):
  // defines, a parameter-chosen format, skip_when, repeat, divide_by.
  Status passRules(const json& pj, const std::string& pp, size_t i, EffectDescription& e,
                   const std::vector<DefineRule>& effectDefines, const LocatedError& located) const {
    PassDescription& pass = e.passes[i];
    pass.defines = effectDefines;
    if (!pass.formatParam.empty()) {
      auto it = std::find_if(e.params.begin(), e.params.end(), [&](const ParamDesc& pd) { return pd.name == pass.formatParam; });
      const bool formats = it != e.params.end() && it->type == ParamType::Enum &&
                           std::all_of(it->choices.begin(), it->choices.end(), [](const std::string& c) { return parseFormat(c).has_value(); });
      if (!formats) return error(pp + "/format/param", "format names '" + pass.formatParam + "', which is not an enum whose choices are formats");
      pass.format = parseFormat(it->choices[size_t(it->defaultValue[0])]);
    }
    if (pj.contains("defines")) POSTFX_TRY(parseDefineRules(pj["defines"], pp + "/defines", e, pass.defines, located));
    if (pj.contains("skip_when")) {
      auto c = conditions(pj["skip_when"], pp + "/skip_when", e);
      if (!c) return c.error();
      pass.skipWhen = *c;
      if (pass.inputs.empty()) return error(pp + "/skip_when", "a skipped pass forwards its first input, and it has none");
    }
    if (pj.contains("repeat")) {
      auto r = repeatRule(pj["repeat"], pp + "/repeat", e);
      if (!r) return r.error();
      pass.repeat = *r;
      if (pass.inputs.empty()) return error(pp + "/repeat", "a repeated pass feeds its output back as its first input, and it has none");
      if (i + 1 == e.passes.size()) return error(pp + "/repeat", "the effect's last pass cannot be repeated (add a pass that reads it)");
      for (size_t q = 0; q < e.passes.size(); ++q)
        for (size_t k = 0; k < e.passes[q].inputs.size(); ++k)
          if (e.passes[q].inputs[k].source == "previous:" + pass.name)
            return error("/passes/" + std::to_string(q) + "/inputs/" + std::to_string(k),
                         "a repeated pass cannot be read as 'previous'");
    }
    if (pass.size.kind == SizeRule::Kind::DivideBy) {
      auto it = std::find_if(e.params.begin(), e.params.end(), [&](const ParamDesc& pd) { return pd.name == pass.size.divideBy; });
      bool numeric = it != e.params.end() && (it->type == ParamType::Int || it->type == ParamType::Enum);
      if (numeric && it->type == ParamType::Int && it->min[0] < 1) numeric = false;
      if (numeric && it->type == ParamType::Enum)
        for (const auto& ch : it->choices) {
          char* end = nullptr;
          const double v = std::strtod(ch.c_str(), &end);
          // A whole number in [1, 16384] ("inf", "nan", "2.5" are not divisors).
          if (end == ch.c_str() || *end != 0 || !(v >= 1 && v <= 16384) || v != std::floor(v)) numeric = false;
        }
      if (!numeric)
        return error(pp + "/size/divide_by", "divide_by names an int parameter with min >= 1 or an enum whose choices are whole numbers in [1, 16384]");
      if (pass.inputs.empty()) return error(pp + "/size", "a divided size is relative to the pass's first input, and it has none");
    }
    if (pass.size.kind == SizeRule::Kind::ScaleBy) {
      auto it = std::find_if(e.params.begin(), e.params.end(), [&](const ParamDesc& pd) { return pd.name == pass.size.scaleBy; });
      bool numeric = it != e.params.end() && it->type == ParamType::Enum;
      if (numeric)
        for (const auto& ch : it->choices) {
          char* end = nullptr;
          const double v = std::strtod(ch.c_str(), &end);
          if (end == ch.c_str() || *end != 0 || !(v > 0 && v <= 16)) numeric = false;  // "inf", "nan", "0" are not scales
        }
      if (!numeric) return error(pp + "/size/scale", "a scale given by name names an enum whose choices are numbers in (0, 16]");
      if (pass.inputs.empty()) return error(pp + "/size", "a scaled size is relative to the pass's first input, and it has none");
    }
    return okStatus();
  }

  Result<EffectDescription> effect(const json& root) const {
    if (!root.is_object()) return error("", "an effect file is a JSON object");
    POSTFX_TRY(onlyKeys(root, "", {"name", "description", "parameters", "resources", "passes", "identity_when", "per_pixel",
                                   "ordered", "defines"}));
    EffectDescription e;
    e.path = path_;
    auto name = string(root, "", "name", true);
    if (!name) return name.error();
    static const std::regex effectName("[a-z0-9_][a-z0-9_-]*");
    if (name->size() > kMaxEffectNameLength)
      return error("/name", "effect name of " + std::to_string(name->size()) + " characters (at most " +
                                std::to_string(kMaxEffectNameLength) + ")");
    if (!std::regex_match(*name, effectName))
      return error("/name", "effect name '" + *name + "' must be lower-case letters, digits, '_' or '-'");
    e.name = *name;
    auto d = string(root, "", "description", false);
    if (!d) return d.error();
    e.description = *d;
    if (root.contains("parameters")) {
      const json& params = root["parameters"];
      if (!params.is_object()) return error("/parameters", "'parameters' must be an object");
      for (const auto& [key, value] : params.items()) {
        auto p = parseParam(key, value, "/parameters/" + key,
                            [this](const std::string& ptr, const std::string& m) { return error(ptr, m); });
        if (!p) return p.error();
        e.params.push_back(std::move(*p));
      }
    }
    if (root.contains("resources")) {
      const json& res = root["resources"];
      if (!res.is_object()) return error("/resources", "'resources' must be an object");
      for (const auto& [key, value] : res.items()) {
        const std::string rp = "/resources/" + key;
        if (!value.is_object()) return error(rp, "a resource must be an object");
        POSTFX_TRY(onlyKeys(value, rp, {"generator", "file", "width", "height", "format", "period", "octaves", "seed"}));
        auto r = parseResource(key, value, rp, [this](const std::string& at, const std::string& message) { return error(at, message); });
        if (!r) return r.error();
        e.resources.push_back(std::move(*r));
      }
    }
    if (!root.contains("passes") || !root["passes"].is_array() || root["passes"].empty())
      return error(root.contains("passes") ? "/passes" : "", "an effect needs a non-empty 'passes' array");
    std::set<std::string> known = {"input", "previous", "scene:depth", "scene:normals", "scene:velocity", "scene:masks"};
    for (const auto& r : e.resources) known.insert(r.name);
    for (size_t i = 0; i < root["passes"].size(); ++i) {
      const std::string pp = "/passes/" + std::to_string(i);
      auto p = pass(root["passes"][i], pp);
      if (!p) return p.error();
      for (size_t k = 0; k < p->inputs.size(); ++k)
        if (!known.count(p->inputs[k].source) && p->inputs[k].source.rfind("previous:", 0) != 0)
          return error(pp + "/inputs/" + std::to_string(k),
                       "input '" + p->inputs[k].source + "' is not 'input', a resource, or an earlier pass");
      if (known.count(p->name)) return error(pp + "/name", "pass name '" + p->name + "' is already used");
      if (p->size.kind == SizeRule::Kind::SameAs && !known.count(p->size.sameAs))
        return error(pp + "/size/same_as", "size same_as '" + p->size.sameAs + "' is not 'input' or an earlier pass");
      if (p->size.kind == SizeRule::Kind::Scale && p->inputs.empty())
        return error(pp + "/size", "a scaled size is relative to the pass's first input, and it has none");
      known.insert(p->name);
      e.passes.push_back(std::move(*p));
    }
    for (size_t i = 0; i < e.passes.size(); ++i)
      for (size_t k = 0; k < e.passes[i].inputs.size(); ++k) {
        const std::string& s = e.passes[i].inputs[k].source;
        if (s.rfind("previous:", 0) != 0) continue;
        const std::string named = s.substr(9);
        if (std::none_of(e.passes.begin(), e.passes.end(), [&](const PassDescription& p) { return p.name == named; }))
          return error("/passes/" + std::to_string(i) + "/inputs/" + std::to_string(k),
                       "'" + s + "' names no pass of this effect");
      }
    const LocatedError located = [this](const std::string& at, const std::string& message) { return error(at, message); };
    std::vector<DefineRule> effectDefines;
    if (root.contains("defines")) POSTFX_TRY(parseDefineRules(root["defines"], "/defines", e, effectDefines, located));
    for (size_t i = 0; i < e.passes.size(); ++i)
      POSTFX_TRY(passRules(root["passes"][i], "/passes/" + std::to_string(i), i, e, effectDefines, located));
    if (root.contains("identity_when")) {
      auto c = conditions(root["identity_when"], "/identity_when", e);
      if (!c) return c.error();
      e.identityWhen = *c;
    }
    if (root.contains("ordered")) POSTFX_TRY(parseOrderedPairs(root["ordered"], e, located));
    if (root.contains("per_pixel")) {
      auto f = string(root, "", "per_pixel", true);
      if (!f) return f.error();
      static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
      if (f->size() > kMaxEffectNameLength || !std::regex_match(*f, identifier))
        return error("/per_pixel", "per_pixel names an HLSL function (an identifier of at most " +
                                       std::to_string(kMaxEffectNameLength) + " characters)");
      if (e.passes.size() != 1) return error("/per_pixel", "a per-pixel effect has exactly one pass");
      for (size_t k = 0; k < e.passes[0].inputs.size(); ++k) {
        const std::string& s = e.passes[0].inputs[k].source;
        const bool resource = std::any_of(e.resources.begin(), e.resources.end(), [&](const ResourceDesc& r) { return r.name == s; });
        if ((k == 0) != (s == "input") || (k > 0 && !resource))
          return error("/passes/0/inputs/" + std::to_string(k),
                       "a per-pixel effect reads 'input' at t0 and only resources after it");
      }
      e.perPixelFunction = *f;
    }
    return e;
  }

 private:
  std::string path_;
  JsonLocations locations_;
};

}  // namespace

Result<EffectDescription> parseEffectDescription(const std::string& path, const std::string& text) {
  auto root = parseEffectJson(path, text);
  if (!root) return root.error();
  return Parser(path, text).effect(*root);
}

}  // namespace postfx
