#include "reference/reference_effects.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "reference/reference_color.hpp"

namespace postfx::reference {
namespace {

double encodeSrgb(double l) { return srgbEncode(std::max(l, 0.0)); }

}  // namespace

PixelsD monochrome(const PixelsD& in, const MonochromeParams& p) {
  PixelsD out = in;
  const bool luma = p.weights == "rec601";
  const double w709[3] = {0.2126, 0.7152, 0.0722}, w601[3] = {0.299, 0.587, 0.114};
  const double* w = luma ? w601 : w709;
  for (size_t i = 0; i < in.rgba.size(); i += 4) {
    double c[3];
    for (int k = 0; k < 3; ++k) c[k] = luma ? encodeSrgb(in.rgba[i + k]) : in.rgba[i + k];
    const double y = w[0] * c[0] + w[1] * c[1] + w[2] * c[2];
    for (int k = 0; k < 3; ++k) {
      const double toned = p.tintDark[k] + (p.tintLight[k] - p.tintDark[k]) * y;
      out.rgba[i + k] = luma ? srgbDecode(toned) : toned;
    }
  }
  return out;
}

PixelsD sepia(const PixelsD& in, const SepiaParams& p) {
  PixelsD out = in;
  const bool display = p.domain == "display";
  // The lookup as the library stores it: entries rounded to fp16.
  std::vector<double> lut(size_t(p.lutWidth) * 3);
  for (unsigned k = 0; k < p.lutWidth; ++k) {
    double rgb[3];
    sepiaTone(double(k) / (p.lutWidth - 1), p.i, p.q, rgb);
    for (int c = 0; c < 3; ++c) lut[k * 3 + c] = roundToHalf(double(float(rgb[c])));
  }
  const double offset[3] = {0.956 * p.i + 0.620 * p.q, -0.272 * p.i - 0.647 * p.q, -1.108 * p.i + 1.705 * p.q};
  for (size_t i = 0; i < in.rgba.size(); i += 4) {
    double c[3];
    for (int k = 0; k < 3; ++k) c[k] = display ? encodeSrgb(in.rgba[i + k]) : in.rgba[i + k];
    const double y = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
    double toned[3];
    if (p.method == "yiq") {
      for (int k = 0; k < 3; ++k) toned[k] = std::max(y + offset[k], 0.0);
    } else {
      // Linear filtering at texel coordinate Y * (W - 1), clamped to the ends.
      const double t = std::clamp(y * (p.lutWidth - 1), 0.0, double(p.lutWidth - 1));
      const unsigned i0 = unsigned(std::floor(t));
      const unsigned i1 = std::min(i0 + 1, p.lutWidth - 1);
      const double f = t - i0;
      for (int k = 0; k < 3; ++k) toned[k] = lut[i0 * 3 + k] * (1 - f) + lut[i1 * 3 + k] * f;
    }
    for (int k = 0; k < 3; ++k) out.rgba[i + k] = display ? srgbDecode(toned[k]) : toned[k];
  }
  return out;
}

}  // namespace postfx::reference
