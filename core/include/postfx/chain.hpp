// The chain: an ordered list of effect instances that the host drives — the
// thesis's post-processing manager. It records passes on the Device the host
// gave it; it never owns the device, the frame or the presentation.
//
// Guarantees:
// - insert/remove/setParam either succeed or return an Error and leave the
//   chain exactly as it was (same effects, order, parameters, device objects).
// - Before running, the chain compiles itself into a plan (plan.hpp): the
//   scene buffers it needs, the passes that survive culling (disabled
//   effects, effects whose parameters make them the identity, passes nothing
//   reads), consecutive per-pixel effects fused into one pass, transient
//   targets from a pool with memory shared between non-overlapping lifetimes.
//   The plan is rebuilt only when the chain, an identity-relevant parameter,
//   or the input's size/format changes.
// - apply() after the first frame with an unchanged plan allocates no host
//   memory and compiles nothing.
// - Device failures (docs/architecture.md, "Failures"): when a device call
//   fails, insert/apply/reloadChanged return its error and the chain is as it
//   was: same effects, order and parameters; whatever the failed call created
//   on the device is destroyed again (an effect's pipelines and lookups, a
//   plan's targets, histories, output and pipelines); histories and
//   generated lookups advance only with a frame that fully succeeded, so the
//   next successful apply() gives the output the failed one would have. An
//   error of code DeviceLost is final: the chain then refuses insert, apply
//   and reloadChanged with a DeviceLost error naming the first loss (remove,
//   queries and destruction still work); the host destroys the chain and the
//   device and creates new ones.
//
// Threading and lifetime:
// - The chain keeps references to the Device and the Registry it was made
//   with: both must outlive it (its destructor releases its textures and
//   pipelines through the device).
// - Not thread-safe. All calls on a chain, on its registry and on its device
//   come from one thread at a time (GL: a thread where the device's context
//   is current). Chains sharing no device and no registry may run on
//   different threads.
// - insert() creates pipelines and lookup textures on the device, plan()
//   creates nothing, apply() draws and submits. insert(), reloadChanged(),
//   setParam() of a file parameter (it reads the file) and planning (plan(), or an apply() that replans: fused passes go
//   through the registry's disk cache) may touch the file system; an apply()
//   with an unchanged plan never does.
// - apply() ends with Device::submit(). On a device with its own queue
//   (headless Vulkan, GL) the output is complete when it returns. Inside a
//   Vulkan host frame (VulkanDevice::beginFrame(cmd) ... endFrame()) it only
//   records into the host's command buffer: the output is complete when the
//   host's submission of that buffer is, readbacks are refused, and repeated
//   passes run their bound with no change checks (IterationReport::checkEvery
//   0, Device::readsBackWithinFrame()).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "postfx/device.hpp"
#include "postfx/export.hpp"
#include "postfx/params.hpp"
#include "postfx/plan.hpp"
#include "postfx/registry.hpp"

namespace postfx {

// The chain's internals (core/src/chain, plan, run).
struct EffectInstance;
struct Program;
class FusionCache;
class VariantCache;
class Executor;

using EffectHandle = Handle<struct EffectTag>;  // device.hpp

// Where insert() puts an effect.
struct Position {
  enum class Kind : uint8_t { End, Index, Before, After } kind = Kind::End;
  size_t index = 0;          // Kind::Index: 0 = first; must be <= size()
  EffectHandle relativeTo;   // Kind::Before / Kind::After
  static Position end() { return {}; }
  static Position at(size_t i) { return {Kind::Index, i, {}}; }
  static Position before(EffectHandle h) { return {Kind::Before, 0, h}; }
  static Position after(EffectHandle h) { return {Kind::After, 0, h}; }
};

struct FrameInputs {
  TextureHandle color;  // the image to process; any supported format
  double time = 0.0;    // seconds, for animated effects
  double dt = 0.0;      // seconds since the previous frame; 0 (paused) is valid
  // Scene buffers, needed only when plan().inputs says so (else may be empty).
  TextureHandle depth;
  TextureHandle normals;
  TextureHandle velocity;
  TextureHandle masks;  // r heat distortion, g plasma-glass coverage, b fire emitter (0..1)
};

struct ChainOptions {
  // Format of targets between effects (docs/catalogue.md: 8-bit intermediates band
  // linear values in the darks). rgba16f by default.
  Format intermediateFormat = Format::RGBA16F;
  // Format of the chain's output; default: the input's format.
  std::optional<Format> outputFormat;
  // Fuse consecutive per-pixel effects into one generated pass (their
  // results then skip the fp16 intermediate between them).
  bool fuse = true;
  // Cull effects whose parameters make them the identity and passes nothing
  // reads (disabled effects are always skipped). Off: for comparisons.
  bool cull = true;
  // The naive baseline (docs/benchmarks.md): the chain runs as a user of a
  // library that does not plan would run it — each effect as if it were its
  // own chain, one after another. Implies fuse = false, cull = false and
  // rgba16f intermediates: every effect's passes as its definition runs them
  // at its parameter values (its skip_when rules are the effect's own
  // structure and still hold), no identity culling, no dead-pass culling, no
  // pass shared between effects, every pass output its own target (no
  // memory shared between lifetimes), each effect's full-resolution output
  // written as rgba16f and read by the next; the last writes outputFormat.
  // For comparisons (postfx_bench, `postfx plan --naive`), never faster.
  bool naive = false;
};

// What a repeated pass (RepeatRule in effect.hpp) did in the last apply().
struct IterationReport {
  std::string pass;            // "canny.hysteresis"
  uint32_t iterations = 0;     // runs this frame
  uint32_t bound = 0;          // the most it may run
  uint32_t checkEvery = 0;     // as run this frame; 0: never checked (ran `bound` times), e.g.
                               // because the device records for the host (readsBackWithinFrame)
  bool converged = false;      // a checked run changed no pixel: the output is the fixed point
  uint64_t changedLast = 0;    // pixels the last checked run changed (0 when converged)
};

struct ChainEntry {
  EffectHandle handle;
  std::string name;
  std::string origin;  // "built-in" or the effect file
};

class POSTFX_CORE_API Chain {
 public:
  Chain(Device& device, Registry& registry, ChainOptions options = {});
  ~Chain();
  Chain(const Chain&) = delete;
  Chain& operator=(const Chain&) = delete;

  // Looks `nameOrPath` up in the registry (see Registry::load), applies
  // `params` over the defaults, creates what the effect needs on the device,
  // and places it at `where`.
  Result<EffectHandle> insert(std::string_view nameOrPath, const ParamOverrides& params = {},
                              Position where = Position::end());
  // Releases everything only this effect used (targets, pipelines, lookups).
  Status remove(EffectHandle effect);

  // A `file` parameter (ParamType::File) reads its file here, before
  // returning: a file that does not load (its error names the file, and the
  // line and column of a .cube) leaves the effect as it was; one that loads
  // is uploaded before the next frame, compiling nothing and keeping the plan.
  Status setParam(EffectHandle effect, std::string_view name, const ParamValue& value);
  Result<ParamValue> param(EffectHandle effect, std::string_view name) const;
  // The parameter declarations of an effect in the chain.
  Result<std::vector<ParamDesc>> params(EffectHandle effect) const;

  // Hot reload: for every effect loaded from a file, checks whether its .pfx,
  // shaders or includes changed on disk (one stat per file when nothing did);
  // a changed effect that loads is swapped in, keeping the values of
  // parameters that still exist with the same type and range; one that fails
  // keeps running as it was and its error is reported. Call it when the host
  // wants (e.g. once a second): it is not part of apply(), which must not
  // touch the file system. Parameter changes never need it.
  struct ReloadReport {
    std::vector<EffectHandle> reloaded;
    std::vector<Error> errors;  // file:line:col of what failed to load
  };
  ReloadReport reloadChanged();

  // A disabled effect stays in the chain (and keeps its parameters) but the
  // plan culls it.
  Status setEnabled(EffectHandle effect, bool enabled);
  Result<bool> enabled(EffectHandle effect) const;

  std::vector<ChainEntry> effects() const;  // in application order
  size_t size() const;

  // The plan for an input of `input`'s size and format (what apply() will
  // run for it). Builds it if needed, compiling fused passes; creates no
  // device objects.
  Result<Plan> plan(const TextureDesc& input);

  // Runs the chain on inputs.color and returns the output texture, owned by
  // the chain and valid until the next apply/insert/remove. An empty (or
  // fully culled) chain returns inputs.color itself. Submits the work.
  Result<TextureHandle> apply(const FrameInputs& inputs);

  // One report per repeated pass the last apply() ran, in execution order
  // (empty when the plan has none). Valid until the next apply/insert/remove.
  std::span<const IterationReport> lastIterations() const;

 private:
  POSTFX_INTERNAL Result<size_t> resolvePosition(const Position& where) const;
  POSTFX_INTERNAL EffectInstance* find(EffectHandle effect) const;
  POSTFX_INTERNAL Status setPath(EffectInstance& instance, size_t param, const std::string& path);
  POSTFX_INTERNAL Result<std::unique_ptr<EffectInstance>> instantiate(std::shared_ptr<const EffectDefinition> def,
                                                                      const ParamOverrides& params);
  POSTFX_INTERNAL Result<const Program*> programFor(const TextureDesc& input);  // planned now if needed
  POSTFX_INTERNAL void invalidate();
  POSTFX_INTERNAL Status refuseIfLost() const;        // DeviceLost once a device call reported a loss
  POSTFX_INTERNAL void noteLoss(const Error& error);  // remembers a DeviceLost error

  Registry& registry_;
  ChainOptions options_;
  std::vector<std::unique_ptr<EffectInstance>> effects_;
  std::unique_ptr<FusionCache> fusion_;   // fused shaders, kept across plans
  std::unique_ptr<VariantCache> variants_;  // pass variants (defines), kept across plans
  std::unique_ptr<Program> program_;      // the current plan (planner.hpp)
  std::unique_ptr<Executor> executor_;    // realises and runs it (the only Device user)
  uint32_t compilations_ = 0;             // shader compilations caused by this chain (loads, fusion)
  uint32_t nextHandle_ = 1;
  std::string lost_;  // the first DeviceLost error's message; empty while the device works
};

}  // namespace postfx
