// The GL DemoBackend (demo/render/gl/) on a headless OSMesa context: a
// hand-built scene (quads and a cube, no glTF) rendered at 96x64 with every
// BufferSet, compared with analytic values computed in double; the
// attachments each BufferSet creates; recreation only on change; chains run on
// the host's textures; the host's GL state survives postfx. Any KHR_debug
// error fails the test.
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "postfx/chain.hpp"
#include "postfx/color.hpp"
#include "postfx/gl/gl_device.hpp"
#include "postfx/support/osmesa_context.hpp"
#include "render/demo_backend.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::demo {
// The Vulkan backend is another helper's; until it is linked in, this weak
// stand-in satisfies createBackend()'s reference (a real definition wins).
__attribute__((weak)) Result<std::unique_ptr<DemoBackend>> createVulkanBackend(const BackendOptions&) {
  return makeError(ErrorCode::Unsupported, "test stand-in: no Vulkan demo backend linked");
}
}  // namespace postfx::demo

namespace postfx::demo {
namespace {

constexpr uint32_t kW = 96, kH = 64;
constexpr double kTanHalfFov = 1.0;  // 90 degrees vertical
constexpr double kAspect = double(kW) / kH;

// Meshes of the test scene.
enum Mesh : uint32_t { kQuad, kReversedQuad, kCube, kBackFacingQuad, kWall, kMeshCount };
// Materials.
enum Material : uint32_t { kQuadMaterial, kWallMaterial, kDoubleSidedMaterial };

const glm::vec4 kAlbedo{0.8f, 0.6f, 0.4f, 1.0f};
const glm::vec3 kEmissive{0.1f, 0.2f, 0.05f};
const glm::vec4 kMasks{0.25f, 0.5f, 0.75f, 0.0f};

SceneVertex vertex(glm::vec3 p, glm::vec3 n) { return {p, p, n, glm::vec2(p.x * 0.5f + 0.5f, 0.5f - p.y * 0.5f)}; }

// A 2x2 quad at z = 0 facing +z; counter-clockwise seen from +z (glTF front)
// unless `reversed`.
RenderMesh quad(uint32_t material, bool reversed, glm::vec3 normal) {
  RenderMesh m;
  m.vertices = {vertex({-1, -1, 0}, normal), vertex({1, -1, 0}, normal), vertex({1, 1, 0}, normal),
                vertex({-1, 1, 0}, normal)};
  m.indices = reversed ? std::vector<uint32_t>{0, 2, 1, 0, 3, 2} : std::vector<uint32_t>{0, 1, 2, 0, 2, 3};
  m.material = material;
  return m;
}

// A unit cube (half size 0.5) with outward counter-clockwise faces.
RenderMesh cube(uint32_t material) {
  RenderMesh m;
  m.material = material;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a) {
    for (float sign : {1.0f, -1.0f}) {
      const glm::vec3 n = axes[a] * sign;
      const glm::vec3 u = axes[(a + 1) % 3] * sign;  // u x v = n keeps the face counter-clockwise from outside
      const glm::vec3 v = axes[(a + 2) % 3];
      const auto base = static_cast<uint32_t>(m.vertices.size());
      for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        m.vertices.push_back(vertex(0.5f * (n + c.x * u + c.y * v), n));
      }
      for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
  }
  return m;
}

RenderScene testScene() {
  RenderScene s;
  RenderMaterial q;
  q.baseColor = kAlbedo;
  q.emissive = kEmissive;
  q.masks = kMasks;
  RenderMaterial wall;
  wall.baseColor = glm::vec4(0.2f, 0.3f, 0.4f, 1.0f);
  RenderMaterial twoSided;
  twoSided.doubleSided = true;
  s.materials = {q, wall, twoSided};
  s.meshes.resize(kMeshCount);
  s.meshes[kQuad] = quad(kQuadMaterial, false, {0, 0, 1});
  s.meshes[kReversedQuad] = quad(kQuadMaterial, true, {0, 0, 1});
  s.meshes[kCube] = cube(kQuadMaterial);
  // Its front faces away from the camera: seen from behind, drawn only because doubleSided.
  s.meshes[kBackFacingQuad] = quad(kDoubleSidedMaterial, true, {0, 0, -1});
  s.meshes[kWall] = quad(kWallMaterial, false, {0, 0, 1});
  return s;
}

glm::mat4 projection() {
  glm::mat4 p = glm::perspectiveRH_ZO(glm::radians(90.0f), float(kAspect), 0.1f, 100.0f);
  p[1][1] *= -1.0f;  // Vulkan clip: NDC y = -1 is memory row 0
  return p;
}

// Layout (pixels): centre quad at z=-3 over x 37..59, y 21..43; the culled
// reversed quad around x 16 (5..27); the double-sided back-facing quad around
// x 80 (69..91); the cube at (0, 2, -4) around (48, 16); a wall at z=-10 over
// x 16..80 drawn last (the depth test must keep it behind).
FrameDesc testFrame() {
  FrameDesc f;
  f.proj = projection();
  f.prevViewProj = f.proj * f.view;
  f.znear = 0.1f;
  f.zfar = 100.0f;
  f.lightDirView = glm::normalize(glm::vec3(0.3f, 0.4f, 1.0f));
  f.lightColor = glm::vec3(1.0f, 0.9f, 0.8f);
  auto at = [](glm::vec3 t) { return glm::translate(glm::mat4(1.0f), t); };
  f.draws = {{kQuad, at({0, 0, -3}), at({0, 0, -3})},
             {kReversedQuad, at({-3, 0, -3}), at({-3, 0, -3})},
             {kBackFacingQuad, at({3, 0, -3}), at({3, 0, -3})},
             {kCube, at({0, 2, -4}), at({0, 2, -4})},
             {kWall, glm::scale(at({0, 0, -10}), {10, 10, 1}), glm::scale(at({0, 0, -10}), {10, 10, 1})}};
  f.dynamicVertices.resize(kMeshCount);
  return f;
}

// The centre quad's shading at pixel (x, y) evaluated in double (scene.hlsl's Lit branch).
glm::dvec4 expectedQuadColor(const FrameDesc& f, uint32_t x, uint32_t y) {
  const double ndcX = (x + 0.5) / kW * 2.0 - 1.0, ndcY = (y + 0.5) / kH * 2.0 - 1.0;
  const double d = 3.0;
  const glm::dvec3 viewPos(ndcX * d * kTanHalfFov * kAspect, -ndcY * d * kTanHalfFov, -d);
  const glm::dvec3 n(0, 0, 1);
  const glm::dvec3 v = glm::normalize(-viewPos);
  const glm::dvec3 l = glm::dvec3(f.lightDirView);
  const glm::dvec3 h = glm::normalize(l + v);
  const double ndl = std::clamp(glm::dot(n, l), 0.0, 1.0), ndh = std::clamp(glm::dot(n, h), 0.0, 1.0);
  const glm::dvec3 lc(f.lightColor);
  const double spec = std::pow(ndh, double(f.shading.specularPower));
  const glm::dvec3 rgb = glm::dvec3(kAlbedo) * (double(f.shading.ambient) + ndl * lc) +
                         double(f.shading.specularStrength) * spec * lc + glm::dvec3(kEmissive);
  return {rgb, std::clamp(double(std::max({kEmissive.x, kEmissive.y, kEmissive.z})), 0.0, 1.0)};
}


// The host-side GL queries the tests make (the backend's context is current).
struct StateGl {
  PFNGLGETINTEGERVPROC GetIntegerv = nullptr;
  PFNGLISENABLEDPROC IsEnabled = nullptr;
  PFNGLGETBOOLEANVPROC GetBooleanv = nullptr;
  void load() {
    auto get = support::OsmesaContext::procAddress();
    GetIntegerv = reinterpret_cast<PFNGLGETINTEGERVPROC>(get("glGetIntegerv"));
    IsEnabled = reinterpret_cast<PFNGLISENABLEDPROC>(get("glIsEnabled"));
    GetBooleanv = reinterpret_cast<PFNGLGETBOOLEANVPROC>(get("glGetBooleanv"));
  }
  GLint integer(GLenum e) const {
    GLint v = -1;
    GetIntegerv(e, &v);
    return v;
  }
};

std::vector<BufferSet> allBufferSets() {
  std::vector<BufferSet> sets;
  for (unsigned i = 0; i < 16; ++i) sets.push_back({(i & 1) != 0, (i & 2) != 0, (i & 4) != 0, (i & 8) != 0});
  return sets;
}

std::string describeSet(const BufferSet& s) {
  std::string out = "{";
  for (auto [on, name] : {std::pair{s.depth, "depth"}, {s.normals, "normals"}, {s.velocity, "velocity"},
                          {s.masks, "masks"}}) {
    if (on) out += std::string(out.size() > 1 ? "," : "") + name;
  }
  return out + "}";
}

class GlHostTest : public ::testing::Test {
 protected:
  void SetUp() override {
    BackendOptions options;
    options.backend = "gl";
    options.validation = true;
    auto created = createBackend(options);
    ASSERT_TRUE(created.ok()) << created.error().describe();
    backend_ = std::move(*created);
    ASSERT_TRUE(backend_->setScene(testScene()).ok());
    chain_ = std::make_unique<Chain>(backend_->device(), testing::testRegistry());
  }
  void TearDown() override {
    if (backend_) {
      for (const auto& m : backend_->debugMessages()) ADD_FAILURE() << "KHR_debug: " << m;
    }
    chain_.reset();
    backend_.reset();
  }

  FrameResult render(const FrameDesc& f, const BufferSet& set) {
    auto r = backend_->frame(f, set, kW, kH, *chain_, 0.5, 1.0 / 60.0);
    EXPECT_TRUE(r.ok()) << r.error().describe();
    return r.ok() ? *r : FrameResult{};
  }
  std::vector<float> read(SceneBuffer b) {
    std::vector<float> v;
    auto s = backend_->readBuffer(b, v);
    EXPECT_TRUE(s.ok()) << toString(b) << ": " << s.error().describe();
    return v;
  }
  static const float* px(const std::vector<float>& v, uint32_t x, uint32_t y) { return &v[(size_t(y) * kW + x) * 4]; }

  std::unique_ptr<DemoBackend> backend_;
  std::unique_ptr<Chain> chain_;
};

// Pixels checked: (48,32) and (42,26) inside the centre quad, (86,32) on the
// double-sided back-facing quad, (10,32) where the reversed single-sided quad
// is culled (sky), (48,16) the cube's near face, (30,50) the wall, (0,0) sky.
TEST_F(GlHostTest, everyBufferSetRendersAnalyticValues) {
  const FrameDesc f = testFrame();
  double worstColor = 0, worstDepth = 0, worstNormal = 0;
  for (const BufferSet& set : allBufferSets()) {
    SCOPED_TRACE(describeSet(set));
    render(f, set);
    // Colour: fp16 storage, which llvmpipe rounds toward zero (measured:
    // 1.03905 -> 1.03809), so up to one fp16 step, 2^-10 relative; plus the
    // float shading (normalize, pow^32: ~1e-5 relative) -> 1.2e-3 relative.
    const std::vector<float> color = read(SceneBuffer::Color);
    for (auto [x, y] : {std::pair{48u, 32u}, {42u, 26u}}) {
      const glm::dvec4 e = expectedQuadColor(f, x, y);
      for (int c = 0; c < 4; ++c) {
        const double err = std::abs(px(color, x, y)[c] - e[c]);
        worstColor = std::max(worstColor, err / std::max(1.0, std::abs(e[c])));
        EXPECT_LE(err, 1.2e-3 * std::max(1.0, std::abs(e[c]))) << "colour (" << x << "," << y << ")[" << c << "]";
      }
    }
    // Sky: the clear converts float -> fp16 in the driver (llvmpipe truncates:
    // 0.35 -> 0.349854, not the nearest 0.350098): within one fp16 step.
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(px(color, 0, 0)[c], f.sky[c], std::ldexp(std::abs(f.sky[c]), -10)) << "sky colour [" << c << "]";
      EXPECT_EQ(px(color, 10, 32)[c], px(color, 0, 0)[c]) << "culled reversed quad [" << c << "]";
    }
    if (set.depth) {
      const std::vector<float> depth = read(SceneBuffer::Depth);
      // RGBA32F, linear depth interpolated across a plane: 1e-5 relative.
      for (auto [x, y, d] : {std::tuple{48u, 32u, 3.0}, {42u, 26u, 3.0}, {86u, 32u, 3.0}, {48u, 16u, 3.5},
                             {30u, 50u, 10.0}}) {
        const double rel = std::abs(px(depth, x, y)[0] - d) / d;
        worstDepth = std::max(worstDepth, rel);
        EXPECT_LE(rel, 1e-5) << "depth (" << x << "," << y << ") = " << px(depth, x, y)[0] << ", expected " << d;
        EXPECT_EQ(px(depth, x, y)[3], 1.0f);
      }
      EXPECT_EQ(px(depth, 0, 0)[0], 0.0f) << "sky depth";
      EXPECT_EQ(px(depth, 10, 32)[0], 0.0f) << "culled quad depth";
    }
    if (set.normals) {
      const std::vector<float> normals = read(SceneBuffer::Normals);
      // Flat normals: exact up to fp16 rounding of a unit vector (2^-11).
      for (auto [x, y] : {std::pair{48u, 32u}, {86u, 32u}, {48u, 16u}, {30u, 50u}}) {
        const float* n = px(normals, x, y);
        const double err = std::max({std::abs(n[0]), std::abs(n[1]), std::abs(n[2] - 1.0f), std::abs(n[3])});
        worstNormal = std::max(worstNormal, err);
        EXPECT_LE(err, 1e-3) << "normal (" << x << "," << y << ") = " << n[0] << "," << n[1] << "," << n[2];
      }
      EXPECT_EQ(px(normals, 0, 0)[2], 0.0f) << "sky normal";
    }
    if (set.velocity) {
      const std::vector<float> velocity = read(SceneBuffer::Velocity);
      // Identical current and previous matrices: the same float computation twice.
      for (auto [x, y] : {std::pair{48u, 32u}, {86u, 32u}, {48u, 16u}, {30u, 50u}}) {
        EXPECT_EQ(px(velocity, x, y)[0], 0.0f);
        EXPECT_EQ(px(velocity, x, y)[1], 0.0f);
        EXPECT_EQ(px(velocity, x, y)[2], 1.0f) << "drawn marker";
      }
      EXPECT_EQ(px(velocity, 0, 0)[2], 0.0f) << "sky marker";
    }
    if (set.masks) {
      const std::vector<float> masks = read(SceneBuffer::Masks);
      for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(px(masks, 48, 32)[c], std::round(kMasks[c] * 255.0f) / 255.0f) << "masks [" << c << "]";
        EXPECT_EQ(px(masks, 30, 50)[c], 0.0f) << "wall masks [" << c << "]";
      }
    }
    for (SceneBuffer b : {SceneBuffer::Depth, SceneBuffer::Normals, SceneBuffer::Velocity, SceneBuffer::Masks}) {
      const bool has = b == SceneBuffer::Depth ? set.depth : b == SceneBuffer::Normals ? set.normals
                       : b == SceneBuffer::Velocity                                     ? set.velocity
                                                                                        : set.masks;
      if (has) continue;
      std::vector<float> unused;
      auto refused = backend_->readBuffer(b, unused);
      ASSERT_FALSE(refused.ok()) << toString(b) << " read although not rendered";
      EXPECT_EQ(refused.error().code, ErrorCode::InvalidArgument);
    }
  }
  std::cout << "  worst colour error (relative) " << worstColor << ", depth " << worstDepth << ", normal "
            << worstNormal << "\n";
}

TEST_F(GlHostTest, velocityOfATranslatedPreviousModel) {
  FrameDesc f = testFrame();
  f.draws[0].prevModel = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, 0.05f, -3.0f));
  render(f, {false, false, true, false});
  const std::vector<float> velocity = read(SceneBuffer::Velocity);
  // The point now at a pixel was 0.1 right and 0.05 up at the same depth 3:
  // NDC shift (0.1 P00, 0.05 P11) / 3 with P00 = 1/(tan * aspect), P11 = -1/tan,
  // velocity = (now - prev) * 0.5 * size (x right, y down).
  const double vx = -(0.1 / (kTanHalfFov * kAspect) / 3.0) * 0.5 * kW;
  const double vy = (0.05 / kTanHalfFov / 3.0) * 0.5 * kH;
  double worst = 0;
  for (auto [x, y] : {std::pair{48u, 32u}, {42u, 26u}, {55u, 40u}}) {
    const float* v = px(velocity, x, y);
    worst = std::max({worst, std::abs(v[0] - vx), std::abs(v[1] - vy)});
    // fp16 of ~1 px, rounded toward zero: one step 2^-10, plus the float
    // division by w (~1e-6 px) -> 2e-3 px.
    EXPECT_NEAR(v[0], vx, 2e-3) << "(" << x << "," << y << ")";
    EXPECT_NEAR(v[1], vy, 2e-3) << "(" << x << "," << y << ")";
    EXPECT_EQ(v[2], 1.0f);
  }
  std::cout << "  velocity expected (" << vx << ", " << vy << ") px, worst error " << worst << "\n";
  EXPECT_EQ(px(velocity, 86, 32)[0], 0.0f) << "a static neighbour moved";
}

TEST_F(GlHostTest, attachmentsFollowTheBufferSet) {
  struct Case {
    BufferSet set;
    std::vector<std::string> names;
  };
  const std::vector<Case> cases = {
      {{}, {"color", "zbuffer"}},
      {{true, false, false, false}, {"color", "depth", "zbuffer"}},
      {{false, false, true, false}, {"color", "velocity", "zbuffer"}},
      {{true, true, false, false}, {"color", "depth", "normals", "zbuffer"}},
      {{true, true, true, true}, {"color", "depth", "normals", "velocity", "masks", "zbuffer"}},
      {{false, true, false, true}, {"color", "normals", "masks", "zbuffer"}},
  };
  const FrameDesc f = testFrame();
  for (const Case& c : cases) {
    SCOPED_TRACE(describeSet(c.set));
    const uint32_t before = backend_->stats().attachmentsCreated;
    render(f, c.set);
    const RenderStats& s = backend_->stats();
    EXPECT_EQ(s.attachments, c.names);
    EXPECT_EQ(s.attachmentsLive, c.names.size());
    EXPECT_EQ(s.attachmentsCreated - before, c.names.size()) << "changing the set recreates";
    EXPECT_EQ(s.scenePasses, 1u);
    EXPECT_EQ(s.drawCalls, f.draws.size());
    render(f, c.set);
    EXPECT_EQ(backend_->stats().attachmentsCreated - before, c.names.size()) << "repeating the set recreated";
  }
  // A new size recreates too.
  const uint32_t before = backend_->stats().attachmentsCreated;
  ASSERT_TRUE(backend_->frame(f, {}, 40, 30, *chain_, 0, 0).ok());
  EXPECT_EQ(backend_->stats().attachmentsCreated - before, 2u);
}

TEST_F(GlHostTest, emptyChainAndSepiaRunOnTheHostTextures) {
  const FrameDesc f = testFrame();
  const FrameResult plain = render(f, {});
  EXPECT_EQ(plain.outputFormat, Format::RGBA16F) << "an empty chain returns the colour import";
  std::vector<uint8_t> plainRgba;
  ASSERT_TRUE(backend_->readOutput(plain, plainRgba).ok());
  ASSERT_EQ(plainRgba.size(), size_t(kW) * kH * 4);
  // Sky: the stored fp16 colour, clamped and sRGB-encoded exactly.
  std::vector<float> color;
  ASSERT_TRUE(backend_->readBuffer(SceneBuffer::Color, color).ok());
  for (int c = 0; c < 4; ++c) {
    const double v = std::clamp(double(color[c]), 0.0, 1.0);
    EXPECT_EQ(plainRgba[c], uint8_t(std::lround((c == 3 ? v : linearToSrgb(v)) * 255.0))) << "sky [" << c << "]";
  }
  const glm::dvec4 e = expectedQuadColor(f, 48, 32);
  const size_t centre = (size_t(32) * kW + 48) * 4;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(plainRgba[centre + c], linearToSrgb(std::min(1.0, e[c])) * 255.0, 1.0) << "quad [" << c << "]";
  }

  ASSERT_TRUE(chain_->insert("sepia").ok());
  const FrameResult sepia = render(f, {});
  std::vector<uint8_t> sepiaRgba;
  ASSERT_TRUE(backend_->readOutput(sepia, sepiaRgba).ok());
  EXPECT_FALSE(sepia.output == plain.output) << "sepia returned the input";
  EXPECT_NE(sepiaRgba, plainRgba) << "sepia changed nothing";
  // Sepia makes the blue sky warm: red >= blue.
  EXPECT_GE(sepiaRgba[0], sepiaRgba[2]);
}

TEST_F(GlHostTest, hostStateSurvivesTheChain) {
  ASSERT_TRUE(chain_->insert("sepia").ok());
  StateGl gl;
  gl.load();
  ASSERT_NE(gl.GetIntegerv, nullptr);
  render(testFrame(), {true, true, false, false});
  // What the scene pass set (and frame() left set) after postfx drew.
  EXPECT_EQ(gl.integer(GL_CLIP_ORIGIN), GL_LOWER_LEFT);
  EXPECT_EQ(gl.integer(GL_CLIP_DEPTH_MODE), GL_ZERO_TO_ONE);
  EXPECT_TRUE(gl.IsEnabled(GL_DEPTH_TEST));
  EXPECT_EQ(gl.integer(GL_DEPTH_FUNC), GL_LESS);
  GLboolean depthWrites = GL_FALSE;
  gl.GetBooleanv(GL_DEPTH_WRITEMASK, &depthWrites);
  EXPECT_TRUE(depthWrites);
  EXPECT_EQ(gl.integer(GL_FRONT_FACE), GL_CW);
  EXPECT_EQ(gl.integer(GL_CULL_FACE_MODE), GL_BACK);
  EXPECT_TRUE(gl.IsEnabled(GL_CULL_FACE)) << "the last draw (the wall) is single-sided";
  EXPECT_FALSE(gl.IsEnabled(GL_BLEND));
  EXPECT_FALSE(gl.IsEnabled(GL_FRAMEBUFFER_SRGB));
  EXPECT_FALSE(gl.IsEnabled(GL_SCISSOR_TEST));
  EXPECT_EQ(gl.integer(GL_DRAW_FRAMEBUFFER_BINDING), 0);
  EXPECT_EQ(gl.integer(GL_UNIFORM_BUFFER_BINDING) != 0, true) << "the ring stays bound";
}

TEST_F(GlHostTest, dynamicMeshesAreRewrittenEachFrame) {
  RenderScene scene = testScene();
  scene.meshes[kQuad].dynamic = true;
  ASSERT_TRUE(backend_->setScene(scene).ok());
  FrameDesc f = testFrame();
  // This frame the quad is 0.5 nearer (z +0.5) and was at rest last frame.
  f.dynamicVertices[kQuad] = scene.meshes[kQuad].vertices;
  for (SceneVertex& v : f.dynamicVertices[kQuad]) v.position.z += 0.5f;
  render(f, {true, false, true, false});
  EXPECT_NEAR(read(SceneBuffer::Depth)[(size_t(32) * kW + 48) * 4], 2.5, 2.5e-5);
  // Back in place: the rewrite happens every frame.
  f.dynamicVertices[kQuad] = scene.meshes[kQuad].vertices;
  render(f, {true, false, true, false});
  EXPECT_NEAR(read(SceneBuffer::Depth)[(size_t(32) * kW + 48) * 4], 3.0, 3e-5);
  const uint32_t created = backend_->stats().attachmentsCreated;
  render(f, {true, false, true, false});
  EXPECT_EQ(backend_->stats().attachmentsCreated, created);

  f.dynamicVertices[kQuad].pop_back();
  auto bad = backend_->frame(f, {}, kW, kH, *chain_, 0, 0);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("dynamic mesh 0"), std::string::npos) << bad.error().message;
}

TEST_F(GlHostTest, badScenesAndFramesAreRefusedClearly) {
  RenderScene scene = testScene();
  scene.meshes[kCube].indices[5] = 999;
  auto s = backend_->setScene(scene);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("mesh 2: index 5 is 999"), std::string::npos) << s.error().message;
  scene = testScene();
  scene.materials[0].baseTexture = 3;
  s = backend_->setScene(scene);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("baseTexture 3"), std::string::npos) << s.error().message;

  FrameDesc f = testFrame();
  f.draws[1].mesh = 17;
  auto r = backend_->frame(f, {}, kW, kH, *chain_, 0, 0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("draw 1 uses mesh 17"), std::string::npos) << r.error().message;
  r = backend_->frame(testFrame(), {}, 0, kH, *chain_, 0, 0);
  ASSERT_FALSE(r.ok());
  // The previous scene is still there after the refused setScene calls.
  render(testFrame(), {true, false, false, false});
  EXPECT_NEAR(read(SceneBuffer::Depth)[(size_t(32) * kW + 48) * 4], 3.0, 3e-5);
}


// Windowed: the chain's output blitted to a GLFW window, flipped so the
// image's top row is the window's top row. Needs an X display (run under
// xvfb-run); skipped without one.
TEST(GlHostWindowed, presentFlipsTheOutputOntoTheWindow) {
  if (glfwInit() != GLFW_TRUE) GTEST_SKIP() << "no display for GLFW (run under xvfb-run)";
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  // Single-buffered: the blit lands in the front buffer, which stays
  // readable (a swapped-out back buffer is undefined, and Xvfb's front
  // buffer of a double-buffered window reads back empty).
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(int(kW), int(kH), "gl_host_test", nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    GTEST_SKIP() << "no GL 4.5 core GLFW window on this display";
  }
  {
    BackendOptions options;
    options.backend = "gl";
    options.validation = true;
    options.window = window;
    auto created = createBackend(options);
    ASSERT_TRUE(created.ok()) << created.error().describe();
    DemoBackend& backend = **created;
    EXPECT_TRUE(backend.windowed());
    ASSERT_TRUE(backend.setScene(testScene()).ok());
    Chain chain(backend.device(), testing::testRegistry());
    auto r = backend.frame(testFrame(), {}, kW, kH, chain, 0, 0);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    std::vector<uint8_t> expected;
    ASSERT_TRUE(backend.readOutput(*r, expected).ok());

    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(window, &fbw, &fbh);
    ASSERT_EQ(fbw, int(kW));
    ASSERT_EQ(fbh, int(kH));
    auto readBuffer = reinterpret_cast<PFNGLREADBUFFERPROC>(glfwGetProcAddress("glReadBuffer"));
    auto readPixels = reinterpret_cast<PFNGLREADPIXELSPROC>(glfwGetProcAddress("glReadPixels"));
    auto attachment = reinterpret_cast<PFNGLGETFRAMEBUFFERATTACHMENTPARAMETERIVPROC>(
        glfwGetProcAddress("glGetFramebufferAttachmentParameteriv"));
    auto bindFramebuffer = reinterpret_cast<PFNGLBINDFRAMEBUFFERPROC>(glfwGetProcAddress("glBindFramebuffer"));
    bindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    GLint encoding = 0;
    attachment(GL_READ_FRAMEBUFFER, GL_FRONT_LEFT, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, &encoding);
    readBuffer(GL_FRONT);
    std::vector<uint8_t> window8(size_t(kW) * kH * 4);
    readPixels(0, 0, GLsizei(kW), GLsizei(kH), GL_RGBA, GL_UNSIGNED_BYTE, window8.data());
    for (const auto& m : backend.debugMessages()) ADD_FAILURE() << "KHR_debug: " << m;
    // sRGB-capable window: the blit encodes with the driver's 8-bit sRGB
    // conversion (within 1 LSB of the exact encoding readOutput uses).
    if (encoding != GL_SRGB) {
      std::cout << "  window framebuffer is not sRGB-capable: comparing rows only\n";
    }
    int worst = 0;
    for (uint32_t y = 0; y < kH; ++y) {
      for (uint32_t x = 0; x < kW; ++x) {
        for (int c = 0; c < 3; ++c) {
          const int got = window8[((size_t(kH - 1 - y)) * kW + x) * 4 + c];  // GL rows are bottom first
          const int want = expected[(size_t(y) * kW + x) * 4 + c];
          worst = std::max(worst, std::abs(got - want));
        }
      }
    }
    std::cout << "  window vs readOutput: max LSB " << worst << " (colour encoding "
              << (encoding == GL_SRGB ? "sRGB" : "linear") << ")\n";
    if (encoding == GL_SRGB) EXPECT_LE(worst, 1);
    // The flip itself, whatever the encoding: the cube (image rows 11..20)
    // is on the window's upper part, not its lower.
    const auto windowPixel = [&](uint32_t x, uint32_t imageRow) {
      return &window8[(size_t(kH - 1 - imageRow) * kW + x) * 4];
    };
    EXPECT_NE(windowPixel(48, 16)[2], windowPixel(48, 63 - 16)[2]) << "the cube is not at the window's top";
  }
  glfwDestroyWindow(window);
  glfwTerminate();
}

}  // namespace
}  // namespace postfx::demo
