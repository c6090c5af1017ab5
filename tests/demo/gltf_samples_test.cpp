// Khronos glTF sample models load with the counts their files declare. The
// folder is the environment variable POSTFX_SAMPLE_GLTF_DIR when set, else the
// build's CMake cache variable of that name; skipped when neither names an
// existing folder.
#include "scene/gltf_loader.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace postfx::demo {
namespace {

std::filesystem::path sampleDir() {
  const char* env = std::getenv("POSTFX_SAMPLE_GLTF_DIR");
  return env && *env ? env : POSTFX_SAMPLE_GLTF_DIR;
}

Scene loadSample(const char* name) {
  const std::filesystem::path dir = sampleDir();
  auto scene = loadGltf((dir / name).string());
  EXPECT_TRUE(scene.ok()) << scene.error().describe();
  return scene.ok() ? std::move(*scene) : Scene{};
}

#define SKIP_WITHOUT_SAMPLES()                                                                   \
  if (!std::filesystem::is_directory(sampleDir()))                                               \
  GTEST_SKIP() << "sample glTF folder " << sampleDir() << " is not set or absent (set POSTFX_SAMPLE_GLTF_DIR)"

TEST(GltfSamples, BoxAnimated) {
  SKIP_WITHOUT_SAMPLES();
  const Scene s = loadSample("BoxAnimated.gltf");
  EXPECT_EQ(s.nodes.size(), 4u);
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.roots, (std::vector<int>{3, 0}));
  ASSERT_EQ(s.animations.size(), 2u);
  EXPECT_EQ(s.animations[0].channels[0].path, AnimPath::Rotation);
  EXPECT_FLOAT_EQ(s.animations[0].duration, 2.5f);
  EXPECT_NEAR(s.animations[1].duration, 3.70833f, 1e-5f);
  EXPECT_EQ(s.meshes[0].primitives[0].indices.size(), 186u);
  EXPECT_TRUE(s.skins.empty());
}

TEST(GltfSamples, SimpleMorph) {
  SKIP_WITHOUT_SAMPLES();
  const Scene s = loadSample("SimpleMorph.gltf");
  EXPECT_EQ(s.nodes.size(), 1u);
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.meshes[0].primitives[0].targets.size(), 2u);
  EXPECT_EQ(s.meshes[0].weights, (std::vector<float>{0.5f, 0.5f}));
  ASSERT_EQ(s.animations.size(), 1u);
  EXPECT_EQ(s.animations[0].channels[0].path, AnimPath::Weights);
  EXPECT_EQ(s.animations[0].samplers[0].components, 2u);
  EXPECT_FLOAT_EQ(s.animations[0].duration, 4.0f);
}

TEST(GltfSamples, SimpleSkin) {
  SKIP_WITHOUT_SAMPLES();
  const Scene s = loadSample("SimpleSkin.gltf");
  EXPECT_EQ(s.nodes.size(), 3u);
  ASSERT_EQ(s.skins.size(), 1u);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.skins[0].joints.size(), 2u);
  EXPECT_EQ(s.skins[0].inverseBind[1][3], glm::vec4(0, -1, 0, 1));
  ASSERT_EQ(s.animations.size(), 1u);
  EXPECT_FLOAT_EQ(s.animations[0].duration, 5.5f);
  const auto& p = s.meshes[0].primitives[0];
  EXPECT_EQ(p.joints.size(), p.positions.size());
  for (const auto& w : p.weights) EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-6f);
}

}  // namespace
}  // namespace postfx::demo
