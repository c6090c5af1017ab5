// An effect file's text to JSON, as untrusted input: its size and nesting are
// checked before the JSON parser runs (it recurses once per level), and every
// parser exception becomes a ParseError located at path:line:col.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "postfx/error.hpp"

namespace postfx {

Result<nlohmann::ordered_json> parseEffectJson(const std::string& path, const std::string& text);

}  // namespace postfx
