// float4x4 parameters on every backend: the runtime writes the 64 bytes in the
// layout the SPIR-V declares, so HLSL's mul(m, c) (default column_major and
// row_major) and GLSL's m * c equal the maths m·c for the parameter's
// m[row][col], apart and fused. The matrices are not symmetric: a transposed
// upload fails. Effects: tests/effects/matrix_probe*.
//
// Tolerance: RGBA32F in and out, fp32 dot products of 4 terms of magnitude
// ≤ 40: ≤ 4 · 40 · 2^-24 ≈ 1e-5 per product; 2e-5 for the fused pair
// (two products in a row) and after the gain multiply.
#include <gtest/gtest.h>

#include <array>

#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

using M16 = std::array<double, 16>;

const M16 kA = {1.5, -2, 0.25, 3,  //
                0.5, 1, -1, 0.75,  //
                -3, 0.125, 2, -0.5,  //
                0.2, 0.4, 0.6, 1.1};
const M16 kB = {0, 1, 0, 0.5,  //
                -1, 0, 0.25, 0,  //
                0.5, 0.5, 1, -2,  //
                1, 0, 0, 1};

// c = (x/8 + 0.1, y/4 − 0.3, 0.25·(x mod 3), 1 − 0.1·y): no component is 1 or 0 everywhere.
PixelsD probeInput(uint32_t w, uint32_t h) {
  PixelsD p{w, h, std::vector<double>(size_t(w) * h * 4)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* c = p.at(x, y);
      c[0] = x / 8.0 + 0.1, c[1] = y / 4.0 - 0.3, c[2] = 0.25 * (x % 3), c[3] = 1 - 0.1 * y;
    }
  return p;
}

PixelsD times(const M16& m, const PixelsD& in, double gain = 1.0) {
  PixelsD out = in;
  for (size_t i = 0; i < in.rgba.size(); i += 4)
    for (int r = 0; r < 4; ++r) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += m[size_t(4 * r + k)] * in.rgba[i + size_t(k)];
      out.rgba[i + size_t(r)] = gain * s;
    }
  return out;
}

class MatrixParamTest : public BackendTest {
 protected:
  void expectProduct(const std::vector<EffectStep>& steps, const PixelsD& expected, double tolerance,
                     const std::string& what, bool fuse = false) {
    ChainOptions options;
    options.fuse = fuse;
    options.intermediateFormat = Format::RGBA32F;
    const Image in = encode(probeInput(8, 4), Format::RGBA32F);
    const Image out = runChainWith(device(), testRegistry(), in, steps, options);
    ASSERT_FALSE(out.bytes.empty()) << what;
    const Difference d = compare(out, encode(expected, Format::RGBA32F));
    std::cout << "  " << GetParam() << " " << what << ": max |error| " << d.maxAbs << "\n";
    EXPECT_LE(d.maxAbs, tolerance) << what << ": " << describe(d);
  }
};

TEST_P(MatrixParamTest, HlslMulIsTheMathsProduct) {
  const PixelsD in = probeInput(8, 4);
  expectProduct({{"matrix_probe", {{"m", kA}}}}, times(kA, in), 1e-5, "column_major mul(A, c)");
  expectProduct({{"matrix_probe_row_major", {{"m", kA}, {"gain", 0.5}}}}, times(kA, in, 0.5), 2e-5,
                "row_major 0.5 mul(A, c)");
  expectProduct({{"glsl_matrix_probe", {{"m", kA}}}}, times(kA, in), 1e-5, "GLSL A * c");
  expectProduct({{"matrix_probe", {}}}, in, 0, "default (identity)");
}

TEST_P(MatrixParamTest, FusedMatricesKeepTheirLayout) {
  const PixelsD in = probeInput(8, 4);
  const std::vector<EffectStep> steps = {{"matrix_probe", {{"m", kA}}}, {"matrix_probe", {{"m", kB}}}};
  expectProduct(steps, times(kB, times(kA, in)), 2e-5, "fused B·(A·c)", true);
  expectProduct(steps, times(kB, times(kA, in)), 2e-5, "apart B·(A·c)", false);
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("matrix_probe", {{"m", kA}}).ok());
  ASSERT_TRUE(chain.insert("matrix_probe", {{"m", kB}}).ok());
  auto plan = chain.plan({8, 4, Format::RGBA32F});
  ASSERT_TRUE(plan.ok()) << plan.error().describe();
  EXPECT_EQ(plan->passes.size(), 1u) << "matrix parameters do not keep an effect out of fusion";
  EXPECT_EQ(plan->fusedPasses, 1u);
}

TEST_P(MatrixParamTest, SetParamAndReadBack) {
  Chain chain(device(), testRegistry());
  auto h = chain.insert("matrix_probe");
  ASSERT_TRUE(h.ok());
  auto v = chain.param(*h, "m");
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(std::get<M16>(*v), (M16{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}));
  ASSERT_TRUE(chain.setParam(*h, "m", kB).ok());
  EXPECT_EQ(std::get<M16>(*chain.param(*h, "m")), kB);
  auto wrong = chain.setParam(*h, "m", std::array<double, 4>{1, 2, 3, 4});
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().code, ErrorCode::WrongType);
  M16 big = kB;
  big[6] = 1000;
  EXPECT_EQ(chain.setParam(*h, "m", big).error().code, ErrorCode::OutOfRange);
  EXPECT_EQ(std::get<M16>(*chain.param(*h, "m")), kB) << "a refused write changes nothing";
}

INSTANTIATE_TEST_SUITE_P(Backends, MatrixParamTest, ::testing::ValuesIn(backendNames()), backendParamName);

}  // namespace
}  // namespace postfx::testing
