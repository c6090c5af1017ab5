// Generated textures for the bundled scene, and their PNG encoding.
#pragma once

#include <cstdint>
#include <vector>

namespace postfx::demo::scene_gen {

// A square RGBA8 brick pattern (sRGB-encoded albedo, alpha 255), row 0 at the
// top: running-bond courses with light mortar and a per-brick tint from a
// fixed integer hash, so it tiles seamlessly when `size` is a multiple of 32.
std::vector<uint8_t> makeBrickAlbedo(uint32_t size);

// PNG bytes of an RGBA8 image (stb_image_write; deterministic for given
// pixels). Throws std::runtime_error when the encoder fails.
std::vector<uint8_t> encodePng(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba);

}  // namespace postfx::demo::scene_gen
