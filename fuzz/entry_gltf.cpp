#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "fuzz_entries.hpp"
#include "scene/gltf_loader.hpp"

namespace postfx::fuzz {

void gltfEntry(const uint8_t* data, size_t size) {
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const char* folder = std::getenv("POSTFX_FUZZ_GLTF_DIR");
  const std::string path = std::string(folder ? folder : ".") + (glb ? "/fuzz_input.glb" : "/fuzz_input.gltf");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  auto scene = demo::loadGltf(path);
  (void)scene;
}

}  // namespace postfx::fuzz
