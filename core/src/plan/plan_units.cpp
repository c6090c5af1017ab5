// Planner stage 1: which effects run, and which of them fuse into one pass.
#include "plan/planner.hpp"

#include "postfx/device_checks.hpp"

namespace postfx {

std::vector<uint32_t> cullEffects(const ChainSnapshot& chain, Plan& plan) {
  std::vector<uint32_t> running;
  for (uint32_t i = 0; i < chain.effects.size(); ++i) {
    const EffectState& e = chain.effects[i];
    if (!e.enabled) {
      plan.culled.push_back({e.def->desc.name, "disabled"});
      continue;
    }
    if (chain.options.cull && isIdentity(e)) {
      std::string why = "identity:";
      for (const auto& c : e.def->desc.identityWhen) why += " " + c.param;
      plan.culled.push_back({e.def->desc.name, why + " at the identity value"});
      continue;
    }
    running.push_back(i);
  }
  return running;
}

namespace {

// What one effect adds to a fused pass, bounded from its description (any
// variant of it fits): its textures besides the input, and its cbuffer
// bytes with every parameter in its own 16-byte slot (a float4x4 in four).
struct FusedCost {
  uint32_t textures = 0;
  uint32_t uniformBytes = 0;
};

FusedCost fusedCost(const EffectState& e) {
  const EffectDescription& d = e.def->desc;
  FusedCost c;
  c.textures = d.passes.front().inputs.empty() ? 0 : uint32_t(d.passes.front().inputs.size() - 1);
  for (const ParamDesc& p : d.params) c.uniformBytes += 16u * uint32_t((componentCount(p.type) + 3) / 4);
  return c;
}

}  // namespace

std::vector<Unit> groupForFusion(const ChainSnapshot& chain, const std::vector<uint32_t>& running) {
  std::vector<Unit> units;
  auto perPixel = [&](uint32_t i) { return !chain.effects[i].def->desc.perPixelFunction.empty(); };
  FusedCost run;  // of units.back() when it is a fused run
  for (uint32_t i : running) {
    const FusedCost c = perPixel(i) ? fusedCost(chain.effects[i]) : FusedCost{};
    // A run closes before it would pass a limit of one pass (kFusionLimits),
    // so any number of per-pixel effects plans and compiles.
    const bool fits = !units.empty() && units.back().instances.size() < kMaxFusedEffects &&
                      1 + run.textures + c.textures <= kMaxPassTextures &&
                      run.uniformBytes + c.uniformBytes <= kMaxFusedUniformBytes;
    if (chain.options.fuse && perPixel(i) && fits && perPixel(units.back().instances.back())) {
      units.back().instances.push_back(i);
      run.textures += c.textures;
      run.uniformBytes += c.uniformBytes;
      continue;
    }
    units.push_back({{i}});
    run = c;
  }
  return units;
}

}  // namespace postfx
