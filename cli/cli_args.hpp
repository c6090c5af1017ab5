// Command-line parsing for `postfx`; every mistake is one line naming it.
#pragma once

#include <string>
#include <vector>

#include "postfx/error.hpp"
#include "postfx/support/effect_spec.hpp"

namespace postfx::cli {

using EffectArg = support::EffectSpec;

struct Args {
  std::string command;  // "apply" | "plan" | "list" | "help"
  std::string backend = "vulkan";
  std::vector<EffectArg> effects;
  std::vector<std::string> searchPaths;
  std::string input, output;
  std::string outputFormat;  // empty: the input's
  bool fuse = true;          // --no-fuse
  bool cull = true;          // --no-cull
  bool naive = false;        // plan: --naive (ChainOptions::naive, the benchmarks' baseline)
  uint32_t width = 1920, height = 1080;  // plan: --size WxH
  std::string inputFormat = "rgba8_srgb";  // plan: --input-format
};

Result<Args> parseArgs(int argc, char** argv);
const char* usage();

}  // namespace postfx::cli
