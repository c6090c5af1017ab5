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

namespace {
ParamDesc matrixParam() {
  ParamDesc d;
  d.name = "m";
  d.type = ParamType::Float4x4;
  d.max[4 * 2 + 3] = 10;  // element [2][3] (row 2, column 3) at most 10
  return d;
}
using M16 = std::array<double, 16>;
}  // namespace

TEST(Params, Float4x4TakesSixteenNumbersRowByRow) {
  M16 m{};
  for (int i = 0; i < 16; ++i) m[size_t(i)] = 0.5 * i;
  auto r = checkParam(matrixParam(), m);
  ASSERT_TRUE(r.ok()) << r.error().describe();
  EXPECT_EQ((*r)[7], 3.5) << "element [1][3]";
  EXPECT_EQ(std::get<M16>(toValue(matrixParam(), *r)), m);
  EXPECT_EQ(componentCount(ParamType::Float4x4), 16);
  EXPECT_EQ(toString(ParamType::Float4x4), "float4x4");
  EXPECT_EQ(toString(ParamValue(M16{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1})),
            "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1");
}

TEST(Params, Float4x4RefusesOtherTypesAndCheckesEveryElement) {
  auto wrong = checkParam(matrixParam(), std::array<double, 4>{1, 0, 0, 0});
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().code, ErrorCode::WrongType);
  std::cout << "  error seen: " << wrong.error().message << "\n";
  EXPECT_NE(wrong.error().message.find("float4x4"), std::string::npos);
  ParamDesc vec4;
  vec4.name = "v";
  vec4.type = ParamType::Float4;
  EXPECT_EQ(checkParam(vec4, M16{}).error().code, ErrorCode::WrongType) << "a float4 takes no matrix";
  M16 big{};
  big[11] = 11;  // [2][3] > 10
  auto range = checkParam(matrixParam(), big);
  ASSERT_FALSE(range.ok());
  std::cout << "  error seen: " << range.error().message << "\n";
  EXPECT_EQ(range.error().code, ErrorCode::OutOfRange);
  EXPECT_NE(range.error().message.find("[2][3]"), std::string::npos);
  M16 nan{};
  nan[0] = std::nan("");
  EXPECT_EQ(checkParam(matrixParam(), nan).error().code, ErrorCode::OutOfRange);
}

TEST(Params, Float4x4TextIsSixteenCommaSeparatedNumbers) {
  auto v = parseParamText(matrixParam(), "1,0,0,0, 0,2,0,0, 0,0,3,0, 4,5,6,1");
  ASSERT_TRUE(v.ok()) << v.error().describe();
  EXPECT_EQ(std::get<M16>(*v)[12], 4.0) << "row 3 comes last";
  EXPECT_EQ(std::get<M16>(*v)[5], 2.0);
  for (const char* bad : {"1,0,0,0", "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0", "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1,0",
                          "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,x"}) {
    auto r = parseParamText(matrixParam(), bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().code, ErrorCode::WrongType);
    std::cout << "  error seen: " << r.error().message << "\n";
  }
  // A float4 given 16 numbers says how many it takes.
  ParamDesc vec4;
  vec4.name = "v";
  vec4.type = ParamType::Float4;
  auto r = parseParamText(vec4, "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("takes 4"), std::string::npos) << r.error().message;
}
