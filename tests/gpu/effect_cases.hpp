// The effect × parameter cases the reference and cross-backend tests share.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "postfx/image.hpp"
#include "reference/reference_effects.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {

struct EffectCase {
  std::string id;                 // test-name fragment
  std::vector<EffectStep> steps;  // the chain
  std::function<PixelsD(const PixelsD&)> reference;
};

const std::vector<EffectCase>& effectCases();

// Inputs: gradients, noise, a photo-like scene, and (float formats) HDR ramps above 1.
struct InputImage {
  std::string id;
  PixelsD pixels;
};
std::vector<InputImage> inputsFor(Format format);
// The three generated images every effect test uses: gradient 256×64,
// noise 97×61, photo-like 128×96 (HDR highlight 6 for float formats).
std::vector<InputImage> standardImages(Format format);

}  // namespace postfx::testing
