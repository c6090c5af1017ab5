#include "render/cel_lookup.hpp"

#include <algorithm>
#include <cmath>

namespace postfx::demo {

std::vector<uint8_t> celLookup(uint32_t steps) {
  steps = std::clamp(steps, 2u, 16u);
  std::vector<uint8_t> rgba(size_t(kCelLookupWidth) * 4);
  for (uint32_t j = 0; j < kCelLookupWidth; ++j) {
    const uint32_t level = std::min(j * steps / kCelLookupWidth, steps - 1);
    const auto code = uint8_t(std::lround(255.0 * double(level) / double(steps - 1)));
    rgba[j * 4 + 0] = rgba[j * 4 + 1] = rgba[j * 4 + 2] = code;
    rgba[j * 4 + 3] = 255;
  }
  return rgba;
}

}  // namespace postfx::demo
