// The bundled demo scene (demo/scene_gen): the build-time files exist, the
// generator writes the same bytes on every run, tinygltf loads the .gltf and
// the .glb cleanly, and the file's content is what bundled_scene_spec.hpp
// promises (names, exact motion, well-formed skin and morph targets).
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "scene_gen/bundled_scene.hpp"
#include "scene_gen/bundled_scene_spec.hpp"

namespace {

namespace fs = std::filesystem;
namespace spec = postfx::demo::bundled;

std::vector<uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

// Byte equality, reported as sizes and the first differing offset.
::testing::AssertionResult sameBytes(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  if (a == b) return ::testing::AssertionSuccess();
  const auto diff = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size() << ", first difference at byte "
                                       << (diff.first - a.begin());
}

// Runs the generator; returns its exit status, its stderr in `stderrText`.
int runGenerator(const std::string& args, std::string& stderrText) {
  const fs::path work = POSTFX_SCENE_GEN_WORK_DIR;
  fs::create_directories(work);
  // One file per test: ctest may run the tests of this binary in parallel.
  const fs::path errFile =
      work / (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".stderr");
  const std::string command = std::string("\"") + POSTFX_DEMO_SCENE_GEN + "\" " + args + " 2> \"" +
                              errFile.string() + "\"";
  const int status = std::system(command.c_str());
  const std::vector<uint8_t> err = readBytes(errFile);
  stderrText.assign(err.begin(), err.end());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool load(tinygltf::Model& model, const fs::path& path, std::string& err, std::string& warn) {
  tinygltf::TinyGLTF loader;
  return path.extension() == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                                    : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
}

// A float accessor's elements, flattened (tightly packed views only, as the generator writes).
std::vector<float> floats(const tinygltf::Model& m, int accessorIndex) {
  const tinygltf::Accessor& a = m.accessors.at(size_t(accessorIndex));
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const tinygltf::BufferView& view = m.bufferViews.at(size_t(a.bufferView));
  EXPECT_EQ(view.byteStride, 0u);
  const size_t n = a.count * size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
  EXPECT_LE(a.byteOffset + n * sizeof(float), view.byteLength);
  std::vector<float> out(n);
  std::memcpy(out.data(), m.buffers.at(size_t(view.buffer)).data.data() + view.byteOffset + a.byteOffset,
              n * sizeof(float));
  return out;
}

int nodeNamed(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return int(i);
  return -1;
}

// The sampler animating (node, path) in the one animation; nullptr if none.
const tinygltf::AnimationSampler* samplerFor(const tinygltf::Model& m, const std::string& node,
                                            const std::string& path) {
  const int n = nodeNamed(m, node);
  for (const tinygltf::AnimationChannel& c : m.animations.at(0).channels)
    if (c.target_node == n && c.target_path == path) return &m.animations[0].samplers.at(size_t(c.sampler));
  return nullptr;
}

glm::dquat quatAt(const std::vector<float>& v, size_t key) {  // file order x, y, z, w
  return glm::dquat(v[key * 4 + 3], v[key * 4 + 0], v[key * 4 + 1], v[key * 4 + 2]);
}

class BundledScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string err, warn;
    ok_ = load(model_, fs::path(POSTFX_DEMO_SCENE_DIR) / spec::kGltfFile, err, warn);
    loadMessages_ = err + warn;
  }
  void SetUp() override { ASSERT_TRUE(ok_) << loadMessages_; }
  static inline tinygltf::Model model_;
  static inline bool ok_ = false;
  static inline std::string loadMessages_;
};

TEST(BundledSceneFiles, BuildTimeFilesEqualAnInMemoryBuild) {
  const fs::path dir = POSTFX_DEMO_SCENE_DIR;
  const auto files = postfx::demo::scene_gen::buildBundledScene();
  EXPECT_TRUE(sameBytes(readBytes(dir / spec::kGltfFile), bytesOf(files.gltf))) << spec::kGltfFile;
  EXPECT_TRUE(sameBytes(readBytes(dir / spec::kBinFile), files.bin)) << spec::kBinFile;
  EXPECT_TRUE(sameBytes(readBytes(dir / spec::kGlbFile), files.glb)) << spec::kGlbFile;
  // "Keep the scene small": a few thousand triangles.
  std::printf("bundled scene: %zu triangles, .bin %zu bytes, .glb %zu bytes\n", files.triangleCount,
              files.bin.size(), files.glb.size());
  EXPECT_GT(files.triangleCount, 1000u);
  EXPECT_LT(files.triangleCount, 6000u);
}

TEST(BundledSceneFiles, TwoGeneratorRunsWriteIdenticalBytes) {
  const fs::path work = POSTFX_SCENE_GEN_WORK_DIR;
  fs::remove_all(work / "run_a");
  fs::remove_all(work / "run_b");
  std::string err;
  ASSERT_EQ(runGenerator("\"" + (work / "run_a").string() + "\"", err), 0) << err;
  ASSERT_EQ(runGenerator("\"" + (work / "run_b").string() + "\"", err), 0) << err;
  for (const char* name : {spec::kGltfFile, spec::kBinFile, spec::kGlbFile}) {
    const std::vector<uint8_t> a = readBytes(work / "run_a" / name), b = readBytes(work / "run_b" / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_TRUE(sameBytes(a, b)) << name << " differs between two runs";
    EXPECT_TRUE(sameBytes(a, readBytes(fs::path(POSTFX_DEMO_SCENE_DIR) / name))) << name << " differs from the build's";
  }
}

TEST(BundledSceneFiles, GeneratorRejectsBadArgumentsClearly) {
  std::string err;
  EXPECT_EQ(runGenerator("", err), 2);
  EXPECT_NE(err.find("usage: postfx-demo-scene-gen OUT_DIR"), std::string::npos) << err;
  // An output folder below a regular file cannot be created.
  const fs::path blocker = fs::path(POSTFX_SCENE_GEN_WORK_DIR) / "a_file";
  std::ofstream(blocker) << "x";
  EXPECT_EQ(runGenerator("\"" + (blocker / "scene").string() + "\"", err), 1);
  EXPECT_NE(err.find((blocker / "scene").string()), std::string::npos) << err;
}

TEST(BundledSceneFiles, GltfAndGlbLoadWithoutErrorsOrWarningsAndAgree) {
  tinygltf::Model gltf, glb;
  std::string err, warn;
  ASSERT_TRUE(load(gltf, fs::path(POSTFX_DEMO_SCENE_DIR) / spec::kGltfFile, err, warn)) << err;
  EXPECT_EQ(err, "");
  EXPECT_EQ(warn, "");
  ASSERT_TRUE(load(glb, fs::path(POSTFX_DEMO_SCENE_DIR) / spec::kGlbFile, err, warn)) << err;
  EXPECT_EQ(err, "");
  EXPECT_EQ(warn, "");
  ASSERT_EQ(gltf.buffers.size(), 1u);
  ASSERT_EQ(glb.buffers.size(), 1u);
  EXPECT_TRUE(sameBytes(gltf.buffers[0].data, glb.buffers[0].data));
  EXPECT_EQ(gltf.nodes.size(), glb.nodes.size());
  EXPECT_EQ(gltf.accessors.size(), glb.accessors.size());
  EXPECT_EQ(gltf.animations.at(0).channels.size(), glb.animations.at(0).channels.size());
  ASSERT_EQ(gltf.images.size(), 1u);
  EXPECT_EQ(gltf.images[0].width, int(spec::kGroundTextureSize));  // the embedded PNG decodes
  EXPECT_EQ(gltf.images[0].height, int(spec::kGroundTextureSize));
  EXPECT_TRUE(sameBytes(gltf.images[0].image, glb.images.at(0).image));
}

// The GLB container by hand (tinygltf accepts some malformed ones): header,
// a JSON chunk padded with spaces, a BIN chunk holding the .bin's bytes padded
// with zeros, lengths multiples of 4 adding up to the file size.
TEST(BundledSceneFiles, GlbContainerIsWellFormed) {
  const std::vector<uint8_t> glb = readBytes(fs::path(POSTFX_DEMO_SCENE_DIR) / spec::kGlbFile);
  const std::vector<uint8_t> bin = readBytes(fs::path(POSTFX_DEMO_SCENE_DIR) / spec::kBinFile);
  auto u32 = [&](size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, glb.data() + at, 4);  // little-endian host, as GLB is
    return v;
  };
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(u32(0), 0x46546C67u);  // "glTF"
  EXPECT_EQ(u32(4), 2u);
  EXPECT_EQ(u32(8), glb.size());
  const uint32_t jsonLength = u32(12);
  EXPECT_EQ(jsonLength % 4, 0u);
  EXPECT_EQ(u32(16), 0x4E4F534Au);  // "JSON"
  ASSERT_LE(20u + jsonLength + 8u, glb.size());
  const uint8_t last = glb[20 + jsonLength - 1];
  EXPECT_TRUE(last == '}' || last == ' ');
  const size_t binAt = 20 + jsonLength;
  const uint32_t binLength = u32(binAt);
  EXPECT_EQ(binLength % 4, 0u);
  EXPECT_EQ(u32(binAt + 4), 0x004E4942u);  // "BIN\0"
  EXPECT_EQ(binAt + 8 + binLength, glb.size());
  ASSERT_GE(binLength, bin.size());
  EXPECT_LT(binLength - bin.size(), 4u);
  const auto binStart = glb.begin() + long(binAt + 8);
  EXPECT_TRUE(sameBytes(std::vector<uint8_t>(binStart, binStart + long(bin.size())), bin));
}

TEST_F(BundledScene, EveryNamedNodeExistsOnceWithItsMeshOrCamera) {
  for (const char* name : spec::kNamedNodes) {
    EXPECT_EQ(std::count_if(model_.nodes.begin(), model_.nodes.end(), [&](auto& n) { return n.name == name; }), 1)
        << name;
    const int n = nodeNamed(model_, name);
    if (n < 0) continue;
    if (std::string(name) == spec::kCamera)
      EXPECT_GE(model_.nodes[size_t(n)].camera, 0);
    else
      EXPECT_GE(model_.nodes[size_t(n)].mesh, 0) << name;
  }
  for (const char* joint : spec::kTentacleJoints) EXPECT_GE(nodeNamed(model_, joint), 0) << joint;
  ASSERT_EQ(model_.animations.size(), 1u);
  EXPECT_EQ(model_.animations[0].name, spec::kAnimationName);
}

TEST_F(BundledScene, MoverTranslatesAtExactlyTheStatedSpeed) {
  const auto* s = samplerFor(model_, spec::kMover, "translation");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->interpolation, "LINEAR");
  const std::vector<float> t = floats(model_, s->input), v = floats(model_, s->output);
  ASSERT_EQ(t.size(), 2u);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(t[0], 0.0f);
  EXPECT_EQ(t[1], float(spec::kDuration));
  for (int c = 0; c < 3; ++c) EXPECT_EQ(v[size_t(c)], float(spec::kMoverStart[size_t(c)])) << c;
  // Exact: computed in float from the stored keys, no tolerance.
  EXPECT_EQ((v[3] - v[0]) / (t[1] - t[0]), float(spec::kMoverSpeed));
  EXPECT_EQ(v[4], v[1]);
  EXPECT_EQ(v[5], v[2]);
  const auto& node = model_.nodes[size_t(nodeNamed(model_, spec::kMover))];
  ASSERT_EQ(node.translation.size(), 3u);
  EXPECT_EQ(float(node.translation[0]), float(spec::kMoverStart[0]));
}

TEST_F(BundledScene, SpinnerKeysAreAtMost90DegreesApartAtTheStatedRate) {
  const auto* s = samplerFor(model_, spec::kSpinner, "rotation");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->interpolation, "LINEAR");
  const std::vector<float> t = floats(model_, s->input), v = floats(model_, s->output);
  ASSERT_EQ(t.size(), spec::kSpinKeyCount);
  ASSERT_EQ(v.size(), 4 * t.size());
  double worstRate = 0.0, worstAngle = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const glm::dquat q = quatAt(v, k);
    EXPECT_EQ(q.x, 0.0);  // the axis is exactly +Y
    EXPECT_EQ(q.z, 0.0);
    EXPECT_GT(q.y, -1e-7);
    worstAngle = std::max(worstAngle, std::abs(2.0 * std::atan2(q.y, q.w) - spec::kSpinRate * t[k]));
    if (k == 0) continue;
    const double dot = glm::dot(quatAt(v, k - 1), q);
    EXPECT_GT(dot, 0.0) << "key " << k << ": slerp would take the long way";
    const double step = 2.0 * std::acos(std::min(1.0, dot));
    EXPECT_LE(step, spec::kPi / 2 + 1e-6) << "keys " << k - 1 << ", " << k;
    worstRate = std::max(worstRate, std::abs(step / (t[k] - t[k - 1]) - spec::kSpinRate));
  }
  // Keys are float quaternions: angles good to ~1e-7 rad, rates to ~1e-6 rad/s.
  std::printf("spinner: worst key angle error %.3g rad, worst rate error %.3g rad/s\n", worstAngle, worstRate);
  EXPECT_LT(worstAngle, 1e-6);
  EXPECT_LT(worstRate, 1e-5);
  EXPECT_EQ(t.back(), float(spec::kDuration));
}

TEST_F(BundledScene, CameraMatchesItsKeysAndProjection) {
  const auto& node = model_.nodes[size_t(nodeNamed(model_, spec::kCamera))];
  const tinygltf::Camera& cam = model_.cameras.at(size_t(node.camera));
  EXPECT_EQ(cam.type, "perspective");
  EXPECT_DOUBLE_EQ(cam.perspective.yfov, spec::kCameraYfov);
  EXPECT_DOUBLE_EQ(cam.perspective.znear, spec::kCameraZnear);
  EXPECT_DOUBLE_EQ(cam.perspective.zfar, spec::kCameraZfar);
  const auto* ts = samplerFor(model_, spec::kCamera, "translation");
  const auto* rs = samplerFor(model_, spec::kCamera, "rotation");
  ASSERT_TRUE(ts && rs);
  EXPECT_EQ(ts->interpolation, "LINEAR");
  EXPECT_EQ(rs->interpolation, "LINEAR");
  const std::vector<float> tt = floats(model_, ts->input), tv = floats(model_, ts->output);
  const std::vector<float> rt = floats(model_, rs->input), rv = floats(model_, rs->output);
  ASSERT_EQ(tt.size(), 2u);
  ASSERT_EQ(rt.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(tt[k], float(spec::kCameraKeyTimes[k]));
    EXPECT_EQ(rt[k], float(spec::kCameraKeyTimes[k]));
    for (size_t c = 0; c < 3; ++c) EXPECT_EQ(tv[k * 3 + c], float(spec::kCameraPositions[k][c]));
    const glm::dquat want = glm::angleAxis(spec::kCameraYaw[k], glm::dvec3(0, 1, 0)) *
                            glm::angleAxis(spec::kCameraPitch, glm::dvec3(1, 0, 0));
    EXPECT_NEAR(glm::dot(want, quatAt(rv, k)), 1.0, 1e-6) << "rotation key " << k;
  }
}

TEST_F(BundledScene, EverySamplerSpansTheDurationWithWellFormedOutput) {
  bool seen[3] = {false, false, false};  // LINEAR, STEP, CUBICSPLINE
  for (const tinygltf::AnimationSampler& s : model_.animations.at(0).samplers) {
    const std::vector<float> t = floats(model_, s.input);
    ASSERT_GE(t.size(), 2u);
    EXPECT_EQ(t.front(), 0.0f);
    EXPECT_EQ(t.back(), float(spec::kDuration));
    for (size_t k = 1; k < t.size(); ++k) EXPECT_LT(t[k - 1], t[k]);
    const size_t perKey = s.interpolation == "CUBICSPLINE" ? 3 : 1;
    seen[s.interpolation == "LINEAR" ? 0 : s.interpolation == "STEP" ? 1 : 2] = true;
    const tinygltf::Accessor& out = model_.accessors[size_t(s.output)];
    if (out.type == TINYGLTF_TYPE_SCALAR)  // morph weights: one per target per key
      EXPECT_EQ(out.count, t.size() * perKey * 2);
    else
      EXPECT_EQ(out.count, t.size() * perKey);
  }
  EXPECT_TRUE(seen[0] && seen[1] && seen[2]) << "LINEAR, STEP and CUBICSPLINE all appear";
  const auto* lamp = samplerFor(model_, spec::kLamp, "scale");
  ASSERT_NE(lamp, nullptr);
  EXPECT_EQ(lamp->interpolation, "STEP");
  for (const char* joint : spec::kTentacleJoints) {
    const auto* s = samplerFor(model_, joint, "rotation");
    ASSERT_NE(s, nullptr) << joint;
    EXPECT_EQ(s->interpolation, "CUBICSPLINE") << joint;
  }
}

TEST_F(BundledScene, TentacleSkinIsWellFormed) {
  const auto& node = model_.nodes[size_t(nodeNamed(model_, spec::kTentacle))];
  ASSERT_GE(node.skin, 0);
  const tinygltf::Skin& skin = model_.skins[size_t(node.skin)];
  ASSERT_EQ(skin.joints.size(), spec::kTentacleJoints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j)
    EXPECT_EQ(model_.nodes[size_t(skin.joints[j])].name, spec::kTentacleJoints[j]);
  const tinygltf::Primitive& prim = model_.meshes[size_t(node.mesh)].primitives.at(0);
  const size_t vertices = model_.accessors[size_t(prim.attributes.at("POSITION"))].count;
  const tinygltf::Accessor& joints = model_.accessors[size_t(prim.attributes.at("JOINTS_0"))];
  ASSERT_EQ(joints.count, vertices);
  ASSERT_EQ(joints.type, TINYGLTF_TYPE_VEC4);
  ASSERT_EQ(joints.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const tinygltf::BufferView& jv = model_.bufferViews[size_t(joints.bufferView)];
  std::vector<uint16_t> ji(vertices * 4);
  std::memcpy(ji.data(), model_.buffers[0].data.data() + jv.byteOffset + joints.byteOffset, ji.size() * 2);
  const std::vector<float> w = floats(model_, prim.attributes.at("WEIGHTS_0"));
  ASSERT_EQ(w.size(), vertices * 4);
  double worstSum = 0.0;
  size_t blended = 0;
  for (size_t v = 0; v < vertices; ++v) {
    double sum = 0.0;
    int influences = 0;
    for (size_t c = 0; c < 4; ++c) {
      EXPECT_LT(ji[v * 4 + c], skin.joints.size());
      EXPECT_GE(w[v * 4 + c], 0.0f);
      sum += w[v * 4 + c];
      influences += w[v * 4 + c] > 0.01f;
    }
    worstSum = std::max(worstSum, std::abs(sum - 1.0));
    blended += influences >= 2;
  }
  // Float weights normalised with the remainder on the largest: the sum is 1 to a few ulps.
  std::printf("tentacle: %zu vertices, worst |sum(weights) - 1| = %.3g, %zu blended over >= 2 joints\n",
              vertices, worstSum, blended);
  EXPECT_LT(worstSum, 1e-6);
  EXPECT_GT(blended, vertices / 2);
  // Inverse bind matrices invert each joint's bind pose (rig translation, joints unrotated).
  const std::vector<float> ibm = floats(model_, skin.inverseBindMatrices);
  ASSERT_EQ(ibm.size(), 16 * skin.joints.size());
  const glm::vec3 rig(float(spec::kTentaclePosition[0]), float(spec::kTentaclePosition[1]),
                      float(spec::kTentaclePosition[2]));
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    glm::mat4 inverseBind;
    std::memcpy(&inverseBind[0][0], &ibm[j * 16], 64);
    const glm::vec3 joint = rig + glm::vec3(0.0f, float(double(j) * spec::kTentacleBoneLength), 0.0f);
    const glm::mat4 bind = glm::translate(glm::mat4(1.0f), joint);
    const glm::mat4 product = bind * inverseBind;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0f : 0.0f, 1e-6f) << "joint " << j;
  }
  // glTF ignores a skinned node's transform: it is a root with none.
  for (const auto& other : model_.nodes)
    EXPECT_EQ(std::count(other.children.begin(), other.children.end(), nodeNamed(model_, spec::kTentacle)), 0);
  EXPECT_TRUE(node.translation.empty() && node.rotation.empty() && node.matrix.empty());
}

TEST_F(BundledScene, BlobMorphTargetsAreWellFormed) {
  const auto& node = model_.nodes[size_t(nodeNamed(model_, spec::kBlob))];
  const tinygltf::Mesh& mesh = model_.meshes[size_t(node.mesh)];
  const tinygltf::Primitive& prim = mesh.primitives.at(0);
  ASSERT_EQ(prim.targets.size(), 2u);
  EXPECT_EQ(mesh.weights.size(), 2u);
  const std::vector<float> base = floats(model_, prim.attributes.at("POSITION"));
  double worst = 0.0;
  for (size_t t = 0; t < 2; ++t) {
    const tinygltf::Accessor& pos = model_.accessors[size_t(prim.targets[t].at("POSITION"))];
    EXPECT_EQ(pos.count * 3, base.size());
    EXPECT_EQ(pos.minValues.size(), 3u);  // required for morph POSITION accessors
    EXPECT_EQ(model_.accessors[size_t(prim.targets[t].at("NORMAL"))].count * 3, base.size());
    const std::vector<float> d = floats(model_, prim.targets[t].at("POSITION"));
    const glm::dvec3 scale = t == 0 ? glm::dvec3(1, 1 + spec::kBlobStretchY, 1)
                                    : glm::dvec3(1 + spec::kBlobBulgeXZ, 1, 1 + spec::kBlobBulgeXZ);
    for (size_t i = 0; i < base.size(); ++i)
      worst = std::max(worst, std::abs(d[i] - base[i] * (scale[int(i % 3)] - 1)));
  }
  std::printf("blob: worst target displacement error %.3g m\n", worst);
  EXPECT_LT(worst, 1e-6);
  const auto* s = samplerFor(model_, spec::kBlob, "weights");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->interpolation, "LINEAR");
  const std::vector<float> w = floats(model_, s->output);
  ASSERT_EQ(w.size(), spec::kBlobWeightKeys.size() * 2);
  for (size_t k = 0; k < spec::kBlobWeightKeys.size(); ++k)
    for (size_t t = 0; t < 2; ++t) EXPECT_EQ(w[k * 2 + t], float(spec::kBlobWeightKeys[k][t]));
}

TEST_F(BundledScene, MaterialsCarryEmissionAndSceneMasks) {
  EXPECT_NE(std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), "KHR_materials_emissive_strength"),
            model_.extensionsUsed.end());
  EXPECT_TRUE(model_.extensionsRequired.empty());
  auto materialOf = [&](const char* name) -> const tinygltf::Material& {
    const auto& n = model_.nodes[size_t(nodeNamed(model_, name))];
    return model_.materials[size_t(model_.meshes[size_t(n.mesh)].primitives[0].material)];
  };
  const tinygltf::Material& lamp = materialOf(spec::kLamp);
  EXPECT_EQ(lamp.emissiveFactor, (std::vector<double>{1.0, 1.0, 1.0}));
  ASSERT_TRUE(lamp.extensions.count("KHR_materials_emissive_strength"));
  EXPECT_EQ(lamp.extensions.at("KHR_materials_emissive_strength").Get("emissiveStrength").GetNumberAsDouble(),
            spec::kLampEmissiveStrength);
  const struct {
    const char* node;
    const char* mask;
    double value;
  } masks[] = {{spec::kHotPlate, "heat", spec::kHotPlateHeat},
               {spec::kGlassOrb, "glass", spec::kGlassOrbGlass},
               {spec::kFirePit, "fire", spec::kFirePitFire}};
  for (const auto& m : masks) {
    const tinygltf::Value& extras = materialOf(m.node).extras;
    ASSERT_TRUE(extras.Has("postfx")) << m.node;
    ASSERT_TRUE(extras.Get("postfx").Has(m.mask)) << m.node;
    EXPECT_EQ(extras.Get("postfx").Get(m.mask).GetNumberAsDouble(), m.value) << m.node;
  }
  EXPECT_GT(materialOf(spec::kFirePit).emissiveFactor.at(0), 0.0);
  EXPECT_GE(materialOf(spec::kGround).pbrMetallicRoughness.baseColorTexture.index, 0);
}

TEST_F(BundledScene, TrianglesFaceTheirNormals) {
  size_t checked = 0, wrong = 0;
  for (const tinygltf::Mesh& mesh : model_.meshes) {
    for (const tinygltf::Primitive& prim : mesh.primitives) {
      const std::vector<float> p = floats(model_, prim.attributes.at("POSITION"));
      const std::vector<float> n = floats(model_, prim.attributes.at("NORMAL"));
      const tinygltf::Accessor& ia = model_.accessors[size_t(prim.indices)];
      ASSERT_EQ(ia.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
      const tinygltf::BufferView& iv = model_.bufferViews[size_t(ia.bufferView)];
      std::vector<uint16_t> idx(ia.count);
      std::memcpy(idx.data(), model_.buffers[0].data.data() + iv.byteOffset + ia.byteOffset, idx.size() * 2);
      auto at = [](const std::vector<float>& a, uint16_t i) {
        return glm::vec3(a[i * 3u], a[i * 3u + 1], a[i * 3u + 2]);
      };
      for (size_t t = 0; t + 2 < idx.size(); t += 3) {
        ASSERT_LT(size_t(std::max({idx[t], idx[t + 1], idx[t + 2]})) * 3, p.size()) << mesh.name;
        const glm::vec3 face = glm::cross(at(p, idx[t + 1]) - at(p, idx[t]), at(p, idx[t + 2]) - at(p, idx[t]));
        wrong += glm::dot(face, at(n, idx[t]) + at(n, idx[t + 1]) + at(n, idx[t + 2])) <= 0.0f;
        ++checked;
      }
    }
  }
  std::printf("winding: %zu triangles checked, %zu against their normals\n", checked, wrong);
  EXPECT_EQ(wrong, 0u);
}

}  // namespace
