// The frame builder: RenderScene contents, previous-frame data, still-frame
// bitwise equality, history independence and allocation-free steady state.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>

#include "scene/frame_builder.hpp"
#include "scene_fixtures.hpp"

// Counts every allocation of this test binary (only the count is read, and
// only around frame() calls). GCC flags free() on memory from a replaced
// operator new as mismatched once both are inlined; here they are a matched
// pair by construction, so that warning is off for this file.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
static std::atomic<long> g_allocations{0};
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace postfx::demo {
namespace {

using test::addChannel;
using test::addNode;
using test::cat;
using test::quatXyzw;

constexpr float kPi = 3.14159265358979f;

template <typename T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Nodes: 0 mover (static box translating at (1, 2, -0.5) m/s), 1 skinned
// mesh node (its translation (100,0,0) must be ignored), 2-3 the two-joint
// skeleton (joint 3 bends 0 -> 90 degrees about Z over 2 s), 4 a morphed
// mesh (weight 0 -> 1 over 1 s), 5 the camera (rotated 90 degrees about Y,
// moving back along world X).
Scene richScene(bool withCamera) {
  Scene s;
  s.path = "rich.gltf";
  const int mover = addNode(s, -1);
  const int skinned = addNode(s, -1, {100, 0, 0});
  const int j0 = addNode(s, -1);
  const int j1 = addNode(s, j0, {0, 1, 0});
  const int morph = addNode(s, -1, {0, 0, -3});
  Primitive box = test::makePrimitive({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  box.material = 0;
  s.nodes[static_cast<size_t>(mover)].mesh = test::addMesh(s, {box});
  Primitive arm = test::makePrimitive({{0, 2, 0}, {0, 0.5f, 0}, {0.1f, 0, 0}});
  arm.joints = {{0, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
  arm.weights = {{0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
  s.nodes[static_cast<size_t>(skinned)].mesh = test::addMesh(s, {arm});
  s.nodes[static_cast<size_t>(skinned)].skin = 0;
  s.skins.push_back(Skin{"arm", {j0, j1}, {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0))}, j0});
  Primitive blob = test::makePrimitive({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  blob.targets.push_back(MorphTarget{std::vector<glm::vec3>(3, glm::vec3(0, 0, 2)), std::vector<glm::vec3>(3, glm::vec3(0))});
  s.nodes[static_cast<size_t>(morph)].mesh = test::addMesh(s, {blob});
  addChannel(s, mover, AnimPath::Translation, Interpolation::Linear, {0.0f, 10.0f}, {0, 0, 0, 10, 20, -5}, 3);
  addChannel(s, j1, AnimPath::Rotation, Interpolation::Linear, {0.0f, 2.0f},
             cat({quatXyzw(0.0f, {0, 0, 1}), quatXyzw(kPi / 2, {0, 0, 1})}), 4);
  addChannel(s, morph, AnimPath::Weights, Interpolation::Linear, {0.0f, 1.0f}, {0, 1}, 1);
  if (withCamera) {
    const int cam = addNode(s, -1);
    s.cameras.push_back(Camera{});
    s.nodes[static_cast<size_t>(cam)].camera = 0;
    s.nodes[static_cast<size_t>(cam)].rotation = glm::angleAxis(kPi / 2, glm::vec3(0, 1, 0));
    addChannel(s, cam, AnimPath::Translation, Interpolation::Linear, {0.0f, 10.0f}, {10, 0, 0, 20, 0, 0}, 3);
  }
  Material m;
  m.emissiveFactor = {1, 0.5f, 0};
  m.emissiveStrength = 4.0f;
  m.heat = 0.25f;
  m.fire = 0.75f;
  m.baseColorTexture = 0;
  s.materials.push_back(m);
  s.images.push_back(ImageRgba8{1, 1, {10, 20, 30, 255}});
  return s;
}

FrameBuilder build(const Scene& s) {
  Result<FrameBuilder> fb = FrameBuilder::create(s);
  if (!fb.ok()) ADD_FAILURE() << fb.error().describe();
  return std::move(fb).value();
}

TEST(DemoFrameBuilder, RenderSceneFromTheScene) {
  const Scene s = richScene(true);
  const FrameBuilder fb = build(s);
  const RenderScene& rs = fb.renderScene();
  ASSERT_EQ(rs.meshes.size(), 3u);
  EXPECT_FALSE(rs.meshes[0].dynamic);
  EXPECT_TRUE(rs.meshes[1].dynamic);  // skinned
  EXPECT_TRUE(rs.meshes[2].dynamic);  // morphed
  for (const RenderMesh& m : rs.meshes)
    for (const SceneVertex& v : m.vertices) EXPECT_TRUE(sameBits(v.position, v.prevPosition));
  EXPECT_EQ(rs.meshes[1].vertices[0].position, glm::vec3(0, 2, 0));  // bind pose
  ASSERT_EQ(rs.materials.size(), 2u);  // the file's + the default for the two without
  EXPECT_EQ(rs.materials[0].emissive, glm::vec3(4, 2, 0));
  EXPECT_EQ(rs.materials[0].masks, glm::vec4(0.25f, 0, 0.75f, 0));
  EXPECT_EQ(rs.materials[0].baseTexture, 0);
  EXPECT_EQ(rs.meshes[0].material, 0u);
  EXPECT_EQ(rs.meshes[1].material, 1u);
  EXPECT_EQ(rs.materials[1].emissive, glm::vec3(0));
  ASSERT_EQ(rs.images.size(), 1u);
  EXPECT_EQ(rs.images[0].pixels, (std::vector<uint8_t>{10, 20, 30, 255}));
}

TEST(DemoFrameBuilder, SkinnedVerticesInWorldSpaceWithIdentityModel) {
  const Scene s = richScene(true);
  FrameBuilder fb = build(s);
  const FrameDesc f = fb.frame(2.0 - 1e-9, 0.5, FrameOptions{});  // just before the loop wraps: 90 degrees
  ASSERT_EQ(f.draws.size(), 3u);
  EXPECT_EQ(f.draws[1].mesh, 1u);
  EXPECT_EQ(f.draws[1].model, glm::mat4(1.0f));
  EXPECT_EQ(f.draws[1].prevModel, glm::mat4(1.0f));
  ASSERT_EQ(f.dynamicVertices[1].size(), 3u);
  EXPECT_TRUE(f.dynamicVertices[0].empty());
  // Hand-computed in deform_test: (0,2,0) half on the bent joint -> (-0.5, 1.5, 0).
  const glm::vec3 p = f.dynamicVertices[1][0].position;
  EXPECT_NEAR(p.x, -0.5f, 1e-5f);
  EXPECT_NEAR(p.y, 1.5f, 1e-5f);
  // Previous frame at t = 1.5: 67.5 degrees. J1 p = (0,1,0) + Rz(67.5)(0,1,0).
  const float a = 0.375f * kPi;
  const glm::vec3 q = f.dynamicVertices[1][0].prevPosition;
  EXPECT_NEAR(q.x, 0.5f * -std::sin(a), 1e-5f);
  EXPECT_NEAR(q.y, 0.5f * 2 + 0.5f * (1 + std::cos(a)), 1e-5f);
  // Morph weight at t ~ 2 (loop of 1 s: ~1) and 1.5 (0.5): z lifted by 2w.
  EXPECT_NEAR(f.dynamicVertices[2][0].position.z, 2.0f, 1e-5f);
  EXPECT_NEAR(f.dynamicVertices[2][0].prevPosition.z, 1.0f, 1e-5f);
}

TEST(DemoFrameBuilder, ConstantSpeedGivesVelocityTimesDt) {
  const Scene s = richScene(true);
  FrameBuilder fb = build(s);
  const double dt = 1.0 / 60.0;
  const FrameDesc f = fb.frame(3.0, dt, FrameOptions{});
  const glm::vec3 v(1, 2, -0.5f);
  const glm::vec3 moved = glm::vec3(f.draws[0].model[3] - f.draws[0].prevModel[3]);
  const glm::vec3 err = moved - v * static_cast<float>(dt);
  std::printf("mover: model - prevModel translation error %.3g %.3g %.3g (m)\n", err.x, err.y, err.z);
  EXPECT_NEAR(moved.x, v.x * dt, 1e-6);
  EXPECT_NEAR(moved.y, v.y * dt, 1e-6);
  EXPECT_NEAR(moved.z, v.z * dt, 1e-6);
}

TEST(DemoFrameBuilder, StillSceneAndCameraAreBitwiseStill) {
  const Scene s = richScene(true);
  FrameBuilder fb = build(s);
  FrameOptions opt;
  opt.stillScene = opt.stillCamera = true;
  const FrameDesc f = fb.frame(1.3, 1.0 / 60.0, opt);
  for (const DrawCall& d : f.draws) EXPECT_TRUE(sameBits(d.model, d.prevModel)) << "mesh " << d.mesh;
  for (const auto& verts : f.dynamicVertices)
    for (const SceneVertex& v : verts) EXPECT_TRUE(sameBits(v.position, v.prevPosition));
  EXPECT_TRUE(sameBits(viewProjOf(f.proj, f.view), f.prevViewProj));
  // Frozen at t = 0: the camera at (10, 0, 0).
  const FrameDesc at0 = fb.frame(0.0, 0.0, FrameOptions{});
  EXPECT_TRUE(sameBits(at0.view, f.view));
}

TEST(DemoFrameBuilder, StillCameraAloneFreezesOnlyTheCamera) {
  const Scene s = richScene(true);
  FrameBuilder fb = build(s);
  FrameOptions opt;
  opt.stillCamera = true;
  const FrameDesc f = fb.frame(4.0, 0.1, opt);
  EXPECT_TRUE(sameBits(viewProjOf(f.proj, f.view), f.prevViewProj));
  EXPECT_FALSE(sameBits(f.draws[0].model, f.draws[0].prevModel));
  // The camera at (10,0,0), its -Z along world -X: the origin 10 ahead.
  EXPECT_NEAR((f.view * glm::vec4(0, 0, 0, 1)).z, -10.0f, 1e-5f);
  // Moving camera: at t = 4 it is at (14, 0, 0).
  const FrameDesc g = fb.frame(4.0, 0.1, FrameOptions{});
  EXPECT_NEAR((g.view * glm::vec4(0, 0, 0, 1)).z, -14.0f, 1e-5f);
  EXPECT_NEAR((g.prevViewProj * glm::vec4(0, 0, 0, 1)).w, 13.9f, 1e-5f);  // clip w = view depth at t - dt
}

TEST(DemoFrameBuilder, FramesDoNotDependOnHistory) {
  const Scene s = richScene(true);
  FrameBuilder a = build(s), b = build(s);
  (void)a.frame(5.0, 0.02, FrameOptions{});
  (void)a.frame(0.7, 0.3, FrameOptions{});
  const FrameDesc fa = a.frame(2.25, 1.0 / 30.0, FrameOptions{});
  const FrameDesc fb = b.frame(2.25, 1.0 / 30.0, FrameOptions{});
  ASSERT_EQ(fa.draws.size(), fb.draws.size());
  for (size_t i = 0; i < fa.draws.size(); ++i) {
    EXPECT_TRUE(sameBits(fa.draws[i].model, fb.draws[i].model));
    EXPECT_TRUE(sameBits(fa.draws[i].prevModel, fb.draws[i].prevModel));
  }
  for (size_t m = 0; m < fa.dynamicVertices.size(); ++m) {
    ASSERT_EQ(fa.dynamicVertices[m].size(), fb.dynamicVertices[m].size());
    if (fa.dynamicVertices[m].empty()) continue;  // memcmp must not see the null data() of an empty vector
    EXPECT_EQ(std::memcmp(fa.dynamicVertices[m].data(), fb.dynamicVertices[m].data(),
                          fa.dynamicVertices[m].size() * sizeof(SceneVertex)),
              0);
  }
  EXPECT_TRUE(sameBits(fa.view, fb.view));
  EXPECT_TRUE(sameBits(fa.prevViewProj, fb.prevViewProj));
}

TEST(DemoFrameBuilder, LightDirectionInViewSpace) {
  const Scene s = richScene(true);
  FrameBuilder fb = build(s);
  FrameOptions opt;
  opt.lightDirWorld = {3, 0, 0};  // toward +X: behind the camera, which looks down -X
  const FrameDesc f = fb.frame(1.0, 0.1, opt);
  EXPECT_NEAR(f.lightDirView.x, 0.0f, 1e-6f);
  EXPECT_NEAR(f.lightDirView.y, 0.0f, 1e-6f);
  EXPECT_NEAR(f.lightDirView.z, 1.0f, 1e-6f);
}

TEST(DemoFrameBuilder, FramingCameraWhenTheFileHasNone) {
  const Scene s = richScene(false);
  FrameBuilder fb = build(s);
  EXPECT_EQ(fb.cameraNode(), -1);
  FrameOptions opt;
  opt.aspect = 2.0f;
  const FrameDesc f = fb.frame(0.0, 0.0, opt);
  EXPECT_NEAR(f.proj[0][0] * 2.0f, -f.proj[1][1], 1e-6f);
  EXPECT_GT(f.znear, 0.0f);
  EXPECT_GT(f.zfar, f.znear);
  for (size_t i = 0; i < f.draws.size(); ++i) {
    const uint32_t m = f.draws[i].mesh;
    const auto& verts = fb.renderScene().meshes[m].dynamic ? f.dynamicVertices[m] : fb.renderScene().meshes[m].vertices;
    for (const SceneVertex& v : verts) {
      const glm::vec4 c = viewProjOf(f.proj, f.view) * f.draws[i].model * glm::vec4(v.position, 1.0f);
      EXPECT_LE(std::abs(c.x), c.w);
      EXPECT_LE(std::abs(c.y), c.w);
      EXPECT_GE(c.z, 0.0f);
      EXPECT_LE(c.z, c.w);
    }
  }
}

TEST(DemoFrameBuilder, SteadyStateFrameAllocatesNothing) {
  const Scene s = richScene(true);
  FrameBuilder fb = build(s);
  FrameDesc out;
  fb.frame(0.5, 0.02, FrameOptions{}, out);
  FrameOptions still;
  still.stillCamera = true;  // the camera on its own clock too
  fb.frame(0.52, 0.02, still, out);
  const long before = g_allocations.load();
  for (int i = 0; i < 10; ++i) fb.frame(0.54 + 0.02 * i, 0.02, i % 2 ? still : FrameOptions{}, out);
  const long allocated = g_allocations.load() - before;
  std::printf("allocations in 10 steady-state frames: %ld\n", allocated);
  EXPECT_EQ(allocated, 0);
}

TEST(DemoFrameBuilder, BadSceneIsNamed) {
  Scene s = richScene(true);
  s.meshes[0].primitives[0].material = 5;
  Result<FrameBuilder> fb = FrameBuilder::create(s);
  ASSERT_FALSE(fb.ok());
  EXPECT_NE(fb.error().message.find("'rich.gltf': mesh 0 primitive 0: material 5 out of range"), std::string::npos)
      << fb.error().message;
}

}  // namespace
}  // namespace postfx::demo
