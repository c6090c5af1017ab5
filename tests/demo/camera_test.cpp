// Projections in Vulkan clip conventions, the scene camera's view, and the
// framing camera's coverage.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "scene/camera.hpp"
#include "scene_fixtures.hpp"

namespace postfx::demo {
namespace {

constexpr float kPi = 3.14159265358979f;

TEST(DemoCamera, PerspectiveDepthIsZeroToOneAndWIsViewDepth) {
  const float n = 0.1f, f = 100.0f;
  const glm::mat4 p = perspectiveProjection(0.8f, 1.5f, n, f);
  float previous = -1.0f;
  for (float d : {0.1f, 0.5f, 2.0f, 10.0f, 99.0f, 100.0f}) {
    const glm::vec4 c = p * glm::vec4(0.3f, -0.2f, -d, 1.0f);
    EXPECT_FLOAT_EQ(c.w, d);
    const float z = c.z / c.w;
    EXPECT_GE(z, 0.0f);
    EXPECT_LE(z, 1.0f + 1e-6f);
    EXPECT_GT(z, previous) << "depth must increase with distance";
    previous = z;
  }
  EXPECT_NEAR((p * glm::vec4(0, 0, -n, 1)).z / n, 0.0f, 1e-6f);
  EXPECT_NEAR((p * glm::vec4(0, 0, -f, 1)).z / f, 1.0f, 1e-6f);
  // Infinite far: z_ndc = 1 - n/d, in [0, 1) for every d >= n.
  const glm::mat4 inf = perspectiveProjection(0.8f, 1.5f, n, 0.0f);
  for (float d : {0.1f, 1.0f, 1e4f}) {
    const glm::vec4 c = inf * glm::vec4(0, 0, -d, 1.0f);
    EXPECT_FLOAT_EQ(c.w, d);
    EXPECT_NEAR(c.z / c.w, 1.0f - n / d, 1e-6f);
  }
}

TEST(DemoCamera, ClipYIsFlippedAndXIsNot) {
  const glm::mat4 p = perspectiveProjection(0.8f, 1.0f, 0.1f, 10.0f);
  const glm::vec4 above = p * glm::vec4(0, 1, -5, 1);
  EXPECT_LT(above.y / above.w, 0.0f) << "a point above the view axis lands in the top rows (NDC y < 0)";
  const glm::vec4 right = p * glm::vec4(1, 0, -5, 1);
  EXPECT_GT(right.x / right.w, 0.0f);
  // The edge of the vertical fov lands on NDC y = -1.
  const glm::vec4 edge = p * glm::vec4(0, 5 * std::tan(0.4f), -5, 1);
  EXPECT_NEAR(edge.y / edge.w, -1.0f, 1e-6f);
  const glm::mat4 o = orthographicProjection(2.0f, 1.0f, 1.0f, 11.0f);
  const glm::vec4 oc = o * glm::vec4(2, 1, -6, 1);
  EXPECT_FLOAT_EQ(oc.w, 1.0f);
  EXPECT_NEAR(oc.x, 1.0f, 1e-6f);
  EXPECT_NEAR(oc.y, -1.0f, 1e-6f);
  EXPECT_NEAR(oc.z, 0.5f, 1e-6f);
}

TEST(DemoCamera, FirstCameraDepthFirstAndItsViewWithoutScale) {
  Scene s;
  s.cameras.resize(2);
  s.cameras[0].yfov = 0.5f;
  s.cameras[0].aspectRatio = 2.0f;
  const int root0 = test::addNode(s, -1, {0, 0, 5});
  const int mid = test::addNode(s, root0);
  const int deep = test::addNode(s, mid, {0, 1, 0});
  const int root1 = test::addNode(s, -1);
  s.nodes[static_cast<size_t>(root0)].scale = glm::vec3(3.0f);
  s.nodes[static_cast<size_t>(root0)].rotation = glm::angleAxis(kPi / 2, glm::vec3(0, 1, 0));
  s.nodes[static_cast<size_t>(deep)].camera = 0;
  s.nodes[static_cast<size_t>(root1)].camera = 1;
  ASSERT_TRUE(validateCameras(s).ok());
  EXPECT_EQ(findCameraNode(s), deep);
  Pose pose = makePose(s);
  evaluatePose(s, 0.0, pose);
  const CameraPose c = cameraForNode(s, deep, pose, 1.0f);
  // The camera sits at root0's translation + R S (0,1,0) = (0, 3, 5).
  const glm::vec4 eye = c.view * glm::vec4(0, 3, 5, 1);
  EXPECT_NEAR(glm::length(glm::vec3(eye)), 0.0f, 1e-5f);
  // Rotated 90 degrees about Y: it looks down world -X (its -Z), no scale.
  const glm::vec4 ahead = c.view * glm::vec4(-2, 3, 5, 1);
  EXPECT_NEAR(ahead.z, -2.0f, 1e-5f);
  EXPECT_NEAR(glm::length(glm::vec3(ahead)), 2.0f, 1e-5f);
  // The camera's own aspect ratio (2) wins over the viewport's (1).
  EXPECT_NEAR(c.proj[0][0] * 2.0f, -c.proj[1][1], 1e-6f);
}

TEST(DemoCamera, FramingCameraContainsEveryVertex) {
  Scene s;
  const int a = test::addNode(s, -1, {3, -1, 2});
  const int b = test::addNode(s, a, {-8, 4, 1});
  s.nodes[static_cast<size_t>(b)].scale = glm::vec3(2, 0.5f, 3);
  const Primitive box = test::makePrimitive(
      {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {-1, 1, 1}, {1, 1, 1}});
  Primitive morphed = box;
  morphed.targets.push_back(MorphTarget{std::vector<glm::vec3>(8, glm::vec3(0, 6, 0)),
                                        std::vector<glm::vec3>(8, glm::vec3(0))});
  s.nodes[static_cast<size_t>(a)].mesh = test::addMesh(s, {box});
  s.nodes[static_cast<size_t>(b)].mesh = test::addMesh(s, {morphed});
  s.meshes[1].weights = {1.0f};  // the default weight lifts the morphed box by 6 (object space)
  Pose pose = makePose(s);
  evaluatePose(s, 0.0, pose);
  const Bounds bounds = sceneBounds(s, pose);
  EXPECT_NEAR(bounds.max.y, -1 + 4 + 0.5f * 7, 1e-5f);  // the morph counted: (1 + 6) * 0.5 + 4 - 1
  for (float aspect : {16.0f / 9.0f, 1.0f, 0.5f}) {
    const CameraPose c = framingCamera(bounds, aspect);
    float maxEdge = 0.0f;
    for (int node : {a, b}) {
      const Primitive& prim = s.meshes[static_cast<size_t>(s.nodes[static_cast<size_t>(node)].mesh)].primitives[0];
      for (size_t v = 0; v < prim.positions.size(); ++v) {
        glm::vec3 p = prim.positions[v];
        if (!prim.targets.empty()) p += prim.targets[0].positions[v];
        const glm::vec4 clip = c.proj * c.view * pose.world[static_cast<size_t>(node)] * glm::vec4(p, 1.0f);
        const glm::vec3 ndc = glm::vec3(clip) / clip.w;
        EXPECT_GT(clip.w, 0.0f);
        EXPECT_LE(std::abs(ndc.x), 1.0f) << "aspect " << aspect;
        EXPECT_LE(std::abs(ndc.y), 1.0f) << "aspect " << aspect;
        EXPECT_GE(ndc.z, 0.0f);
        EXPECT_LE(ndc.z, 1.0f);
        maxEdge = std::max({maxEdge, std::abs(ndc.x), std::abs(ndc.y)});
      }
    }
    // Not absurdly far: the sphere fits, so the box fills a good part of the view.
    EXPECT_GT(maxEdge, 0.3f) << "aspect " << aspect;
    std::printf("framing aspect %.3f: largest |NDC x|,|y| of a vertex %.3f\n", aspect, maxEdge);
  }
}

TEST(DemoCamera, BadCameraIsNamed) {
  Scene s;
  s.path = "cam.gltf";
  s.cameras.resize(1);
  s.cameras[0].name = "top";
  s.cameras[0].perspective = false;
  s.cameras[0].znear = 1.0f;
  s.cameras[0].zfar = 1.0f;
  const Status st = validateCameras(s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("camera 0 'top': orthographic zfar"), std::string::npos) << st.error().message;
}

}  // namespace
}  // namespace postfx::demo
