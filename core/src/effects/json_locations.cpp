#include "effects/json_locations.hpp"

#include <vector>

namespace postfx {

namespace {

// Escapes a key for a JSON pointer (RFC 6901).
std::string escapeKey(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

}  // namespace

JsonLocations::JsonLocations(const std::string& text) {
  struct Frame {
    std::string pointer;
    bool isObject;
    int index;               // arrays: next element index
    std::string pendingKey;  // objects: key of the value that follows
  };
  std::vector<Frame> stack;
  int line = 1, col = 1;
  size_t i = 0;
  // Records the position of a value about to start at (line, col).
  auto beginValue = [&]() -> std::string {
    if (stack.empty()) {
      positions_[""] = {line, col};
      return "";
    }
    Frame& f = stack.back();
    std::string p;
    if (f.isObject) {
      p = f.pointer + "/" + escapeKey(f.pendingKey);
    } else {
      p = f.pointer + "/" + std::to_string(f.index++);
      positions_.emplace(p, std::make_pair(line, col));
    }
    return p;
  };
  auto advance = [&](char c) {
    if (c == '\n') { ++line; col = 1; } else { ++col; }
    ++i;
  };
  bool expectKey = false;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '"') {
      const int startLine = line, startCol = col;
      std::string s;
      advance(c);
      while (i < text.size() && text[i] != '"') {
        if (text[i] == '\\' && i + 1 < text.size()) {
          advance(text[i]);
          const char e = text[i];
          s += (e == 'n') ? '\n' : (e == 't') ? '\t' : e;  // enough for key matching
          advance(e);
          continue;
        }
        s += text[i];
        advance(text[i]);
      }
      advance('"');
      if (expectKey && !stack.empty() && stack.back().isObject) {
        stack.back().pendingKey = s;
        positions_[stack.back().pointer + "/" + escapeKey(s)] = {startLine, startCol};
        expectKey = false;
      } else {  // a string value: located at its opening quote
        const int endLine = line, endCol = col;
        line = startLine, col = startCol;
        beginValue();
        line = endLine, col = endCol;
      }
      continue;
    }
    if (c == '{' || c == '[') {
      const std::string p = beginValue();
      stack.push_back({p, c == '{', 0, {}});
      expectKey = c == '{';
      advance(c);
      continue;
    }
    if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
      advance(c);
      continue;
    }
    if (c == ',') {
      expectKey = !stack.empty() && stack.back().isObject;
      advance(c);
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ':') {
      advance(c);
      continue;
    }
    // A scalar literal: number, true, false, null.
    beginValue();
    while (i < text.size() && text[i] != ',' && text[i] != '}' && text[i] != ']' &&
           text[i] != ' ' && text[i] != '\n' && text[i] != '\r' && text[i] != '\t')
      advance(text[i]);
  }
}

SourceLocation JsonLocations::at(const std::string& file, const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    auto it = positions_.find(p);
    if (it != positions_.end()) return {file, it->second.first, it->second.second};
    const size_t slash = p.rfind('/');
    if (slash == std::string::npos) return {file, 1, 1};
    p.resize(slash);
  }
}

SourceLocation JsonLocations::fromOffset(const std::string& file, const std::string& text, size_t offset) {
  int line = 1, col = 1;
  for (size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
  }
  return {file, line, col};
}

}  // namespace postfx
