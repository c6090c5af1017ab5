// postfx-demo-scene-gen OUT_DIR: writes the demo's bundled scene
// (postfx_demo.gltf + postfx_demo.bin, and postfx_demo.glb) into OUT_DIR.
// Exit status: 0 written, 1 failed (the message names the path), 2 bad usage.
#include <cstdio>
#include <exception>

#include "scene_gen/bundled_scene.hpp"

int main(int argc, char** argv) {
  if (argc != 2 || argv[1][0] == '\0') {
    std::fprintf(stderr, "usage: postfx-demo-scene-gen OUT_DIR\n");
    return 2;
  }
  try {
    const auto files = postfx::demo::scene_gen::buildBundledScene();
    const std::string error = postfx::demo::scene_gen::writeBundledScene(files, argv[1]);
    if (!error.empty()) {
      std::fprintf(stderr, "postfx-demo-scene-gen: %s\n", error.c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "postfx-demo-scene-gen: %s\n", e.what());
    return 1;
  }
  return 0;
}
