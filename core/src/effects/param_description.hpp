// Parsing of one "parameters" entry of an effect file.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "effects/resource_description.hpp"  // LocatedError
#include "postfx/effect.hpp"
#include "postfx/error.hpp"

namespace postfx {

// A number, or an array of n numbers (float4x4: 16, or 4 rows of 4), as the
// n components of a value; `what` names it in errors.
Result<ParamComponents> parseParamComponents(const LocatedError& error, const nlohmann::ordered_json& v,
                                             const std::string& pointer, int n, const std::string& what);

// `value` is the entry, `pointer` its JSON pointer ("/parameters/<name>").
Result<ParamDesc> parseParam(const std::string& name, const nlohmann::ordered_json& value, const std::string& pointer,
                             const LocatedError& error);

}  // namespace postfx
