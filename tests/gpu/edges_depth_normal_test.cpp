// edges_depth_normal on every backend against the double reference
// (reference_edges.cpp) on a synthetic scene with known geometry: a floor
// plane (1/z affine in screen position), a box face in front of it, a roof
// whose two planes meet in a crease, and sky. Hard cases: planes give no
// edges however tilted; sky pixels are never edges and object pixels next to
// sky always are; the plan asks for depth and normals.
//
// Tolerance (tests/support/tolerances.hpp): binary output, every pixel equal
// except where the reference's tested quantity is within
// kEdgesDepthNormalMargin = 1e-3 of its threshold (fp32 division and the
// rgba16f normals' quantisation, |n|² off 1 by ≤ 1e-3, move them by less), at
// most kEdgesDepthNormalExcusedShare of the pixels; GL vs Vulkan identical
// (resample_cross_backend_test.cpp). Counts are asserted on the GPU's mask.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "reference/reference_edges.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

constexpr double kMargin = tolerance::kEdgesDepthNormalMargin;
constexpr uint32_t kW = 80, kH = 64;

struct Scene {
  PixelsD color, depth, normals;
};

void setNormal(double* n, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  n[0] = x / len, n[1] = y / len, n[2] = z / len, n[3] = 1;
}

// withObjects false: floor and sky only.
Scene syntheticScene(bool withObjects, bool withSky) {
  Scene s{PixelsD{kW, kH, std::vector<double>(kW * kH * 4, 0.0)}, PixelsD{kW, kH, std::vector<double>(kW * kH * 4, 0.0)},
          PixelsD{kW, kH, std::vector<double>(kW * kH * 4, 0.0)}};
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      double* c = s.color.at(x, y);
      c[0] = 0.2 + 0.6 * x / kW, c[1] = 0.5, c[2] = 0.3 + 0.5 * y / kH, c[3] = 1;
      double* z = s.depth.at(x, y);
      double* n = s.normals.at(x, y);
      z[3] = 1;
      // Floor: 1/z = 0.05 + 0.002 y + 0.0007 x (tilted both ways).
      z[0] = 1.0 / (0.05 + 0.002 * y + 0.0007 * x);
      setNormal(n, 0.1, 1, 0.2);
      if (withSky && y < 5) z[0] = std::numeric_limits<double>::infinity();
      if (withObjects && x >= 10 && x < 30 && y >= 12 && y < 32) {  // box face, fronto-parallel at z = 3
        z[0] = 3.0;
        setNormal(n, 0, 0, -1);
      }
      if (withObjects && x >= 40 && x < 70 && y >= 30 && y < 56) {  // roof: two planes meeting at x = 55
        z[0] = 1.0 / (0.3 + 0.01 * std::fabs(double(x) - 55.0));
        setNormal(n, x < 55 ? -1 : 1, 0, -1);
      }
    }
  return s;
}

class DepthNormalEdgesTest : public BackendTest {
 protected:
  Image run(const Scene& s, const ParamOverrides& params) {
    Chain chain(device(), testRegistry());
    EXPECT_TRUE(chain.insert("edges_depth_normal", params).ok());
    const Image color = encode(s.color, Format::RGBA8_UNORM);
    const TextureHandle c = upload(color), d = upload(encode(s.depth, Format::RGBA32F)),
                        n = upload(encode(s.normals, Format::RGBA16F));
    FrameInputs frame{c};
    frame.depth = d;
    frame.normals = n;
    auto out = chain.apply(frame);
    EXPECT_TRUE(out.ok()) << out.error().describe();
    Image img = out.ok() ? download(*out) : Image{};
    for (TextureHandle t : {c, d, n}) device().destroyTexture(t);
    return img;
  }
  // Mask mode vs the reference; returns the GPU's edge count.
  size_t check(const std::string& what, const Scene& s) {
    const Image mask = run(s, {{"output", std::string("mask")}});
    const auto ref = reference::edgesDepthNormal(s.depth, decode(encode(s.normals, Format::RGBA16F)), 0.02, 0.2);
    if (mask.bytes.size() != ref.edge.size() * 4) {
      ADD_FAILURE() << what << ": no output";
      return 0;
    }
    size_t edges = 0, gpuEdges = 0, mismatched = 0, unexplained = 0;
    for (size_t i = 0; i < ref.edge.size(); ++i) {
      const bool e = mask.bytes[i * 4] == 255;
      EXPECT_TRUE(mask.bytes[i * 4] == 0 || e) << what << ": mask value " << int(mask.bytes[i * 4]) << " at " << i;
      edges += ref.edge[i];
      gpuEdges += e;
      if (e != bool(ref.edge[i])) {
        ++mismatched;
        unexplained += ref.margin[i] >= kMargin;
      }
    }
    std::cout << "  " << what << ": " << gpuEdges << " GPU edge px, " << edges << " reference, mismatched "
              << mismatched << " (unexplained " << unexplained << ")\n";
    EXPECT_EQ(unexplained, 0u) << what;
    EXPECT_LE(double(mismatched), tolerance::kEdgesDepthNormalExcusedShare * double(ref.edge.size()))
        << what << ": too many excused pixels";
    return gpuEdges;
  }

};


bool maskAt(const Image& m, uint32_t x, uint32_t y) { return m.bytes[(size_t(y) * m.width + x) * 4] == 255; }

TEST_P(DepthNormalEdgesTest, MatchesReferenceOnASyntheticScene) {
  const Scene s = syntheticScene(true, true);
  EXPECT_GT(check("floor + box + roof + sky", s), 100u);
  const Image mask = run(s, {{"output", std::string("mask")}});
  // The box's silhouette against the floor, the roof's crease, nothing inside the box.
  EXPECT_TRUE(maskAt(mask, 10, 20) || maskAt(mask, 9, 20)) << "box left edge";
  EXPECT_TRUE(maskAt(mask, 55, 40) || maskAt(mask, 54, 40)) << "roof crease";
  EXPECT_FALSE(maskAt(mask, 20, 22)) << "inside the box face";
  EXPECT_FALSE(maskAt(mask, 46, 40)) << "on one roof plane";
}

TEST_P(DepthNormalEdgesTest, PlanesGiveNoEdgesHoweverTilted) {
  const Scene s = syntheticScene(false, false);
  EXPECT_EQ(check("tilted floor only", s), 0u);
  const Image mask = run(s, {{"output", std::string("mask")}});
  size_t n = 0;
  for (size_t i = 0; i < mask.pixelCount(); ++i) n += mask.bytes[i * 4] != 0;
  EXPECT_EQ(n, 0u);
}

TEST_P(DepthNormalEdgesTest, SkyIsNeverAnEdgeAndItsBorderAlwaysIs) {
  const Scene s = syntheticScene(false, true);
  check("floor + sky", s);
  const Image mask = run(s, {{"output", std::string("mask")}});
  for (uint32_t x = 0; x < kW; ++x) {
    for (uint32_t y = 0; y < 5; ++y) EXPECT_FALSE(maskAt(mask, x, y)) << "sky (" << x << ", " << y << ")";
    EXPECT_TRUE(maskAt(mask, x, 5)) << "first floor row under the sky, x " << x;
    EXPECT_FALSE(maskAt(mask, x, 7)) << "floor, x " << x;
  }
}

TEST_P(DepthNormalEdgesTest, OverlayDrawsLinesAndKeepsTheRest) {
  const Scene s = syntheticScene(true, true);
  const Image mask = run(s, {{"output", std::string("mask")}});
  const Image over = run(s, {{"line_color", std::array<double, 3>{1.0, 0.0, 0.0}}});
  const Image color = encode(s.color, Format::RGBA8_UNORM);
  size_t bad = 0;
  for (size_t i = 0; i < mask.pixelCount(); ++i) {
    const uint8_t* o = &over.bytes[i * 4];
    const uint8_t* c = &color.bytes[i * 4];
    if (mask.bytes[i * 4] == 255) bad += !(o[0] == 255 && o[1] == 0 && o[2] == 0 && o[3] == c[3]);
    else bad += !(o[0] == c[0] && o[1] == c[1] && o[2] == c[2] && o[3] == c[3]);
  }
  EXPECT_EQ(bad, 0u) << "edge pixels are line_color, others the input exactly";
}

TEST_P(DepthNormalEdgesTest, ThePlanAsksForDepthAndNormals) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("edges_depth_normal").ok());
  auto plan = chain.plan({16, 8, Format::RGBA8_UNORM});
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->inputs.depth);
  EXPECT_TRUE(plan->inputs.normals);
  EXPECT_FALSE(plan->inputs.velocity);
}

INSTANTIATE_TEST_SUITE_P(Backends, DepthNormalEdgesTest, ::testing::ValuesIn(backendNames()), backendParamName);

}  // namespace
}  // namespace postfx::testing
