#include "effects/effect_json.hpp"

#include <optional>

#include "effects/json_locations.hpp"
#include "postfx/effect.hpp"

namespace postfx {
namespace {

using json = nlohmann::ordered_json;

// The offset of the first '[' or '{' nested deeper than `limit` outside
// strings, or nullopt.
std::optional<size_t> firstTooDeep(const std::string& text, int limit) {
  int depth = 0;
  bool inString = false, escaped = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace

Result<json> parseEffectJson(const std::string& path, const std::string& text) {
  if (text.size() > kMaxEffectFileBytes)
    return makeError(ErrorCode::ParseError, "effect file of " + std::to_string(text.size()) + " bytes (at most " +
                                                std::to_string(kMaxEffectFileBytes) + ")", {path, 0, 0});
  if (auto at = firstTooDeep(text, kMaxEffectJsonDepth))
    return makeError(ErrorCode::ParseError, "JSON nested deeper than " + std::to_string(kMaxEffectJsonDepth) + " levels",
                     JsonLocations::fromOffset(path, text, *at));
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto pos = what.find("parse error");
    what = pos == std::string::npos ? what : what.substr(pos);
    return makeError(ErrorCode::ParseError, "invalid JSON: " + what,
                     JsonLocations::fromOffset(path, text, e.byte == 0 ? 0 : e.byte - 1));
  } catch (const json::exception& e) {  // e.g. out_of_range.406: a number beyond double's range
    std::string what = e.what();
    const auto pos = what.find("] ");
    what = pos == std::string::npos ? what : what.substr(pos + 2);
    // The message quotes the offending token ("number overflow parsing '1e400'"): locate it.
    SourceLocation where{path, 0, 0};
    const auto open = what.find('\''), close = what.rfind('\'');
    if (open != std::string::npos && close > open)
      if (const auto at = text.find(what.substr(open + 1, close - open - 1)); at != std::string::npos)
        where = JsonLocations::fromOffset(path, text, at);
    return makeError(ErrorCode::ParseError, "invalid JSON: " + what, std::move(where));
  }
}

}  // namespace postfx
