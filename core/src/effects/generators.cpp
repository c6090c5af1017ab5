#include "postfx/generators.hpp"

#include <algorithm>
#include <string>

namespace postfx {
namespace {

int paramIndex(const EffectDescription& e, const char* name) {
  for (size_t i = 0; i < e.params.size(); ++i)
    if (e.params[i].name == name) return int(i);
  return -1;
}

constexpr const char* kSepiaParams[] = {"i", "q"};

void sepiaLut(const EffectDescription& e, std::span<const ParamComponents> values, std::span<float> rgba) {
  const double i = values[size_t(paramIndex(e, "i"))][0];
  const double q = values[size_t(paramIndex(e, "q"))][0];
  const size_t width = rgba.size() / 4;
  for (size_t k = 0; k < width; ++k) {
    double rgb[3];
    sepiaToneEntry(double(k) / double(width - 1), i, q, rgb);
    rgba[k * 4 + 0] = float(rgb[0]);
    rgba[k * 4 + 1] = float(rgb[1]);
    rgba[k * 4 + 2] = float(rgb[2]);
    rgba[k * 4 + 3] = 1.0f;
  }
}

const Generator kGenerators[] = {
    {"sepia_tone", kSepiaParams, sepiaLut},
};

}  // namespace

void sepiaToneEntry(double y, double i, double q, double rgb[3]) {
  // Inverse YIQ (EFFECTS.md §2a), I and Q replaced by the parameters.
  rgb[0] = std::clamp(y + 0.956 * i + 0.620 * q, 0.0, 1.0);
  rgb[1] = std::clamp(y - 0.272 * i - 0.647 * q, 0.0, 1.0);
  rgb[2] = std::clamp(y - 1.108 * i + 1.705 * q, 0.0, 1.0);
}

const Generator* findGenerator(std::string_view name) {
  for (const auto& g : kGenerators)
    if (name == g.name) return &g;
  return nullptr;
}

}  // namespace postfx
