// postfx-demo's command line. Every mistake is one line naming it (exit 2).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "postfx/error.hpp"
#include "postfx/support/effect_spec.hpp"
#include "render/render_types.hpp"

namespace postfx::demo {

struct DemoArgs {
  std::string backend = "vulkan";      // --backend vulkan|gl
  bool headless = false;               // --headless: no window; frames to --out
  std::string scene;                   // --scene FILE.gltf|.glb (default: the bundled scene)
  uint32_t frames = 0;                 // --frames N (headless default 8; windowed 0 = until closed)
  std::string out = "demo-frames";     // --out DIR (headless)
  bool dumpBuffers = false;            // --dump-buffers: every rendered scene buffer as PFM
  uint32_t width = 640, height = 360;  // --size WxH
  double fps = 30.0;                   // --fps N: the fixed time step is 1/N s
  double start = 0.0;                  // --start T: scene time of frame 0, seconds
  std::vector<support::EffectSpec> effects;  // --effect NAME[:k=v...], in order
  std::string preset;                  // --preset FILE: effects one a line (after --effect ones)
  std::vector<std::string> searchPaths;  // --effects-dir DIR
  Shading shading = Shading::Lit;      // --shading lit|cel
  bool stillScene = false;             // --still-scene: animations frozen at t = 0
  bool stillCamera = false;            // --still-camera: camera frozen at t = 0
  bool frameTimes = false;             // --frame-times: windowed, one line per frame with its time
  std::string holdFile;                // --hold-file PATH: windowed, after the last frame write PATH and
                                       // keep the window (the last frame on screen) until PATH is removed
  bool validation = false;             // --validation: Vulkan validation layer / GL KHR_debug;
                                       // any message makes the run fail (exit 1)
  bool help = false;
};

Result<DemoArgs> parseDemoArgs(int argc, char** argv);
const char* demoUsage();

}  // namespace postfx::demo
