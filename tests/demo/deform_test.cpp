// Morph targets and skinning against positions and normals computed by hand.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "scene/deform.hpp"
#include "scene_fixtures.hpp"

namespace postfx::demo {
namespace {

constexpr float kPi = 3.14159265358979f;

void expectVec(const glm::vec3& got, const glm::vec3& want, float tol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

TEST(DemoDeform, MorphWeightsZeroHalfOne) {
  Primitive prim = test::makePrimitive({{1, 0, 0}});
  prim.targets.push_back(MorphTarget{{{0, 2, 0}}, {{0, 1, -1}}});
  std::vector<glm::vec3> pos, nrm;
  const float w0[] = {0.0f}, wHalf[] = {0.5f}, w1[] = {1.0f};
  deformPrimitive(prim, w0, nullptr, pos, nrm);
  expectVec(pos[0], {1, 0, 0}, 0.0f);
  expectVec(nrm[0], {0, 0, 1}, 0.0f);
  deformPrimitive(prim, wHalf, nullptr, pos, nrm);
  expectVec(pos[0], {1, 1, 0}, 1e-6f);
  // n = (0,0,1) + 0.5 (0,1,-1) = (0, 0.5, 0.5), renormalised.
  expectVec(nrm[0], {0, std::sqrt(0.5f), std::sqrt(0.5f)}, 1e-6f);
  deformPrimitive(prim, w1, nullptr, pos, nrm);
  expectVec(pos[0], {1, 2, 0}, 1e-6f);
  expectVec(nrm[0], {0, 1, 0}, 1e-6f);
}

// Two joints: joint 0 at the origin, joint 1 one unit up (bind pose), so
// inverseBind(1) = translate(0, -1, 0). Joint 1 bends 90 degrees about Z.
// A vertex at (0, 2, 0) weighted 50/50:
//   J0 p = (0, 2, 0)
//   J1 p = T(0,1,0) Rz(90) T(0,-1,0) (0,2,0) = T(0,1,0) Rz(90) (0,1,0)
//        = T(0,1,0) (-1, 0, 0) = (-1, 1, 0)
//   p' = 0.5 (0,2,0) + 0.5 (-1,1,0) = (-0.5, 1.5, 0)
// Normal (1,0,0): blended 3x3 = 0.5 (I + Rz(90)), a rotation by 45 degrees
// scaled by sqrt(2)/2, whose inverse transpose turns it by 45 degrees:
//   n' = (cos 45, sin 45, 0).
TEST(DemoDeform, TwoJointSkinBendsAVertex) {
  Skin skin;
  skin.joints = {0, 1};
  skin.inverseBind = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0))};
  const glm::mat4 world[2] = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) *
                                                   glm::rotate(glm::mat4(1.0f), kPi / 2, glm::vec3(0, 0, 1))};
  JointMatrices joints;
  computeJointMatrices(skin, world, joints);
  Primitive prim = test::makePrimitive({{0, 2, 0}, {0, 0.5f, 0}});
  prim.normals = {{1, 0, 0}, {1, 0, 0}};
  prim.joints = {{0, 1, 0, 0}, {0, 7, 0, 0}};  // vertex 1: unused influence names joint 7
  prim.weights = {{0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}};
  std::vector<glm::vec3> pos, nrm;
  deformPrimitive(prim, {}, &joints, pos, nrm);
  expectVec(pos[0], {-0.5f, 1.5f, 0}, 1e-6f);
  expectVec(nrm[0], {std::sqrt(0.5f), std::sqrt(0.5f), 0}, 1e-6f);
  expectVec(pos[1], {0, 0.5f, 0}, 1e-6f);  // fully on the unmoved joint 0
  expectVec(nrm[1], {1, 0, 0}, 1e-6f);
}

TEST(DemoDeform, NormalsUseTheInverseTranspose) {
  Skin skin;
  skin.joints = {0};
  skin.inverseBind = {glm::mat4(1.0f)};
  const glm::mat4 world[1] = {glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1))};
  JointMatrices joints;
  computeJointMatrices(skin, world, joints);
  Primitive prim = test::makePrimitive({{1, 1, 0}});
  prim.normals = {glm::normalize(glm::vec3(1, 1, 0))};
  prim.joints = {{0, 0, 0, 0}};
  prim.weights = {{1, 0, 0, 0}};
  std::vector<glm::vec3> pos, nrm;
  deformPrimitive(prim, {}, &joints, pos, nrm);
  expectVec(pos[0], {2, 1, 0}, 1e-6f);
  // inverse transpose diag(1/2, 1, 1): (1,1,0) -> (0.5, 1, 0), renormalised.
  expectVec(nrm[0], glm::normalize(glm::vec3(0.5f, 1, 0)), 1e-6f);
}

TEST(DemoDeform, MorphThenSkin) {
  Skin skin;
  skin.joints = {0};
  skin.inverseBind = {glm::mat4(1.0f)};
  const glm::mat4 world[1] = {glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0))};
  JointMatrices joints;
  computeJointMatrices(skin, world, joints);
  Primitive prim = test::makePrimitive({{0, 0, 0}});
  prim.targets.push_back(MorphTarget{{{0, 0, 4}}, {{0, 0, 0}}});
  prim.joints = {{0, 0, 0, 0}};
  prim.weights = {{1, 0, 0, 0}};
  std::vector<glm::vec3> pos, nrm;
  const float w[] = {0.5f};
  deformPrimitive(prim, w, &joints, pos, nrm);
  expectVec(pos[0], {10, 0, 2}, 1e-6f);  // (0,0,0) + 0.5 (0,0,4), then moved by the joint
}

TEST(DemoDeform, SizedOutputsAreReused) {
  Primitive prim = test::makePrimitive({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  std::vector<glm::vec3> pos, nrm;
  deformPrimitive(prim, {}, nullptr, pos, nrm);
  const glm::vec3* p = pos.data();
  const glm::vec3* n = nrm.data();
  deformPrimitive(prim, {}, nullptr, pos, nrm);
  EXPECT_EQ(pos.data(), p);
  EXPECT_EQ(nrm.data(), n);
}

TEST(DemoDeform, JointOutsideTheSkinIsNamed) {
  Scene s;
  s.path = "skin.gltf";
  const int n = test::addNode(s, -1);
  Primitive prim = test::makePrimitive({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  prim.joints = {{0, 0, 0, 0}, {3, 0, 0, 0}, {0, 0, 0, 0}};
  prim.weights = {{1, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
  s.nodes[0].mesh = test::addMesh(s, {prim});
  s.nodes[0].skin = 0;
  s.skins.push_back(Skin{"", {n}, {glm::mat4(1.0f)}, -1});
  const Status st = validateDeform(s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("vertex 1: joint 3 outside skin 0 (1 joints)"), std::string::npos)
      << st.error().message;
}

}  // namespace
}  // namespace postfx::demo
