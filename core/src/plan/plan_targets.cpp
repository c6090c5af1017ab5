// Planner stage 3: what the renderer must supply, and where every value
// lives. Each value lives from its pass to its last reader; a target is
// reused by a later value of the same description once free. A pass some
// pass reads as "previous" writes into its own two-deep history instead.
#include <algorithm>
#include <string_view>

#include "plan/planner.hpp"
#include "plan/texture_desc.hpp"

namespace postfx {
namespace {

void planInputs(Program& program) {
  Plan& plan = program.plan;
  for (const ExecPass& ep : program.passes) {
    for (const ReservedWrite& r : ep.reserved)
      if (std::string_view(kReservedUniforms[r.reserved].name) == "pfx_time" ||
          std::string_view(kReservedUniforms[r.reserved].name) == "pfx_dt")
        plan.inputs.time = true;
  }
  plan.inputs.depth = program.needsScene[size_t(SceneBuffer::Depth)];
  plan.inputs.normals = program.needsScene[size_t(SceneBuffer::Normals)];
  plan.inputs.velocity = program.needsScene[size_t(SceneBuffer::Velocity)];
  plan.inputs.masks = program.needsScene[size_t(SceneBuffer::Masks)];
}

// Marks the values that live in histories; returns them per value.
std::vector<bool> planHistories(const ChainSnapshot& chain, Program& program, const std::vector<TextureDesc>& valueDesc) {
  std::vector<bool> persistent(valueDesc.size(), false);
  program.valueHistory.assign(valueDesc.size(), {});
  for (const ExecPass& ep : program.passes) {
    if (ep.fused >= 0) continue;
    const EffectDefinition& def = *chain.effects[ep.instance].def;
    const bool kept = std::any_of(def.passes.begin(), def.passes.end(), [&](const CompiledPass& cp) {
      return std::any_of(cp.inputSources.begin(), cp.inputSources.end(), [&](const InputSource& s) {
        return s.kind == InputSource::Kind::Previous && s.index == ep.pass;
      });
    });
    if (!kept) continue;
    persistent[ep.value] = true;
    program.valueTarget[ep.value] = -2;
    program.valueHistory[ep.value] = {ep.instance, ep.pass, valueDesc[ep.value]};
    program.histories.push_back(program.valueHistory[ep.value]);
  }
  return persistent;
}

}  // namespace

void planTargets(const ChainSnapshot& chain, Program& program, const std::vector<TextureDesc>& valueDesc) {
  Plan& plan = program.plan;
  planInputs(program);
  const size_t n = valueDesc.size();
  std::vector<uint32_t> lastUse(n);
  for (size_t v = 0; v < n; ++v) lastUse[v] = uint32_t(v);  // value v is written by pass v
  for (size_t p = 0; p < program.passes.size(); ++p)
    for (const ExecInput& in : program.passes[p].inputs)
      if (in.kind == ExecInput::Kind::Value) lastUse[in.index] = std::max(lastUse[in.index], uint32_t(p));
  program.valueTarget.assign(n, -1);
  const uint32_t outputValue = program.passes.back().value;
  const std::vector<bool> persistent = planHistories(chain, program, valueDesc);
  // A target free before pass `first` (same description), or a new one; it
  // is then busy until pass `last`. Naive: always a new one.
  const bool share = !chain.options.naive;
  auto allocate = [&](const TextureDesc& desc, uint32_t first, uint32_t last) {
    int32_t chosen = -1;
    for (size_t t = 0; share && t < plan.targets.size() && chosen < 0; ++t)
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
    program.valueTarget[v] = allocate(valueDesc[v], uint32_t(v), lastUse[v]);
    // A repeated pass also needs its second ping-pong target (which may hold
    // the result, so it lives as long as the value) and the change
    // detector's levels (busy during the pass only).
    ExecPass& ep = program.passes[v];
    if (ep.report < 0) continue;
    ep.pingTarget = allocate(valueDesc[v], uint32_t(v), lastUse[v]);
    for (const TextureDesc& level : ep.detectorDescs) ep.detectorTargets.push_back(allocate(level, uint32_t(v), uint32_t(v)));
    plan.passes[v].pingTarget = ep.pingTarget;
    plan.passes[v].detectorTargets = ep.detectorTargets;
  }
  for (const auto& t : plan.targets) plan.targetBytes += t.bytes;
  for (size_t p = 0; p < plan.passes.size(); ++p) plan.passes[p].target = program.valueTarget[program.passes[p].value];
  plan.outputDesc = valueDesc[outputValue];
  program.outputIsHistory = persistent[outputValue];
}

}  // namespace postfx
