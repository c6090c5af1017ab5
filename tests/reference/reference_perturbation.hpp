// CPU references of the texture-perturbation effects (EFFECTS.md §6),
// double precision, from the shaders' headers.
#pragma once

#include <string>

#include "postfx/image.hpp"

namespace postfx::reference {

struct HeatShimmerParams {
  double amount = 3.0, frequency = 0.35, speed = 4.0;
  std::string mask = "alpha";  // alpha | none
};
PixelsD heatShimmer(const PixelsD& in, const HeatShimmerParams& p, double time);

}  // namespace postfx::reference
