// The chain's API: effect instances, their parameters and device objects.
// Planning and running live in chain_program.cpp.
#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "chain/chain_internal.hpp"
#include "postfx/color.hpp"

namespace postfx {

bool Chain::Instance::isIdentity() const {
  return !def->desc.identityWhen.empty() && conditionsHold(def->desc.identityWhen);
}

double Chain::Instance::numericValue(const std::string& name) const {
  const auto& params = def->desc.params;
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].name != name) continue;
    if (params[i].type == ParamType::Enum) return std::strtod(params[i].choices[size_t(values[i][0])].c_str(), nullptr);
    return values[i][0];
  }
  return 1.0;
}

bool Chain::Instance::planRelevant(size_t param) const {
  const std::string& name = def->desc.params[param].name;
  auto named = [&](const std::vector<IdentityCondition>& cs) {
    return std::any_of(cs.begin(), cs.end(), [&](const IdentityCondition& c) { return c.param == name; });
  };
  if (named(def->desc.identityWhen)) return true;
  for (const auto& p : def->desc.passes)
    if (named(p.skipWhen) || (p.size.kind == SizeRule::Kind::DivideBy && p.size.divideBy == name) ||
        p.repeat.maxParam == name || p.repeat.checkEveryParam == name)
      return true;
  return false;
}

bool Chain::Instance::conditionsHold(const std::vector<IdentityCondition>& conditions) const {
  for (const IdentityCondition& c : conditions) {
    const auto& params = def->desc.params;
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

Chain::Chain(Device& device, Registry& registry, ChainOptions options)
    : device_(device), registry_(registry), options_(options), pool_(std::make_unique<TargetPool>(device)) {}

Chain::~Chain() {
  for (auto& e : effects_) release(*e);
  for (auto& f : fused_)
    for (PipelineHandle& h : f->pipelines)
      if (h) device_.destroyPipeline(h);
  if (output_) device_.destroyTexture(output_);
  if (countChangedPipeline_) device_.destroyPipeline(countChangedPipeline_);
  if (sumBlocksPipeline_) device_.destroyPipeline(sumBlocksPipeline_);
}

void Chain::release(Instance& inst) {
  for (auto& perFormat : inst.pipelines)
    for (PipelineHandle& h : perFormat)
      if (h) device_.destroyPipeline(h);
  inst.pipelines.clear();
  for (auto& r : inst.resources)
    if (r.texture) device_.destroyTexture(r.texture);
  inst.resources.clear();
  for (auto& h : inst.history)
    for (TextureHandle& t : h.texture)
      if (t) device_.destroyTexture(t), t = {};
  inst.history.clear();
}

void Chain::invalidate() { program_.reset(); }

Chain::Instance* Chain::find(EffectHandle effect) const {
  for (const auto& e : effects_)
    if (e->handle == effect) return e.get();
  return nullptr;
}

size_t Chain::size() const { return effects_.size(); }

std::vector<ChainEntry> Chain::effects() const {
  std::vector<ChainEntry> out;
  for (const auto& e : effects_)
    out.push_back({e->handle, e->def->desc.name,
                   e->def->desc.path.rfind("<built-in>", 0) == 0 ? "built-in" : e->def->desc.path});
  return out;
}

Result<size_t> Chain::resolvePosition(const Position& where) const {
  switch (where.kind) {
    case Position::Kind::End: return effects_.size();
    case Position::Kind::Index:
      if (where.index > effects_.size())
        return makeError(ErrorCode::InvalidArgument, "position " + std::to_string(where.index) +
                                                         " is past the end of a chain of " +
                                                         std::to_string(effects_.size()));
      return where.index;
    case Position::Kind::Before:
    case Position::Kind::After:
      for (size_t i = 0; i < effects_.size(); ++i)
        if (effects_[i]->handle == where.relativeTo) return i + (where.kind == Position::Kind::After ? 1 : 0);
      return makeError(ErrorCode::InvalidHandle, "the effect to insert next to is not in this chain");
  }
  return effects_.size();
}

Status Chain::prepareResources(Instance& inst) {
  for (auto& r : inst.resources) {
    if (!r.dirty) continue;
    r.generator->generate(inst.def->desc, inst.def->desc.resources[size_t(&r - inst.resources.data())], inst.values, r.texels);
    if (r.format == Format::RGBA32F) {
      std::memcpy(r.upload.data(), r.texels.data(), r.texels.size() * sizeof(float));
    } else {
      for (size_t i = 0; i < r.texels.size(); ++i) {
        const uint16_t h = floatToHalf(r.texels[i]);
        std::memcpy(r.upload.data() + i * 2, &h, 2);
      }
    }
    POSTFX_TRY(device_.upload(r.texture, r.upload));
    r.dirty = false;
  }
  return okStatus();
}

Result<PipelineHandle> Chain::pipelineFor(Instance& inst, size_t passIndex, Format format) {
  PipelineHandle& slot = inst.pipelines[passIndex][size_t(format)];
  if (slot) return slot;
  const CompiledPass& cp = inst.def->passes[passIndex];
  PipelineDesc desc;
  desc.vertexSpirv = registry_.vertexShader(cp.reflection.readsTexcoord);
  desc.fragmentSpirv = cp.spirv;
  desc.fragmentEntry = cp.desc.entry;
  desc.textureCount = uint32_t(cp.desc.inputs.size());
  desc.uniformBytes = cp.reflection.uniformBytes;
  desc.targetFormat = format;
  desc.debugName = inst.def->desc.name + "." + cp.desc.name;
  auto p = device_.createPipeline(desc);
  if (!p) return p.error();
  slot = *p;
  return slot;
}

Result<EffectHandle> Chain::insert(std::string_view nameOrPath, const ParamOverrides& params, Position where) {
  auto position = resolvePosition(where);
  if (!position) return position.error();
  const size_t compiledBefore = registry_.compileStats().compilations;
  auto def = registry_.load(nameOrPath);
  compilations_ += uint32_t(registry_.compileStats().compilations - compiledBefore);
  if (!def) return def.error();
  auto inst = instantiate(*def, params);
  if (!inst) return inst.error();
  (*inst)->handle = EffectHandle{nextHandle_++};
  const EffectHandle handle = (*inst)->handle;
  effects_.insert(effects_.begin() + std::ptrdiff_t(*position), std::move(*inst));
  invalidate();
  return handle;
}

Chain::ReloadReport Chain::reloadChanged() {
  ReloadReport report;
  for (auto& slot : effects_) {
    const size_t compiledBefore = registry_.compileStats().compilations;
    auto fresh = registry_.reloadIfChanged(*slot->def);
    compilations_ += uint32_t(registry_.compileStats().compilations - compiledBefore);
    if (!fresh) {
      report.errors.push_back(fresh.error());
      continue;
    }
    if (!*fresh) continue;
    // Carry over parameter values that still fit the new declarations.
    ParamOverrides keep;
    const auto& oldParams = slot->def->desc.params;
    for (const ParamDesc& p : (**fresh)->desc.params) {
      for (size_t i = 0; i < oldParams.size(); ++i) {
        if (oldParams[i].name != p.name || oldParams[i].type != p.type) continue;
        const ParamValue v = toValue(oldParams[i], slot->values[i]);
        if (checkParam(p, v).ok()) keep.emplace_back(p.name, v);
      }
    }
    auto inst = instantiate(**fresh, keep);
    if (!inst) {
      report.errors.push_back(inst.error());
      continue;
    }
    (*inst)->handle = slot->handle;
    (*inst)->enabled = slot->enabled;
    release(*slot);
    slot = std::move(*inst);
    report.reloaded.push_back(slot->handle);
    invalidate();
  }
  return report;
}

Result<std::unique_ptr<Chain::Instance>> Chain::instantiate(std::shared_ptr<const EffectDefinition> def,
                                                            const ParamOverrides& params) {
  auto inst = std::make_unique<Instance>();
  inst->def = std::move(def);
  const EffectDescription& d = inst->def->desc;
  for (const auto& p : d.params) inst->values.push_back(p.defaultValue);
  for (const auto& [name, value] : params) {
    auto it = std::find_if(d.params.begin(), d.params.end(), [&](const ParamDesc& p) { return p.name == name; });
    if (it == d.params.end())
      return makeError(ErrorCode::UnknownParameter, "effect '" + d.name + "' has no parameter '" + name + "'");
    auto c = checkParam(*it, value);
    if (!c) return c.error();
    inst->values[size_t(it - d.params.begin())] = *c;
  }
  // Device objects: on any failure release what was made, leave the chain as it was.
  auto fail = [&](Error e) -> Result<std::unique_ptr<Instance>> {
    release(*inst);
    return e;
  };
  for (const auto& r : d.resources) {
    Instance::Resource res;
    res.generator = findGenerator(r.generator);
    res.format = r.format;
    res.texels.assign(size_t(r.width) * r.height * 4, 0.0f);
    res.upload.assign(size_t(r.width) * r.height * bytesPerPixel(r.format), 0);
    auto tex = device_.createTexture({r.width, r.height, r.format});
    if (!tex) return fail(tex.error());
    res.texture = *tex;
    inst->resources.push_back(std::move(res));
  }
  if (auto s = prepareResources(*inst); !s) return fail(s.error());
  inst->pipelines.assign(inst->def->passes.size(), {});
  inst->history.assign(inst->def->passes.size(), {});
  for (size_t i = 0; i < inst->def->passes.size(); ++i) {
    // One pipeline now, so that backend compile/link errors surface at insert.
    const CompiledPass& cp = inst->def->passes[i];
    auto p = pipelineFor(*inst, i, cp.desc.format.value_or(options_.intermediateFormat));
    if (!p) return fail(p.error());
  }
  return inst;
}

Status Chain::remove(EffectHandle effect) {
  for (auto it = effects_.begin(); it != effects_.end(); ++it) {
    if ((*it)->handle == effect) {
      release(**it);
      effects_.erase(it);
      invalidate();
      return okStatus();
    }
  }
  return makeError(ErrorCode::InvalidHandle, "effect handle " + std::to_string(effect.id) + " is not in this chain");
}

static Error notInChain(EffectHandle effect) {
  return makeError(ErrorCode::InvalidHandle, "effect handle " + std::to_string(effect.id) + " is not in this chain");
}

Status Chain::setParam(EffectHandle effect, std::string_view name, const ParamValue& value) {
  Instance* inst = find(effect);
  if (!inst) return notInChain(effect);
  const auto& params = inst->def->desc.params;
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].name != name) continue;
    auto c = checkParam(params[i], value);
    if (!c) return c.error();
    const bool changed = inst->values[i] != *c;
    inst->values[i] = *c;
    for (auto& r : inst->resources)
      for (const char* p : r.generator->params)
        if (name == p) r.dirty = true;
    if (changed && inst->planRelevant(i)) invalidate();  // culling, skipping or sizes change
    return okStatus();
  }
  return makeError(ErrorCode::UnknownParameter,
                   "effect '" + inst->def->desc.name + "' has no parameter '" + std::string(name) + "'");
}

Result<ParamValue> Chain::param(EffectHandle effect, std::string_view name) const {
  const Instance* inst = find(effect);
  if (!inst) return notInChain(effect);
  const auto& params = inst->def->desc.params;
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) return toValue(params[i], inst->values[i]);
  return makeError(ErrorCode::UnknownParameter,
                   "effect '" + inst->def->desc.name + "' has no parameter '" + std::string(name) + "'");
}

Result<std::vector<ParamDesc>> Chain::params(EffectHandle effect) const {
  const Instance* inst = find(effect);
  if (!inst) return notInChain(effect);
  return inst->def->desc.params;
}

Status Chain::setEnabled(EffectHandle effect, bool on) {
  Instance* inst = find(effect);
  if (!inst) return notInChain(effect);
  if (inst->enabled != on) {
    inst->enabled = on;
    invalidate();
  }
  return okStatus();
}

Result<bool> Chain::enabled(EffectHandle effect) const {
  const Instance* inst = find(effect);
  if (!inst) return notInChain(effect);
  return inst->enabled;
}

}  // namespace postfx
