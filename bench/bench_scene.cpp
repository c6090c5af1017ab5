#include "bench_scene.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace postfx::bench {

const SceneImages& sceneImages(Size size) {
  static std::map<std::pair<uint32_t, uint32_t>, SceneImages> cache;
  auto [it, fresh] = cache.try_emplace({size.width, size.height});
  if (!fresh) return it->second;
  const uint32_t w = size.width, h = size.height;
  PixelsD depth{w, h, std::vector<double>(size_t(w) * h * 4, 0.0)};
  PixelsD normals = depth, velocity = depth, masks = depth;
  const double horizon = h / 6.0;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* d = depth.at(x, y);
      double* n = normals.at(x, y);
      double* v = velocity.at(x, y);
      double* m = masks.at(x, y);
      const bool box = x > w * 0.35 && x < w * 0.6 && y > h * 0.3 && y < h * 0.8;
      m[0] = y > h * 0.85 ? 1.0 : 0.0;                                 // heat
      m[2] = (y > h * 0.8 && y < h * 0.83 && x > w * 0.4 && x < w * 0.5) ? 1.0 : 0.0;  // fire
      if (box) {
        m[1] = 1.0;                                                      // glass
        const bool side = x > w * 0.52;  // a crease between the box's front and its side
        d[0] = 3.0 + (side ? (x - w * 0.52) / w * 4.0 : 0.0);
        n[0] = side ? 0.6 : 0.0, n[2] = side ? 0.8 : 1.0;
        v[0] = 12.0, v[1] = -2.0;
      } else if (y > horizon) {
        d[0] = 2.0 + 60.0 * horizon / (y - horizon + horizon * 0.02);  // a plane seen at a grazing angle
        n[1] = 1.0;
        v[0] = 4.0;
      } else {
        v[0] = 4.0;  // sky: depth 0, normal 0
      }
      d[3] = n[3] = v[3] = m[3] = 1.0;
    }
  it->second = {encode(depth, Format::RGBA32F), encode(normals, Format::RGBA16F), encode(velocity, Format::RGBA16F),
                encode(masks, Format::RGBA8_UNORM)};
  return it->second;
}

}  // namespace postfx::bench
