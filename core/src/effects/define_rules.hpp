// Parsing of an effect file's "defines" (on the effect or on a pass): which
// preprocessor defines a pass's shader is compiled with, read from the
// parameters at plan time (DefineRule in effect.hpp; docs/effect-files.md).
#pragma once

#include <nlohmann/json.hpp>

#include "effects/resource_description.hpp"
#include "postfx/effect.hpp"

namespace postfx {

// `value` is the "defines" object at JSON pointer `pointer`; parameters and
// resources of `effect` are already parsed. Appends to `rules`; a name twice
// (here or already in `rules`) is an error.
Status parseDefineRules(const nlohmann::ordered_json& value, const std::string& pointer,
                        const EffectDescription& effect, std::vector<DefineRule>& rules, const LocatedError& error);

}  // namespace postfx
