// Plan::describe: the plan as a few lines a person can read.
#include <sstream>

#include "postfx/plan.hpp"

namespace postfx {

std::string Plan::describe() const {
  std::ostringstream out;
  out << passes.size() << " pass(es), " << targets.size() << " transient target(s) = " << targetBytes
      << " B (unshared: " << unsharedBytes << " B), fused away: " << fusedPasses << ", compilations: " << compilations
      << "\n  inputs: color" << (inputs.depth ? ", depth" : "") << (inputs.normals ? ", normals" : "")
      << (inputs.velocity ? ", velocity" : "") << (inputs.masks ? ", masks" : "") << (inputs.time ? ", time" : "")
      << (inputs.previousFrames ? ", previous frames (kept by the chain)" : "") << "\n";
  if (naive) out << "  naive baseline: no fusion, no culling, no sharing; rgba16f between effects\n";
  out << "  traffic per frame: " << bytesWritten << " B written, " << bytesRead << " B read (each texture a pass reads once)\n";
  for (size_t i = 0; i < passes.size(); ++i) {
    const PlanPass& p = passes[i];
    out << "  pass " << i << ": " << p.label << (p.variant.empty() ? "" : " [" + p.variant + "]") << " → " << p.output.width << "x" << p.output.height << " "
        << toString(p.output.format)
        << (p.target == -1 ? " (output)" : p.target == -2 ? " (history)" : " (target " + std::to_string(p.target) + ")");
    if (p.pingTarget >= 0) {
      out << ", repeated up to " << p.maxIterations << "x, ping-pong with target " << p.pingTarget;
      if (p.checkEvery > 0) out << ", until unchanged (checked every " << p.checkEvery << ")";
    }
    out << "\n";
  }
  for (const auto& c : culled) out << "  culled: " << c.what << " (" << c.why << ")\n";
  return out.str();
}

}  // namespace postfx
