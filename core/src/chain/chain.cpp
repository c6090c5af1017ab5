// The chain's API: a façade over its effect instances and parameters, the
// planner (plan/planner.hpp: snapshot → program, no device) and the
// executor (run/executor.hpp: program → device objects and draws).
#include <algorithm>

#include "chain/effect_instance.hpp"
#include "plan/planner.hpp"
#include "postfx/registry_internals.hpp"
#include "run/executor.hpp"

namespace postfx {
namespace {

Error notInChain(EffectHandle effect) {
  return makeError(ErrorCode::InvalidHandle, "effect handle " + std::to_string(effect.id) + " is not in this chain");
}

}  // namespace

Chain::Chain(Device& device, Registry& registry, ChainOptions options)
    : registry_(registry), options_(effectiveOptions(options)), fusion_(std::make_unique<FusionCache>()),
      variants_(std::make_unique<VariantCache>()),
      executor_(std::make_unique<Executor>(device, registry)) {}

Chain::~Chain() {
  for (auto& e : effects_) executor_->release(e->objects);
}

Status Chain::refuseIfLost() const {
  if (lost_.empty()) return okStatus();
  return makeError(ErrorCode::DeviceLost, "the chain's device was lost (" + lost_ +
                                              "); the chain refuses all work: destroy it and the device, "
                                              "then create new ones");
}

void Chain::noteLoss(const Error& error) {
  if (error.code == ErrorCode::DeviceLost && lost_.empty()) lost_ = error.message;
}

void Chain::invalidate() {
  program_.reset();
  executor_->invalidate();
}

EffectInstance* Chain::find(EffectHandle effect) const {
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

Result<EffectHandle> Chain::insert(std::string_view nameOrPath, const ParamOverrides& params, Position where) {
  POSTFX_TRY(refuseIfLost());
  auto position = resolvePosition(where);
  if (!position) return position.error();
  const size_t compiledBefore = registry_.compileStats().compilations;
  auto def = registry_.load(nameOrPath);
  compilations_ += uint32_t(registry_.compileStats().compilations - compiledBefore);
  if (!def) return def.error();
  auto inst = instantiate(*def, params);
  if (!inst) {
    noteLoss(inst.error());
    return inst.error();
  }
  (*inst)->handle = EffectHandle{nextHandle_++};
  const EffectHandle handle = (*inst)->handle;
  effects_.insert(effects_.begin() + std::ptrdiff_t(*position), std::move(*inst));
  invalidate();
  return handle;
}

Chain::ReloadReport Chain::reloadChanged() {
  ReloadReport report;
  if (Status lost = refuseIfLost(); !lost) {
    report.errors.push_back(lost.error());
    return report;
  }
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
        const ParamValue v = p.type == ParamType::File ? ParamValue(slot->paths[i]) : toValue(oldParams[i], slot->values[i]);
        if (checkParam(p, v).ok()) keep.emplace_back(p.name, v);
      }
    }
    auto inst = instantiate(**fresh, keep);
    if (!inst) {
      noteLoss(inst.error());
      report.errors.push_back(inst.error());
      continue;
    }
    (*inst)->handle = slot->handle;
    (*inst)->enabled = slot->enabled;
    executor_->release(slot->objects);
    slot = std::move(*inst);
    report.reloaded.push_back(slot->handle);
    invalidate();
  }
  return report;
}

Result<std::unique_ptr<EffectInstance>> Chain::instantiate(std::shared_ptr<const EffectDefinition> def,
                                                           const ParamOverrides& params) {
  auto inst = std::make_unique<EffectInstance>();
  inst->def = std::move(def);
  const EffectDescription& d = inst->def->desc;
  for (const auto& p : d.params) inst->values.push_back(p.defaultValue), inst->paths.push_back(p.defaultPath);
  for (const auto& [name, value] : params) {
    auto it = std::find_if(d.params.begin(), d.params.end(), [&name = name](const ParamDesc& p) { return p.name == name; });
    if (it == d.params.end())
      return makeError(ErrorCode::UnknownParameter, "effect '" + d.name + "' has no parameter '" + name + "'");
    auto c = checkParam(*it, value);
    if (!c) return c.error();
    inst->values[size_t(it - d.params.begin())] = *c;
    if (it->type == ParamType::File) inst->paths[size_t(it - d.params.begin())] = std::get<std::string>(value);
  }
  POSTFX_TRY(checkParamOrder(d, inst->values));
  // On failure the executor has released what it made: the chain is as it was.
  POSTFX_TRY(executor_->createObjects(*inst, options_.intermediateFormat));
  return inst;
}

Status Chain::remove(EffectHandle effect) {
  for (auto it = effects_.begin(); it != effects_.end(); ++it) {
    if ((*it)->handle == effect) {
      executor_->release((*it)->objects);
      effects_.erase(it);
      invalidate();
      return okStatus();
    }
  }
  return notInChain(effect);
}

Status Chain::setParam(EffectHandle effect, std::string_view name, const ParamValue& value) {
  EffectInstance* inst = find(effect);
  if (!inst) return notInChain(effect);
  const auto& params = inst->def->desc.params;
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].name != name) continue;
    auto c = checkParam(params[i], value);
    if (!c) return c.error();
    if (params[i].type == ParamType::File) return setPath(*inst, i, std::get<std::string>(value));
    const bool changed = inst->values[i] != *c;
    // Culling, skipping, sizes or the shader variant change: replan.
    std::vector<ParamComponents> before;  // only for a parameter shaping a counted table
    if (changed && program_ && shapesCountedTable(*inst->def, i)) before = inst->values;
    const ParamComponents previous = inst->values[i];
    inst->values[i] = *c;
    if (Status order = checkParamOrder(inst->def->desc, inst->values); !order) {
      inst->values[i] = previous;  // refused without a trace
      return order;
    }
    for (auto& r : inst->objects.resources)  // regenerated before the next frame
      for (const char* p : r.generator->params)
        if (name == p) r.dirty = true;
    if (changed && planRelevant(*inst->def, i)) invalidate();
    if (!before.empty() && variantChanged(*inst->def, before, inst->values)) invalidate();
    return okStatus();
  }
  return makeError(ErrorCode::UnknownParameter,
                   "effect '" + inst->def->desc.name + "' has no parameter '" + std::string(name) + "'");
}

// A file parameter: every resource reading it is reloaded from `path` (even
// an unchanged path: setting it again re-reads the file). Uploads before the
// next frame; nothing is compiled and the plan stays.
Status Chain::setPath(EffectInstance& inst, size_t param, const std::string& path) {
  const EffectDescription& d = inst.def->desc;
  for (size_t r = 0; r < d.resources.size(); ++r)
    if (d.resources[r].fileParam == d.params[param].name) POSTFX_TRY(executor_->loadFileResource(inst, r, path));
  inst.paths[param] = path;
  return okStatus();
}

Result<ParamValue> Chain::param(EffectHandle effect, std::string_view name) const {
  const EffectInstance* inst = find(effect);
  if (!inst) return notInChain(effect);
  const auto& params = inst->def->desc.params;
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name)
      return params[i].type == ParamType::File ? ParamValue(inst->paths[i]) : toValue(params[i], inst->values[i]);
  return makeError(ErrorCode::UnknownParameter,
                   "effect '" + inst->def->desc.name + "' has no parameter '" + std::string(name) + "'");
}

Result<std::vector<ParamDesc>> Chain::params(EffectHandle effect) const {
  const EffectInstance* inst = find(effect);
  if (!inst) return notInChain(effect);
  return inst->def->desc.params;
}

Status Chain::setEnabled(EffectHandle effect, bool on) {
  EffectInstance* inst = find(effect);
  if (!inst) return notInChain(effect);
  if (inst->enabled != on) {
    inst->enabled = on;
    invalidate();
  }
  return okStatus();
}

Result<bool> Chain::enabled(EffectHandle effect) const {
  const EffectInstance* inst = find(effect);
  if (!inst) return notInChain(effect);
  return inst->enabled;
}

Result<const Program*> Chain::programFor(const TextureDesc& input) {
  if (program_ && sameDesc(program_->input, input)) return program_.get();
  std::vector<EffectState> states;
  for (const auto& e : effects_) states.push_back(e->state());
  ChainSnapshot snapshot{states, options_, !RegistryAccess::chainShaders(registry_).countChanged.empty(), 0};
  if (executor_->deviceInfo().maxTextureSize > 0) snapshot.maxTextureSize = executor_->deviceInfo().maxTextureSize;
  // Fused passes and pass variants compile through the registry's shader cache.
  const ShaderCompiler compile = [this](const ShaderSource& source, const CompileOptions& options) {
    const size_t before = registry_.compileStats().compilations;
    auto compiled = RegistryAccess::compileShader(registry_, source, options);
    compilations_ += uint32_t(registry_.compileStats().compilations - before);
    return compiled;
  };
  auto built = planProgram(snapshot, input, *fusion_, *variants_, compile);
  if (!built) return built.error();
  (*built)->plan.compilations = compilations_;  // including the fused passes it compiled
  executor_->invalidate();
  program_ = std::move(*built);
  return program_.get();
}

Result<Plan> Chain::plan(const TextureDesc& input) {
  auto program = programFor(input);
  if (!program) return program.error();
  return (*program)->plan;
}

Result<TextureHandle> Chain::apply(const FrameInputs& frame) {
  POSTFX_TRY(refuseIfLost());
  auto inputDesc = executor_->describe(frame.color);
  if (!inputDesc) {
    noteLoss(inputDesc.error());
    return inputDesc.error();
  }
  auto program = programFor(*inputDesc);
  if (!program) return program.error();
  if (!executor_->realised()) {
    if (Status realised = executor_->realise(**program, effects_); !realised) {
      noteLoss(realised.error());
      return realised.error();
    }
  }
  auto out = executor_->run(**program, effects_, frame);
  if (!out) noteLoss(out.error());
  return out;
}

std::span<const IterationReport> Chain::lastIterations() const {
  if (!program_) return {};
  return executor_->realised() ? executor_->reports() : std::span<const IterationReport>(program_->reports);
}

}  // namespace postfx
