// Planner stage 1: which effects run, and which of them fuse into one pass.
#include "plan/planner.hpp"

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

std::vector<Unit> groupForFusion(const ChainSnapshot& chain, const std::vector<uint32_t>& running) {
  std::vector<Unit> units;
  auto perPixel = [&](uint32_t i) { return !chain.effects[i].def->desc.perPixelFunction.empty(); };
  for (uint32_t i : running) {
    if (chain.options.fuse && perPixel(i) && !units.empty() && perPixel(units.back().instances.back())) {
      units.back().instances.push_back(i);
      continue;
    }
    units.push_back({{i}});
  }
  return units;
}

}  // namespace postfx
