#include "plan/planner.hpp"

namespace postfx {

Result<std::unique_ptr<Program>> planProgram(const ChainSnapshot& given, const TextureDesc& input,
                                             FusionCache& fusion, VariantCache& variants,
                                             const ShaderCompiler& compile) {
  ChainSnapshot chain = given;
  chain.options = effectiveOptions(given.options);
  auto program = std::make_unique<Program>();
  program->input = input;
  program->needsScene.assign(std::size(kSceneSources), 0);
  Plan& plan = program->plan;
  fusion.dropStale(chain.effects);
  variants.dropStale(chain.effects);
  const std::vector<Unit> units = groupForFusion(chain, cullEffects(chain, plan));
  std::vector<TextureDesc> valueDesc;
  if (!units.empty()) POSTFX_TRY(planPasses(chain, units, *program, valueDesc, fusion, variants, compile));
  if (units.empty() || program->passthrough || program->passes.empty()) {
    program->passthrough = true;
    program->passes.clear();
    program->reports.clear();
    program->fused.clear();
    plan.passes.clear();
    plan.outputDesc = input;
  } else {
    planTargets(chain, *program, valueDesc);
    planTraffic(chain, *program, valueDesc);
  }
  plan.naive = chain.options.naive;
  plan.compilations = chain.compilations;
  return program;
}

}  // namespace postfx
