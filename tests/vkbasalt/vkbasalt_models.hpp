// What the comparison with vkBasalt needs besides the project's CPU
// references: the matched parameters of each effect (one table: the postfx
// --effect spec, the vkBasalt.conf keys and the references all come from it),
// the test LUT both sides load, and double-precision models of the variants
// vkBasalt runs where they differ from postfx's (its CAS takes the soft
// minimum and maximum over the 3x3 square, AMD's CAS_BETTER_DIAGONALS form;
// its FXAA reads green as luma).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "postfx/image.hpp"
#include "reference/reference_lut.hpp"

namespace postfx::vkbasalt {

struct EffectMatch {
  std::string name;           // vkBasalt's effect name (also postfx's where postfx has it)
  std::string postfxSpec;     // the postfx --effect argument ("" : postfx has no such effect here)
  std::string vkbasaltKeys;   // the vkBasalt.conf lines besides "effects = NAME" (lutFile added by writeConf)
  std::string shouldMatch;    // "yes" or why not: the two run different variants or algorithms
};

// lut, cas, fxaa, deband, smaa, in the report's order.
const std::vector<EffectMatch>& effectMatches();
const EffectMatch* findEffect(const std::string& name);

// The test LUT: 17^3, a gentle S-curve, a warm shift and 20 % desaturation
// (a 3D table, so channels interact), in display (sRGB-encoded) values.
reference::LutTable testLut();
// testLut() as an Adobe .cube file (red fastest), values with 9 decimals.
std::string testLutCube();

// vkBasalt's CAS on the values it reads (the swapchain image through a UNORM
// view: sRGB-encoded values): soft min/max = (cross + 3x3) / 2, amplitude
// sqrt(clamp(min(mn, 2 - mx) / mx)), weight -amp / lerp(8, 5, sharpness), the
// cross filter normalised, clamped to [0, 1]. Edges clamp.
PixelsD casDiagonals(const PixelsD& in, double sharpness);

// In vkBasalt's convention: `captured` is the untouched frame as it reached
// the screen (RGBA8_SRGB); returns the frame vkBasalt's published variant
// would produce, or nothing where it is not modelled (deband: a different
// algorithm; smaa: no reference here).
std::optional<Image> vkbasaltModel(const std::string& effect, const Image& captured);
// In postfx's convention (linear values, the project's CPU references with
// the matched parameters); nothing where postfx has no such effect.
std::optional<Image> postfxReference(const std::string& effect, const Image& captured);

}  // namespace postfx::vkbasalt
