// The plan a chain compiles itself into before it runs, and that the host and
// the tests can read: which scene buffers to render, which passes run (with
// the effect each came from), which targets they write (after sharing memory
// between targets whose lifetimes do not overlap), what was culled and why.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "postfx/device.hpp"
#include "postfx/export.hpp"

namespace postfx {

// What a renderer must supply for the chain as planned.
struct PlanInputs {
  bool color = true;       // always: the image to process
  bool depth = false;      // some pass reads "scene:depth"
  bool normals = false;    // "scene:normals"
  bool velocity = false;   // "scene:velocity"
  bool masks = false;      // "scene:masks" (heat / plasma glass / fire coverage)
  bool time = false;       // some pass reads pfx_time or pfx_dt
  bool previousFrames = false;  // some effect reads its previous output (the chain keeps it)
};

struct PlanPass {
  std::string label;                 // "sepia.main", or "fused(sepia+monochrome)"
  std::vector<uint32_t> effects;     // EffectHandle ids it implements (several when fused)
  std::string variant;               // "SAMPLING=0 TAP_COUNT=7": the values of the defines its
                                     // shader was compiled with ("" for none; unfused passes only)
  TextureDesc output;
  int32_t target = -1;               // index into Plan::targets; -1: the chain's output
                                     // texture; -2: a history kept for "previous" inputs
  // A repeated pass (RepeatRule): up to maxIterations runs per frame,
  // ping-ponging between `target` and `pingTarget`; with checkEvery >= 1 the
  // change detector's levels (detectorTargets, largest first) count the
  // changed pixels after every checkEvery-th run. 1/0/-1/{} otherwise.
  uint32_t maxIterations = 1;
  uint32_t checkEvery = 0;
  int32_t pingTarget = -1;
  std::vector<int32_t> detectorTargets;
};

struct PlanTarget {
  TextureDesc desc;
  uint64_t bytes = 0;
  uint32_t firstPass = 0;            // written by this pass first
  uint32_t lastPass = 0;             // last read by this pass
  uint32_t sharedBy = 1;             // how many pass outputs live in it, one after another
};

struct PlanCulled {
  std::string what;                  // effect or "effect.pass"
  std::string why;                   // "disabled", "identity: sigma = 0", "output unused"
};

struct Plan {
  std::vector<PlanPass> passes;      // in execution order
  std::vector<PlanTarget> targets;   // transient targets (pooled), excluding the output
  TextureDesc outputDesc{};          // the chain's output texture (not pooled)
  uint64_t targetBytes = 0;          // sum of targets' bytes
  uint64_t unsharedBytes = 0;        // what one target per pass output would cost
  uint32_t fusedPasses = 0;          // passes saved by fusion
  PlanInputs inputs;
  std::vector<PlanCulled> culled;
  uint32_t compilations = 0;         // shader compilations this chain caused so far
  // Memory traffic per frame as planned (plan_traffic.cpp): every pass's
  // output written once, every distinct texture a pass reads counted once at
  // its full size (whatever its taps: what a cache-friendly pass moves);
  // a repeated pass counted once (its runs multiply both); scene buffers
  // (host formats) not counted.
  uint64_t bytesWritten = 0;
  uint64_t bytesRead = 0;
  bool naive = false;                // planned with ChainOptions::naive

  // A few lines a person can read (used in docs and notes).
  POSTFX_CORE_API std::string describe() const;
};

}  // namespace postfx
