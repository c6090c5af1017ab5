// Writing a value into a pass's cbuffer bytes as the shader's reflection laid it out.
#pragma once

#include <cstdint>
#include <vector>

#include "postfx/effect.hpp"

namespace postfx {

// `c`: the value's components (a float4x4 as m[r][c] at 4·r + c). Nothing
// happens for a slot the pass does not have (offset < 0).
void writeUniform(std::vector<uint8_t>& block, const UniformSlot& slot, const double* c);

}  // namespace postfx
