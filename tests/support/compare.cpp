#include "support/compare.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

namespace postfx::testing {

double halfUlp(double v) {
  const double a = std::fabs(v);
  if (a < std::ldexp(1.0, -14)) return std::ldexp(1.0, -24);
  int e = 0;
  std::frexp(a, &e);  // a = m * 2^e, m in [0.5, 1)
  return std::ldexp(1.0, e - 11);
}

Difference compare(const Image& actual, const Image& expected) {
  Difference d;
  d.pixels = actual.pixelCount();
  if (actual.width != expected.width || actual.height != expected.height || actual.format != expected.format) {
    d.maxAbs = INFINITY;
    d.worst = "size or format mismatch";
    return d;
  }
  const size_t bpp = bytesPerPixel(actual.format);
  for (size_t p = 0; p < d.pixels; ++p)
    if (std::memcmp(actual.bytes.data() + p * bpp, expected.bytes.data() + p * bpp, bpp) != 0) ++d.differingPixels;
  const PixelsD a = decode(actual), e = decode(expected);
  const bool eightBit = !isFloat(actual.format);
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    const double av = a.rgba[i], ev = e.rgba[i];
    if (!std::isfinite(ev)) {
      if (!(std::isnan(ev) ? std::isnan(av) : av == ev)) ++d.nonFinite;
      continue;
    }
    if (!std::isfinite(av)) {
      ++d.nonFinite;
      continue;
    }
    const double err = std::fabs(av - ev);
    double lsb = 0.0;
    if (eightBit) lsb = std::fabs(double(actual.bytes[i]) - double(expected.bytes[i]));
    const double ulp = err / halfUlp(ev);
    if (err > d.maxAbs || lsb > d.maxLsb) {
      std::ostringstream w;
      w << "pixel " << (i / 4) % actual.width << "," << (i / 4) / actual.width << " ch" << i % 4 << ": "
        << av << " vs " << ev;
      d.worst = w.str();
    }
    d.maxAbs = std::max(d.maxAbs, err);
    d.maxLsb = std::max(d.maxLsb, lsb);
    d.maxUlpHalf = std::max(d.maxUlpHalf, ulp);
  }
  return d;
}

double worstOverBound(const Image& actual, const Image& expected, const std::function<double(double)>& bound) {
  if (actual.width != expected.width || actual.height != expected.height || actual.format != expected.format)
    return INFINITY;
  const PixelsD a = decode(actual), e = decode(expected);
  double worst = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    if (!std::isfinite(e.rgba[i])) continue;
    if (!std::isfinite(a.rgba[i])) return INFINITY;
    worst = std::max(worst, std::fabs(a.rgba[i] - e.rgba[i]) / bound(e.rgba[i]));
  }
  return worst;
}

std::string describe(const Difference& d) {
  std::ostringstream out;
  out << "max |err| " << d.maxAbs;
  out << ", max LSB " << d.maxLsb;
  out << ", max fp16 ulp " << d.maxUlpHalf;
  out << ", differing pixels " << d.differingPixels << "/" << d.pixels;
  if (d.nonFinite) out << ", non-finite mismatches " << d.nonFinite;
  if (!d.worst.empty()) out << " (worst: " << d.worst << ")";
  return out.str();
}

}  // namespace postfx::testing
