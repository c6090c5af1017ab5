// Planner stage 2: units → passes. A fused unit is one generated pass; an
// effect's passes are planned after its skip rules (a skipped pass forwards
// its first input) and liveness (passes nothing reads are culled), each with
// its size rule, format, uniforms and repeat rule.
#include <algorithm>
#include <cmath>

#include "plan/planner.hpp"

namespace postfx {
namespace {

// Saturates instead of overflowing: a chain of scaled passes can grow past
// any texture size (planPass refuses it by name).
uint32_t scaled(uint32_t size, double scale) {
  const double s = std::ceil(double(size) * scale - 1e-9);
  return s >= double(UINT32_MAX) ? UINT32_MAX : std::max<uint32_t>(1, uint32_t(s));
}

// Plans the units one after another; `current` is what the next unit reads.
class PassPlanner {
 public:
  PassPlanner(const ChainSnapshot& chain, Program& program, std::vector<TextureDesc>& valueDesc,
              VariantCache& variants, const ShaderCompiler& compile)
      : chain_(chain), program_(program), plan_(program.plan), valueDesc_(valueDesc), variants_(variants),
        compile_(compile),
        currentDesc_(program.input),
        outputFormat_(chain.options.outputFormat.value_or(program.input.format)) {}

  Status fusedUnit(const Unit& unit, bool lastUnit, FusionCache& fusion);
  Status effectUnit(uint32_t instance, bool lastUnit);

 private:
  // Per pass of one effect: skipped, live, and what reading it reads.
  struct EffectPasses {
    std::vector<bool> skipped, live;
    std::vector<ExecInput> out;
    std::vector<TextureDesc> desc;
    int64_t outputPass = -1;  // the pass the effect's output stands for; -1: its input
  };
  EffectPasses analyse(const EffectState& effect) const;
  Status planPass(uint32_t instance, size_t p, bool lastUnit, EffectPasses& ep);
  TextureDesc descOf(const ExecInput& in, const EffectState& effect) const;
  TextureDesc sizeOf(const EffectState& effect, size_t p, const TextureDesc& first, const EffectPasses& ep,
                     const TextureDesc& effectInput) const;
  Status repeatRule(const EffectState& effect, const CompiledPass& cp, bool last, ExecPass& pass, PlanPass& pp);
  uint32_t addValue(ExecPass&& pass, PlanPass&& pp);

  const ChainSnapshot& chain_;
  Program& program_;
  Plan& plan_;
  std::vector<TextureDesc>& valueDesc_;
  VariantCache& variants_;
  const ShaderCompiler& compile_;
  ExecInput current_{ExecInput::Kind::ChainInput, 0, 0, Filter::Nearest};
  TextureDesc currentDesc_;
  const Format outputFormat_;
};

uint32_t PassPlanner::addValue(ExecPass&& pass, PlanPass&& pp) {
  pass.value = uint32_t(valueDesc_.size());
  valueDesc_.push_back(pass.output);
  pp.output = pass.output;
  const uint32_t value = pass.value;
  program_.passes.push_back(std::move(pass));
  plan_.passes.push_back(std::move(pp));
  return value;
}

TextureDesc PassPlanner::descOf(const ExecInput& in, const EffectState& effect) const {
  switch (in.kind) {
    case ExecInput::Kind::ChainInput: return program_.input;
    case ExecInput::Kind::Value: return valueDesc_[in.index];
    case ExecInput::Kind::Resource: {
      const auto& r = effect.def->desc.resources[in.index];
      return {r.width, r.height, r.format};
    }
    case ExecInput::Kind::Scene: return currentDesc_;
    case ExecInput::Kind::Previous: return currentDesc_;
  }
  return program_.input;
}

Status PassPlanner::fusedUnit(const Unit& unit, bool lastUnit, FusionCache& fusion) {
  std::vector<FusionPart> parts;
  for (uint32_t i : unit.instances) {
    auto choice = variants_.choose(chain_.effects[i], 0, compile_);
    if (!choice) return choice.error();
    parts.push_back({chain_.effects[i].def, choice->pass});
  }
  auto fused = fusion.get(parts, compile_);
  if (!fused) return fused.error();
  const FusedShader& fp = **fused;
  ExecPass ep;
  ep.instance = unit.instances.front();
  ep.fused = int32_t(program_.fused.size());
  program_.fused.push_back(*fused);
  ep.output = {currentDesc_.width, currentDesc_.height, lastUnit ? outputFormat_ : chain_.options.intermediateFormat};
  ep.inputSize = currentDesc_;
  ep.inputs.push_back(current_);
  for (const auto& r : fp.resources)
    ep.inputs.push_back({ExecInput::Kind::Resource, r.resource, unit.instances[r.groupIndex], r.filter});
  for (const auto& m : fp.members) {
    if (m.groupIndex < 0) ep.reserved.push_back({m.index, m.slot});
    else ep.params.push_back({unit.instances[size_t(m.groupIndex)], m.index, m.slot});
  }
  ep.uniformBytes = fp.shader.reflection.uniformBytes;
  PlanPass pp;
  pp.label = "fused(";
  for (size_t k = 0; k < unit.instances.size(); ++k) {
    const EffectState& e = chain_.effects[unit.instances[k]];
    pp.label += (k ? "+" : "") + e.def->desc.name;
    pp.effects.push_back(e.handle);
  }
  pp.label += ")";
  plan_.fusedPasses += uint32_t(unit.instances.size() - 1);
  current_ = {ExecInput::Kind::Value, addValue(std::move(ep), std::move(pp)), 0, Filter::Nearest};
  return okStatus();
}

PassPlanner::EffectPasses PassPlanner::analyse(const EffectState& effect) const {
  const auto& passes = effect.def->passes;
  EffectPasses ep;
  // Skipped passes (their skip_when holds) forward their first input.
  ep.skipped.assign(passes.size(), false);
  for (size_t p = 0; p < passes.size(); ++p)
    ep.skipped[p] = !passes[p].desc.skipWhen.empty() && conditionsHold(effect, passes[p].desc.skipWhen);
  auto forwardOf = [&](size_t p) -> int64_t {  // the pass p stands for: itself, or what it forwards
    while (ep.skipped[p]) {
      const InputSource& first = passes[p].inputSources.front();
      if (first.kind != InputSource::Kind::Pass) return -1;  // forwards the effect's input
      p = first.index;
    }
    return int64_t(p);
  };
  ep.outputPass = forwardOf(passes.size() - 1);
  if (ep.outputPass < 0) return ep;
  // Passes nothing reads (backwards from the effect's output pass) are culled.
  // A pass read as "previous:<pass>" by a live pass is live too (a delay
  // line of copies is read only that way); those may point forward, so
  // repeat until nothing changes.
  ep.live.assign(passes.size(), !chain_.options.cull);
  ep.live[size_t(ep.outputPass)] = true;
  for (bool grew = true; grew;) {
    grew = false;
    auto mark = [&](int64_t f) {
      if (f >= 0 && !ep.live[size_t(f)]) ep.live[size_t(f)] = true, grew = true;
    };
    for (size_t p = passes.size(); p-- > 0;) {
      if (!ep.live[p] || ep.skipped[p]) continue;
      for (const InputSource& s : passes[p].inputSources) {
        if (s.kind == InputSource::Kind::Pass) mark(forwardOf(s.index));
        if (s.kind == InputSource::Kind::Previous && !ep.skipped[s.index]) mark(int64_t(s.index));
      }
      if (passes[p].desc.size.kind == SizeRule::Kind::SameAs)
        for (size_t k = 0; k < p; ++k)
          if (passes[k].desc.name == passes[p].desc.size.sameAs) mark(forwardOf(k));
    }
  }
  ep.out.assign(passes.size(), current_);
  ep.desc.assign(passes.size(), currentDesc_);
  return ep;
}

Status PassPlanner::effectUnit(uint32_t instance, bool lastUnit) {
  const EffectState& effect = chain_.effects[instance];
  const auto& passes = effect.def->passes;
  EffectPasses ep = analyse(effect);
  if (ep.outputPass < 0) {  // every pass on the way skipped: the effect is the identity here
    plan_.culled.push_back({effect.def->desc.name, "identity: every pass skipped"});
    if (lastUnit && !program_.passes.empty()) {
      // The previous unit's last pass becomes the chain output.
      ExecPass& prev = program_.passes.back();
      prev.output.format = outputFormat_;
      valueDesc_[prev.value].format = outputFormat_;
      plan_.passes.back().output = prev.output;
    } else if (lastUnit) {
      program_.passthrough = true;
    }
    return okStatus();
  }
  for (size_t p = 0; p < passes.size(); ++p) {
    const CompiledPass& cp = passes[p];
    if (ep.skipped[p]) {
      const InputSource& first = cp.inputSources.front();
      if (first.kind == InputSource::Kind::Pass) ep.out[p] = ep.out[first.index], ep.desc[p] = ep.desc[first.index];
      std::string why = "skipped: skip_when holds for";
      for (const auto& c : cp.desc.skipWhen) why += " " + c.param;
      plan_.culled.push_back({effect.def->desc.name + "." + cp.desc.name, why});
      continue;
    }
    if (!ep.live[p]) {
      plan_.culled.push_back({effect.def->desc.name + "." + cp.desc.name, "output unused"});
      continue;
    }
    POSTFX_TRY(planPass(instance, p, lastUnit, ep));
  }
  current_ = ep.out[size_t(ep.outputPass)];
  currentDesc_ = ep.desc[size_t(ep.outputPass)];
  return okStatus();
}

TextureDesc PassPlanner::sizeOf(const EffectState& effect, size_t p, const TextureDesc& first,
                                const EffectPasses& ep, const TextureDesc& effectInput) const {
  const auto& passes = effect.def->passes;
  const SizeRule& size = passes[p].desc.size;
  TextureDesc out{effectInput.width, effectInput.height, Format::RGBA16F};
  switch (size.kind) {
    case SizeRule::Kind::Input: break;
    case SizeRule::Kind::Scale:
      out.width = scaled(first.width, size.scale);
      out.height = scaled(first.height, size.scale);
      break;
    case SizeRule::Kind::DivideBy: {
      const double divisor = numericValue(effect, size.divideBy);
      out.width = scaled(first.width, 1.0 / divisor);
      out.height = scaled(first.height, 1.0 / divisor);
      break;
    }
    case SizeRule::Kind::ScaleBy: {
      const double factor = numericValue(effect, size.scaleBy);
      out.width = scaled(first.width, factor);
      out.height = scaled(first.height, factor);
      break;
    }
    case SizeRule::Kind::SameAs:
      if (size.sameAs != "input")
        for (size_t k = 0; k < p; ++k)
          if (passes[k].desc.name == size.sameAs) out.width = ep.desc[k].width, out.height = ep.desc[k].height;
      break;
    case SizeRule::Kind::Fixed: out.width = size.width, out.height = size.height; break;
  }
  return out;
}

Status PassPlanner::planPass(uint32_t ii, size_t p, bool lastUnit, EffectPasses& ep) {
  const EffectState& effect = chain_.effects[ii];
  auto choice = variants_.choose(effect, p, compile_);  // the variant its parameters select
  if (!choice) return choice.error();
  const CompiledPass& cp = *choice->pass;
  // What the effect reads as its input: the unit's input, unchanged while its passes are planned.
  const ExecInput effectInputRef = current_;
  const TextureDesc effectInput = currentDesc_;
  ExecPass pass;
  pass.instance = ii;
  pass.pass = uint32_t(p);
  pass.variant = choice->variant;
  for (size_t k = 0; k < cp.inputSources.size(); ++k) {
    const InputSource& s = cp.inputSources[k];
    ExecInput in;
    switch (s.kind) {
      case InputSource::Kind::EffectInput: in = effectInputRef; break;
      case InputSource::Kind::Pass: in = ep.out[s.index]; break;
      case InputSource::Kind::Resource: in.kind = ExecInput::Kind::Resource, in.index = s.index, in.instance = ii; break;
      case InputSource::Kind::Scene:
        in.kind = ExecInput::Kind::Scene, in.index = s.index;
        program_.needsScene[s.index] = 1;
        break;
      case InputSource::Kind::Previous:
        in.kind = ExecInput::Kind::Previous, in.instance = ii, in.index = s.index;
        plan_.inputs.previousFrames = true;
        break;
    }
    in.filter = cp.desc.inputs[k].filter;
    pass.inputs.push_back(in);
  }
  const bool last = int64_t(p) == ep.outputPass;
  const TextureDesc first = pass.inputs.empty() ? effectInput : descOf(pass.inputs.front(), effect);
  TextureDesc out = sizeOf(effect, p, first, ep, effectInput);
  if (out.width > chain_.maxTextureSize || out.height > chain_.maxTextureSize)
    return makeError(ErrorCode::Unsupported,
                     "pass '" + effect.def->desc.name + "." + cp.desc.name + "' would be " + std::to_string(out.width) +
                         "x" + std::to_string(out.height) + ": past the device's largest texture side (" +
                         std::to_string(chain_.maxTextureSize) + ")");
  out.format = (last && lastUnit) ? outputFormat_
               : last             ? chain_.options.intermediateFormat
                                  : passFormat(effect, cp.desc).value_or(chain_.options.intermediateFormat);
  pass.output = out;
  pass.inputSize = first;
  for (size_t i = 0; i < effect.def->desc.params.size(); ++i)
    if (cp.paramSlots[i].offset >= 0) pass.params.push_back({ii, uint32_t(i), cp.paramSlots[i]});
  for (size_t r = 0; r < cp.reservedSlots.size(); ++r)
    if (cp.reservedSlots[r].offset >= 0) pass.reserved.push_back({uint32_t(r), cp.reservedSlots[r]});
  pass.uniformBytes = cp.reflection.uniformBytes;
  PlanPass pp;
  pp.label = effect.def->desc.name + "." + cp.desc.name;
  for (const ShaderDefine& d : cp.defines)  // the rules' values (not an enum's NAME_<choice> constants)
    if (std::any_of(cp.desc.defines.begin(), cp.desc.defines.end(), [&](const DefineRule& r) { return r.name == d.name; }))
      pp.variant += (pp.variant.empty() ? "" : " ") + d.name + "=" + d.value;
  POSTFX_TRY(repeatRule(effect, cp, last, pass, pp));
  pp.effects.push_back(effect.handle);
  ep.out[p] = {ExecInput::Kind::Value, addValue(std::move(pass), std::move(pp)), 0, Filter::Nearest};
  ep.desc[p] = out;
  return okStatus();
}

Status PassPlanner::repeatRule(const EffectState& effect, const CompiledPass& cp, bool last, ExecPass& pass,
                               PlanPass& pp) {
  const RepeatRule& rule = cp.desc.repeat;
  if (!rule.enabled) return okStatus();
  if (last)
    return makeError(ErrorCode::InvalidArgument,
                     "'" + pp.label + "' is repeated and would be the effect's output (every later pass skipped)",
                     cp.desc.where);
  pass.maxIterations = rule.maxParam.empty() ? rule.max : uint32_t(numericValue(effect, rule.maxParam));
  pass.checkEvery = rule.checkEveryParam.empty() ? rule.checkEvery : uint32_t(numericValue(effect, rule.checkEveryParam));
  if (pass.checkEvery > 0 && !chain_.hasChangeDetector)
    return makeError(ErrorCode::InvalidArgument,
                     "'" + pp.label + "' repeats until unchanged, but the registry has no change-detector shaders",
                     cp.desc.where);
  if (pass.checkEvery > 0) {
    TextureDesc level{pass.output.width, pass.output.height, Format::RGBA32F};
    do {
      level.width = (level.width + 7) / 8;
      level.height = (level.height + 7) / 8;
      pass.detectorDescs.push_back(level);
    } while (level.width > 1 || level.height > 1);
  }
  pass.report = int32_t(program_.reports.size());
  program_.reports.push_back({pp.label, 0, pass.maxIterations, pass.checkEvery, false, 0});
  pp.maxIterations = pass.maxIterations;
  pp.checkEvery = pass.checkEvery;
  return okStatus();
}

}  // namespace

Status planPasses(const ChainSnapshot& chain, const std::vector<Unit>& units, Program& program,
                  std::vector<TextureDesc>& valueDesc, FusionCache& fusion, VariantCache& variants,
                  const ShaderCompiler& compile) {
  PassPlanner planner(chain, program, valueDesc, variants, compile);
  for (size_t u = 0; u < units.size(); ++u) {
    const bool lastUnit = u + 1 == units.size();
    if (units[u].instances.size() > 1) POSTFX_TRY(planner.fusedUnit(units[u], lastUnit, fusion));
    else POSTFX_TRY(planner.effectUnit(units[u].instances.front(), lastUnit));
  }
  return okStatus();
}

}  // namespace postfx
