// The program a plan compiles to: executable passes, the values they write
// and read, which target (or history) each value lives in, and the Plan the
// host reads. Pure data: made by the planner (planner.hpp) with no device,
// realised and run by the executor (run/executor.hpp).
//
// Indices: `instance` is a position in the ChainSnapshot the program was
// planned from (the chain's effects, in order); value v is written by pass v.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "plan/fusion.hpp"
#include "postfx/chain.hpp"

namespace postfx {

// Where a pass input comes from at run time.
struct ExecInput {
  enum class Kind : uint8_t { ChainInput, Value, Resource, Scene, Previous } kind = Kind::ChainInput;
  uint32_t index = 0;     // Value: value id; Resource: resource index; Scene: SceneBuffer
  uint32_t instance = 0;  // Resource, Previous: owning instance
                          // (Previous: `index` is the pass whose history is read)
  Filter filter = Filter::Nearest;
};

struct ParamWrite {
  uint32_t instance;
  uint32_t param;
  UniformSlot slot;
};
struct ReservedWrite {
  uint32_t reserved;  // index into kReservedUniforms
  UniformSlot slot;
};

struct ExecPass {
  uint32_t instance = 0;   // the first, for fused passes
  uint32_t pass = 0;       // pass within the instance (unfused)
  int32_t fused = -1;      // index into Program::fused, or -1
  // The pass compiled for other defines than its definition's (plan/variants.hpp);
  // null: the definition's own pass.
  std::shared_ptr<const CompiledPass> variant;
  TextureDesc output{};
  uint32_t value = 0;      // the value this pass writes
  std::vector<ExecInput> inputs;
  std::vector<ParamWrite> params;
  std::vector<ReservedWrite> reserved;
  uint32_t uniformBytes = 0;
  TextureDesc inputSize{};  // the texture at t0, for pfx_input_size
  // Repeated passes (RepeatRule): resolved bound and check interval, the
  // second ping-pong target, the detector's levels (indices into the plan's
  // targets), and the report this pass fills each frame (index into reports).
  uint32_t maxIterations = 1;
  uint32_t checkEvery = 0;
  int32_t pingTarget = -1;
  std::vector<int32_t> detectorTargets;
  std::vector<TextureDesc> detectorDescs;
  int32_t report = -1;
};

struct Program {
  TextureDesc input{};
  std::vector<ExecPass> passes;
  // Per value: index into plan.targets; -1: the chain's output texture;
  // -2: a history texture (valueHistory says whose), for "previous" inputs.
  std::vector<int32_t> valueTarget;
  struct HistoryRef {
    uint32_t instance = 0, pass = 0;
    TextureDesc desc{};
  };
  std::vector<HistoryRef> valueHistory;  // per value; meaningful where valueTarget == -2
  std::vector<HistoryRef> histories;     // every history the plan keeps
  std::vector<IterationReport> reports;  // one per repeated pass, as planned (0 runs)
  std::vector<uint8_t> needsScene;       // per SceneBuffer: 1 if read
  std::vector<std::shared_ptr<const FusedShader>> fused;  // the fused passes' shaders
  bool outputIsHistory = false;          // the chain's output is a feedback effect's history
  bool passthrough = false;              // nothing runs: output = input
  Plan plan;
};

}  // namespace postfx
