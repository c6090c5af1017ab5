// CPU reference of the `tonemap` built-in (catalogue §8), in double precision,
// written from the definitions, not from the shader. Input and output are
// shader-view linear light.
//
// Per channel c: NaN -> 0; x = clamp(c * 2^exposure, 0, kMaxExposed);
//   reinhard        c / (1 + c)
//   reinhard_white  L = Rec.709 luminance of x, L_d = L (1 + L / white²) / (1 + L),
//                   out = x * L_d / L (0 where L = 0), capped at kMaxOutput
//   aces            saturate(x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14))
//                   (K. Narkowicz's fit of the ACES filmic curve, 2015/16)
//   clamp           saturate(x)
// Alpha passes through, NaN alpha -> 0.
#pragma once

#include <string>

#include "postfx/image.hpp"

namespace postfx::reference {

struct TonemapParams {
  std::string curve = "aces";  // reinhard | reinhard_white | aces | clamp
  double exposure = 0.0;       // stops
  double white = 4.0;          // L_white (reinhard_white)
};

// The documented limits of the non-finite policy.
inline constexpr double kTonemapMaxExposed = 1e9;   // +Inf and huge inputs clamp here before the curve
inline constexpr double kTonemapMaxOutput = 65504;  // reinhard_white's burnt-out highlights stop here

// One channel value through the per-channel curves (not reinhard_white).
double tonemapChannel(double c, const TonemapParams& p);
PixelsD tonemap(const PixelsD& in, const TonemapParams& p);

}  // namespace postfx::reference
