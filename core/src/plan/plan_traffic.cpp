// Planner stage 4, a report only: the bytes a frame writes and reads as
// planned (Plan::bytesWritten / bytesRead). Each pass writes its output once
// and reads each distinct texture it samples once at its full size — the
// traffic of a pass whose taps hit the cache; taps beyond that are the
// fetch count's business, not this one's. A repeated pass is counted once.
// Scene buffers are the host's (their formats are not in the plan): not counted.
#include <algorithm>
#include <tuple>

#include "plan/planner.hpp"
#include "plan/texture_desc.hpp"

namespace postfx {
namespace {

// The description of what `in` reads, or nullopt for a scene buffer.
std::optional<TextureDesc> readDesc(const ChainSnapshot& chain, const Program& program, const ExecInput& in,
                                    const std::vector<TextureDesc>& valueDesc) {
  switch (in.kind) {
    case ExecInput::Kind::ChainInput: return program.input;
    case ExecInput::Kind::Value: return valueDesc[in.index];
    case ExecInput::Kind::Resource: {
      const auto& r = chain.effects[in.instance].def->desc.resources[in.index];
      return TextureDesc{r.width, r.height, r.format};
    }
    case ExecInput::Kind::Scene: return std::nullopt;
    case ExecInput::Kind::Previous:
      for (const ExecPass& p : program.passes)
        if (p.fused < 0 && p.instance == in.instance && p.pass == in.index) return p.output;
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

void planTraffic(const ChainSnapshot& chain, Program& program, const std::vector<TextureDesc>& valueDesc) {
  Plan& plan = program.plan;
  plan.bytesWritten = 0;
  plan.bytesRead = 0;
  for (const ExecPass& pass : program.passes) {
    plan.bytesWritten += textureBytes(pass.output);
    std::vector<std::tuple<int, uint32_t, uint32_t>> seen;
    for (const ExecInput& in : pass.inputs) {
      const auto key = std::tuple{int(in.kind), in.index, in.instance};
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
      seen.push_back(key);
      if (auto d = readDesc(chain, program, in, valueDesc)) plan.bytesRead += textureBytes(*d);
    }
  }
}

}  // namespace postfx
