// Cross-parameter order constraints of an effect description ("ordered").
#include "effects/param_order.hpp"

#include <algorithm>
#include <sstream>

namespace postfx {

Status parseOrderedPairs(const nlohmann::ordered_json& list, EffectDescription& e, const LocatedError& error) {
  if (!list.is_array()) return error("/ordered", "'ordered' is an array of [lower, upper] parameter-name pairs");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string op = "/ordered/" + std::to_string(i);
    const auto& pair = list[i];
    if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
      return error(op, "an ordered pair is [\"lower\", \"upper\"], two parameter names");
    size_t index[2];
    for (size_t k = 0; k < 2; ++k) {
      const std::string name = pair[k].get<std::string>();
      auto it = std::find_if(e.params.begin(), e.params.end(), [&](const ParamDesc& d) { return d.name == name; });
      if (it == e.params.end() || (it->type != ParamType::Float && it->type != ParamType::Int))
        return error(op + "/" + std::to_string(k), "'" + name + "' is not a float or int parameter of this effect");
      index[k] = size_t(it - e.params.begin());
    }
    if (index[0] == index[1]) return error(op, "an ordered pair names two different parameters");
    if (e.params[index[0]].defaultValue[0] > e.params[index[1]].defaultValue[0])
      return error(op, "the defaults break the order: " + e.params[index[0]].name + " > " + e.params[index[1]].name);
    e.ordered.push_back({index[0], index[1]});
  }
  return okStatus();
}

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
