// Command-line parsing for `postfx`; every mistake is one line naming it.
#pragma once

#include <string>
#include <vector>

#include "postfx/error.hpp"

namespace postfx::cli {

struct EffectArg {
  std::string name;                                        // name or .pfx path
  std::vector<std::pair<std::string, std::string>> params;  // raw "key=value" pairs
};

struct Args {
  std::string command;  // "apply" | "list" | "help"
  std::string backend = "vulkan";
  std::vector<EffectArg> effects;
  std::vector<std::string> searchPaths;
  std::string input, output;
  std::string outputFormat;  // empty: the input's
};

// --effect NAME[:key=value[:key=value...]] (vector values: key=a,b,c)
Result<EffectArg> parseEffectArg(const std::string& text);
Result<Args> parseArgs(int argc, char** argv);
const char* usage();

}  // namespace postfx::cli
