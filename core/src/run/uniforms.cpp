#include "run/uniforms.hpp"

#include <cstring>

namespace postfx {

void writeUniform(std::vector<uint8_t>& block, const UniformSlot& slot, const double* c) {
  if (slot.offset < 0) return;
  uint8_t* dst = block.data() + slot.offset;
  switch (slot.type) {
    case UniformType::Float:
    case UniformType::Float2:
    case UniformType::Float3:
    case UniformType::Float4: {
      const int n = 1 + int(slot.type) - int(UniformType::Float);
      for (int i = 0; i < n; ++i) {
        const float f = float(c[i]);
        std::memcpy(dst + 4 * i, &f, 4);
      }
      break;
    }
    case UniformType::Int:
    case UniformType::Uint:
    case UniformType::Bool: {
      const int32_t v = int32_t(c[0]);
      std::memcpy(dst, &v, 4);
      break;
    }
    case UniformType::Float4x4:  // c: m[r][c] at 4·r + c
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) {
          const float f = float(c[4 * r + k]);
          std::memcpy(dst + (slot.matrixRowsContiguous ? 16 * r + 4 * k : 16 * k + 4 * r), &f, 4);
        }
      break;
    case UniformType::Other: break;
  }
}

}  // namespace postfx
