// Declarations of the generated built-in data (definitions live in the build
// folder, written by postfx-shaderc and shaders_src/CMakeLists.txt).
#pragma once

#include <span>
#include <vector>

#include "postfx/registry.hpp"

namespace postfx::builtin {

std::span<const uint32_t> fullscreenVertexShader();
std::span<const uint32_t> positionOnlyVertexShader();
std::span<const uint32_t> changedPixelsCountShader();  // common/changed_pixels.hlsl#count
std::span<const uint32_t> changedPixelsSumShader();    // common/changed_pixels.hlsl#sum
std::vector<BuiltinEffect> catalogue();

}  // namespace postfx::builtin
