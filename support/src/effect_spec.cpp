#include "postfx/support/effect_spec.hpp"

#include <algorithm>
#include <fstream>

namespace postfx::support {

Result<EffectSpec> parseEffectSpec(const std::string& text) {
  EffectSpec spec;
  size_t colon = text.find(':');
  spec.name = text.substr(0, colon);
  if (spec.name.empty()) return makeError(ErrorCode::InvalidArgument, "--effect '" + text + "': missing effect name");
  while (colon != std::string::npos) {
    const size_t start = colon + 1;
    colon = text.find(':', start);
    const std::string kv = text.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size())
      return makeError(ErrorCode::InvalidArgument, "--effect '" + text + "': expected key=value, got '" + kv + "'");
    const std::string key = kv.substr(0, eq);
    const bool repeated = std::any_of(spec.params.begin(), spec.params.end(), [&](const auto& p) { return p.first == key; });
    if (repeated)
      return makeError(ErrorCode::InvalidArgument, "--effect '" + text + "': parameter '" + key + "' is given twice");
    spec.params.emplace_back(key, kv.substr(eq + 1));
  }
  return spec;
}

Result<std::vector<EffectSpec>> loadChainPreset(const std::string& path) {
  std::ifstream in(path);
  if (!in) return makeError(ErrorCode::FileNotFound, "chain preset '" + path + "' cannot be read", {path, 0, 0});
  std::vector<EffectSpec> specs;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto last = line.find_last_not_of(" \t\r");
    auto spec = parseEffectSpec(line.substr(first, last - first + 1));
    if (!spec) {
      Error e = spec.error();
      e.where = {path, number, int(first) + 1};
      return e;
    }
    specs.push_back(std::move(*spec));
  }
  return specs;
}

}  // namespace postfx::support
