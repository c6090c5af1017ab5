#include "postfx/generators.hpp"

#include "postfx/color_lut.hpp"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <string>
#include <vector>

namespace postfx {
namespace {

int paramIndex(const EffectDescription& e, const char* name) {
  for (size_t i = 0; i < e.params.size(); ++i)
    if (e.params[i].name == name) return int(i);
  return -1;
}

constexpr const char* kSepiaParams[] = {"i", "q"};

void sepiaLut(const EffectDescription& e, const ResourceDesc&, std::span<const ParamComponents> values,
              std::span<float> rgba) {
  const double i = values[size_t(paramIndex(e, "i"))][0];
  const double q = values[size_t(paramIndex(e, "q"))][0];
  const size_t width = rgba.size() / 4;
  for (size_t k = 0; k < width; ++k) {
    double rgb[3];
    sepiaToneEntry(double(k) / double(width - 1), i, q, rgb);
    rgba[k * 4 + 0] = float(rgb[0]);
    rgba[k * 4 + 1] = float(rgb[1]);
    rgba[k * 4 + 2] = float(rgb[2]);
    rgba[k * 4 + 3] = 1.0f;
  }
}

constexpr const char* kGaussianParams[] = {"sigma", "quality", "sampling"};

// The kernel the gaussian_taps table holds for these values: σ in pixels of
// the pass (after the downsample factor), radius and sampling.
struct GaussianKernel {
  double sigma = 0;
  size_t radius = 0;
  bool linear = false;
};
GaussianKernel gaussianKernel(const EffectDescription& e, std::span<const ParamComponents> values, size_t width) {
  // With an optional "downsample" parameter (enum of factors) the blur runs
  // at 1/factor resolution, so the kernel shrinks by the same factor.
  const int downsample = paramIndex(e, "downsample");
  const double factor =
      downsample < 0 ? 1.0 : std::strtod(e.params[size_t(downsample)].choices[size_t(values[size_t(downsample)][0])].c_str(), nullptr);
  GaussianKernel g;
  g.sigma = values[size_t(paramIndex(e, "sigma"))][0] / factor;
  const double k = values[size_t(paramIndex(e, "quality"))][0] == 0 ? 3.0 : 4.0;
  g.linear = values[size_t(paramIndex(e, "sampling"))][0] != 0;
  // Radius ceil(k·σ); σ below 1e-3 is the identity. A table too narrow for
  // the radius truncates it (the built-in's width fits σ = 64 at 4σ).
  const size_t maxRadius = g.linear ? 2 * (width - 1) : width - 1;
  g.radius = g.sigma < 1e-3 ? 0 : std::min(size_t(std::ceil(k * g.sigma)), maxRadius);
  return g;
}

uint32_t gaussianEntries(const EffectDescription& e, const ResourceDesc& r, std::span<const ParamComponents> values) {
  const GaussianKernel g = gaussianKernel(e, values, r.width);
  return uint32_t(1 + (g.linear ? (g.radius + 1) / 2 : g.radius));
}

// Gaussian tap table (layout in generators.hpp). All arithmetic in double;
// the table is stored as fp32 (the effect declares its resource rgba32f).
void gaussianTaps(const EffectDescription& e, const ResourceDesc&, std::span<const ParamComponents> values,
                  std::span<float> rgba) {
  const size_t width = rgba.size() / 4;
  std::fill(rgba.begin(), rgba.end(), 0.0f);
  const GaussianKernel g = gaussianKernel(e, values, width);
  const double sigma = g.sigma;
  const size_t radius = g.radius;
  const bool linear = g.linear;
  // exp(-i²/2σ²) relative to the centre (g[0] = 1, so the sum never
  // underflows), normalised by the truncated sum.
  std::vector<double> w(radius + 2, 0.0);  // w[radius + 1] = 0 pads the last pair
  double sum = 0.0;
  for (size_t i = 0; i <= radius; ++i) {
    w[i] = std::exp(-double(i * i) / (2.0 * sigma * sigma));
    sum += i == 0 ? w[i] : 2.0 * w[i];
  }
  for (double& v : w) v /= sum;
  // Entries: (weight, offset) per side; entry 0 is the centre.
  std::vector<double> weight{w[0]}, offset{0.0};
  for (size_t i = 1; i <= radius; i += linear ? 2 : 1) {
    if (!linear) {
      weight.push_back(w[i]), offset.push_back(double(i));
    } else {
      // Rákos 2010: taps i and i+1 as one bilinear fetch at their weighted mean.
      // (Tiny σ: both weights underflow to 0; keep the offset finite.)
      const double pair = w[i] + w[i + 1];
      weight.push_back(pair);
      offset.push_back(pair > 0 ? (double(i) * w[i] + double(i + 1) * w[i + 1]) / pair : double(i));
    }
  }
  // Store fp32; the centre absorbs the fp32 rounding of the others, so the
  // stored weights still sum to 1 to within one fp32 rounding of the centre.
  double others = 0.0;
  for (size_t j = 1; j < weight.size(); ++j) others += 2.0 * double(float(weight[j]));
  for (size_t j = 0; j < weight.size(); ++j) {
    rgba[j * 4 + 0] = float(j == 0 ? 1.0 - others : weight[j]);
    rgba[j * 4 + 1] = float(offset[j]);
  }
  rgba[2] = float(weight.size());
}

constexpr const char* kCelParams[] = {"levels"};

// Cel-shading steps (layout in generators.hpp).
void celSteps(const EffectDescription& e, const ResourceDesc&, std::span<const ParamComponents> values,
              std::span<float> rgba) {
  const size_t width = rgba.size() / 4;
  for (size_t k = 0; k < width; ++k) {
    const double q = celStepEntry(k, width, int(values[size_t(paramIndex(e, "levels"))][0]));
    rgba[k * 4 + 0] = rgba[k * 4 + 1] = rgba[k * 4 + 2] = float(q);
    rgba[k * 4 + 3] = 1.0f;
  }
}

void noiseMap(const EffectDescription&, const ResourceDesc& r, std::span<const ParamComponents>, std::span<float> rgba) {
  for (uint32_t y = 0; y < r.height; ++y)
    for (uint32_t x = 0; x < r.width; ++x)
      for (uint32_t c = 0; c < 4; ++c) rgba[(size_t(y) * r.width + x) * 4 + c] = float(periodicNoise(x, y, c, r));
}

void perturbationMap(const EffectDescription&, const ResourceDesc& r, std::span<const ParamComponents>,
                     std::span<float> rgba) {
  for (uint32_t y = 0; y < r.height; ++y)
    for (uint32_t x = 0; x < r.width; ++x)
      for (uint32_t c = 0; c < 4; ++c)
        rgba[(size_t(y) * r.width + x) * 4 + c] = float(2.0 * periodicNoise(x, y, c, r) - 1.0);
}

template <void (*Texel)(uint32_t, uint32_t, uint32_t, uint32_t, double*)>
void texelMap(const EffectDescription&, const ResourceDesc& r, std::span<const ParamComponents>, std::span<float> rgba) {
  for (uint32_t y = 0; y < r.height; ++y)
    for (uint32_t x = 0; x < r.width; ++x) {
      double t[4];
      Texel(x, y, r.width, r.height, t);
      for (int c = 0; c < 4; ++c) rgba[(size_t(y) * r.width + x) * 4 + size_t(c)] = float(t[c]);
    }
}

template <void (*Table)(uint32_t, uint32_t, std::span<float>)>
void tableMap(const EffectDescription&, const ResourceDesc& r, std::span<const ParamComponents>, std::span<float> rgba) {
  Table(r.width, r.height, rgba);
}

// color_lut: file-backed; `generate` is never called for it.
void noTexels(const EffectDescription&, const ResourceDesc&, std::span<const ParamComponents>, std::span<float>) {}

Result<FileTexture> loadLutTexture(const std::string& path) {
  auto lut = loadColorLut(path);
  if (!lut) return lut.error();
  LutTexture t = lutTexture(*lut);
  return FileTexture{t.width, t.height, std::move(t.rgba)};
}

const Generator kGenerators[] = {
    {"sepia_tone", kSepiaParams, sepiaLut},
    {"gaussian_taps", kGaussianParams, gaussianTaps, false, false, gaussianEntries},
    {"cel_steps", kCelParams, celSteps},
    {"noise", {}, noiseMap, true, true},
    {"perturbation", {}, perturbationMap, true, true},
    {"fire_base", {}, texelMap<fireBaseTexel>, true, false},
    {"sphere_env", {}, texelMap<sphereEnvTexel>, true, false},
    {"smaa_area", {}, tableMap<smaaAreaTable>, true, false},
    {"smaa_search", {}, tableMap<smaaSearchTable>, true, false},
    {"color_lut", {}, noTexels, true, false, nullptr, loadLutTexture},
};

}  // namespace

void sepiaToneEntry(double y, double i, double q, double rgb[3]) {
  // Inverse YIQ (catalogue §2a), I and Q replaced by the parameters.
  rgb[0] = std::clamp(y + 0.956 * i + 0.620 * q, 0.0, 1.0);
  rgb[1] = std::clamp(y - 0.272 * i - 0.647 * q, 0.0, 1.0);
  rgb[2] = std::clamp(y - 1.108 * i + 1.705 * q, 0.0, 1.0);
}

double celStepEntry(size_t k, size_t width, int levels) {
  const int n = std::max(levels, 2);
  const double encoded = std::min(std::floor((double(k) + 0.5) / double(width) * n), double(n - 1)) / double(n - 1);
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

const Generator* findGenerator(std::string_view name) {
  for (const auto& g : kGenerators)
    if (name == g.name) return &g;
  return nullptr;
}

}  // namespace postfx
