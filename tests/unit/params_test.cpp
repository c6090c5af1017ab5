#include <gtest/gtest.h>

#include <cmath>

#include "postfx/params.hpp"

using namespace postfx;

namespace {
ParamDesc floatParam() {
  ParamDesc d;
  d.name = "i";
  d.type = ParamType::Float;
  d.min[0] = -0.5;
  d.max[0] = 0.5;
  return d;
}
}  // namespace

TEST(Params, FloatAcceptsNumbersInRange) {
  auto r = checkParam(floatParam(), 0.25);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ((*r)[0], 0.25);
  EXPECT_TRUE(checkParam(floatParam(), int64_t(0)).ok());
}

TEST(Params, WrongTypeIsRefused) {
  auto r = checkParam(floatParam(), std::string("warm"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::WrongType);
  EXPECT_NE(r.error().message.find("'i'"), std::string::npos);
}

TEST(Params, OutOfRangeAndNonFiniteAreRefused) {
  EXPECT_EQ(checkParam(floatParam(), 0.51).error().code, ErrorCode::OutOfRange);
  EXPECT_EQ(checkParam(floatParam(), std::nan("")).error().code, ErrorCode::OutOfRange);
}

TEST(Params, VectorsCheckEveryComponent) {
  ParamDesc d;
  d.name = "tint";
  d.type = ParamType::Float3;
  d.min = {0, 0, 0, 0};
  d.max = {1, 1, 1, 1};
  EXPECT_TRUE(checkParam(d, std::array<double, 3>{0.1, 0.2, 1.0}).ok());
  EXPECT_EQ(checkParam(d, std::array<double, 3>{0.1, 1.2, 1.0}).error().code, ErrorCode::OutOfRange);
  EXPECT_EQ(checkParam(d, std::array<double, 2>{0.1, 0.2}).error().code, ErrorCode::WrongType);
}

TEST(Params, EnumsTakeTheirChoices) {
  ParamDesc d;
  d.name = "method";
  d.type = ParamType::Enum;
  d.choices = {"yiq", "lut"};
  auto r = checkParam(d, std::string("lut"));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ((*r)[0], 1.0);
  EXPECT_EQ(std::get<std::string>(toValue(d, *r)), "lut");
  EXPECT_EQ(checkParam(d, std::string("hsv")).error().code, ErrorCode::OutOfRange);
}

TEST(Params, TextParsing) {
  ParamDesc d;
  d.name = "tint";
  d.type = ParamType::Float3;
  auto v = parseParamText(d, "0.2,1,0.5");
  ASSERT_TRUE(v.ok());
  using V3 = std::array<double, 3>;
  EXPECT_EQ(std::get<V3>(*v)[1], 1.0);
  EXPECT_FALSE(parseParamText(d, "0.2,1").ok());
  EXPECT_FALSE(parseParamText(floatParam(), "abc").ok());
}
