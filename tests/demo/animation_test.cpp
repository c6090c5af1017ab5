// Animation sampling and posing against values computed by hand.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

#include "scene/animation.hpp"
#include "scene_fixtures.hpp"

namespace postfx::demo {
namespace {

using test::addChannel;
using test::addNode;
using test::cat;
using test::quatXyzw;

constexpr float kPi = 3.14159265358979f;

Pose posed(const Scene& s, double t, AnimationClock clock = AnimationClock::Loop) {
  EXPECT_TRUE(validateHierarchy(s).ok());
  const Status st = validateAnimations(s);
  EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().describe());
  Pose p = makePose(s);
  evaluatePose(s, t, p, clock);
  return p;
}

void expectVec(const glm::vec3& got, const glm::vec3& want, float tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

TEST(DemoAnimation, LinearTranslationLerps) {
  Scene s;
  const int n = addNode(s, -1);
  addChannel(s, n, AnimPath::Translation, Interpolation::Linear, {0.0f, 2.0f}, {0, 0, 0, 4, 2, -2}, 3);
  // t = 0.5: u = 0.25 -> 0.25 * (4, 2, -2) = (1, 0.5, -0.5).
  expectVec(posed(s, 0.5).translation[0], {1.0f, 0.5f, -0.5f}, 1e-6f);
  expectVec(posed(s, 0.5).world[0][3], {1.0f, 0.5f, -0.5f}, 1e-6f);
}

// The previous frame's pose never wraps a loop: at the loop point and just
// after it, the previous pose is the loop's start (no teleport from its end);
// inside the loop it is the pose at now - dt. (Without this, frame 0 of a
// looping scene smeared the whole frame in a velocity blur.)
TEST(DemoAnimation, PreviousPoseNeverWrapsTheLoop) {
  Scene s;
  const int n = addNode(s, -1);
  addChannel(s, n, AnimPath::Translation, Interpolation::Linear, {0.0f, 2.0f}, {0, 0, 0, 4, 0, 0}, 3);
  Pose prev = makePose(s);
  evaluatePreviousPose(s, 0.0, 0.1, prev);
  EXPECT_FLOAT_EQ(prev.translation[0].x, 0.0f) << "loop start: no motion, not the end of the loop";
  evaluatePreviousPose(s, 2.05, 0.1, prev);  // wrapped now = 0.05; previous clamps to the loop start
  EXPECT_FLOAT_EQ(prev.translation[0].x, 0.0f);
  evaluatePreviousPose(s, 1.0, 0.25, prev);
  EXPECT_NEAR(prev.translation[0].x, 1.5f, 1e-6f);
  EXPECT_NEAR(posed(s, 1.95).translation[0].x, 3.9f, 1e-5f) << "plain evaluation at now - dt would wrap to here";
}

TEST(DemoAnimation, StepHoldsTheKeyUntilTheNext) {
  Scene s;
  const int n = addNode(s, -1);
  addChannel(s, n, AnimPath::Scale, Interpolation::Step, {0.0f, 1.0f, 3.0f}, {1, 1, 1, 5, 5, 5, 9, 9, 9}, 3);
  EXPECT_FLOAT_EQ(posed(s, 0.99, AnimationClock::Clamp).scale[0].x, 1.0f);
  EXPECT_FLOAT_EQ(posed(s, 1.0, AnimationClock::Clamp).scale[0].x, 5.0f);
  EXPECT_FLOAT_EQ(posed(s, 2.9, AnimationClock::Clamp).scale[0].x, 5.0f);
  EXPECT_FLOAT_EQ(posed(s, 3.5, AnimationClock::Clamp).scale[0].x, 9.0f);
}

TEST(DemoAnimation, CubicSplineIsHermiteWithTangentsScaledByTheInterval) {
  Scene s;
  const int n = addNode(s, -1);
  // Keys at t = 1 and 3 (interval h = 2), x only: v0 = 0 with out-tangent
  // b0 = 1, v1 = 2 with in-tangent a1 = -1. Layout per key: a, v, b.
  addChannel(s, n, AnimPath::Translation, Interpolation::CubicSpline, {1.0f, 3.0f},
             cat({{9, 0, 0}, {0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {2, 0, 0}, {9, 0, 0}}), 3);
  // u = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125
  //   p = 0.125*2*1 + 0.5*2 + (-0.125)*2*(-1) = 0.25 + 1 + 0.25 = 1.5
  EXPECT_NEAR(posed(s, 2.0).translation[0].x, 1.5f, 1e-6f);
  // u = 0.25: h10 = 0.140625, h01 = 0.15625, h11 = -0.046875
  //   p = 0.28125 + 0.3125 + 0.09375 = 0.6875
  EXPECT_NEAR(posed(s, 1.5).translation[0].x, 0.6875f, 1e-6f);
  // Outside the keys: the key values, never the tangents (9).
  EXPECT_FLOAT_EQ(posed(s, 0.5).translation[0].x, 0.0f);
  EXPECT_FLOAT_EQ(posed(s, 7.0, AnimationClock::Clamp).translation[0].x, 2.0f);
}

TEST(DemoAnimation, CubicSplineRotationIsNormalised) {
  Scene s;
  const int n = addNode(s, -1);
  const std::vector<float> zero{0, 0, 0, 0};
  addChannel(s, n, AnimPath::Rotation, Interpolation::CubicSpline, {0.0f, 1.0f},
             cat({zero, quatXyzw(0.0f, {0, 1, 0}), zero, zero, quatXyzw(2.0f, {0, 1, 0}), zero}), 4);
  const glm::quat q = posed(s, 0.5).rotation[0];
  EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::angle(q), 1.0f, 1e-5f);  // symmetric Hermite with zero tangents: halfway
}

TEST(DemoAnimation, SlerpTakesTheShortestArc) {
  Scene s;
  const int n = addNode(s, -1);
  // The second key is -q(90 deg about Y): the same rotation, on the far side
  // of the 4-sphere. Halfway must be 45 degrees, not 135.
  std::vector<float> far = quatXyzw(kPi / 2, {0, 1, 0});
  for (float& c : far) c = -c;
  addChannel(s, n, AnimPath::Rotation, Interpolation::Linear, {0.0f, 1.0f}, cat({quatXyzw(0.0f, {0, 1, 0}), far}), 4);
  const glm::quat q = posed(s, 0.5).rotation[0];
  const glm::vec3 x = q * glm::vec3(1, 0, 0);
  expectVec(x, {std::cos(kPi / 4), 0.0f, -std::sin(kPi / 4)}, 1e-6f);
}

TEST(DemoAnimation, SlerpHasConstantAngularSpeed) {
  Scene s;
  const int n = addNode(s, -1);
  addChannel(s, n, AnimPath::Rotation, Interpolation::Linear, {0.0f, 4.0f},
             cat({quatXyzw(0.0f, {0, 0, 1}), quatXyzw(2.0f * kPi / 3, {0, 0, 1})}), 4);
  for (int i = 1; i < 4; ++i) {
    const glm::quat q = posed(s, i).rotation[0];
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
    const glm::vec3 x = q * glm::vec3(1, 0, 0);
    const float angle = std::atan2(x.y, x.x);  // 30, 60, 90 degrees
    EXPECT_NEAR(angle, i * kPi / 6, 1e-5f) << "t = " << i;
  }
}

TEST(DemoAnimation, TimesOutsideTheKeysClamp) {
  Scene s;
  const int n = addNode(s, -1);
  addChannel(s, n, AnimPath::Translation, Interpolation::Linear, {1.0f, 2.0f}, {3, 0, 0, 7, 0, 0}, 3);
  EXPECT_FLOAT_EQ(posed(s, 0.25).translation[0].x, 3.0f);  // before the first key (loop: 0.25 of 2 s)
  EXPECT_FLOAT_EQ(posed(s, -5.0, AnimationClock::Clamp).translation[0].x, 3.0f);
  EXPECT_FLOAT_EQ(posed(s, 10.0, AnimationClock::Clamp).translation[0].x, 7.0f);
}

TEST(DemoAnimation, LoopWrapsEachAnimationOnItsOwnDuration) {
  Scene s;
  const int a = addNode(s, -1);
  const int b = addNode(s, -1);
  addChannel(s, a, AnimPath::Translation, Interpolation::Linear, {0.0f, 2.0f}, {0, 0, 0, 4, 0, 0}, 3);
  addChannel(s, b, AnimPath::Translation, Interpolation::Linear, {0.0f, 3.0f}, {0, 0, 0, 3, 0, 0}, 3);
  const Pose p = posed(s, 2.5);
  EXPECT_NEAR(p.translation[0].x, 1.0f, 1e-6f);  // 2.5 mod 2 = 0.5 -> 1
  EXPECT_NEAR(p.translation[1].x, 2.5f, 1e-6f);  // 2.5 mod 3 = 2.5 -> 2.5
  EXPECT_NEAR(posed(s, -0.5).translation[0].x, 3.0f, 1e-6f);  // -0.5 wraps to 1.5
  EXPECT_NEAR(posed(s, 2.5, AnimationClock::Clamp).translation[0].x, 4.0f, 1e-6f);
}

TEST(DemoAnimation, WeightsChannelWithThreeTargets) {
  Scene s;
  const int n = addNode(s, -1);
  Primitive prim = test::makePrimitive({{0, 0, 0}});
  prim.targets.resize(3, MorphTarget{{{0, 0, 0}}, {{0, 0, 0}}});
  s.nodes[0].mesh = test::addMesh(s, {prim});
  addChannel(s, n, AnimPath::Weights, Interpolation::Linear, {0.0f, 1.0f}, {0, 1, 0.5f, 1, 0, 0.5f}, 3);
  const Pose p = posed(s, 0.25);
  ASSERT_EQ(p.weights[0].size(), 3u);
  EXPECT_NEAR(p.weights[0][0], 0.25f, 1e-6f);
  EXPECT_NEAR(p.weights[0][1], 0.75f, 1e-6f);
  EXPECT_NEAR(p.weights[0][2], 0.5f, 1e-6f);
}

TEST(DemoAnimation, ChildFollowsItsRotatingParent) {
  Scene s;
  // The child is listed first: world matrices must still go parent first.
  s.nodes.resize(2);
  s.nodes[0].parent = 1;
  s.nodes[0].translation = {1, 0, 0};
  s.nodes[1].children = {0};
  s.roots = {1};
  addChannel(s, 1, AnimPath::Rotation, Interpolation::Linear, {0.0f, 1.0f},
             cat({quatXyzw(0.0f, {0, 1, 0}), quatXyzw(kPi / 2, {0, 1, 0})}), 4);
  // Parent at angle a about Y maps (1,0,0) to (cos a, 0, -sin a).
  expectVec(posed(s, 0.5).world[0][3], {std::cos(kPi / 4), 0.0f, -std::sin(kPi / 4)}, 1e-6f);
  expectVec(posed(s, 1.0, AnimationClock::Clamp).world[0][3], {0.0f, 0.0f, -1.0f}, 1e-6f);  // (loop: 1.0 wraps to 0)
}

TEST(DemoAnimation, BadInputsAreNamed) {
  Scene s;
  s.path = "bad.gltf";
  const int n = addNode(s, -1);
  addChannel(s, n, AnimPath::Translation, Interpolation::CubicSpline, {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, 3);
  Status st = validateAnimations(s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("animation 0 sampler 0: 6 output values, expected 18"), std::string::npos)
      << st.error().message;

  Scene cyc;
  cyc.nodes.resize(2);
  cyc.nodes[0].parent = 1;
  cyc.nodes[0].children = {1};
  cyc.nodes[1].parent = 0;
  cyc.nodes[1].children = {0};
  st = validateHierarchy(cyc);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("cycle"), std::string::npos) << st.error().message;
}

}  // namespace
}  // namespace postfx::demo
