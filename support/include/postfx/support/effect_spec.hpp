// Effects named on a command line or in a chain preset file:
// NAME[:key=value[:key=value...]] (vector values: key=a,b,c). Shared by the
// postfx CLI (--effect) and the demo (--effect, --preset).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "postfx/chain.hpp"
#include "postfx/error.hpp"
#include "postfx/registry.hpp"

namespace postfx::support {

struct EffectSpec {
  std::string name;                                         // name or .pfx path
  std::vector<std::pair<std::string, std::string>> params;  // raw "key=value" pairs
};

// Errors (InvalidArgument) quote the text and name what is wrong; a key given
// twice is an error (never "the last one wins").
Result<EffectSpec> parseEffectSpec(const std::string& text);

// A chain preset file: one effect spec a line, in application order; blank
// lines and lines starting with '#' are ignored; surrounding spaces trimmed.
// Errors name the file and line ("presets/x.chain:3: ...").
Result<std::vector<EffectSpec>> loadChainPreset(const std::string& path);

// Inserts the specs at the end of `chain`, parsing each key=value against the
// effect's own parameter declarations. Stops at the first error (effects
// inserted before it stay).
Status insertEffectSpecs(Chain& chain, Registry& registry, const std::vector<EffectSpec>& specs);

}  // namespace postfx::support
