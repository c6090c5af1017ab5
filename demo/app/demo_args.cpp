#include "app/demo_args.hpp"

#include <charconv>
#include <cstring>

namespace postfx::demo {

const char* demoUsage() {
  return "usage: postfx-demo [--backend vulkan|gl] [--headless] [--scene FILE.gltf|FILE.glb]\n"
         "                   [--frames N] [--out DIR] [--dump-buffers] [--size WxH] [--fps N] [--start T]\n"
         "                   [--effect NAME[:key=value...]]... [--preset FILE] [--effects-dir DIR]...\n"
         "                   [--shading lit|cel] [--still-scene] [--still-camera] [--validation]\n"
         "                   [--frame-times] [--hold-file PATH]\n"
         "Renders a glTF scene (default: the bundled one) with only the scene buffers the chain reads,\n"
         "applies the chain, and writes frames + a contact sheet (--headless) or shows them in a window\n"
         "(keys: 1-9 toggle effect, Tab select, +/- its first parameter, C cel/lit, Space pause, Esc quit).\n";
}

namespace {

Error argError(const std::string& message) { return makeError(ErrorCode::InvalidArgument, message); }

template <typename T>
bool parseNumber(const std::string& text, T& out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

Result<DemoArgs> parseDemoArgs(int argc, char** argv) {
  DemoArgs a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* what) -> Result<std::string> {
      if (i + 1 >= argc) return argError(std::string(arg) + ": missing " + what);
      return std::string(argv[++i]);
    };
    if (arg == "--help" || arg == "-h") {
      a.help = true;
    } else if (arg == "--backend") {
      auto v = value("vulkan|gl");
      if (!v) return v.error();
      if (*v != "vulkan" && *v != "gl") return argError("--backend '" + *v + "': expected vulkan or gl");
      a.backend = *v;
    } else if (arg == "--headless") {
      a.headless = true;
    } else if (arg == "--scene") {
      auto v = value("FILE");
      if (!v) return v.error();
      a.scene = *v;
    } else if (arg == "--frames") {
      auto v = value("N");
      if (!v) return v.error();
      if (!parseNumber(*v, a.frames) || a.frames > 100000)
        return argError("--frames '" + *v + "': expected a count 0..100000");
    } else if (arg == "--out") {
      auto v = value("DIR");
      if (!v) return v.error();
      a.out = *v;
    } else if (arg == "--dump-buffers") {
      a.dumpBuffers = true;
    } else if (arg == "--size") {
      auto v = value("WxH");
      if (!v) return v.error();
      const auto x = v->find('x');
      if (x == std::string::npos || !parseNumber(v->substr(0, x), a.width) ||
          !parseNumber(v->substr(x + 1), a.height) || a.width < 1 || a.height < 1 || a.width > 8192 ||
          a.height > 8192)
        return argError("--size '" + *v + "': expected WxH, each 1..8192");
    } else if (arg == "--fps") {
      auto v = value("N");
      if (!v) return v.error();
      if (!parseNumber(*v, a.fps) || !(a.fps >= 1.0 && a.fps <= 1000.0))
        return argError("--fps '" + *v + "': expected 1..1000");
    } else if (arg == "--start") {
      auto v = value("T");
      if (!v) return v.error();
      if (!parseNumber(*v, a.start) || !(a.start >= 0.0 && a.start <= 1e6))
        return argError("--start '" + *v + "': expected seconds 0..1e6");
    } else if (arg == "--effect") {
      auto v = value("NAME[:key=value...]");
      if (!v) return v.error();
      auto spec = support::parseEffectSpec(*v);
      if (!spec) return spec.error();
      a.effects.push_back(std::move(*spec));
    } else if (arg == "--preset") {
      auto v = value("FILE");
      if (!v) return v.error();
      a.preset = *v;
    } else if (arg == "--effects-dir") {
      auto v = value("DIR");
      if (!v) return v.error();
      a.searchPaths.push_back(*v);
    } else if (arg == "--shading") {
      auto v = value("lit|cel");
      if (!v) return v.error();
      if (*v == "lit") a.shading = Shading::Lit;
      else if (*v == "cel") a.shading = Shading::Cel;
      else return argError("--shading '" + *v + "': expected lit or cel");
    } else if (arg == "--still-scene") {
      a.stillScene = true;
    } else if (arg == "--still-camera") {
      a.stillCamera = true;
    } else if (arg == "--frame-times") {
      a.frameTimes = true;
    } else if (arg == "--hold-file") {
      auto v = value("PATH");
      if (!v) return v.error();
      if (v->empty()) return argError("--hold-file: expected a path");
      a.holdFile = *v;
    } else if (arg == "--validation") {
      a.validation = true;
    } else {
      return argError("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (a.headless && a.frames == 0) a.frames = 8;
  if (a.headless && (a.frameTimes || !a.holdFile.empty()))
    return argError(std::string(a.frameTimes ? "--frame-times" : "--hold-file") + " needs a window (not --headless)");
  if (!a.holdFile.empty() && a.frames == 0) return argError("--hold-file needs --frames N (the frame to hold)");
  return a;
}

}  // namespace postfx::demo
