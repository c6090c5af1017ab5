// Running a realised program for one frame: bind inputs, write uniforms,
// draw (repeated passes until their bound or a fixed point), submit, flip
// histories. Allocates nothing.
#include <cstring>

#include "run/executor.hpp"
#include "run/uniforms.hpp"

namespace postfx {

TextureHandle Executor::targetOf(const Program& program, Effects effects, uint32_t value) const {
  if (repeatedResult_[value]) return repeatedResult_[value];
  const int32_t target = program.valueTarget[value];
  if (target == -1) return output_;
  if (target == -2) {
    const Program::HistoryRef& ref = program.valueHistory[value];
    const EffectObjects& objects = effects[ref.instance]->objects;
    return objects.history[ref.pass].texture[objects.current];
  }
  return targets_[size_t(target)];
}

Result<uint64_t> Executor::countChanged(const ExecPass& ep, TextureHandle now, TextureHandle before) {
  PassInput inputs[2] = {{now, Filter::Nearest}, {before, Filter::Nearest}};
  PassDesc draw;
  draw.pipeline = countChangedPipeline_;
  draw.inputs = std::span<const PassInput>(inputs, 2);
  for (size_t level = 0; level < ep.detectorTargets.size(); ++level) {
    draw.target = targets_[size_t(ep.detectorTargets[level])];
    POSTFX_TRY(device_.draw(draw));
    inputs[0] = {draw.target, Filter::Nearest};
    draw.pipeline = sumBlocksPipeline_;
    draw.inputs = std::span<const PassInput>(inputs, 1);
  }
  POSTFX_TRY(device_.download(draw.target, readback_));
  float count = 0;
  std::memcpy(&count, readback_.data(), sizeof count);
  return uint64_t(count);
}

Status Executor::runRepeated(const Program& program, size_t index) {
  const ExecPass& ep = program.passes[index];
  PassState& state = passes_[index];
  IterationReport& report = reports_[size_t(ep.report)];
  const TextureHandle buffers[2] = {targets_[size_t(program.valueTarget[ep.value])], targets_[size_t(ep.pingTarget)]};
  const TextureHandle seed = state.bound[0].texture;
  PassDesc draw;
  draw.pipeline = state.pipeline;
  draw.inputs = state.bound;
  draw.uniforms = state.uniforms;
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
    state.bound[0].texture = before;
    draw.target = buffers[(k - 1) % 2];
    POSTFX_TRY(device_.draw(draw));
    report.iterations = k;
    repeatedResult_[ep.value] = draw.target;
    if (checkEvery == 0 || (k % checkEvery != 0 && k != ep.maxIterations)) continue;
    auto changed = countChanged(ep, draw.target, before);
    if (!changed) return changed.error();
    report.changedLast = *changed;
    if (*changed == 0) {
      report.converged = true;
      break;
    }
  }
  state.bound[0].texture = seed;
  return okStatus();
}

void Executor::bindPass(const Program& program, Effects effects, size_t index, const FrameInputs& frame) {
  const ExecPass& ep = program.passes[index];
  PassState& state = passes_[index];
  const TextureHandle scene[] = {frame.depth, frame.normals, frame.velocity, frame.masks};
  for (size_t i = 0; i < ep.inputs.size(); ++i) {
    const ExecInput& in = ep.inputs[i];
    TextureHandle t;
    switch (in.kind) {
      case ExecInput::Kind::ChainInput: t = frame.color; break;
      case ExecInput::Kind::Value: t = targetOf(program, effects, in.index); break;
      case ExecInput::Kind::Previous: {
        const EffectObjects& owner = effects[in.instance]->objects;
        t = owner.history[in.index].texture[1 - owner.current];
        break;
      }
      case ExecInput::Kind::Resource: t = effects[in.instance]->objects.resources[in.index].texture; break;
      case ExecInput::Kind::Scene: t = scene[in.index]; break;
    }
    state.bound[i] = {t, in.filter};
  }
  const double reserved[][2] = {{double(ep.output.width), double(ep.output.height)},
                                {1.0 / ep.output.width, 1.0 / ep.output.height},
                                {double(ep.inputSize.width), double(ep.inputSize.height)},
                                {frame.time, 0},
                                {frame.dt, 0},
                                {effects[ep.instance]->objects.historyValid ? 1.0 : 0.0, 0}};
  for (const ReservedWrite& r : ep.reserved) writeUniform(state.uniforms, r.slot, reserved[r.reserved]);
  for (const ParamWrite& w : ep.params) writeUniform(state.uniforms, w.slot, effects[w.instance]->values[w.param].data());
}

Result<TextureHandle> Executor::run(const Program& program, Effects effects, const FrameInputs& frame) {
  if (program.passthrough) return frame.color;
  const TextureHandle scene[] = {frame.depth, frame.normals, frame.velocity, frame.masks};
  for (size_t s = 0; s < std::size(scene); ++s)
    if (program.needsScene[s] && !scene[s])
      return makeError(ErrorCode::InvalidArgument, std::string("the chain reads ") + kSceneSources[s] +
                                                       " but FrameInputs does not supply it");
  for (const auto& inst : effects) POSTFX_TRY(prepareResources(*inst));
  for (size_t i = 0; i < program.passes.size(); ++i) {
    const ExecPass& ep = program.passes[i];
    bindPass(program, effects, i, frame);
    if (ep.report >= 0) {
      POSTFX_TRY(runRepeated(program, i));
      continue;
    }
    PassDesc draw;
    draw.pipeline = passes_[i].pipeline;
    draw.inputs = passes_[i].bound;
    draw.uniforms = passes_[i].uniforms;
    draw.target = targetOf(program, effects, ep.value);
    POSTFX_TRY(device_.draw(draw));
  }
  POSTFX_TRY(device_.submit());
  const TextureHandle result = targetOf(program, effects, program.passes.back().value);
  // Every effect with histories flips them once per frame.
  for (const auto& inst : effects) {
    bool keeps = false;
    for (const auto& h : inst->objects.history) keeps = keeps || bool(h.texture[0]);
    if (!keeps) continue;
    inst->objects.current ^= 1u;
    inst->objects.historyValid = true;
  }
  return result;
}

}  // namespace postfx
