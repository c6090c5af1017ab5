#include "support/scene_run.hpp"

#include <cmath>
#include <limits>

namespace postfx::testing {
namespace {

void setNormal(double* n, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  n[0] = x / len, n[1] = y / len, n[2] = z / len, n[3] = 1;
}

}  // namespace

SceneBuffers syntheticScene(uint32_t w, uint32_t h) {
  SceneBuffers s{PixelsD{w, h, std::vector<double>(size_t(w) * h * 4, 0.0)},
                 PixelsD{w, h, std::vector<double>(size_t(w) * h * 4, 0.0)}};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const double u = (x + 0.5) / w, v = (y + 0.5) / h;
      double* z = s.depth.at(x, y);
      double* n = s.normals.at(x, y);
      z[3] = 1;
      // Floor: 1/z affine in (u, v), from z = 12 at the left to z = 1 at the right.
      z[0] = 1.0 / (1.0 / 12 + (1.0 - 1.0 / 12) * u * (0.7 + 0.3 * v));
      setNormal(n, 0.1, 1, 0.2);
      if (v < 1.0 / 6) z[0] = std::numeric_limits<double>::infinity();
      if (u >= 0.12 && u < 0.38 && v >= 0.2 && v < 0.5) {  // box face at z = 3
        z[0] = 3.0;
        setNormal(n, 0, 0, -1);
      }
      if (u >= 0.5 && u < 0.88 && v >= 0.45 && v < 0.88) {  // roof: two planes meeting at u = 0.69
        z[0] = 1.0 / (0.2 + 0.8 * std::fabs(u - 0.69));
        setNormal(n, u < 0.69 ? -1 : 1, 0, -1);
      }
    }
  return s;
}

Image runWithScene(Device& device, const Image& color, const SceneBuffers& scene, const std::vector<EffectStep>& steps) {
  Chain chain(device, testRegistry());
  for (const EffectStep& s : steps) {
    auto h = chain.insert(s.name, s.params);
    if (!h.ok()) {
      ADD_FAILURE() << s.name << ": " << h.error().describe();
      return {};
    }
  }
  std::vector<TextureHandle> textures;
  auto upload = [&](const Image& img) {
    auto t = device.createTexture({img.width, img.height, img.format});
    EXPECT_TRUE(t.ok() && device.upload(*t, img.bytes).ok());
    textures.push_back(t.ok() ? *t : TextureHandle{});
    return textures.back();
  };
  FrameInputs frame{upload(color)};
  frame.depth = upload(encode(scene.depth, Format::RGBA32F));
  frame.normals = upload(encode(scene.normals, Format::RGBA16F));
  auto out = chain.apply(frame);
  Image img;
  if (!out.ok()) {
    ADD_FAILURE() << out.error().describe();
  } else {
    img = Image(color.width, color.height, color.format);
    EXPECT_TRUE(device.download(*out, img.bytes).ok());
  }
  for (TextureHandle t : textures) device.destroyTexture(t);
  return img;
}

}  // namespace postfx::testing
