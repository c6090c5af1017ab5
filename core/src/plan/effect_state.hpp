// An effect as the planner sees it: its definition and its parameter values,
// and the questions the plan asks of them (is it the identity, is a pass
// skipped, what does a size or repeat rule read).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "postfx/effect.hpp"

namespace postfx {

struct EffectState {
  uint32_t handle = 0;                       // EffectHandle id
  const EffectDefinition* def = nullptr;
  const std::vector<ParamComponents>* values = nullptr;  // indexed like def->desc.params
  bool enabled = true;
};

// Every condition holds (a condition on a parameter the effect lacks holds).
bool conditionsHold(const EffectState& effect, const std::vector<IdentityCondition>& conditions);
// Every identity_when condition holds, and there is one.
bool isIdentity(const EffectState& effect);
// An int's value, or an enum's choice read as a number; 1 for an unknown name.
double numericValue(const EffectState& effect, const std::string& param);
// An intermediate pass's own format: from its format parameter, else its
// "format" (nullopt: the chain's intermediate format).
std::optional<Format> passFormat(const EffectState& effect, const PassDescription& pass);
// Whether parameter `param` can change the plan: named by identity_when,
// skip_when, a divide_by or named scale size rule, a repeat rule, a format or a define.
bool planRelevant(const EffectDefinition& def, size_t param);
// Whether `param` is read by the generator of a table an {"entries": ...}
// define counts (so a change may select another variant).
bool shapesCountedTable(const EffectDefinition& def, size_t param);
// Whether some pass compiles with other defines for `after` than for `before`
// (both indexed like def.desc.params).
bool variantChanged(const EffectDefinition& def, std::span<const ParamComponents> before,
                    std::span<const ParamComponents> after);

}  // namespace postfx
