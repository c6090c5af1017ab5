// The executor: realises a planned Program on a Device and runs it. It is the
// only code in core that calls the Device: it makes and releases every
// effect's objects (generated resources, pipelines, histories), the pooled
// targets, the chain's output texture, fused and change-detector pipelines,
// and records the passes of a frame (repeated passes with their change
// detector, histories flipped once per frame).
//
// Contract: realise(program) before run(program); a new program (the chain
// replanned) needs invalidate() first. Between realise and the next
// invalidate, run() allocates nothing on the host heap.
//
// Failures: a failed createObjects() or realise() destroys every device
// object it created before returning the error (the pool's new targets,
// histories, the output, pipelines), so the device holds what it held
// before the call (less what the new program no longer needed). A failed
// run() leaves the realised program in place: histories flip and resources
// count as uploaded only once a frame fully succeeded, so the next run()
// redraws the whole frame from the same state.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "chain/effect_instance.hpp"
#include "plan/program.hpp"
#include "postfx/registry_internals.hpp"
#include "run/target_pool.hpp"

namespace postfx {

class Executor {
 public:
  using Effects = std::span<const std::unique_ptr<EffectInstance>>;  // indexed like the program's instances

  // `registry` supplies the full-screen vertex shaders and the change
  // detector's shaders; both must outlive the executor.
  Executor(Device& device, const Registry& registry) : device_(device), registry_(registry), pool_(device) {}
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;
  const DeviceInfo& deviceInfo() const { return device_.info(); }

  // Makes a new effect's objects: generated resources (uploaded), and one
  // pipeline per pass in its format (so backend errors surface now). On
  // failure releases what it made and returns the error.
  Status createObjects(EffectInstance& instance, Format intermediateFormat);
  void release(EffectObjects& objects);
  // Reads file-backed resource `resource` from `path` (its generator's load)
  // for upload before the next frame: the same texture when the size is
  // unchanged, else a new one (no pipeline, no plan changes). On failure
  // (the file's located error, or the device's) nothing changed.
  Status loadFileResource(EffectInstance& instance, size_t resource, const std::string& path);

  Result<TextureDesc> describe(TextureHandle texture) const { return device_.describe(texture); }

  void invalidate() { realised_ = false; }
  bool realised() const { return realised_; }
  Status realise(const Program& program, Effects effects);
  // Records the program's passes for one frame and submits them; the output
  // texture (frame.color itself for a passthrough program).
  Result<TextureHandle> run(const Program& program, Effects effects, const FrameInputs& frame);
  // The repeated passes' reports of the last run (the program's, unrun, before).
  std::span<const IterationReport> reports() const { return reports_; }

  size_t pooledTargets() const { return pool_.textureCount(); }

 private:
  struct FusedPipelines {
    std::shared_ptr<const FusedShader> shader;
    std::array<PipelineHandle, 4> pipelines{};
  };
  // A pass variant's pipelines (plan/variants.hpp), kept while the chain's
  // variant cache holds the variant, so switching back to it creates nothing.
  struct VariantPipelines {
    std::weak_ptr<const CompiledPass> variant;
    const CompiledPass* key = nullptr;
    std::array<PipelineHandle, 4> pipelines{};
  };
  // Per pass of the realised program: its pipeline and per-frame scratch.
  struct PassState {
    PipelineHandle pipeline;
    std::vector<uint8_t> uniforms;
    std::vector<PassInput> bound;
  };

  Status prepareResources(EffectInstance& instance);
  Result<PipelineHandle> pipelineFor(EffectInstance& instance, size_t pass, Format format);
  Result<PipelineHandle> variantPipeline(const EffectInstance& instance, const std::shared_ptr<const CompiledPass>& variant,
                                         Format format);
  Result<PipelineHandle> createPassPipeline(const EffectInstance& instance, const CompiledPass& pass, Format format);
  Result<PipelineHandle> fusedPipeline(const std::shared_ptr<const FusedShader>& shader, Format format,
                                       uint32_t textureCount);
  Status realiseHistories(const Program& program, Effects effects);
  Status realiseOutput(const Program& program);
  Status realiseDetector(const Program& program);
  Status realiseSteps(const Program& program, Effects effects);
  // Destroys what the failed realisation made (madeTextures_/madePipelines_
  // and the pool's fresh targets) and clears every slot that named it.
  void undoRealise(Effects effects);
  void forgetPipeline(PipelineHandle pipeline, Effects effects);
  void bindPass(const Program& program, Effects effects, size_t pass, const FrameInputs& frame);
  TextureHandle targetOf(const Program& program, Effects effects, uint32_t value) const;
  Status runRepeated(const Program& program, size_t pass);
  Result<uint64_t> countChanged(const ExecPass& pass, TextureHandle now, TextureHandle before);

  Device& device_;
  const Registry& registry_;
  TargetPool pool_;
  TextureHandle output_;
  TextureDesc outputDesc_{};
  PipelineHandle countChangedPipeline_;  // the change detector (made on first use)
  PipelineHandle sumBlocksPipeline_;
  std::vector<FusedPipelines> fused_;
  std::vector<VariantPipelines> variants_;

  // The realised program.
  bool realised_ = false;
  std::vector<TextureHandle> targets_;         // per plan target, from the pool
  std::vector<PassState> passes_;
  std::vector<TextureHandle> repeatedResult_;  // per value: where a repeated pass left its result
  std::vector<IterationReport> reports_;
  std::array<uint8_t, 16> readback_{};         // the detector's 1×1 RGBA32F result
  // Made by the realisation under way (undone if it fails).
  std::vector<TextureHandle> madeTextures_;
  std::vector<PipelineHandle> madePipelines_;
};

}  // namespace postfx
