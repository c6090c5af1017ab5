// linkEffect: the binding-convention check between an effect's description and
// its compiled shaders (see effect.hpp).
#include <algorithm>
#include <set>

#include "postfx/effect.hpp"
#include "postfx/generators.hpp"

namespace postfx {
namespace {

bool compatible(ParamType p, UniformType u) {
  switch (p) {
    case ParamType::Float: return u == UniformType::Float;
    case ParamType::Float2: return u == UniformType::Float2;
    case ParamType::Float3: return u == UniformType::Float3;
    case ParamType::Float4: return u == UniformType::Float4;
    case ParamType::Float4x4: return u == UniformType::Float4x4;
    case ParamType::Int:
    case ParamType::Enum: return u == UniformType::Int || u == UniformType::Uint;
    case ParamType::Bool: return u == UniformType::Bool || u == UniformType::Int || u == UniformType::Uint;
    case ParamType::File: return false;  // a path reaches the shader as a resource, never a uniform
  }
  return false;
}

Error bindingError(const PassDescription& pass, const std::string& message) {
  return makeError(ErrorCode::BindingError, message, pass.where);
}

}  // namespace

Result<CompiledPass> linkPass(const EffectDescription& desc, size_t p, CompiledShader shader,
                              std::vector<ShaderDefine> defines, std::vector<bool>* paramUsed) {
  const PassDescription& pass = desc.passes[p];
  CompiledPass cp;
  cp.desc = pass;
  cp.defines = std::move(defines);
  cp.sourcePath = shader.dependencies.empty() ? pass.shader : shader.dependencies.front();
  cp.sourceText = std::move(shader.source);
  cp.spirv = std::move(shader.spirv);
  cp.reflection = std::move(shader.reflection);
  cp.paramSlots.assign(desc.params.size(), UniformSlot{});
  cp.reservedSlots.assign(std::size(kReservedUniforms), UniformSlot{});
  for (const UniformMember& m : cp.reflection.uniforms) {
    bool matched = false;
    for (size_t r = 0; r < std::size(kReservedUniforms); ++r) {
      if (m.name != kReservedUniforms[r].name) continue;
      if (m.type != kReservedUniforms[r].type)
        return bindingError(pass, "cbuffer member '" + m.name + "' has the wrong type for a reserved uniform");
      cp.reservedSlots[r] = {int32_t(m.offset), m.type};
      matched = true;
    }
    for (size_t i = 0; i < desc.params.size() && !matched; ++i) {
      if (m.name != desc.params[i].name) continue;
      if (!compatible(desc.params[i].type, m.type))
        return bindingError(pass, "cbuffer member '" + m.name + "' does not match parameter type " +
                                      std::string(toString(desc.params[i].type)));
      cp.paramSlots[i] = {int32_t(m.offset), m.type, m.matrixRowsContiguous};
      if (paramUsed) (*paramUsed)[i] = true;
      matched = true;
    }
    if (!matched)
      return bindingError(pass, "cbuffer member '" + m.name + "' in '" + pass.shader +
                                    "' is neither a parameter of the effect nor a reserved pfx_ uniform");
  }
  if (cp.reflection.textureSlots > pass.inputs.size())
    return bindingError(pass, "'" + pass.shader + "' samples register(t" +
                                  std::to_string(cp.reflection.textureSlots - 1) + ") but the pass declares " +
                                  std::to_string(pass.inputs.size()) + " input(s)");
  for (const PassInputDesc& in : pass.inputs) {
    InputSource source;
    bool found = in.source == "input";
    if (in.source == "previous") source = {InputSource::Kind::Previous, uint32_t(desc.passes.size() - 1)}, found = true;
    for (size_t k = 0; k < desc.passes.size() && !found; ++k)
      if (in.source == "previous:" + desc.passes[k].name) source = {InputSource::Kind::Previous, uint32_t(k)}, found = true;
    for (size_t k = 0; k < p && !found; ++k)
      if (desc.passes[k].name == in.source) { source = {InputSource::Kind::Pass, uint32_t(k)}; found = true; }
    for (size_t r = 0; r < desc.resources.size() && !found; ++r)
      if (desc.resources[r].name == in.source) { source = {InputSource::Kind::Resource, uint32_t(r)}; found = true; }
    for (size_t s = 0; s < std::size(kSceneSources) && !found; ++s)
      if (in.source == kSceneSources[s]) { source = {InputSource::Kind::Scene, uint32_t(s)}; found = true; }
    if (!found) return bindingError(pass, "input '" + in.source + "' names nothing before this pass");
    cp.inputSources.push_back(source);
  }
  return cp;
}

Result<std::shared_ptr<const EffectDefinition>> linkEffect(EffectDescription desc,
                                                           std::vector<CompiledShader> shaders) {
  if (shaders.size() != desc.passes.size())
    return makeError(ErrorCode::InvalidArgument, "one compiled shader per pass expected");
  auto def = std::make_shared<EffectDefinition>();
  std::vector<bool> paramUsed(desc.params.size(), false);
  const std::vector<ParamComponents> defaults = defaultValues(desc);
  for (const auto& r : desc.resources) {
    const Generator* g = findGenerator(r.generator);
    if (!g) return makeError(ErrorCode::ParseError, "resource '" + r.name + "': unknown generator '" + r.generator + "'", {desc.path, 0, 0});
    if (!r.fileParam.empty()) {  // a file-backed table reads the path of a `file` parameter
      auto it = std::find_if(desc.params.begin(), desc.params.end(), [&](const ParamDesc& d) { return d.name == r.fileParam; });
      if (it == desc.params.end() || it->type != ParamType::File)
        return makeError(ErrorCode::ParseError, "resource '" + r.name + "': 'file' names '" + r.fileParam +
                                                    "', which is not a file parameter of the effect", {desc.path, 0, 0});
      paramUsed[size_t(it - desc.params.begin())] = true;
    }
    for (const char* needed : g->params) {
      bool found = false;
      for (size_t i = 0; i < desc.params.size(); ++i)
        if (desc.params[i].name == needed) { found = true; paramUsed[i] = true; }
      if (!found)
        return makeError(ErrorCode::ParseError, "generator '" + r.generator + "' reads parameter '" +
                                                    needed + "', which the effect does not declare",
                         {desc.path, 0, 0});
    }
  }
  // A path has no value a condition could compare.
  auto isFile = [&](const std::string& name) {
    return std::any_of(desc.params.begin(), desc.params.end(), [&](const ParamDesc& d) { return d.name == name && d.type == ParamType::File; });
  };
  for (const auto& c : desc.identityWhen)
    if (isFile(c.param)) return makeError(ErrorCode::ParseError, "identity_when names the file parameter '" + c.param + "'", {desc.path, 0, 0});
  for (const auto& pass : desc.passes)
    for (const auto& c : pass.skipWhen)
      if (isFile(c.param)) return makeError(ErrorCode::ParseError, "skip_when names the file parameter '" + c.param + "'", pass.where);
  for (size_t p = 0; p < desc.passes.size(); ++p) {
    std::vector<std::string> deps = shaders[p].dependencies;
    auto cp = linkPass(desc, p, std::move(shaders[p]), passDefines(desc, desc.passes[p], defaults), &paramUsed);
    if (!cp) return cp.error();
    def->passes.push_back(std::move(*cp));
    for (auto& d : deps) def->dependencies.push_back(std::move(d));
  }
  // Parameters the plan reads (conditions, divided sizes) are used too.
  auto markNamed = [&](const std::string& name) {
    for (size_t i = 0; i < desc.params.size(); ++i)
      if (desc.params[i].name == name) paramUsed[i] = true;
  };
  for (const auto& c : desc.identityWhen) markNamed(c.param);
  for (const auto& pass : desc.passes) {
    for (const auto& c : pass.skipWhen) markNamed(c.param);
    if (pass.size.kind == SizeRule::Kind::DivideBy) markNamed(pass.size.divideBy);
    if (pass.size.kind == SizeRule::Kind::ScaleBy) markNamed(pass.size.scaleBy);
    if (!pass.repeat.maxParam.empty()) markNamed(pass.repeat.maxParam);
    if (!pass.repeat.checkEveryParam.empty()) markNamed(pass.repeat.checkEveryParam);
    if (!pass.formatParam.empty()) markNamed(pass.formatParam);
    for (const DefineRule& rule : pass.defines)
      if (rule.kind == DefineRule::Kind::Param) markNamed(rule.source);
  }
  for (size_t i = 0; i < desc.params.size(); ++i)
    if (!paramUsed[i])
      return makeError(ErrorCode::BindingError,
                       "parameter '" + desc.params[i].name + "' is not a cbuffer member of any pass (nor a define)",
                       {desc.path, 0, 0});
  def->desc = std::move(desc);
  return std::shared_ptr<const EffectDefinition>(std::move(def));
}

}  // namespace postfx
