// Small facts about texture descriptions shared by the planner and the executor.
#pragma once

#include <cstdint>

#include "postfx/device.hpp"

namespace postfx {

inline uint64_t textureBytes(const TextureDesc& d) { return uint64_t(d.width) * d.height * bytesPerPixel(d.format); }
inline bool sameDesc(const TextureDesc& a, const TextureDesc& b) {
  return a.width == b.width && a.height == b.height && a.format == b.format;
}

}  // namespace postfx
