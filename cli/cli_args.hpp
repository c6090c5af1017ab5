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
  std::string command;  // "apply" | "plan" | "list" | "help"
  std::string backend = "vulkan";
  std::vector<EffectArg> effects;
  std::vector<std::string> searchPaths;
  std::string input, output;
  std::string outputFormat;  // empty: the input's
  bool fuse = true;          // --no-fuse
  bool cull = true;          // --no-cull
  uint32_t width = 1920, height = 1080;  // plan: --size WxH
  std::string inputFormat = "rgba8_srgb";  // plan: --input-format
};

// --effect NAME[:key=value[:key=value...]] (vector values: key=a,b,c)
Result<EffectArg> parseEffectArg(const std::string& text);
Result<Args> parseArgs(int argc, char** argv);
const char* usage();

}  // namespace postfx::cli
