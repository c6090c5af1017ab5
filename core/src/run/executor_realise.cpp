// Realising a program: pooled targets, histories, the output texture, and
// every pipeline its passes use (made once, reused by later programs).
#include <algorithm>
#include <tuple>

#include "run/executor.hpp"

namespace postfx {

Result<PipelineHandle> Executor::fusedPipeline(const std::shared_ptr<const FusedShader>& shader, Format format,
                                               uint32_t textureCount) {
  auto it = std::find_if(fused_.begin(), fused_.end(), [&](const FusedPipelines& f) { return f.shader == shader; });
  if (it == fused_.end()) it = fused_.insert(fused_.end(), FusedPipelines{shader, {}});
  PipelineHandle& slot = it->pipelines[size_t(format)];
  if (slot) return slot;
  PipelineDesc desc;
  desc.vertexSpirv = RegistryAccess::vertexShader(registry_, shader->shader.reflection.readsTexcoord);
  desc.fragmentSpirv = shader->shader.spirv;
  desc.textureCount = textureCount;
  desc.uniformBytes = shader->shader.reflection.uniformBytes;
  desc.targetFormat = format;
  desc.debugName = "fused";
  auto p = device_.createPipeline(desc);
  if (!p) return p.error();
  madePipelines_.push_back(*p);
  slot = *p;
  return slot;
}

Status Executor::realiseHistories(const Program& program, Effects effects) {
  for (const Program::HistoryRef& ref : program.histories) {
    EffectObjects& objects = effects[ref.instance]->objects;
    EffectObjects::History& h = objects.history[ref.pass];
    if (h.texture[0] && sameDesc(h.desc, ref.desc)) continue;
    for (TextureHandle& t : h.texture) {
      if (t) device_.destroyTexture(t);
      t = {};
      auto tex = device_.createTexture(ref.desc);
      if (!tex) return tex.error();
      t = *tex;
      madeTextures_.push_back(t);
      // Defined contents before the first frame: zero.
      POSTFX_TRY(device_.upload(t, std::vector<uint8_t>(textureBytes(ref.desc), 0)));
    }
    h.desc = ref.desc;
    objects.historyValid = false;
    objects.current = 0;
  }
  return okStatus();
}

Status Executor::realiseOutput(const Program& program) {
  if (program.passthrough || program.outputIsHistory || (output_ && sameDesc(outputDesc_, program.plan.outputDesc)))
    return okStatus();
  if (output_) device_.destroyTexture(output_);
  output_ = {};
  auto tex = device_.createTexture(program.plan.outputDesc);
  if (!tex) return tex.error();
  output_ = *tex;
  madeTextures_.push_back(output_);
  outputDesc_ = program.plan.outputDesc;
  return okStatus();
}

Status Executor::realiseDetector(const Program& program) {
  const bool detects = std::any_of(program.passes.begin(), program.passes.end(),
                                   [](const ExecPass& ep) { return ep.checkEvery > 0; });
  if (!detects || countChangedPipeline_) return okStatus();
  const ChainShaders& shaders = RegistryAccess::chainShaders(registry_);
  for (auto [spirv, textures, slot, name] :
       {std::tuple{shaders.countChanged, 2u, &countChangedPipeline_, "changed_pixels.count"},
        std::tuple{shaders.sumBlocks, 1u, &sumBlocksPipeline_, "changed_pixels.sum"}}) {
    PipelineDesc desc;
    desc.vertexSpirv = RegistryAccess::vertexShader(registry_, false);
    desc.fragmentSpirv = spirv;
    desc.fragmentEntry = textures == 2 ? "count" : "sum";
    desc.textureCount = textures;
    desc.targetFormat = Format::RGBA32F;
    desc.debugName = name;
    auto p = device_.createPipeline(desc);
    if (!p) return p.error();
    madePipelines_.push_back(*p);
    *slot = *p;
  }
  return okStatus();
}

Status Executor::realise(const Program& program, Effects effects) {
  realised_ = false;
  madeTextures_.clear();
  madePipelines_.clear();
  Status status = realiseSteps(program, effects);
  if (!status) undoRealise(effects);
  pool_.commit();
  madeTextures_.clear();
  madePipelines_.clear();
  if (status) realised_ = true;
  return status;
}

void Executor::forgetPipeline(PipelineHandle h, Effects effects) {
  auto clear = [h](PipelineHandle& slot) {
    if (slot == h) slot = {};
  };
  for (auto& f : fused_) std::for_each(f.pipelines.begin(), f.pipelines.end(), clear);
  for (auto& v : variants_) std::for_each(v.pipelines.begin(), v.pipelines.end(), clear);
  for (const auto& inst : effects)
    for (auto& perFormat : inst->objects.pipelines) std::for_each(perFormat.begin(), perFormat.end(), clear);
  clear(countChangedPipeline_);
  clear(sumBlocksPipeline_);
}

void Executor::undoRealise(Effects effects) {
  for (PipelineHandle h : madePipelines_) {
    forgetPipeline(h, effects);
    device_.destroyPipeline(h);
  }
  for (TextureHandle t : madeTextures_) {
    if (output_ == t) output_ = {}, outputDesc_ = {};
    for (const auto& inst : effects)
      for (auto& h : inst->objects.history)
        for (TextureHandle& slot : h.texture)
          if (slot == t) slot = {};
    device_.destroyTexture(t);
  }
  pool_.rollback();
  targets_.clear();
}

Status Executor::realiseSteps(const Program& program, Effects effects) {
  pool_.releaseAll();
  targets_.clear();
  for (const PlanTarget& t : program.plan.targets) {
    auto tex = pool_.acquire(t.desc);
    if (!tex) return tex.error();
    targets_.push_back(*tex);
  }
  pool_.trim();
  // Fused pipelines no pass of this program uses any more are released.
  std::erase_if(fused_, [&](FusedPipelines& f) {
    if (std::find(program.fused.begin(), program.fused.end(), f.shader) != program.fused.end()) return false;
    for (PipelineHandle& h : f.pipelines)
      if (h) device_.destroyPipeline(h);
    return true;
  });
  // Variant pipelines whose variant the chain's cache dropped (its effect left).
  std::erase_if(variants_, [&](VariantPipelines& v) {
    if (!v.variant.expired()) return false;
    for (PipelineHandle& h : v.pipelines)
      if (h) device_.destroyPipeline(h);
    return true;
  });
  POSTFX_TRY(realiseHistories(program, effects));
  POSTFX_TRY(realiseOutput(program));
  passes_.assign(program.passes.size(), {});
  for (size_t i = 0; i < program.passes.size(); ++i) {
    const ExecPass& ep = program.passes[i];
    auto p = ep.fused >= 0 ? fusedPipeline(program.fused[size_t(ep.fused)], ep.output.format, uint32_t(ep.inputs.size()))
             : ep.variant  ? variantPipeline(*effects[ep.instance], ep.variant, ep.output.format)
                           : pipelineFor(*effects[ep.instance], ep.pass, ep.output.format);
    if (!p) return p.error();
    passes_[i].pipeline = *p;
    passes_[i].uniforms.assign(ep.uniformBytes, 0);
    passes_[i].bound.assign(ep.inputs.size(), PassInput{});
  }
  POSTFX_TRY(realiseDetector(program));
  repeatedResult_.assign(program.passes.size(), TextureHandle{});
  reports_ = program.reports;
  return okStatus();
}

}  // namespace postfx
