// CPU references of resample.hlsl's passes (see the header).
#include "reference/reference_resample.hpp"

#include <algorithm>

#include "reference/reference_motion_blur.hpp"

namespace postfx::reference {

void resampleBlock(uint32_t x, uint32_t in, uint32_t out, uint32_t& first, uint32_t& last) {
  first = uint32_t((uint64_t(x) * in) / out);
  last = std::max(first + 1, std::min(uint32_t((uint64_t(x + 1) * in) / out), in));
}

uint32_t nominalBlock(uint32_t in, uint32_t out) { return (in + out - 1) / out; }

PixelsD boxDown(const PixelsD& in, uint32_t ow, uint32_t oh, bool areaWeighted) {
  PixelsD out{ow, oh, std::vector<double>(size_t(ow) * oh * 4, 0.0)};
  const double nominal = double(nominalBlock(in.width, ow) * nominalBlock(in.height, oh));
  for (uint32_t y = 0; y < oh; ++y)
    for (uint32_t x = 0; x < ow; ++x) {
      uint32_t x0, x1, y0, y1;
      resampleBlock(x, in.width, ow, x0, x1);
      resampleBlock(y, in.height, oh, y0, y1);
      double* o = out.at(x, y);
      for (uint32_t v = y0; v < y1; ++v)
        for (uint32_t u = x0; u < x1; ++u)
          for (int c = 0; c < 4; ++c) o[c] += in.at(u, v)[c];
      const double area = areaWeighted ? nominal : double((x1 - x0) * (y1 - y0));
      for (int c = 0; c < 4; ++c) o[c] /= area;
    }
  return out;
}

PixelsD bilinearUp(const PixelsD& in, uint32_t ow, uint32_t oh) {
  PixelsD out{ow, oh, std::vector<double>(size_t(ow) * oh * 4, 0.0)};
  for (uint32_t y = 0; y < oh; ++y)
    for (uint32_t x = 0; x < ow; ++x)
      bilinear(in, (x + 0.5) * in.width / ow, (y + 0.5) * in.height / oh, out.at(x, y));
  return out;
}

}  // namespace postfx::reference
