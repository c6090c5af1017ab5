// Line:column of every value in a JSON text, by JSON pointer ("/passes/0/shader"),
// so that schema errors found after parsing can name where they are.
#pragma once

#include <string>
#include <unordered_map>

#include "postfx/error.hpp"

namespace postfx {

class JsonLocations {
 public:
  // `text` must be valid JSON (parse it with nlohmann first).
  explicit JsonLocations(const std::string& text);
  // Location of the value at `pointer`; for object members, of the member's key.
  // Falls back to the nearest enclosing value, then to 1:1.
  SourceLocation at(const std::string& file, const std::string& pointer) const;
  // 1-based line and column of byte `offset`.
  static SourceLocation fromOffset(const std::string& file, const std::string& text, size_t offset);

 private:
  std::unordered_map<std::string, std::pair<int, int>> positions_;
};

}  // namespace postfx
