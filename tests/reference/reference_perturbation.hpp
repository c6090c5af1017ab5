// CPU references of the texture-perturbation effects (catalogue §6),
// double precision, from the shaders' headers. The generated maps are the
// library's generators (generators.hpp) with the settings of the effects'
// .pfx files, rounded to fp32 as the rgba32f resources hold them.
#pragma once

#include <array>
#include <string>

#include "postfx/effect.hpp"
#include "postfx/image.hpp"

namespace postfx::reference {

struct HeatShimmerParams {
  double amount = 3.0, frequency = 0.35, speed = 4.0;
  std::string mask = "alpha";  // alpha | none | scene (reads masks .r)
};
PixelsD heatShimmer(const PixelsD& in, const HeatShimmerParams& p, double time, const PixelsD* masks = nullptr);

// A generated resource as the GPU holds it (fp32 texels).
PixelsD generatedMap(const ResourceDesc& resource);
// Bilinear with wrap-around addressing at texel coordinates (centres at +0.5).
void sampleWrapped(const PixelsD& map, double x, double y, double out[4]);

struct FireParams {
  std::string mask = "region";  // region | scene (reads masks .b)
  std::array<double, 4> region = {0.35, 0.45, 0.65, 1.0};
  int height = 40;
  double intensity = 2.0, speed = 30.0, distortion = 0.15, noiseScale = 0.5;
};
PixelsD fire(const PixelsD& in, const FireParams& p, double time, const PixelsD* masks = nullptr);

struct CloudsParams {
  std::string where = "sky";  // sky (reads depth) | everywhere
  double opacity = 1.0, scale = 0.4, warp = 6.0, cover = 0.45;
  std::array<double, 2> wind = {12.0, 2.0};
  std::array<double, 3> zenith = {0.15, 0.35, 0.8}, horizon = {0.75, 0.85, 0.95}, cloud = {1.0, 1.0, 1.0};
};
PixelsD clouds(const PixelsD& in, const CloudsParams& p, double time, const PixelsD* depth = nullptr);

struct PlasmaGlassParams {
  double fovY = 60.0, f0 = 0.04, speed = 1.0, scale = 0.35, warp = 6.0, bend = 0.2;
  std::array<double, 3> colorA = {0.9, 0.1, 0.6}, colorB = {0.1, 0.5, 1.0};
};
PixelsD plasmaGlass(const PixelsD& in, const PixelsD& masks, const PixelsD& normals, const PlasmaGlassParams& p,
                    double time);

}  // namespace postfx::reference
