#include "scene_gen/textures.hpp"

// The implementation lives in libstb (Debian libstb-dev), as for
// postfx::support's image files; nothing here defines it.
#include <stb_image_write.h>

#include <stdexcept>
#include <string>

namespace postfx::demo::scene_gen {
namespace {

uint32_t hash32(uint32_t x) {  // a fixed integer mix (no std:: randomness: same bytes everywhere)
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

}  // namespace

std::vector<uint8_t> makeBrickAlbedo(uint32_t size) {
  constexpr uint32_t kBrickW = 32, kBrickH = 16, kMortar = 2;
  std::vector<uint8_t> px(size_t(size) * size * 4);
  for (uint32_t y = 0; y < size; ++y) {
    const uint32_t course = y / kBrickH;
    const uint32_t shifted = (course % 2 == 0) ? 0 : kBrickW / 2;  // running bond
    for (uint32_t x = 0; x < size; ++x) {
      const uint32_t bx = (x + shifted) % size;
      const uint32_t brick = bx / kBrickW;
      const bool mortar = (y % kBrickH) < kMortar || (bx % kBrickW) < kMortar;
      uint8_t* p = &px[(size_t(y) * size + x) * 4];
      if (mortar) {
        p[0] = 188, p[1] = 182, p[2] = 170;
      } else {
        const uint32_t h = hash32(course * 131u + brick * 7919u + 17u);
        const int tint = int(h % 41u) - 20;  // -20..20
        const int grain = int(hash32(y * size + x) % 13u) - 6;
        auto clamp8 = [](int v) { return uint8_t(v < 0 ? 0 : v > 255 ? 255 : v); };
        p[0] = clamp8(150 + tint + grain);
        p[1] = clamp8(72 + tint / 2 + grain);
        p[2] = clamp8(52 + tint / 3 + grain);
      }
      p[3] = 255;
    }
  }
  return px;
}

std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
  if (rgba.size() != size_t(width) * height * 4)
    throw std::invalid_argument("textures: " + std::to_string(rgba.size()) + " bytes are not a " +
                                std::to_string(width) + "x" + std::to_string(height) + " RGBA8 image");
  std::vector<uint8_t> out;
  auto sink = [](void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(context);
    bytes->insert(bytes->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  if (!stbi_write_png_to_func(sink, &out, int(width), int(height), 4, rgba.data(), int(width * 4)))
    throw std::runtime_error("textures: stb_image_write could not encode a " + std::to_string(width) + "x" +
                             std::to_string(height) + " PNG");
  return out;
}

}  // namespace postfx::demo::scene_gen
