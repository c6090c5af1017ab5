// The Vulkan DemoBackend as a postfx host, headless, validation layer on and
// no message allowed: a hand-built scene (a tilted quad, a cube, the quad
// with reversed winding) rendered at 96x64 with every BufferSet, checked
// against values computed in double on the CPU (the camera ray through a
// pixel centre intersected with the quad's plane), the attachments each set
// creates, recreation only on change, and chains (empty, sepia) run on it.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <bit>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "postfx/chain.hpp"
#include "postfx/color.hpp"
#include "postfx/registry.hpp"
#include "render/cel_lookup.hpp"
#include "render/demo_backend.hpp"

namespace postfx::demo {

// This test links only the Vulkan host; a GL host linked into the same
// executable (its real createGlBackend) takes precedence over this weak one.
[[gnu::weak]] Result<std::unique_ptr<DemoBackend>> createGlBackend(const BackendOptions&) {
  return makeError(ErrorCode::Unsupported, "the GL backend is not linked into this test");
}

namespace {

constexpr uint32_t kW = 96, kH = 64;
constexpr uint32_t kPx = 48, kPy = 30;  // the probe pixel, inside the quad
const glm::vec4 kSky{0.35f, 0.5f, 0.8f, 0.0f};

enum Mesh : uint32_t { kQuad = 0, kCube = 1, kQuadCw = 2, kQuadCwDouble = 3 };

SceneVertex vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv) { return {p, p, n, uv}; }

RenderMesh quad(bool counterClockwise, uint32_t material) {
  RenderMesh m;
  const glm::vec3 n{0, 0, 1};
  m.vertices = {vertex({-1, -1, 0}, n, {0, 1}), vertex({1, -1, 0}, n, {1, 1}), vertex({1, 1, 0}, n, {1, 0}),
                vertex({-1, 1, 0}, n, {0, 0})};
  // Counter-clockwise seen from +z (where its normal points): glTF's front.
  m.indices = counterClockwise ? std::vector<uint32_t>{0, 1, 2, 0, 2, 3} : std::vector<uint32_t>{0, 2, 1, 0, 3, 2};
  m.material = material;
  return m;
}

RenderMesh cube(uint32_t material) {
  RenderMesh m;
  m.material = material;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a) {
    for (float s : {1.0f, -1.0f}) {
      const glm::vec3 n = axes[a] * s;
      const glm::vec3 u = axes[(a + 1) % 3] * s, v = axes[(a + 2) % 3];
      const uint32_t base = uint32_t(m.vertices.size());
      for (glm::vec2 c : {glm::vec2{-1, -1}, glm::vec2{1, -1}, glm::vec2{1, 1}, glm::vec2{-1, 1}})
        m.vertices.push_back(vertex(0.5f * (n + c.x * u + c.y * v), n, c * 0.5f + 0.5f));
      for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);  // u x v = n: CCW from outside
    }
  }
  return m;
}

RenderScene makeScene() {
  RenderScene scene;
  RenderMaterial quadMat;
  quadMat.baseColor = {0.8f, 0.5f, 0.3f, 1.0f};
  quadMat.emissive = {0.05f, 0.02f, 0.0f};
  quadMat.masks = {0.2f, 0.6f, 1.0f, 0.0f};
  RenderMaterial doubleSided = quadMat;
  doubleSided.doubleSided = true;
  RenderMaterial cubeMat;
  cubeMat.baseColor = {0.2f, 0.7f, 0.3f, 1.0f};
  scene.materials = {quadMat, doubleSided, cubeMat};
  scene.meshes = {quad(true, 0), cube(2), quad(false, 0), quad(false, 1)};
  return scene;
}

struct Camera {
  glm::dmat4 view, proj, model;
};

Camera camera() {
  Camera c;
  c.view = glm::lookAt(glm::dvec3(0.3, 0.4, 3.0), glm::dvec3(0.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0));
  c.proj = glm::perspectiveRH_ZO(glm::radians(50.0), double(kW) / kH, 0.1, 50.0);
  c.proj[1][1] *= -1.0;  // Vulkan clip: NDC y = -1 is memory row 0
  c.model = glm::translate(glm::dmat4(1.0), glm::dvec3(0.1, -0.05, -0.5)) *
            glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(0, 1, 0)) *
            glm::rotate(glm::dmat4(1.0), -0.3, glm::dvec3(1, 0, 0));
  return c;
}

FrameDesc makeFrame(const Camera& c, std::vector<uint32_t> meshes) {
  FrameDesc f;
  f.view = glm::mat4(c.view);
  f.proj = glm::mat4(c.proj);
  f.prevViewProj = f.proj * f.view;  // in float, as the renderer computes view_proj: equal bits
  f.znear = 0.1f;
  f.zfar = 50.0f;
  for (uint32_t m : meshes) {
    DrawCall d;
    d.mesh = m;
    d.model = d.prevModel = glm::mat4(c.model);
    if (m == kCube) d.model = d.prevModel = glm::translate(glm::mat4(1.0f), glm::vec3(1.3f, 0.7f, -1.0f));
    f.draws.push_back(d);
  }
  f.dynamicVertices.resize(4);
  f.lightDirView = glm::normalize(glm::vec3(0.3f, 0.5f, 1.0f));
  f.lightColor = {1.0f, 0.9f, 0.8f};
  f.sky = kSky;
  return f;
}

// What the probe pixel sees of the quad, in double.
struct Expected {
  glm::dvec3 world, viewPos, normal;  // normal: view space, toward the camera
  glm::dvec2 objectXY;
};

Expected probe(const Camera& c, uint32_t px, uint32_t py) {
  const glm::dmat4 inv = glm::inverse(c.proj * c.view);
  const glm::dvec2 ndc((px + 0.5) / kW * 2.0 - 1.0, (py + 0.5) / kH * 2.0 - 1.0);
  glm::dvec4 a = inv * glm::dvec4(ndc, 0.0, 1.0), b = inv * glm::dvec4(ndc, 1.0, 1.0);
  const glm::dvec3 o = glm::dvec3(a) / a.w, dir = glm::normalize(glm::dvec3(b) / b.w - o);
  const glm::dvec3 p0 = glm::dvec3(c.model * glm::dvec4(0, 0, 0, 1));
  const glm::dvec3 n = glm::normalize(glm::dmat3(c.model) * glm::dvec3(0, 0, 1));
  const double t = glm::dot(p0 - o, n) / glm::dot(dir, n);
  Expected e;
  e.world = o + t * dir;
  e.viewPos = glm::dvec3(c.view * glm::dvec4(e.world, 1.0));
  e.normal = glm::normalize(glm::dmat3(c.view) * n);
  e.objectXY = glm::dvec2(glm::inverse(c.model) * glm::dvec4(e.world, 1.0));
  return e;
}

// The scene shader's lit formula for the quad's material, in double.
glm::dvec4 litColour(const FrameDesc& f, const RenderMaterial& m, const Expected& e) {
  const glm::dvec3 n = e.normal, v = glm::normalize(-e.viewPos), l = glm::dvec3(f.lightDirView);
  const glm::dvec3 h = glm::normalize(l + v);
  const double ndl = std::clamp(glm::dot(n, l), 0.0, 1.0), ndh = std::clamp(glm::dot(n, h), 0.0, 1.0);
  const double spec = std::pow(ndh, double(f.shading.specularPower));
  const glm::dvec3 lc(f.lightColor), albedo(m.baseColor);
  const glm::dvec3 rgb = albedo * (double(f.shading.ambient) + ndl * lc) + double(f.shading.specularStrength) * spec * lc +
                         glm::dvec3(m.emissive);
  const double glow = std::clamp(std::max({double(m.emissive.x), double(m.emissive.y), double(m.emissive.z)}), 0.0, 1.0);
  return {rgb, glow};
}

const float* at(const std::vector<float>& rgba, uint32_t x, uint32_t y) { return &rgba[(size_t(y) * kW + x) * 4]; }

std::vector<std::string> namesFor(const BufferSet& s) {
  std::vector<std::string> n{"color"};
  if (s.depth) n.push_back("depth");
  if (s.normals) n.push_back("normals");
  if (s.velocity) n.push_back("velocity");
  if (s.masks) n.push_back("masks");
  n.push_back("zbuffer");
  return n;
}

BufferSet setOf(unsigned bits) { return {(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0}; }

class VulkanHost : public ::testing::Test {
 protected:
  void SetUp() override {
    BackendOptions o;
    o.validation = true;
    auto b = createVulkanBackend(o);
    ASSERT_TRUE(b.ok()) << b.error().describe();
    backend = std::move(*b);
    ASSERT_TRUE(backend->setScene(scene).ok());
    registry = std::make_unique<Registry>(Registry::withBuiltins());
  }
  void TearDown() override {
    if (!backend) return;
    for (const auto& m : backend->debugMessages()) ADD_FAILURE() << m;
    std::cout << "  " << backend->debugMessages().size() << " validation messages\n";
  }
  Result<FrameResult> render(const FrameDesc& f, const BufferSet& s, Chain& chain) {
    return backend->frame(f, s, kW, kH, chain, 0.5, 1.0 / 60.0);
  }
  std::vector<float> read(SceneBuffer b) {
    std::vector<float> v;
    auto st = backend->readBuffer(b, v);
    EXPECT_TRUE(st.ok()) << toString(b) << ": " << (st.ok() ? "" : st.error().describe());
    if (!st.ok()) v.assign(size_t(kW) * kH * 4, -1.0f);
    return v;
  }

  RenderScene scene = makeScene();
  Camera cam = camera();
  std::unique_ptr<DemoBackend> backend;
  std::unique_ptr<Registry> registry;
};

// Every BufferSet: the attachments it has, their contents at the probe pixel
// and at a sky pixel, the buffers it lacks refused; recreation counted.
TEST_F(VulkanHost, everyBufferSetRendersItsBuffersAndOnlyThem) {
  Chain chain(backend->device(), *registry);
  const FrameDesc f = makeFrame(cam, {kQuad, kCube});
  const Expected e = probe(cam, kPx, kPy);
  ASSERT_LT(std::abs(e.objectXY.x), 0.9);
  ASSERT_LT(std::abs(e.objectXY.y), 0.9);
  const glm::dvec4 colour = litColour(f, scene.materials[0], e);
  const double depth = -e.viewPos.z;
  double worstDepth = 0, worstNormal = 0, worstColour = 0, worstStill = 0;
  uint32_t created = backend->stats().attachmentsCreated;
  for (unsigned bits = 0; bits < 16; ++bits) {
    const BufferSet s = setOf(bits);
    const uint32_t count = 2 + uint32_t(std::popcount(bits));
    for (int repeat = 0; repeat < 2; ++repeat) {
      auto r = render(f, s, chain);
      ASSERT_TRUE(r.ok()) << r.error().describe();
      const RenderStats& st = backend->stats();
      if (repeat == 0) created += count;  // the set changed: all recreated, z-buffer included
      EXPECT_EQ(st.attachmentsCreated, created) << "set " << bits << " repeat " << repeat;
      EXPECT_EQ(st.attachmentsLive, count);
      EXPECT_EQ(st.attachments, namesFor(s)) << "set " << bits;
      EXPECT_EQ(st.scenePasses, 1u);
      EXPECT_EQ(st.drawCalls, 2u);
    }
    const std::vector<float> c = read(SceneBuffer::Color);
    for (int k = 0; k < 4; ++k) {
      const double err = std::abs(double(at(c, kPx, kPy)[k]) - colour[k]);
      worstColour = std::max(worstColour, err);
      // fp16 storage: half an ulp is 2^-11 relative; 2e-3 absolute covers it for values <= 1.
      EXPECT_LE(err, 2e-3 * std::max(1.0, std::abs(colour[k]))) << "colour channel " << k;
      // The clear converts to fp16 (lavapipe truncates, RNE would round): either neighbour.
      EXPECT_LE(std::abs(at(c, 0, 0)[k] - kSky[k]), 0.5f / 1024.0f) << "sky channel " << k;
    }
    std::vector<float> v;
    for (SceneBuffer b : {SceneBuffer::Depth, SceneBuffer::Normals, SceneBuffer::Velocity, SceneBuffer::Masks}) {
      const bool in = (b == SceneBuffer::Depth && s.depth) || (b == SceneBuffer::Normals && s.normals) ||
                      (b == SceneBuffer::Velocity && s.velocity) || (b == SceneBuffer::Masks && s.masks);
      if (!in) {
        EXPECT_FALSE(backend->readBuffer(b, v).ok()) << toString(b) << " read though not in set " << bits;
        continue;
      }
      const std::vector<float> px = read(b);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(at(px, 0, 0)[k], 0.0f) << toString(b) << " sky channel " << k;
      const float* p = at(px, kPx, kPy);
      if (b == SceneBuffer::Depth) {
        const double rel = std::abs(p[0] - depth) / depth;
        worstDepth = std::max(worstDepth, rel);
        EXPECT_LE(rel, 1e-5) << "depth " << p[0] << " expected " << depth;  // RGBA32F: float interpolation only
        EXPECT_EQ(p[3], 1.0f);
      } else if (b == SceneBuffer::Normals) {
        for (int k = 0; k < 3; ++k) {
          const double err = std::abs(p[k] - e.normal[k]);
          worstNormal = std::max(worstNormal, err);
          EXPECT_LE(err, 1e-3) << "normal " << k;  // fp16: <= 2^-12 for |x| < 1, plus float normalize
        }
      } else if (b == SceneBuffer::Velocity) {
        // Identical matrices: no motion, exactly (the scene shader computes
        // both clip positions with `precise`, the same operations in the same
        // order; without it llvmpipe fused one product and not the other and
        // left 2.4e-7 px).
        worstStill = std::max({worstStill, double(std::abs(p[0])), double(std::abs(p[1]))});
        EXPECT_EQ(p[0], 0.0f) << "identical matrices: no motion";
        EXPECT_EQ(p[1], 0.0f);
        EXPECT_EQ(p[2], 1.0f);
      } else {
        for (int k = 0; k < 4; ++k)
          EXPECT_EQ(p[k], std::round(scene.materials[0].masks[k] * 255.0f) / 255.0f) << "masks " << k;
      }
    }
  }
  std::cout << "  probe depth " << depth << ": worst relative error " << worstDepth << "; normal worst "
            << worstNormal << "; colour worst " << worstColour << "; still velocity worst " << worstStill
            << " px\n";
  // Back to a set seen before: recreated (only the current set is kept).
  ASSERT_TRUE(render(f, BufferSet{}, chain).ok());
  EXPECT_EQ(backend->stats().attachmentsCreated, created + 2);
  EXPECT_EQ(backend->stats().attachments, (std::vector<std::string>{"color", "zbuffer"}));
  // A size change recreates too.
  ASSERT_TRUE(backend->frame(f, BufferSet{}, kW / 2, kH / 2, chain, 0.0, 0.0).ok());
  EXPECT_EQ(backend->stats().attachmentsCreated, created + 4);
}

// Velocity of a translated previous model matrix, against the projection of
// the same surface point by the previous matrices.
TEST_F(VulkanHost, velocityOfMovedObjectIsAnalytic) {
  Chain chain(backend->device(), *registry);
  FrameDesc f = makeFrame(cam, {kQuad});
  const glm::dmat4 prevModel = glm::translate(glm::dmat4(1.0), glm::dvec3(-0.05, 0.03, 0.02)) * cam.model;
  f.draws[0].prevModel = glm::mat4(prevModel);
  auto r = render(f, {false, false, true, false}, chain);
  ASSERT_TRUE(r.ok()) << r.error().describe();
  const std::vector<float> v = read(SceneBuffer::Velocity);
  double worst = 0;
  for (auto [px, py] : {std::pair{kPx, kPy}, std::pair{40u, 36u}, std::pair{55u, 25u}}) {
    const Expected e = probe(cam, px, py);
    const glm::dvec4 obj = glm::inverse(cam.model) * glm::dvec4(e.world, 1.0);
    const glm::dvec4 now = cam.proj * cam.view * glm::dvec4(e.world, 1.0);
    const glm::dvec4 prev = cam.proj * cam.view * prevModel * obj;
    const glm::dvec2 vel = (glm::dvec2(now) / now.w - glm::dvec2(prev) / prev.w) * 0.5 * glm::dvec2(kW, kH);
    const float* p = at(v, px, py);
    for (int k = 0; k < 2; ++k) {
      const double err = std::abs(p[k] - vel[k]);
      worst = std::max(worst, err);
      // fp16 of a few pixels: half an ulp <= 2^-9; float projection and interpolation below that.
      EXPECT_LE(err, 5e-3) << "pixel " << px << "," << py << " component " << k << ": " << p[k] << " vs " << vel[k];
    }
    EXPECT_GT(std::abs(vel.x) + std::abs(vel.y), 0.5) << "the motion is visible";
    EXPECT_EQ(p[2], 1.0f);
  }
  std::cout << "  velocity worst error " << worst << " px\n";
}

// Culling: glTF's counter-clockwise front. The clockwise quad is culled when
// single-sided; double-sided it is drawn with its normal turned to the camera.
TEST_F(VulkanHost, backFacesCulledUnlessDoubleSided) {
  Chain chain(backend->device(), *registry);
  const Expected e = probe(cam, kPx, kPy);
  const BufferSet s{true, true, false, false};
  ASSERT_TRUE(render(makeFrame(cam, {kQuadCw}), s, chain).ok());
  EXPECT_EQ(read(SceneBuffer::Depth)[(size_t(kPy) * kW + kPx) * 4], 0.0f) << "clockwise single-sided quad drawn";
  ASSERT_TRUE(render(makeFrame(cam, {kQuad}), s, chain).ok());
  EXPECT_GT(read(SceneBuffer::Depth)[(size_t(kPy) * kW + kPx) * 4], 0.0f) << "counter-clockwise quad culled";
  ASSERT_TRUE(render(makeFrame(cam, {kQuadCwDouble}), s, chain).ok());
  const std::vector<float> n = read(SceneBuffer::Normals);
  EXPECT_GT(read(SceneBuffer::Depth)[(size_t(kPy) * kW + kPx) * 4], 0.0f) << "double-sided quad culled";
  // Its vertex normals point away from the camera (+z of the quad, seen from
  // behind its winding): turned toward the camera, as for a back face.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(at(n, kPx, kPy)[k], -e.normal[k], 1e-3) << k;
}

// Cel shading through the lookup (steps changed from the default): the
// formula in double with the lookup's 8-bit entries.
TEST_F(VulkanHost, celShadingReadsTheLookup) {
  Chain chain(backend->device(), *registry);
  FrameDesc f = makeFrame(cam, {kQuad});
  f.shading.mode = Shading::Cel;
  f.shading.celSteps = 4;
  ASSERT_TRUE(render(f, {}, chain).ok());
  const Expected e = probe(cam, kPx, kPy);
  const glm::dvec3 n = e.normal, v = glm::normalize(-e.viewPos), l = glm::dvec3(f.lightDirView);
  const double ndl = std::clamp(glm::dot(n, l), 0.0, 1.0);
  const double spec = std::pow(std::clamp(glm::dot(n, glm::normalize(l + v)), 0.0, 1.0), 32.0);
  const auto lookup = celLookup(4);
  const size_t j = size_t(std::floor(ndl * (kCelLookupWidth - 1) + 0.5));
  const double diffuse = lookup[j * 4] / 255.0;
  ASSERT_GT(glm::dot(n, v), f.shading.silhouette) << "probe must not be on the silhouette";
  const RenderMaterial& m = scene.materials[0];
  const std::vector<float> c = read(SceneBuffer::Color);
  for (int k = 0; k < 3; ++k) {
    const double want = m.baseColor[k] * (f.shading.ambient + diffuse * f.lightColor[k]) +
                        f.shading.specularStrength * (spec > f.shading.celSpecularThreshold ? 1.0 : 0.0) * f.lightColor[k] +
                        m.emissive[k];
    EXPECT_NEAR(at(c, kPx, kPy)[k], want, 2e-3) << "channel " << k << " (diffuse level " << diffuse << ")";
  }
}

// Chains on the host's buffers: empty (the colour import is the output) and sepia.
TEST_F(VulkanHost, emptyChainAndSepiaRun) {
  const FrameDesc f = makeFrame(cam, {kQuad, kCube});
  std::vector<uint8_t> plain, sepia;
  {
    Chain chain(backend->device(), *registry);
    auto r = render(f, {}, chain);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->outputFormat, Format::RGBA16F);
    ASSERT_TRUE(backend->readOutput(*r, plain).ok());
    ASSERT_EQ(plain.size(), size_t(kW) * kH * 4);
    for (int k = 0; k < 3; ++k) {  // the sky, encoded exactly
      const double want = linearToSrgb(kSky[k]) * 255.0;  // the stored fp16 sky is within 2^-11 of it
      EXPECT_NEAR(plain[k], want, 0.51) << "sky channel " << k;
    }
  }
  {
    Chain chain(backend->device(), *registry);
    ASSERT_TRUE(chain.insert("sepia").ok());
    for (int frame = 0; frame < 3; ++frame) {
      auto r = render(f, {}, chain);
      ASSERT_TRUE(r.ok()) << r.error().describe();
      ASSERT_TRUE(backend->readOutput(*r, sepia).ok());
    }
  }
  ASSERT_EQ(sepia.size(), plain.size());
  size_t differing = 0;
  for (size_t i = 0; i < plain.size(); ++i) differing += plain[i] != sepia[i];
  std::cout << "  sepia changed " << differing << " of " << plain.size() << " bytes\n";
  EXPECT_GT(differing, plain.size() / 2);
}

// Bad input gets a clear error, not a crash.
TEST_F(VulkanHost, badInputIsRefused) {
  Chain chain(backend->device(), *registry);
  FrameDesc f = makeFrame(cam, {kQuad});
  f.draws[0].mesh = 9;
  auto r = render(f, {}, chain);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("mesh 9"), std::string::npos) << r.error().message;
  RenderScene bad = scene;
  bad.meshes[0].indices[1] = 77;
  auto s = backend->setScene(bad);
  ASSERT_FALSE(s.ok());
  std::cout << "  " << s.error().describe() << "\n";
  EXPECT_FALSE(backend->frame(makeFrame(cam, {}), {}, 0, 4, chain, 0, 0).ok());
  std::vector<float> v;
  EXPECT_FALSE(backend->readBuffer(SceneBuffer::Depth, v).ok());
}

}  // namespace
}  // namespace postfx::demo
