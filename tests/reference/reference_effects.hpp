// CPU references: the definitions of the effects, in double precision, in the
// same colour domain as the shaders. Input and output are shader-view values
// (what the shader reads / writes before the target's encoding).
#pragma once

#include <string>

#include "postfx/image.hpp"
#include "postfx/params.hpp"

namespace postfx::reference {

struct MonochromeParams {
  std::string weights = "rec709";  // rec709 (linear) | rec601 (display-encoded)
  double tintDark[3] = {0, 0, 0};
  double tintLight[3] = {1, 1, 1};
};
PixelsD monochrome(const PixelsD& in, const MonochromeParams& p);

struct SepiaParams {
  std::string method = "yiq";     // yiq | lut
  std::string domain = "display"; // display | linear
  double i = 0.2, q = 0.0;
  unsigned lutWidth = 256;        // the built-in's "tone" resource width
};
PixelsD sepia(const PixelsD& in, const SepiaParams& p);

}  // namespace postfx::reference
