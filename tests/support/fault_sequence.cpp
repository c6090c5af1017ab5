#include "support/fault_sequence.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace postfx::testing {
namespace {

// One step of the sequence: insert effects[index], or apply (index < 0).
struct StepResult {
  Status status = okStatus();
  std::vector<uint8_t> output;  // apply steps that succeeded
};

StepResult runStep(Chain& chain, int index, const std::vector<FaultEffect>& effects, TextureHandle input,
                   const ReadOutput& read) {
  if (index >= 0) {
    auto h = chain.insert(effects[size_t(index)].name, effects[size_t(index)].params);
    if (!h) return {h.error(), {}};
    return {};
  }
  auto out = chain.apply({input, 0.0, 0.0});
  if (!out) return {out.error(), {}};
  return {okStatus(), read(*out)};
}

struct CleanStep {
  uint64_t callsAfter = 0;  // cumulative counted calls once the step is done
  size_t liveTextures = 0, livePipelines = 0;
  std::vector<uint8_t> output;
};

std::vector<int> sequenceOf(const std::vector<FaultEffect>& effects) {
  std::vector<int> steps;
  for (size_t i = 0; i < effects.size(); ++i) steps.push_back(int(i));
  steps.push_back(-1);  // first apply: plan, realisation, first frame
  steps.push_back(-1);  // steady state
  return steps;
}

std::string stepName(const std::vector<FaultEffect>& effects, size_t step, int index) {
  return index >= 0 ? "insert '" + effects[size_t(index)].name + "'"
                    : step == effects.size() ? "first apply" : "steady-state apply";
}

}  // namespace

std::vector<std::string> chainSnapshot(const Chain& chain) {
  std::vector<std::string> s;
  for (const ChainEntry& e : chain.effects()) {
    s.push_back(e.name + (chain.enabled(e.handle).value() ? "" : " (disabled)"));
    for (const ParamDesc& p : chain.params(e.handle).value())
      s.push_back("  " + p.name + "=" + toString(chain.param(e.handle, p.name).value()));
  }
  return s;
}

const std::vector<FaultEffect>& faultSweepChain() {
  static const std::vector<FaultEffect> chain = {
      {"monochrome", {}},
      {"sepia", {{"method", std::string("lut")}}},
      {"canny", {{"sigma", 1.0}, {"max_iterations", int64_t(12)}, {"check_every", int64_t(4)}}},
      {"feedback_mix", {}},
  };
  return chain;
}

FaultSweepReport runFaultSweep(Device& device, Registry& registry, TextureHandle input,
                               const std::vector<FaultEffect>& effects, const ReadOutput& read) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<int> steps = sequenceOf(effects);
  FaultSweepReport report;
  std::vector<CleanStep> clean;
  {
    FaultyDevice faulty(device);
    Chain chain(faulty, registry);
    for (size_t s = 0; s < steps.size(); ++s) {
      StepResult r = runStep(chain, steps[s], effects, input, read);
      if (!r.status) {
        ADD_FAILURE() << "the clean run failed at " << stepName(effects, s, steps[s]) << ": "
                      << r.status.error().describe();
        return report;
      }
      clean.push_back({faulty.calls(), faulty.liveTextures().size(), faulty.livePipelines().size(), r.output});
    }
    report.calls = faulty.calls();
  }
  for (uint64_t n = 1; n <= report.calls; ++n) {
    FaultyDevice faulty(device);
    bool good = true, failed = false;
    auto expect = [&](bool condition, const std::string& what) {
      if (condition) return;
      good = false;
      ADD_FAILURE() << "call " << n << " of " << report.calls << " failing (" << faulty.lastFault() << "): " << what;
    };
    {
      Chain chain(faulty, registry);
      faulty.failCall(n);
      for (size_t s = 0; s < steps.size() && good; ++s) {
        const std::vector<std::string> before = chainSnapshot(chain);
        const std::set<uint32_t> texturesBefore = faulty.liveTextures(), pipelinesBefore = faulty.livePipelines();
        StepResult r = runStep(chain, steps[s], effects, input, read);
        if (!r.status) {
          const Error& e = r.status.error();
          expect(!failed, "a second step failed: " + e.describe());
          failed = true;
          ++report.injected;
          const uint64_t first = s == 0 ? 0 : clean[s - 1].callsAfter;
          expect(n > first && n <= clean[s].callsAfter,
                 stepName(effects, s, steps[s]) + " failed, but call " + std::to_string(n) + " is in another step");
          expect(e.code == ErrorCode::BackendError && e.message.find("injected fault") != std::string::npos,
                 "the step did not return the injected error but: " + e.describe());
          expect(chainSnapshot(chain) == before, stepName(effects, s, steps[s]) + " changed the chain");
          // An insert, and an apply failing before its frame is drawn (describe,
          // or creation and history clearing while realising its plan), must
          // leave exactly the objects there were; a frame that fails while
          // drawing keeps the realised plan, no more than a good frame holds.
          const std::string& call = faulty.lastFault();
          const bool drawing = call.rfind("draw", 0) == 0 || call.rfind("submit", 0) == 0 ||
                               call.rfind("download", 0) == 0;
          if (steps[s] >= 0 || !drawing) {
            expect(faulty.liveTextures() == texturesBefore && faulty.livePipelines() == pipelinesBefore,
                   "the failed " + stepName(effects, s, steps[s]) + " left device objects behind (" +
                       std::to_string(faulty.liveTextures().size()) + " textures, " +
                       std::to_string(faulty.livePipelines().size()) + " pipelines; before: " +
                       std::to_string(texturesBefore.size()) + ", " + std::to_string(pipelinesBefore.size()) + ")");
          } else {
            expect(faulty.liveTextures().size() <= clean[s].liveTextures &&
                       faulty.livePipelines().size() <= clean[s].livePipelines,
                   "the failed apply left more device objects than a successful one holds (" +
                       std::to_string(faulty.liveTextures().size()) + " textures, " +
                       std::to_string(faulty.livePipelines().size()) + " pipelines; clean: " +
                       std::to_string(clean[s].liveTextures) + ", " + std::to_string(clean[s].livePipelines) + ")");
          }
          faulty.failCall(0);
          // What the failed frame recorded before its failure is flushed (as
          // a host's next frame would), so a frame's record holds one frame.
          if (steps[s] < 0) (void)device.submit();
          r = runStep(chain, steps[s], effects, input, read);
          expect(r.status.ok(), "the retried " + stepName(effects, s, steps[s]) + " failed: " +
                                    (r.status ? std::string() : r.status.error().describe()));
          if (!r.status) break;
        }
        if (steps[s] < 0)
          expect(r.output == clean[s].output,
                 "the output of the " + stepName(effects, s, steps[s]) + " differs from the clean run's");
      }
      expect(failed, "no step failed although call " + std::to_string(n) + " was to fail");
    }
    expect(faulty.liveTextures().empty() && faulty.livePipelines().empty(),
           "the destroyed chain left " + std::to_string(faulty.liveTextures().size()) + " textures and " +
               std::to_string(faulty.livePipelines().size()) + " pipelines alive");
    if (good) ++report.survived;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace postfx::testing
