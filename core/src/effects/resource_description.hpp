// Parsing of one "resources" entry of an effect file (generator, size,
// format, noise settings), every limit checked with the entry's location.
#pragma once

#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "postfx/effect.hpp"
#include "postfx/error.hpp"

namespace postfx {

// Makes an error located at a JSON pointer of the file being parsed.
using LocatedError = std::function<Error(const std::string& pointer, const std::string& message)>;

// `value` is the entry (an object whose keys were already checked), `pointer`
// its JSON pointer ("/resources/<key>").
Result<ResourceDesc> parseResource(const std::string& key, const nlohmann::ordered_json& value,
                                   const std::string& pointer, const LocatedError& error);

}  // namespace postfx
