// Planning and running: the chain → a Program (executable passes, values,
// targets) whose public face is a Plan; realising it on the device; apply().
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <tuple>

#include "chain/chain_internal.hpp"

namespace postfx {
namespace {

uint32_t scaled(uint32_t size, double scale) {
  return std::max<uint32_t>(1, uint32_t(std::ceil(double(size) * scale - 1e-9)));
}

// The runnable units of a chain after culling: one effect, or a fused run.
struct Unit {
  std::vector<uint32_t> instances;  // indices into effects_
};

void writeUniform(std::vector<uint8_t>& block, const UniformSlot& slot, const double* c) {
  if (slot.offset < 0) return;
  uint8_t* dst = block.data() + slot.offset;
  switch (slot.type) {
    case UniformType::Float:
    case UniformType::Float2:
    case UniformType::Float3:
    case UniformType::Float4: {
      const int n = 1 + int(slot.type) - int(UniformType::Float);
      for (int i = 0; i < n; ++i) {
        const float f = float(c[i]);
        std::memcpy(dst + 4 * i, &f, 4);
      }
      break;
    }
    case UniformType::Int:
    case UniformType::Uint:
    case UniformType::Bool: {
      const int32_t v = int32_t(c[0]);
      std::memcpy(dst, &v, 4);
      break;
    }
    case UniformType::Float4x4:  // c: m[r][c] at 4·r + c
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) {
          const float f = float(c[4 * r + k]);
          std::memcpy(dst + (slot.matrixRowsContiguous ? 16 * r + 4 * k : 16 * k + 4 * r), &f, 4);
        }
      break;
    case UniformType::Other: break;
  }
}

}  // namespace

std::string Plan::describe() const {
  std::ostringstream out;
  out << passes.size() << " pass(es), " << targets.size() << " transient target(s) = " << targetBytes
      << " B (unshared: " << unsharedBytes << " B), fused away: " << fusedPasses << ", compilations: " << compilations
      << "\n  inputs: color" << (inputs.depth ? ", depth" : "") << (inputs.normals ? ", normals" : "")
      << (inputs.velocity ? ", velocity" : "") << (inputs.masks ? ", masks" : "") << (inputs.time ? ", time" : "")
      << (inputs.previousFrames ? ", previous frames (kept by the chain)" : "") << "\n";
  for (size_t i = 0; i < passes.size(); ++i) {
    const PlanPass& p = passes[i];
    out << "  pass " << i << ": " << p.label << " → " << p.output.width << "x" << p.output.height << " "
        << toString(p.output.format)
        << (p.target == -1 ? " (output)" : p.target == -2 ? " (history)" : " (target " + std::to_string(p.target) + ")");
    if (p.pingTarget >= 0) {
      out << ", repeated up to " << p.maxIterations << "x, ping-pong with target " << p.pingTarget;
      if (p.checkEvery > 0) out << ", until unchanged (checked every " << p.checkEvery << ")";
    }
    out << "\n";
  }
  for (const auto& c : culled) out << "  culled: " << c.what << " (" << c.why << ")\n";
  return out.str();
}

Result<std::unique_ptr<Chain::Program>> Chain::buildProgram(const TextureDesc& input) {
  auto program = std::make_unique<Program>();
  program->input = input;
  program->needsScene.assign(std::size(kSceneSources), 0);
  Plan& plan = program->plan;
  // Fused programs of definitions no longer in the chain (removed, reloaded) go.
  for (size_t f = 0; f < fused_.size();) {
    const bool stale = std::any_of(fused_[f]->defs.begin(), fused_[f]->defs.end(), [&](const EffectDefinition* d) {
      return std::none_of(effects_.begin(), effects_.end(), [&](const auto& e) { return e->def.get() == d; });
    });
    if (stale) {
      for (PipelineHandle& h : fused_[f]->pipelines)
        if (h) device_.destroyPipeline(h);
      fused_.erase(fused_.begin() + std::ptrdiff_t(f));
    } else {
      ++f;
    }
  }
  for (auto& f : fused_) f->usedByPlan = false;

  // 1. Units: culling disabled and identity effects; runs of per-pixel effects.
  std::vector<Unit> units;
  for (uint32_t i = 0; i < effects_.size(); ++i) {
    const Instance& inst = *effects_[i];
    if (!inst.enabled) {
      plan.culled.push_back({inst.def->desc.name, "disabled"});
      continue;
    }
    if (options_.cull && inst.isIdentity()) {
      std::string why = "identity:";
      for (const auto& c : inst.def->desc.identityWhen) why += " " + c.param;
      plan.culled.push_back({inst.def->desc.name, why + " at the identity value"});
      continue;
    }
    const bool perPixel = !inst.def->desc.perPixelFunction.empty();
    if (options_.fuse && perPixel && !units.empty()) {
      const Instance& prev = *effects_[units.back().instances.back()];
      if (!prev.def->desc.perPixelFunction.empty()) {
        units.back().instances.push_back(i);
        continue;
      }
    }
    units.push_back({{i}});
  }
  if (units.empty()) {
    program->passthrough = true;
    plan.outputDesc = input;
    plan.compilations = compilations_;
    return program;
  }

  // 2. Passes. Values: 0..n-1, one per pass output, in execution order.
  const Format outputFormat = options_.outputFormat.value_or(input.format);
  ExecInput current{ExecInput::Kind::ChainInput, 0, 0, Filter::Nearest};
  TextureDesc currentDesc = input;
  std::vector<TextureDesc> valueDesc;
  auto descOf = [&](const ExecInput& in, const Instance& inst) -> TextureDesc {
    switch (in.kind) {
      case ExecInput::Kind::ChainInput: return input;
      case ExecInput::Kind::Value: return valueDesc[in.index];
      case ExecInput::Kind::Resource: {
        const auto& r = inst.def->desc.resources[in.index];
        return {r.width, r.height, r.format};
      }
      case ExecInput::Kind::Scene: return currentDesc;
      case ExecInput::Kind::Previous: return currentDesc;
    }
    return input;
  };
  for (size_t u = 0; u < units.size(); ++u) {
    const bool lastUnit = u + 1 == units.size();
    if (units[u].instances.size() > 1) {
      auto fused = fusedProgramFor(units[u].instances);
      if (!fused) return fused.error();
      FusedProgram& fp = *fused_[size_t(*fused)];
      fp.usedByPlan = true;
      ExecPass ep;
      ep.instance = units[u].instances.front();
      ep.fused = *fused;
      ep.output = {currentDesc.width, currentDesc.height, lastUnit ? outputFormat : options_.intermediateFormat};
      ep.inputSize = currentDesc;
      ep.inputs.push_back(current);
      for (const auto& r : fp.resources)
        ep.inputs.push_back({ExecInput::Kind::Resource, r.resource, units[u].instances[r.groupIndex], r.filter});
      for (const auto& m : fp.members) {
        if (m.groupIndex < 0) ep.reserved.push_back({m.index, m.slot});
        else ep.params.push_back({units[u].instances[size_t(m.groupIndex)], m.index, m.slot});
      }
      ep.uniforms.assign(fp.shader.reflection.uniformBytes, 0);
      PlanPass pp;
      pp.label = "fused(";
      for (size_t k = 0; k < units[u].instances.size(); ++k) {
        const Instance& inst = *effects_[units[u].instances[k]];
        pp.label += (k ? "+" : "") + inst.def->desc.name;
        pp.effects.push_back(inst.handle.id);
      }
      pp.label += ")";
      plan.fusedPasses += uint32_t(units[u].instances.size() - 1);
      ep.value = uint32_t(valueDesc.size());
      valueDesc.push_back(ep.output);
      pp.output = ep.output;
      current = {ExecInput::Kind::Value, ep.value, 0, Filter::Nearest};
      program->passes.push_back(std::move(ep));
      plan.passes.push_back(std::move(pp));
      continue;
    }
    const uint32_t ii = units[u].instances.front();
    const Instance& inst = *effects_[ii];
    const auto& passes = inst.def->passes;
    // Skipped passes (their skip_when holds) forward their first input.
    std::vector<bool> skipped(passes.size(), false);
    for (size_t p = 0; p < passes.size(); ++p)
      skipped[p] = !passes[p].desc.skipWhen.empty() && inst.conditionsHold(passes[p].desc.skipWhen);
    auto forwardOf = [&](size_t p) -> int64_t {  // the pass p stands for: itself, or what it forwards
      while (skipped[p]) {
        const InputSource& first = passes[p].inputSources.front();
        if (first.kind != InputSource::Kind::Pass) return -1;  // forwards the effect's input
        p = first.index;
      }
      return int64_t(p);
    };
    const int64_t outputPass = forwardOf(passes.size() - 1);
    if (outputPass < 0) {  // every pass on the way skipped: the effect is the identity here
      plan.culled.push_back({inst.def->desc.name, "identity: every pass skipped"});
      if (lastUnit && !program->passes.empty()) {
        // The previous unit's last pass becomes the chain output.
        ExecPass& prev = program->passes.back();
        prev.output.format = outputFormat;
        valueDesc[prev.value].format = outputFormat;
        plan.passes.back().output = prev.output;
      } else if (lastUnit) {
        program->passthrough = true;
      }
      continue;
    }
    // Passes nothing reads (backwards from the effect's output pass) are culled.
    // A pass read as "previous:<pass>" by a live pass is live too (a delay
    // line of copies is read only that way); those may point forward, so
    // repeat until nothing changes.
    std::vector<bool> live(passes.size(), !options_.cull);
    live[size_t(outputPass)] = true;
    for (bool grew = true; grew;) {
      grew = false;
      auto mark = [&](int64_t f) {
        if (f >= 0 && !live[size_t(f)]) live[size_t(f)] = true, grew = true;
      };
      for (size_t p = passes.size(); p-- > 0;) {
        if (!live[p] || skipped[p]) continue;
        for (const InputSource& s : passes[p].inputSources) {
          if (s.kind == InputSource::Kind::Pass) mark(forwardOf(s.index));
          if (s.kind == InputSource::Kind::Previous && !skipped[s.index]) mark(int64_t(s.index));
        }
        if (passes[p].desc.size.kind == SizeRule::Kind::SameAs)
          for (size_t k = 0; k < p; ++k)
            if (passes[k].desc.name == passes[p].desc.size.sameAs) mark(forwardOf(k));
      }
    }
    const TextureDesc effectInput = currentDesc;
    const ExecInput effectInputRef = current;
    std::vector<ExecInput> passOut(passes.size(), effectInputRef);  // what reading pass p reads
    std::vector<TextureDesc> passDesc(passes.size(), effectInput);
    for (size_t p = 0; p < passes.size(); ++p) {
      const CompiledPass& cp = passes[p];
      if (skipped[p]) {
        const InputSource& first = cp.inputSources.front();
        if (first.kind == InputSource::Kind::Pass) passOut[p] = passOut[first.index], passDesc[p] = passDesc[first.index];
        std::string why = "skipped: skip_when holds for";
        for (const auto& c : cp.desc.skipWhen) why += " " + c.param;
        plan.culled.push_back({inst.def->desc.name + "." + cp.desc.name, why});
        continue;
      }
      if (!live[p]) {
        plan.culled.push_back({inst.def->desc.name + "." + cp.desc.name, "output unused"});
        continue;
      }
      ExecPass ep;
      ep.instance = ii;
      ep.pass = uint32_t(p);
      for (size_t k = 0; k < cp.inputSources.size(); ++k) {
        const InputSource& s = cp.inputSources[k];
        ExecInput in;
        switch (s.kind) {
          case InputSource::Kind::EffectInput: in = effectInputRef; break;
          case InputSource::Kind::Pass: in = passOut[s.index]; break;
          case InputSource::Kind::Resource: in.kind = ExecInput::Kind::Resource, in.index = s.index, in.instance = ii; break;
          case InputSource::Kind::Scene:
            in.kind = ExecInput::Kind::Scene, in.index = s.index;
            program->needsScene[s.index] = 1;
            break;
          case InputSource::Kind::Previous:
            in.kind = ExecInput::Kind::Previous, in.instance = ii, in.index = s.index;
            plan.inputs.previousFrames = true;
            break;
        }
        in.filter = cp.desc.inputs[k].filter;
        ep.inputs.push_back(in);
      }
      const bool last = int64_t(p) == outputPass;
      TextureDesc out{effectInput.width, effectInput.height, Format::RGBA16F};
      const TextureDesc first = ep.inputs.empty() ? effectInput : descOf(ep.inputs.front(), inst);
      switch (cp.desc.size.kind) {
        case SizeRule::Kind::Input: break;
        case SizeRule::Kind::Scale:
          out.width = scaled(first.width, cp.desc.size.scale);
          out.height = scaled(first.height, cp.desc.size.scale);
          break;
        case SizeRule::Kind::DivideBy: {
          const double divisor = inst.numericValue(cp.desc.size.divideBy);
          out.width = scaled(first.width, 1.0 / divisor);
          out.height = scaled(first.height, 1.0 / divisor);
          break;
        }
        case SizeRule::Kind::SameAs:
          if (cp.desc.size.sameAs != "input")
            for (size_t k = 0; k < p; ++k)
              if (passes[k].desc.name == cp.desc.size.sameAs) out.width = passDesc[k].width, out.height = passDesc[k].height;
          break;
        case SizeRule::Kind::Fixed: out.width = cp.desc.size.width, out.height = cp.desc.size.height; break;
      }
      out.format = (last && lastUnit) ? outputFormat : last ? options_.intermediateFormat
                                                            : cp.desc.format.value_or(options_.intermediateFormat);
      ep.output = out;
      ep.inputSize = first;
      for (size_t i = 0; i < inst.def->desc.params.size(); ++i)
        if (cp.paramSlots[i].offset >= 0) ep.params.push_back({ii, uint32_t(i), cp.paramSlots[i]});
      for (size_t r = 0; r < cp.reservedSlots.size(); ++r)
        if (cp.reservedSlots[r].offset >= 0) ep.reserved.push_back({uint32_t(r), cp.reservedSlots[r]});
      ep.uniforms.assign(cp.reflection.uniformBytes, 0);
      PlanPass pp;
      pp.label = inst.def->desc.name + "." + cp.desc.name;
      if (const RepeatRule& rule = cp.desc.repeat; rule.enabled) {
        if (last)
          return makeError(ErrorCode::InvalidArgument,
                           "'" + pp.label + "' is repeated and would be the effect's output (every later pass skipped)",
                           cp.desc.where);
        ep.maxIterations = rule.maxParam.empty() ? rule.max : uint32_t(inst.numericValue(rule.maxParam));
        ep.checkEvery = rule.checkEveryParam.empty() ? rule.checkEvery : uint32_t(inst.numericValue(rule.checkEveryParam));
        if (ep.checkEvery > 0 && registry_.chainShaders().countChanged.empty())
          return makeError(ErrorCode::InvalidArgument,
                           "'" + pp.label + "' repeats until unchanged, but the registry has no change-detector shaders",
                           cp.desc.where);
        if (ep.checkEvery > 0) {
          TextureDesc level{out.width, out.height, Format::RGBA32F};
          do {
            level.width = (level.width + 7) / 8;
            level.height = (level.height + 7) / 8;
            ep.detectorDescs.push_back(level);
          } while (level.width > 1 || level.height > 1);
        }
        ep.report = int32_t(program->reports.size());
        program->reports.push_back({pp.label, 0, ep.maxIterations, ep.checkEvery, false, 0});
        pp.maxIterations = ep.maxIterations;
        pp.checkEvery = ep.checkEvery;
      }
      ep.value = uint32_t(valueDesc.size());
      passOut[p] = {ExecInput::Kind::Value, ep.value, 0, Filter::Nearest};
      passDesc[p] = out;
      valueDesc.push_back(out);
      pp.effects.push_back(inst.handle.id);
      pp.output = out;
      program->passes.push_back(std::move(ep));
      plan.passes.push_back(std::move(pp));
    }
    current = passOut[size_t(outputPass)];
    currentDesc = passDesc[size_t(outputPass)];
  }
  if (program->passthrough || program->passes.empty()) {
    program->passthrough = true;
    program->passes.clear();
    plan.passes.clear();
    plan.outputDesc = input;
    plan.compilations = compilations_;
    return program;
  }

  // 3. Inputs the renderer must supply.
  for (const ExecPass& ep : program->passes) {
    for (const ReservedWrite& r : ep.reserved)
      if (std::string_view(kReservedUniforms[r.reserved].name) == "pfx_time" ||
          std::string_view(kReservedUniforms[r.reserved].name) == "pfx_dt")
        plan.inputs.time = true;
  }
  plan.inputs.depth = program->needsScene[size_t(SceneBuffer::Depth)];
  plan.inputs.normals = program->needsScene[size_t(SceneBuffer::Normals)];
  plan.inputs.velocity = program->needsScene[size_t(SceneBuffer::Velocity)];
  plan.inputs.masks = program->needsScene[size_t(SceneBuffer::Masks)];

  // 4. Targets: each value lives from its pass to its last reader; a target
  // is reused by a later value of the same description once free.
  const size_t n = valueDesc.size();
  std::vector<uint32_t> lastUse(n);
  for (size_t v = 0; v < n; ++v) lastUse[v] = uint32_t(v);  // value v is written by pass v
  for (size_t p = 0; p < program->passes.size(); ++p)
    for (const ExecInput& in : program->passes[p].inputs)
      if (in.kind == ExecInput::Kind::Value) lastUse[in.index] = std::max(lastUse[in.index], uint32_t(p));
  program->valueTarget.assign(n, -1);
  const uint32_t outputValue = program->passes.back().value;
  // A pass some pass reads as "previous" writes into its own two-deep
  // history instead of a pooled target (or the output texture).
  std::vector<bool> persistent(n, false);
  program->valueHistory.assign(n, {});
  for (const ExecPass& ep : program->passes) {
    if (ep.fused >= 0) continue;
    const Instance& inst = *effects_[ep.instance];
    const bool kept = std::any_of(inst.def->passes.begin(), inst.def->passes.end(), [&](const CompiledPass& cp) {
      return std::any_of(cp.inputSources.begin(), cp.inputSources.end(), [&](const InputSource& s) {
        return s.kind == InputSource::Kind::Previous && s.index == ep.pass;
      });
    });
    if (!kept) continue;
    persistent[ep.value] = true;
    program->valueTarget[ep.value] = -2;
    program->valueHistory[ep.value] = {ep.instance, ep.pass, valueDesc[ep.value]};
    program->histories.push_back(program->valueHistory[ep.value]);
  }
  // A target free before pass `first` (same description), or a new one; it
  // is then busy until pass `last`.
  auto allocate = [&](const TextureDesc& desc, uint32_t first, uint32_t last) {
    int32_t chosen = -1;
    for (size_t t = 0; t < plan.targets.size() && chosen < 0; ++t)
      if (sameDesc(plan.targets[t].desc, desc) && plan.targets[t].lastPass < first) chosen = int32_t(t);
    if (chosen < 0) {
      plan.targets.push_back({desc, textureBytes(desc), first, last, 0});
      chosen = int32_t(plan.targets.size() - 1);
    }
    PlanTarget& t = plan.targets[size_t(chosen)];
    t.lastPass = last;
    t.sharedBy += 1;
    plan.unsharedBytes += textureBytes(desc);
    return chosen;
  };
  for (size_t v = 0; v < n; ++v) {
    if (persistent[v] || v == outputValue) continue;
    program->valueTarget[v] = allocate(valueDesc[v], uint32_t(v), lastUse[v]);
    // A repeated pass also needs its second ping-pong target (which may hold
    // the result, so it lives as long as the value) and the change
    // detector's levels (busy during the pass only).
    ExecPass& ep = program->passes[v];
    if (ep.report < 0) continue;
    ep.pingTarget = allocate(valueDesc[v], uint32_t(v), lastUse[v]);
    for (const TextureDesc& level : ep.detectorDescs) ep.detectorTargets.push_back(allocate(level, uint32_t(v), uint32_t(v)));
    plan.passes[v].pingTarget = ep.pingTarget;
    plan.passes[v].detectorTargets = ep.detectorTargets;
  }
  program->repeatedResult.assign(n, TextureHandle{});
  for (const auto& t : plan.targets) plan.targetBytes += t.bytes;
  for (size_t p = 0; p < plan.passes.size(); ++p)
    plan.passes[p].target = program->valueTarget[program->passes[p].value];
  plan.outputDesc = valueDesc[outputValue];
  program->outputIsHistory = persistent[outputValue];
  for (ExecPass& ep : program->passes) ep.bound.assign(ep.inputs.size(), PassInput{});
  plan.compilations = compilations_;
  return program;
}

Result<Plan> Chain::plan(const TextureDesc& input) {
  if (!program_ || !sameDesc(program_->input, input)) {
    auto built = buildProgram(input);
    if (!built) return built.error();
    program_ = std::move(*built);
  }
  return program_->plan;
}

Status Chain::realise(Program& program) {
  pool_->releaseAll();
  program.targets.clear();
  for (const PlanTarget& t : program.plan.targets) {
    auto tex = pool_->acquire(t.desc);
    if (!tex) return tex.error();
    program.targets.push_back(*tex);
  }
  pool_->trim();
  // Fused programs no plan uses any more are released.
  for (size_t i = 0; i < fused_.size(); ++i) {
    if (fused_[i]->usedByPlan) continue;
    for (PipelineHandle& h : fused_[i]->pipelines)
      if (h) device_.destroyPipeline(h), h = {};
  }
  for (const Program::HistoryRef& ref : program.histories) {
    Instance& inst = *effects_[ref.instance];
    Instance::History& h = inst.history[ref.pass];
    if (h.texture[0] && sameDesc(h.desc, ref.desc)) continue;
    for (TextureHandle& t : h.texture) {
      if (t) device_.destroyTexture(t);
      t = {};
      auto tex = device_.createTexture(ref.desc);
      if (!tex) return tex.error();
      t = *tex;
      // Defined contents before the first frame: zero.
      POSTFX_TRY(device_.upload(t, std::vector<uint8_t>(textureBytes(ref.desc), 0)));
    }
    h.desc = ref.desc;
    inst.historyValid = false;
    inst.current = 0;
  }
  if (!program.passthrough && !program.outputIsHistory &&
      (!output_ || !sameDesc(outputDesc_, program.plan.outputDesc))) {
    if (output_) device_.destroyTexture(output_);
    output_ = {};
    auto tex = device_.createTexture(program.plan.outputDesc);
    if (!tex) return tex.error();
    output_ = *tex;
    outputDesc_ = program.plan.outputDesc;
  }
  for (ExecPass& ep : program.passes) {
    if (ep.fused >= 0) {
      FusedProgram& fp = *fused_[size_t(ep.fused)];
      PipelineHandle& slot = fp.pipelines[size_t(ep.output.format)];
      if (!slot) {
        PipelineDesc desc;
        desc.vertexSpirv = registry_.vertexShader(fp.shader.reflection.readsTexcoord);
        desc.fragmentSpirv = fp.shader.spirv;
        desc.textureCount = uint32_t(ep.inputs.size());
        desc.uniformBytes = fp.shader.reflection.uniformBytes;
        desc.targetFormat = ep.output.format;
        desc.debugName = "fused";
        auto p = device_.createPipeline(desc);
        if (!p) return p.error();
        slot = *p;
      }
    } else {
      auto p = pipelineFor(*effects_[ep.instance], ep.pass, ep.output.format);
      if (!p) return p.error();
    }
  }
  const bool detects = std::any_of(program.passes.begin(), program.passes.end(),
                                   [](const ExecPass& ep) { return ep.checkEvery > 0; });
  if (detects && !countChangedPipeline_) {
    const ChainShaders& shaders = registry_.chainShaders();
    for (auto [spirv, textures, slot, name] :
         {std::tuple{shaders.countChanged, 2u, &countChangedPipeline_, "changed_pixels.count"},
          std::tuple{shaders.sumBlocks, 1u, &sumBlocksPipeline_, "changed_pixels.sum"}}) {
      PipelineDesc desc;
      desc.vertexSpirv = registry_.vertexShader(false);
      desc.fragmentSpirv = spirv;
      desc.fragmentEntry = textures == 2 ? "count" : "sum";
      desc.textureCount = textures;
      desc.targetFormat = Format::RGBA32F;
      desc.debugName = name;
      auto p = device_.createPipeline(desc);
      if (!p) return p.error();
      *slot = *p;
    }
  }
  program.realised = true;
  return okStatus();
}

Result<uint64_t> Chain::countChanged(Program& program, size_t index, TextureHandle now, TextureHandle before) {
  ExecPass& ep = program.passes[index];
  PassInput inputs[2] = {{now, Filter::Nearest}, {before, Filter::Nearest}};
  PassDesc draw;
  draw.pipeline = countChangedPipeline_;
  draw.inputs = std::span<const PassInput>(inputs, 2);
  for (size_t level = 0; level < ep.detectorTargets.size(); ++level) {
    draw.target = program.targets[size_t(ep.detectorTargets[level])];
    POSTFX_TRY(device_.draw(draw));
    inputs[0] = {draw.target, Filter::Nearest};
    draw.pipeline = sumBlocksPipeline_;
    draw.inputs = std::span<const PassInput>(inputs, 1);
  }
  POSTFX_TRY(device_.download(draw.target, program.readback));
  float count = 0;
  std::memcpy(&count, program.readback.data(), sizeof count);
  return uint64_t(count);
}

Status Chain::runRepeated(Program& program, size_t index) {
  ExecPass& ep = program.passes[index];
  IterationReport& report = program.reports[size_t(ep.report)];
  const TextureHandle buffers[2] = {program.targets[size_t(program.valueTarget[ep.value])],
                                    program.targets[size_t(ep.pingTarget)]};
  const TextureHandle seed = ep.bound[0].texture;
  PassDesc draw;
  draw.pipeline = effects_[ep.instance]->pipelines[ep.pass][size_t(ep.output.format)];
  draw.inputs = ep.bound;
  draw.uniforms = ep.uniforms;
  report.iterations = 0;
  report.converged = false;
  report.changedLast = 0;
  // Checks need the count read back now; a device recording for the host
  // cannot, so the pass then runs its bound (and the report says unchecked).
  const uint32_t checkEvery = device_.readsBackWithinFrame() ? ep.checkEvery : 0;
  report.checkEvery = checkEvery;
  // Run k writes buffers[(k - 1) % 2] and reads run k-1's (buffers[k % 2]),
  // the first run reads the declared input.
  for (uint32_t k = 1; k <= ep.maxIterations; ++k) {
    const TextureHandle before = k == 1 ? seed : buffers[k % 2];
    ep.bound[0].texture = before;
    draw.target = buffers[(k - 1) % 2];
    POSTFX_TRY(device_.draw(draw));
    report.iterations = k;
    program.repeatedResult[ep.value] = draw.target;
    if (checkEvery == 0 || (k % checkEvery != 0 && k != ep.maxIterations)) continue;
    auto changed = countChanged(program, index, draw.target, before);
    if (!changed) return changed.error();
    report.changedLast = *changed;
    if (*changed == 0) {
      report.converged = true;
      break;
    }
  }
  ep.bound[0].texture = seed;
  return okStatus();
}

std::span<const IterationReport> Chain::lastIterations() const {
  if (!program_) return {};
  return program_->reports;
}

TextureHandle Chain::targetOf(const Program& program, uint32_t value) const {
  if (program.repeatedResult[value]) return program.repeatedResult[value];
  const int32_t target = program.valueTarget[value];
  if (target == -1) return output_;
  if (target == -2) {
    const Program::HistoryRef& ref = program.valueHistory[value];
    const Instance& inst = *effects_[ref.instance];
    return inst.history[ref.pass].texture[inst.current];
  }
  return program.targets[size_t(target)];
}

Result<TextureHandle> Chain::apply(const FrameInputs& frame) {
  auto inputDesc = device_.describe(frame.color);
  if (!inputDesc) return inputDesc.error();
  if (!program_ || !sameDesc(program_->input, *inputDesc)) {
    auto built = buildProgram(*inputDesc);
    if (!built) return built.error();
    program_ = std::move(*built);
  }
  Program& program = *program_;
  if (!program.realised) POSTFX_TRY(realise(program));
  if (program.passthrough) return frame.color;
  const TextureHandle scene[] = {frame.depth, frame.normals, frame.velocity, frame.masks};
  for (size_t s = 0; s < std::size(scene); ++s)
    if (program.needsScene[s] && !scene[s])
      return makeError(ErrorCode::InvalidArgument, std::string("the chain reads ") + kSceneSources[s] +
                                                       " but FrameInputs does not supply it");
  for (auto& inst : effects_) POSTFX_TRY(prepareResources(*inst));

  for (ExecPass& ep : program.passes) {
    for (size_t i = 0; i < ep.inputs.size(); ++i) {
      const ExecInput& in = ep.inputs[i];
      TextureHandle t;
      switch (in.kind) {
        case ExecInput::Kind::ChainInput: t = frame.color; break;
        case ExecInput::Kind::Value: t = targetOf(program, in.index); break;
        case ExecInput::Kind::Previous: {
          const Instance& owner = *effects_[in.instance];
          t = owner.history[in.index].texture[1 - owner.current];
          break;
        }
        case ExecInput::Kind::Resource: t = effects_[in.instance]->resources[in.index].texture; break;
        case ExecInput::Kind::Scene: t = scene[in.index]; break;
      }
      ep.bound[i] = {t, in.filter};
    }
    const double reserved[][2] = {{double(ep.output.width), double(ep.output.height)},
                                  {1.0 / ep.output.width, 1.0 / ep.output.height},
                                  {double(ep.inputSize.width), double(ep.inputSize.height)},
                                  {frame.time, 0},
                                  {frame.dt, 0},
                                  {effects_[ep.instance]->historyValid ? 1.0 : 0.0, 0}};
    for (const ReservedWrite& r : ep.reserved) writeUniform(ep.uniforms, r.slot, reserved[r.reserved]);
    for (const ParamWrite& w : ep.params) writeUniform(ep.uniforms, w.slot, effects_[w.instance]->values[w.param].data());
    if (ep.report >= 0) {
      POSTFX_TRY(runRepeated(program, size_t(&ep - program.passes.data())));
      continue;
    }
    PassDesc draw;
    draw.pipeline = ep.fused >= 0 ? fused_[size_t(ep.fused)]->pipelines[size_t(ep.output.format)]
                                  : effects_[ep.instance]->pipelines[ep.pass][size_t(ep.output.format)];
    draw.inputs = ep.bound;
    draw.uniforms = ep.uniforms;
    draw.target = targetOf(program, ep.value);
    POSTFX_TRY(device_.draw(draw));
  }
  POSTFX_TRY(device_.submit());
  const TextureHandle result = targetOf(program, program.passes.back().value);
  // Every effect with histories flips them once per frame.
  for (const auto& inst : effects_) {
    bool keeps = false;
    for (const auto& h : inst->history) keeps = keeps || bool(h.texture[0]);
    if (!keeps) continue;
    inst->current ^= 1u;
    inst->historyValid = true;
  }
  return result;
}

}  // namespace postfx
