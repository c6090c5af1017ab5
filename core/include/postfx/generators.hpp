// Textures the library generates for effects (never shipped as images).
// An effect file names a generator in its "resources"; the chain calls it
// when the effect is inserted and again whenever a parameter it reads changes.
#pragma once

#include <span>
#include <string_view>

#include "postfx/effect.hpp"

namespace postfx {

struct Generator {
  const char* name;
  // Parameters the generator reads (by name); all must be declared by the effect.
  std::span<const char* const> params;
  // Fills `rgba` (4 floats per texel, width texels) from the parameter values.
  void (*generate)(const EffectDescription& effect, std::span<const ParamComponents> values,
                   std::span<float> rgba);
};

const Generator* findGenerator(std::string_view name);

// The sepia tone curve of the dependent-read method: entry k holds the YIQ
// sepia colour (display-encoded, clamped to [0,1]) of luma Y = k / (width-1)
// with the effect's I and Q. Exposed for the CPU reference.
void sepiaToneEntry(double y, double i, double q, double rgb[3]);

}  // namespace postfx
