#include <cmath>
#include <cstdlib>
#include <span>
#include <string_view>

#include "fuzz_entries.hpp"
#include "postfx/color_lut.hpp"

namespace postfx::fuzz {
namespace {

// A LUT that loaded is whole and finite: what the lut shader will sample.
void checkLut(const Result<ColorLut>& lut) {
  if (!lut) {
    if (lut.error().message.empty()) std::abort();
    return;
  }
  const size_t entries = lut->dimensions == 3 ? size_t(lut->size) * lut->size * lut->size : lut->size;
  if (lut->rgb.size() != 3 * entries) std::abort();
  for (double v : lut->rgb)
    if (!std::isfinite(v)) std::abort();
  for (int c = 0; c < 3; ++c)
    if (!(lut->domainMin[c] < lut->domainMax[c])) std::abort();
}

}  // namespace

void cubeEntry(const uint8_t* data, size_t size) {
  checkLut(parseCubeLut("fuzz.cube", std::string_view(reinterpret_cast<const char*>(data), size)));
  checkLut(decodePngStrip("fuzz.png", std::span<const uint8_t>(data, size)));
}

}  // namespace postfx::fuzz
