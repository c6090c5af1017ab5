// The planner: a pure function from a snapshot of the chain (its effects with
// their parameter values, the options) and an input description to the
// program the executor runs. It calls no Device; the only thing it may do
// besides computing is compile a fused pass or a pass variant (through the
// compiler it is given).
//
// Stages, each its own file, in the order they run:
//   1. plan_units.cpp     culling (disabled, identity) and fusion grouping → units
//   2. plan_passes.cpp    units → passes: skip rules, passes nothing reads,
//                         sizes, formats, repeat rules, uniforms to write
//   3. plan_targets.cpp   what the renderer must supply; value lifetimes →
//                         pooled targets, histories, ping-pong and detector levels
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "plan/effect_state.hpp"
#include "plan/fusion.hpp"
#include "plan/program.hpp"
#include "plan/variants.hpp"

namespace postfx {

struct ChainSnapshot {
  std::span<const EffectState> effects;  // in application order; Program's `instance` indexes this
  ChainOptions options;
  bool hasChangeDetector = false;        // shaders for "repeat until unchanged" exist
  uint32_t compilations = 0;             // copied into Plan::compilations
  uint32_t maxTextureSize = 16384;       // the device's largest texture side; larger passes are refused
};

// The compiler is used for fused passes not in `fusion` and pass variants
// not in `variants` yet.
Result<std::unique_ptr<Program>> planProgram(const ChainSnapshot& chain, const TextureDesc& input,
                                             FusionCache& fusion, VariantCache& variants,
                                             const ShaderCompiler& compile);

// ---- The stages (shared by planner.cpp and the stage files only) ----

// The runnable units of a chain after culling: one effect, or a fused run.
struct Unit {
  std::vector<uint32_t> instances;  // indices into ChainSnapshot::effects
};
// Stage 1a: the effects that run (culled ones are recorded in `plan`).
std::vector<uint32_t> cullEffects(const ChainSnapshot& chain, Plan& plan);
// Stage 1b: consecutive per-pixel effects grouped (when fusing), else one unit each.
std::vector<Unit> groupForFusion(const ChainSnapshot& chain, const std::vector<uint32_t>& running);
// Stage 2: appends the units' passes to `program` (values, plan passes);
// returns with program.passthrough set when nothing is left to run.
Status planPasses(const ChainSnapshot& chain, const std::vector<Unit>& units, Program& program,
                  std::vector<TextureDesc>& valueDesc, FusionCache& fusion, VariantCache& variants,
                  const ShaderCompiler& compile);
// Stage 3: scene inputs, lifetimes, targets and histories.
void planTargets(const ChainSnapshot& chain, Program& program, const std::vector<TextureDesc>& valueDesc);
// Stage 4 (report only): Plan::bytesWritten / bytesRead.
void planTraffic(const ChainSnapshot& chain, Program& program, const std::vector<TextureDesc>& valueDesc);

// ChainOptions::naive's implications applied (plan_naive.cpp): what the
// chain and the planner run with. Other options unchanged.
ChainOptions effectiveOptions(const ChainOptions& options);

}  // namespace postfx
