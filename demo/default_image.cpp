// postfx-default-image OUT.png [WIDTH HEIGHT]: writes the project's photo-like
// default scene (sky gradient, sun, hills, fine texture, a red object) as an
// sRGB PNG, the input of the demo run.
#include <cstdlib>
#include <iostream>
#include <string>

#include "postfx/support/image_io.hpp"
#include "postfx/support/test_images.hpp"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::cerr << "usage: postfx-default-image OUT.png [WIDTH HEIGHT]\n";
    return 2;
  }
  const long w = argc == 4 ? std::strtol(argv[2], nullptr, 10) : 640;
  const long h = argc == 4 ? std::strtol(argv[3], nullptr, 10) : 360;
  if (w < 1 || h < 1 || w > 8192 || h > 8192) {
    std::cerr << "postfx-default-image: size must be 1..8192 pixels per side\n";
    return 2;
  }
  const postfx::Image img = postfx::encode(postfx::support::photoLike(uint32_t(w), uint32_t(h)), postfx::Format::RGBA8_SRGB);
  if (auto s = postfx::support::savePng(argv[1], img); !s) {
    std::cerr << "postfx-default-image: " << s.error().describe() << "\n";
    return 1;
  }
  return 0;
}
