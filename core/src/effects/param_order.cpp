// Cross-parameter order constraints of an effect description ("ordered").
#include <sstream>

#include "postfx/effect.hpp"

namespace postfx {

Status checkParamOrder(const EffectDescription& desc, const std::vector<ParamComponents>& values) {
  for (const EffectDescription::ParamOrder& o : desc.ordered) {
    const double lower = values[o.lower][0];
    const double upper = values[o.upper][0];
    if (lower <= upper) continue;
    std::ostringstream msg;
    msg << "effect '" << desc.name << "': " << desc.params[o.lower].name << " (" << lower << ") must not exceed "
        << desc.params[o.upper].name << " (" << upper << ")";
    return makeError(ErrorCode::OutOfRange, msg.str());
  }
  return okStatus();
}

}  // namespace postfx
