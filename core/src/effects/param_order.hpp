// The "ordered" parameter pairs of an effect file (checked by
// checkParamOrder in effect.hpp).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "effects/resource_description.hpp"
#include "postfx/effect.hpp"

namespace postfx {

// "ordered": [["a", "b"], ...]: pairs of scalar float/int parameters of `e`
// whose defaults already satisfy a <= b; appended to e.ordered.
Status parseOrderedPairs(const nlohmann::ordered_json& list, EffectDescription& e, const LocatedError& error);

}  // namespace postfx
