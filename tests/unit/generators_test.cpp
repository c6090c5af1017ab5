// Generated resources without a GPU: the gaussian_taps table's contract
// (generators.hpp) and the optional resource "format" key of effect files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "postfx/effect.hpp"
#include "postfx/generators.hpp"

using namespace postfx;

namespace {

const char* kBlurLike = R"({
  "name": "b", "description": "d",
  "parameters": {
    "sigma": { "type": "float", "default": 2, "min": 0, "max": 64 },
    "quality": { "type": "enum", "choices": ["3sigma", "4sigma"], "default": "3sigma" },
    "sampling": { "type": "enum", "choices": ["discrete", "linear"], "default": "discrete" }
  },
  "resources": { "taps": { "generator": "gaussian_taps", "width": 257, "format": "rgba32f" } },
  "passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input", "taps"] } ]
})";

// Runs the generator; returns the table (4 floats per texel).
std::vector<float> taps(const EffectDescription& e, double sigma, int quality, int sampling) {
  std::vector<ParamComponents> values = {{sigma}, {double(quality)}, {double(sampling)}};
  std::vector<float> rgba(size_t(e.resources[0].width) * 4, -1.0f);
  findGenerator("gaussian_taps")->generate(e, e.resources[0], values, rgba);
  return rgba;
}

}  // namespace

TEST(Generators, ResourceFormatKey) {
  auto r = parseEffectDescription("fx/b.pfx", kBlurLike);
  ASSERT_TRUE(r.ok()) << r.error().describe();
  EXPECT_EQ(r->resources[0].format, Format::RGBA32F);
  std::string bad = kBlurLike;
  bad.replace(bad.find("rgba32f"), 7, "rgba8");
  EXPECT_FALSE(parseEffectDescription("fx/b.pfx", bad).ok()) << "only rgba16f / rgba32f resources";
}

TEST(Generators, GaussianTapsAreNormalisedAndFinite) {
  auto e = parseEffectDescription("fx/b.pfx", kBlurLike);
  ASSERT_TRUE(e.ok());
  for (double sigma : {1e-3, 0.5, 2.0, 5.0, 64.0})
    for (int quality : {0, 1})
      for (int sampling : {0, 1}) {
        const auto t = taps(*e, sigma, quality, sampling);
        const int count = int(t[2]);
        const int radius = int(std::ceil((quality ? 4.0 : 3.0) * sigma));
        EXPECT_EQ(count, sampling ? 1 + (radius + 1) / 2 : radius + 1) << sigma;
        double sum = t[0];
        for (int j = 1; j < count; ++j) {
          EXPECT_TRUE(std::isfinite(t[size_t(j) * 4]) && t[size_t(j) * 4] >= 0) << sigma << " tap " << j;
          sum += 2.0 * t[size_t(j) * 4];
          const double o = t[size_t(j) * 4 + 1];
          EXPECT_TRUE(std::isfinite(o)) << sigma << " tap " << j;
          if (sampling) EXPECT_TRUE(o >= 2 * j - 1 && o <= 2 * j) << "pair offset between its taps";
          else EXPECT_EQ(o, double(j));
        }
        EXPECT_NEAR(sum, 1.0, 1e-7) << sigma << " " << quality << " " << sampling;
        for (size_t i = size_t(count) * 4 + 4; i < t.size(); ++i) EXPECT_EQ(t[i], 0.0f);
      }
}

TEST(Generators, GaussianTapsTinySigmaIsTheIdentity) {
  auto e = parseEffectDescription("fx/b.pfx", kBlurLike);
  ASSERT_TRUE(e.ok());
  for (double sigma : {0.0, 5e-4})
    for (int sampling : {0, 1}) {
      const auto t = taps(*e, sigma, 1, sampling);
      EXPECT_EQ(t[0], 1.0f);
      EXPECT_EQ(t[1], 0.0f);
      EXPECT_EQ(t[2], 1.0f);
      EXPECT_EQ(t[4], 0.0f);
    }
}

// ---- 2D maps (generators.hpp). Known values are computed here from the
// documented definition, independently of the library's code.
namespace {

uint32_t lowbias32(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

double corner(uint32_t i, uint32_t j, uint32_t c, uint32_t o, uint32_t seed) {
  return double(lowbias32(i + lowbias32(j + lowbias32(c + 4 * o + lowbias32(seed)))) >> 8) / 16777216.0;
}

ResourceDesc noiseDesc(uint32_t w, uint32_t h, uint32_t period, uint32_t octaves, uint32_t seed) {
  ResourceDesc r;
  r.generator = "noise", r.width = w, r.height = h, r.period = period, r.octaves = octaves, r.seed = seed;
  return r;
}

std::vector<float> generate(const ResourceDesc& r) {
  std::vector<float> rgba(size_t(r.width) * r.height * 4, -7.0f);
  EffectDescription none;
  findGenerator(r.generator)->generate(none, r, {}, rgba);
  return rgba;
}

const char* kMapEffect = R"({
  "name": "m", "description": "d",
  "resources": { "n": { "generator": "noise", "width": 64, "height": 32, "period": 4, "octaves": 3, "seed": 9 } },
  "passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input", "n"] } ]
})";

}  // namespace

TEST(Generators, NoiseKnownTexels) {
  // 16 x 8 map, period 2, one octave: cells 8 x 4 texels.
  const ResourceDesc r = noiseDesc(16, 8, 2, 1, 5);
  const auto t = generate(r);
  auto texel = [&](uint32_t x, uint32_t y, uint32_t c) { return double(t[(size_t(y) * 16 + x) * 4 + c]); };
  // Texel (0, 0) sits on lattice corner (0, 0); (8, 4) on corner (1, 1).
  for (uint32_t c = 0; c < 4; ++c) {
    EXPECT_EQ(texel(0, 0, c), double(float(corner(0, 0, c, 0, 5))));
    EXPECT_EQ(texel(8, 4, c), double(float(corner(1, 1, c, 0, 5))));
  }
  // Texel (4, 0): fx = 1/2, s = 1/2: the mean of corners (0,0) and (1,0).
  EXPECT_EQ(texel(4, 0, 1), double(float(0.5 * (corner(0, 0, 1, 0, 5) + corner(1, 0, 1, 0, 5)))));
  // Texel (12, 2): fx = fy = 1/2; the right corner wraps to column 0.
  const double mid = 0.25 * (corner(1, 0, 2, 0, 5) + corner(0, 0, 2, 0, 5) + corner(1, 1, 2, 0, 5) + corner(0, 1, 2, 0, 5));
  EXPECT_EQ(texel(12, 2, 2), double(float(mid)));
  // Texel (2, 0): fx = 1/4, s = 1/16·(3 − 1/2) = 5/32.
  const double s = 5.0 / 32.0;
  EXPECT_EQ(texel(2, 0, 0), double(float(corner(0, 0, 0, 0, 5) + (corner(1, 0, 0, 0, 5) - corner(0, 0, 0, 0, 5)) * s)));
  // Two octaves at (0, 0): (v0 + v1/2) / 1.5 with octave 1's own corner.
  const auto t2 = generate(noiseDesc(16, 8, 2, 2, 5));
  EXPECT_EQ(double(t2[3]), double(float((corner(0, 0, 3, 0, 5) + 0.5 * corner(0, 0, 3, 1, 5)) / 1.5)));
}

TEST(Generators, NoiseIsDeterministicSeededAndInRange) {
  const auto a = generate(noiseDesc(64, 32, 4, 3, 9)), b = generate(noiseDesc(64, 32, 4, 3, 9));
  const auto c = generate(noiseDesc(64, 32, 4, 3, 10));
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c) << "the seed changes the map";
  for (float v : a) EXPECT_TRUE(v >= 0.0f && v < 1.0f) << v;
}

// Tileable: column 0 continues from the last column (and row 0 from the last
// row) as smoothly as any two neighbours inside the map do, and the defining
// function at x = W equals column 0 exactly.
TEST(Generators, NoiseTiles) {
  for (const ResourceDesc& r : {noiseDesc(64, 32, 4, 3, 9), noiseDesc(48, 48, 3, 1, 2), noiseDesc(128, 128, 4, 4, 7)}) {
    const auto t = generate(r);
    auto at = [&](uint32_t x, uint32_t y, uint32_t c) { return double(t[(size_t(y) * r.width + x) * 4 + c]); };
    double interior = 0.0, seam = 0.0;
    for (uint32_t c = 0; c < 4; ++c)
      for (uint32_t y = 0; y < r.height; ++y) {
        for (uint32_t x = 0; x + 1 < r.width; ++x) interior = std::max(interior, std::abs(at(x + 1, y, c) - at(x, y, c)));
        seam = std::max(seam, std::abs(at(0, y, c) - at(r.width - 1, y, c)));
        EXPECT_EQ(periodicNoise(r.width, y, c, r), periodicNoise(0, y, c, r));
        EXPECT_EQ(periodicNoise(-1, y, c, r), periodicNoise(r.width - 1, y, c, r));
      }
    for (uint32_t x = 0; x < r.width; ++x) seam = std::max(seam, std::abs(at(x, 0, 1) - at(x, r.height - 1, 1)));
    std::cout << "  " << r.width << "x" << r.height << " period " << r.period << " octaves " << r.octaves
              << ": largest step inside " << interior << ", across the seam " << seam << "\n";
    EXPECT_LE(seam, interior * 1.5 + 1e-6) << "no seam";
  }
}

TEST(Generators, PerturbationIsTwiceNoiseMinusOne) {
  ResourceDesc n = noiseDesc(32, 32, 2, 2, 4), p = n;
  p.generator = "perturbation";
  const auto a = generate(n), b = generate(p);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(b[i], float(2.0 * periodicNoise(int64_t(i / 4 % 32), int64_t(i / 4 / 32), uint32_t(i % 4), n) - 1.0));
}

TEST(Generators, FireBaseKnownTexels) {
  double t[4];
  // Bottom-centre texel of a 4 x 4 map: u = 5/8 (d = 1/4), h = 1/8, w = 1 − 0.9/8 = 0.8875.
  fireBaseTexel(2, 3, 4, 4, t);
  const double q = 0.25 / 0.8875, i = (1 - q * q) * (7.0 / 8.0);
  EXPECT_DOUBLE_EQ(t[3], i);
  EXPECT_DOUBLE_EQ(t[0], 1.0);
  EXPECT_DOUBLE_EQ(t[1], std::clamp(3 * i - 1, 0.0, 1.0));
  EXPECT_DOUBLE_EQ(t[2], std::clamp(3 * i - 2, 0.0, 1.0));
  // A corner texel at the top lies outside the flame: black, I = 0.
  fireBaseTexel(0, 0, 4, 4, t);
  EXPECT_EQ(t[0] + t[1] + t[2] + t[3], 0.0);
}

TEST(Generators, SphereEnvKnownTexels) {
  double t[4], expected[3];
  // The centre of an odd map reflects straight back: R = (0, 0, 1), Ry = 0: the horizon colour.
  sphereEnvTexel(2, 2, 5, 5, t);
  EXPECT_DOUBLE_EQ(t[0], 0.9);
  EXPECT_DOUBLE_EQ(t[2], 0.95);
  EXPECT_EQ(t[3], 1.0);
  // Texel (2, 1) of 5 x 5: sx = 0, sy = 0.4, nz = √0.84: R = (0, 0.8·√0.84, 0.68).
  sphereEnvTexel(2, 1, 5, 5, t);
  const double ry = 0.8 * std::sqrt(0.84);
  EXPECT_DOUBLE_EQ(t[1], 0.9 + (0.4 - 0.9) * ry);
  sphereEnvDirection(0.0, ry, 0.68, expected);
  EXPECT_DOUBLE_EQ(t[2], expected[2]);
  // Straight up (Ry = 1): zenith plus the full light strip.
  sphereEnvDirection(0.0, 1.0, 0.0, expected);
  EXPECT_DOUBLE_EQ(expected[0], 0.2 + 4.0);
}

TEST(Generators, MapResourcesParseAndAreChecked) {
  auto e = parseEffectDescription("fx/m.pfx", kMapEffect);
  ASSERT_TRUE(e.ok()) << e.error().describe();
  EXPECT_EQ(e->resources[0].height, 32u);
  EXPECT_EQ(e->resources[0].period, 4u);
  EXPECT_EQ(e->resources[0].octaves, 3u);
  EXPECT_EQ(e->resources[0].seed, 9u);
  struct Bad {
    const char* from;
    const char* to;
    const char* says;
  };
  const Bad bad[] = {
      {"\"octaves\": 3", "\"octaves\": 5", "must divide the size"},  // 4 · 2^4 = 64 does not divide 32
      {"\"period\": 4", "\"period\": 5", "must divide the size"},
      {"\"height\": 32", "\"height\": 5000", "'height' must be an integer in [1, 4096]"},
      {"\"width\": 64, \"height\": 32", "\"width\": 4096, \"height\": 512", "texels"},
      {"\"octaves\": 3", "\"octaves\": 9", "'octaves' must be an integer in [1, 8]"},
      {"\"seed\": 9", "\"seed\": -1", "'seed' must be an integer"},
      {"\"generator\": \"noise\"", "\"generator\": \"nosie\"", "unknown generator 'nosie'"},
      {"\"generator\": \"noise\"", "\"generator\": \"cel_steps\"", "height' must be 1"},
      {"\"generator\": \"noise\", \"width\": 64, \"height\": 32, \"period\": 4", "\"generator\": \"fire_base\", \"width\": 64, \"height\": 32, \"period\": 4", "takes no 'period'"},
  };
  for (const Bad& b : bad) {
    std::string text = kMapEffect;
    const size_t at = text.find(b.from);
    ASSERT_NE(at, std::string::npos) << b.from;
    text.replace(at, std::string(b.from).size(), b.to);
    auto r = parseEffectDescription("fx/m.pfx", text);
    ASSERT_FALSE(r.ok()) << b.to;
    const std::string message = r.error().describe();
    std::cout << "  " << message << "\n";
    EXPECT_NE(message.find(b.says), std::string::npos) << message;
    EXPECT_NE(message.find("fx/m.pfx:3:"), std::string::npos) << "located at the resource line: " << message;
  }
}
