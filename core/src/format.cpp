#include "postfx/format.hpp"

namespace postfx {

std::string_view toString(Format f) {
  switch (f) {
    case Format::RGBA8_UNORM: return "rgba8";
    case Format::RGBA8_SRGB: return "rgba8_srgb";
    case Format::RGBA16F: return "rgba16f";
    case Format::RGBA32F: return "rgba32f";
  }
  return "?";
}

std::optional<Format> parseFormat(std::string_view name) {
  for (Format f : {Format::RGBA8_UNORM, Format::RGBA8_SRGB, Format::RGBA16F, Format::RGBA32F})
    if (toString(f) == name) return f;
  return std::nullopt;
}

}  // namespace postfx
