#include <gtest/gtest.h>

#include <cmath>

#include "postfx/color.hpp"
#include "postfx/image.hpp"

using namespace postfx;

TEST(Half, RoundTripsEveryFiniteHalf) {
  for (uint32_t h = 0; h < 0x10000; ++h) {
    const uint16_t bits = uint16_t(h);
    if ((bits & 0x7c00) == 0x7c00) continue;  // Inf / NaN
    ASSERT_EQ(floatToHalf(halfToFloat(bits)), bits) << std::hex << h;
  }
}

TEST(Half, RoundsToNearestEvenAndOverflowsToInf) {
  EXPECT_EQ(floatToHalf(1.0f + 1.0f / 2048), 0x3c00);       // tie → even
  EXPECT_EQ(floatToHalf(1.0f + 3.0f / 2048), 0x3c02);       // tie → even
  EXPECT_EQ(floatToHalf(65504.0f), 0x7bff);
  EXPECT_EQ(floatToHalf(65520.0f), 0x7c00);
  EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(std::nanf("")))));
  EXPECT_EQ(halfToFloat(0x0001), std::ldexp(1.0f, -24));
}

TEST(Srgb, TransferFunctionsInvertEachOther) {
  for (int i = 0; i <= 255; ++i) {
    const double c = i / 255.0;
    EXPECT_NEAR(linearToSrgb(srgbToLinear(c)), c, 1e-12);
  }
}

TEST(Image, EncodeDecodeRoundTripsEightBitCodes) {
  for (Format f : {Format::RGBA8_UNORM, Format::RGBA8_SRGB}) {
    Image img(256, 1, f);
    for (size_t i = 0; i < img.bytes.size(); ++i) img.bytes[i] = uint8_t(i / 4);
    EXPECT_EQ(encode(decode(img), f).bytes, img.bytes) << toString(f);
  }
}
