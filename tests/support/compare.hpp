// Image comparison for tests: the error statistics every test prints.
#pragma once

#include <functional>
#include <string>

#include "postfx/image.hpp"

namespace postfx::testing {

struct Difference {
  double maxAbs = 0.0;        // in shader-view units (decoded values)
  double maxLsb = 0.0;        // 8-bit formats: in codes (LSB); else 0
  double maxUlpHalf = 0.0;    // maxAbs measured in fp16 ulps at the reference's magnitude
  size_t differingPixels = 0; // pixels with any channel byte different
  size_t pixels = 0;
  size_t nonFinite = 0;       // NaN/Inf in `actual` where `expected` is finite
  std::string worst;          // "x,y channel: actual vs expected" of the largest error
};

// Compares two images of the same size and format byte-wise and value-wise.
Difference compare(const Image& actual, const Image& expected);
std::string describe(const Difference& d);

// The largest |a - e| / bound(e) over the values whose expected e is finite
// (a non-finite a counts as infinitely far): <= 1 means every value is within
// its own bound. Images of different size or format give +Inf.
double worstOverBound(const Image& actual, const Image& expected, const std::function<double(double)>& bound);

// fp16 ulp at magnitude |v| (normal range; subnormal ulp below 2^-14).
double halfUlp(double v);

}  // namespace postfx::testing
