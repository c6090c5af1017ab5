#include "cli_args.hpp"

#include <cstdio>

#include "postfx/format.hpp"

namespace postfx::cli {

const char* usage() {
  return "usage:\n"
         "  postfx apply [--backend vulkan|gl] [--effect NAME[:key=value...]]... [--effects-dir DIR]...\n"
         "               [--format rgba8|rgba8_srgb|rgba16f|rgba32f] IN.png|IN.hdr OUT.png\n"
         "  postfx plan [--backend vulkan|gl] [--effect ...]... [--size WxH] [--input-format F] [--no-fuse] [--no-cull] [--naive]\n"
         "  postfx list [--effects-dir DIR]...\n"
         "Effects apply in the order given. NAME is a built-in, an effect on an --effects-dir, or a .pfx path.\n"
         "plan needs no GPU (it plans on a device that renders nothing; --backend is ignored).\n"
         "plan --naive prints the naive baseline: each effect on its own, no fusion, culling or sharing.\n";
}

Result<Args> parseArgs(int argc, char** argv) {
  Args a;
  if (argc < 2) return makeError(ErrorCode::InvalidArgument, "missing command (apply, plan, list)");
  a.command = argv[1];
  if (a.command == "help" || a.command == "--help" || a.command == "-h") {
    a.command = "help";
    return a;
  }
  if (a.command != "apply" && a.command != "list" && a.command != "plan")
    return makeError(ErrorCode::InvalidArgument, "unknown command '" + a.command + "' (apply, plan, list)");
  std::vector<std::string> positional;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* flag) -> Result<std::string> {
      if (i + 1 >= argc) return makeError(ErrorCode::InvalidArgument, std::string(flag) + " needs a value");
      return std::string(argv[++i]);
    };
    if (arg == "--backend") {
      auto v = value("--backend");
      if (!v) return v.error();
      if (*v != "vulkan" && *v != "gl")
        return makeError(ErrorCode::InvalidArgument, "--backend '" + *v + "': expected vulkan or gl");
      a.backend = *v;
    } else if (arg == "--effect") {
      auto v = value("--effect");
      if (!v) return v.error();
      auto e = support::parseEffectSpec(*v);
      if (!e) return e.error();
      a.effects.push_back(*e);
    } else if (arg == "--effects-dir") {
      auto v = value("--effects-dir");
      if (!v) return v.error();
      a.searchPaths.push_back(*v);
    } else if (arg == "--format") {
      auto v = value("--format");
      if (!v) return v.error();
      if (!parseFormat(*v))
        return makeError(ErrorCode::InvalidArgument, "--format '" + *v + "': expected rgba8, rgba8_srgb, rgba16f or rgba32f");
      a.outputFormat = *v;
    } else if (arg == "--no-fuse") {
      a.fuse = false;
    } else if (arg == "--no-cull") {
      a.cull = false;
    } else if (arg == "--naive") {
      a.naive = true;
    } else if (arg == "--size") {
      auto v = value("--size");
      if (!v) return v.error();
      unsigned w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(v->c_str(), "%u%c%u%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 1 || h < 1 || w > 16384 || h > 16384)
        return makeError(ErrorCode::InvalidArgument, "--size '" + *v + "': expected WIDTHxHEIGHT, 1..16384");
      a.width = w, a.height = h;
    } else if (arg == "--input-format") {
      auto v = value("--input-format");
      if (!v) return v.error();
      if (!parseFormat(*v))
        return makeError(ErrorCode::InvalidArgument, "--input-format '" + *v + "': expected rgba8, rgba8_srgb, rgba16f or rgba32f");
      a.inputFormat = *v;
    } else if (arg.rfind("--", 0) == 0) {
      return makeError(ErrorCode::InvalidArgument, "unknown option '" + arg + "'");
    } else {
      positional.push_back(arg);
    }
  }
  if (a.command == "apply") {
    if (positional.size() != 2)
      return makeError(ErrorCode::InvalidArgument, "apply takes IN and OUT image paths, got " +
                                                       std::to_string(positional.size()) + " path(s)");
    a.input = positional[0];
    a.output = positional[1];
  } else if (!positional.empty()) {
    return makeError(ErrorCode::InvalidArgument, "list takes no paths, got '" + positional[0] + "'");
  }
  return a;
}

}  // namespace postfx::cli
