// Known values, computed by hand from the documented formulas, for every core
// generator and colour curve whose output a shader reads — and for the
// references' own versions of them (tests/reference/reference_color.hpp), so
// neither side can drift while the other follows it. The hand computations
// are in the comments; 1e-9 is far below any table's fp32/fp16 storage.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "postfx/color.hpp"
#include "postfx/effect.hpp"
#include "postfx/generators.hpp"
#include "reference/reference_color.hpp"

using namespace postfx;

namespace {

// sRGB decode of the display values 1/3 and 2/3: ((v + 0.055) / 1.055)^2.4.
constexpr double kDecodedThird = 0.09084171118340768;     // (0.388333 / 1.055)^2.4
constexpr double kDecodedTwoThirds = 0.4019777798321958;  // (0.721667 / 1.055)^2.4

}  // namespace

// cel_steps, 256 entries, 4 levels: entry k's centre (k + ½)/256 · 4 picks
// level ⌊·⌋ (at most 3), whose display value index/3 is stored decoded.
// k = 63: 63.5/64 = 0.992 → level 0; k = 64: 64.5/64 = 1.008 → level 1; the
// boundaries 127/128 and 191/192 likewise. An off-by-one table fails here.
TEST(GeneratorValues, CelSteps) {
  struct Entry {
    size_t k;
    int levels;
    double value;
  };
  const Entry entries[] = {{0, 4, 0.0},
                           {63, 4, 0.0},
                           {64, 4, kDecodedThird},
                           {127, 4, kDecodedThird},
                           {128, 4, kDecodedTwoThirds},
                           {191, 4, kDecodedTwoThirds},
                           {192, 4, 1.0},
                           {255, 4, 1.0},
                           {127, 2, 0.0},   // 127.5/128 = 0.996 → level 0
                           {128, 2, 1.0},   // 128.5/128 → level 1 = white
                           {200, 1, 1.0},   // levels < 2 count as 2
                           {84, 3, 0.0},    // 84.5/256·3 = 0.990 → level 0
                           {85, 3, 0.21404114048223255}};  // 1.002 → level 1 of 3: display ½, ((0.555)/1.055)^2.4
  for (const Entry& e : entries) {
    const double expected = e.value;
    EXPECT_NEAR(celStepEntry(e.k, 256, e.levels), expected, 1e-9) << "core k " << e.k << " levels " << e.levels;
    EXPECT_NEAR(reference::celStep(e.k, 256, e.levels), expected, 1e-9) << "reference k " << e.k << " levels " << e.levels;
  }
}

// sepia_tone entry of luma Y with (I, Q): inverse YIQ, clamped.
//   Y 0.5, I 0.2, Q 0:     R 0.5 + 0.1912 = 0.6912, G 0.5 − 0.0544 = 0.4456, B 0.5 − 0.2216 = 0.2784
//   Y 0.95, I 0.2, Q 0:    R 1.1412 → 1, G 0.8956, B 0.7284
//   Y 0.1, I −0.1, Q 0.15: R 0.1 − 0.0956 + 0.093 = 0.0974, G 0.1 + 0.0272 − 0.09705 = 0.03015,
//                          B 0.1 + 0.1108 + 0.25575 = 0.46655
//   Y 0.02, I 0.2, Q 0:    B 0.02 − 0.2216 → 0
TEST(GeneratorValues, SepiaTone) {
  struct Entry {
    double y, i, q, rgb[3];
  };
  const Entry entries[] = {{0.5, 0.2, 0.0, {0.6912, 0.4456, 0.2784}},
                           {0.95, 0.2, 0.0, {1.0, 0.8956, 0.7284}},
                           {0.1, -0.1, 0.15, {0.0974, 0.03015, 0.46655}},
                           {0.02, 0.2, 0.0, {0.2112, 0.0, 0.0}}};  // R 0.02 + 0.1912, G 0.02 − 0.0544 → 0
  for (const Entry& e : entries) {
    double core[3], ref[3];
    sepiaToneEntry(e.y, e.i, e.q, core);
    reference::sepiaTone(e.y, e.i, e.q, ref);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(core[c], e.rgb[c], 1e-9) << "core Y " << e.y << " channel " << c;
      EXPECT_NEAR(ref[c], e.rgb[c], 1e-9) << "reference Y " << e.y << " channel " << c;
    }
  }
}

// IEC 61966-2-1 at hand-computed points: the linear segment's end
// 0.04045/12.92 = 0.0031308049535603713, ½ ↔ 0.21404114048223255
// (((0.5 + 0.055)/1.055)^2.4) and 0.5 → 0.7353569830524495 (1.055·0.5^(1/2.4) − 0.055).
TEST(GeneratorValues, SrgbCurve) {
  const double decode[][2] = {{0.0, 0.0}, {0.04045, 0.0031308049535603713}, {0.5, 0.21404114048223255}, {1.0, 1.0},
                              {0.02, 0.02 / 12.92}};
  for (const auto& d : decode) {
    EXPECT_NEAR(srgbToLinear(d[0]), d[1], 1e-12) << "core " << d[0];
    EXPECT_NEAR(reference::srgbDecode(d[0]), d[1], 1e-12) << "reference " << d[0];
  }
  const double encode[][2] = {{0.0, 0.0}, {0.5, 0.7353569830524495}, {1.0, 1.0}, {0.002, 0.02584}};
  for (const auto& e : encode) {
    EXPECT_NEAR(linearToSrgb(e[0]), e[1], 1e-12) << "core " << e[0];
    EXPECT_NEAR(reference::srgbEncode(e[0]), e[1], 1e-12) << "reference " << e[0];
  }
}

// fp16 rounding of the references (reference::roundToHalf) against core's
// binary16 conversion and hand values: 1 + 2^-11 is a tie → 1 (even);
// 1 + 3·2^-11 is a tie → 1 + 2·2^-10 (even); 65504 stays, 65520 overflows.
TEST(GeneratorValues, HalfRounding) {
  EXPECT_EQ(reference::roundToHalf(1.0 + std::ldexp(1.0, -11)), 1.0);
  EXPECT_EQ(reference::roundToHalf(1.0 + 3 * std::ldexp(1.0, -11)), 1.0 + 2 * std::ldexp(1.0, -10));
  EXPECT_EQ(reference::roundToHalf(65504.0), 65504.0);
  EXPECT_TRUE(std::isinf(reference::roundToHalf(65520.0)));
  EXPECT_EQ(reference::roundToHalf(std::ldexp(1.0, -24)), std::ldexp(1.0, -24));  // smallest subnormal
  for (double v : {0.1, 0.2784, 0.46655, 3.14159, 1e-5, 7e-8, 1000.3})
    EXPECT_EQ(reference::roundToHalf(v), double(halfToFloat(floatToHalf(float(v))))) << v;
}

// gaussian_taps at σ = 1, 3σ (radius 3): exp(−i²/2) = 1, 0.60653066, 0.13533528,
// 0.011109 normalised by their sum 1 + 2·0.75297494 = 2.50594987:
// w0 0.39905028, w1 0.24203623, w2 0.05400558, w3 0.00443305. Linear pairs:
// (1, 2) weight 0.29604181 at offset (w1 + 2 w2)/(w1 + w2) = 1.18242552; (3)
// weight w3 at offset 3.
TEST(GeneratorValues, GaussianTaps) {
  const char* blur = R"({
    "name": "b", "description": "d",
    "parameters": {
      "sigma": { "type": "float", "default": 2, "min": 0, "max": 64 },
      "quality": { "type": "enum", "choices": ["3sigma", "4sigma"], "default": "3sigma" },
      "sampling": { "type": "enum", "choices": ["discrete", "linear"], "default": "discrete" }
    },
    "resources": { "taps": { "generator": "gaussian_taps", "width": 16, "format": "rgba32f" } },
    "passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input", "taps"] } ]
  })";
  auto e = parseEffectDescription("fx/b.pfx", blur);
  ASSERT_TRUE(e.ok()) << e.error().describe();
  auto run = [&](int sampling) {
    std::vector<ParamComponents> values = {{1.0}, {0.0}, {double(sampling)}};
    std::vector<float> rgba(16 * 4, -1.0f);
    findGenerator("gaussian_taps")->generate(*e, e->resources[0], values, rgba);
    return rgba;
  };
  const std::vector<float> d = run(0);
  EXPECT_EQ(d[2], 4.0f);  // entry count
  const double w[] = {0.39905027965245493, 0.24203622937611435, 0.0540055826224145, 0.004433048175243746};
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(d[size_t(j) * 4], w[j], 1e-7) << "discrete tap " << j;  // stored as fp32
    EXPECT_EQ(d[size_t(j) * 4 + 1], float(j));
  }
  const std::vector<float> l = run(1);
  EXPECT_EQ(l[2], 3.0f);
  EXPECT_NEAR(l[0], w[0], 1e-7);
  EXPECT_NEAR(l[4], 0.29604181199852886, 1e-7);
  EXPECT_NEAR(l[5], 1.1824255238063563, 1e-6);
  EXPECT_NEAR(l[8], w[3], 1e-7);
  EXPECT_NEAR(l[9], 3.0, 1e-6);
}
