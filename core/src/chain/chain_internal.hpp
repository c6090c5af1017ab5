// The chain's private state: effect instances, the executable program a plan
// compiles to, and fused programs. Shared by chain.cpp (the API, instances),
// chain_program.cpp (planning, realising, running) and fusion.cpp.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "chain/target_pool.hpp"
#include "postfx/chain.hpp"
#include "postfx/generators.hpp"

namespace postfx {

struct Chain::Instance {
  EffectHandle handle;
  std::shared_ptr<const EffectDefinition> def;
  std::vector<ParamComponents> values;
  bool enabled = true;
  // Pipelines per pass, one per target format, made on first use.
  std::vector<std::array<PipelineHandle, 4>> pipelines;
  struct Resource {
    TextureHandle texture;
    const Generator* generator = nullptr;
    Format format = Format::RGBA16F;
    std::vector<float> texels;    // generator output, sized at insert
    std::vector<uint8_t> upload;  // bytes in `format`, sized at insert
    bool dirty = true;
  };
  std::vector<Resource> resources;
  // Feedback ("previous" inputs): per pass that some pass reads as previous,
  // its output kept two frames deep. Indexed by pass; empty where unused.
  struct History {
    std::array<TextureHandle, 2> texture{};
    TextureDesc desc{};
  };
  std::vector<History> history;
  uint32_t current = 0;       // texture[current] is written this frame
  bool historyValid = false;  // texture[1 - current] holds a real frame

  bool isIdentity() const;  // every identity_when condition holds (and there is one)
  bool conditionsHold(const std::vector<IdentityCondition>& conditions) const;
  double numericValue(const std::string& param) const;  // an int, or an enum's choice as a number
  bool planRelevant(size_t param) const;  // named by identity_when, skip_when or divide_by
};

// Where a pass input comes from at run time.
struct ExecInput {
  enum class Kind : uint8_t { ChainInput, Value, Resource, Scene, Previous } kind = Kind::ChainInput;
  uint32_t index = 0;     // Value: value id; Resource: resource index; Scene: SceneBuffer
  uint32_t instance = 0;  // Resource, Previous: owning instance (index into effects_)
                          // (Previous: `index` is the pass whose history is read)
  Filter filter = Filter::Nearest;
};

struct ParamWrite {
  uint32_t instance;  // index into effects_
  uint32_t param;
  UniformSlot slot;
};
struct ReservedWrite {
  uint32_t reserved;  // index into kReservedUniforms
  UniformSlot slot;
};

struct ExecPass {
  uint32_t instance = 0;   // index into effects_ (the first, for fused passes)
  uint32_t pass = 0;       // pass within the instance (unfused)
  int32_t fused = -1;      // index into Chain::fused_, or -1
  TextureDesc output{};
  uint32_t value = 0;      // the value this pass writes
  std::vector<ExecInput> inputs;
  std::vector<ParamWrite> params;
  std::vector<ReservedWrite> reserved;
  std::vector<uint8_t> uniforms;  // sized when planned
  std::vector<PassInput> bound;   // sized when planned
  TextureDesc inputSize{};        // the texture at t0, for pfx_input_size
  // Repeated passes (RepeatRule): resolved bound and check interval, the
  // second ping-pong target, the detector's levels (indices into targets),
  // and the report this pass fills each frame (index into Program::reports).
  uint32_t maxIterations = 1;
  uint32_t checkEvery = 0;
  int32_t pingTarget = -1;
  std::vector<int32_t> detectorTargets;
  std::vector<TextureDesc> detectorDescs;
  int32_t report = -1;
};

struct Chain::Program {
  TextureDesc input{};
  std::vector<ExecPass> passes;
  // Per value: index into targets; -1: the chain's output texture;
  // -2: a history texture (valueHistory says whose), for "previous" inputs.
  std::vector<int32_t> valueTarget;
  struct HistoryRef {
    uint32_t instance = 0, pass = 0;
    TextureDesc desc{};
  };
  std::vector<HistoryRef> valueHistory;  // per value; meaningful where valueTarget == -2
  std::vector<HistoryRef> histories;     // every history the plan keeps
  std::vector<TextureHandle> targets;     // realised from the pool
  // Per value: the texture a repeated pass left its result in this frame
  // (it alternates between two targets); none for other values.
  std::vector<TextureHandle> repeatedResult;
  std::vector<IterationReport> reports;   // one per repeated pass, filled by apply()
  std::array<uint8_t, 16> readback{};     // the detector's 1×1 RGBA32F result
  std::vector<uint8_t> needsScene;        // per SceneBuffer: 1 if read
  bool outputIsHistory = false;           // the chain's output is a feedback effect's history
  bool realised = false;
  bool passthrough = false;               // nothing runs: output = input
  Plan plan;
};

struct Chain::FusedProgram {
  std::vector<uint32_t> handles;          // effect ids, in order
  std::vector<const EffectDefinition*> defs;
  CompiledShader shader;
  std::array<PipelineHandle, 4> pipelines{};
  // Per cbuffer member of the fused shader: which effect (position in the
  // group) and parameter it carries, or a reserved uniform.
  struct Member {
    int32_t groupIndex = -1;  // -1: reserved
    uint32_t index = 0;       // param index, or reserved index
    UniformSlot slot;
  };
  std::vector<Member> members;
  // Texture slots after t0: (position in the group, resource index, filter).
  struct Resource {
    uint32_t groupIndex;
    uint32_t resource;
    Filter filter;
  };
  std::vector<Resource> resources;
  bool usedByPlan = false;
};

// Builds the fused HLSL for consecutive per-pixel effects (fusion.cpp).
struct FusionSource {
  std::string text;
  IncludeResolver resolve;
};
Result<FusionSource> fusedSource(const std::vector<const EffectDefinition*>& defs);

}  // namespace postfx
