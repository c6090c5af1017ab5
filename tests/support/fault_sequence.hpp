// The fault-injection sweep every backend (and the null device) runs: a
// chain's life — insert each effect, apply (plan, realisation, first frame),
// apply (steady state) — is run once clean to count its K device calls, then
// K more times on fresh chains with call N = 1..K failing (FaultyDevice).
// Each time the step holding call N must return the injected error (no crash,
// no exception), leave the chain's effects and parameters as they were, keep
// no device object beyond what the clean run holds after that step (a failed
// insert: none beyond what it held before), and, retried, give outputs
// bit-identical to the clean run's; after the chain is destroyed nothing
// made through the faulty device may be live.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "postfx/chain.hpp"
#include "support/faulty_device.hpp"

namespace postfx::testing {

struct FaultEffect {
  std::string name;
  ParamOverrides params;
};

struct FaultSweepReport {
  uint64_t calls = 0;      // K: counted device calls of the clean sequence
  uint64_t injected = 0;   // faults injected (K when all ran)
  uint64_t survived = 0;   // runs that met every expectation
  double seconds = 0;
};

// What a test reads as "the output" of an apply (the downloaded bytes on a
// GPU, the frame's draw list on the null device); it must not go through the
// faulty device.
using ReadOutput = std::function<std::vector<uint8_t>(TextureHandle output)>;

// Runs the sweep on `device` (the real one; the sweep wraps it), with
// `input` (a live texture of that device) as the chain's input.
FaultSweepReport runFaultSweep(Device& device, Registry& registry, TextureHandle input,
                               const std::vector<FaultEffect>& effects, const ReadOutput& read);

// The chain's state a failed step must not change: names, enabled flags and
// parameter values, in order.
std::vector<std::string> chainSnapshot(const Chain& chain);

// The chain every sweep uses: per-pixel effects that fuse (monochrome, sepia
// with its generated lookup and a define variant), a multi-pass effect with
// intermediates and a repeated pass with its change detector (canny), and
// an effect with a history (feedback_mix, tests/effects).
const std::vector<FaultEffect>& faultSweepChain();

}  // namespace postfx::testing
