// The glTF loader decodes what glTF allows to known values: every component
// type of indices and attributes, normalized integers (spec mapping), strides
// and offsets, sparse accessors, quantized meshes, strips/fans, materials,
// nodes, skins, animations, cameras; .gltf (data URI / external .bin) and .glb
// give the same scene.
#include "gltf_test_builder.hpp"

#include "scene/gltf_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace postfx::demo {
namespace {

using test::GltfBuilder;
using test::kByte, test::kFloat, test::kShort, test::kUByte, test::kUInt, test::kUShort;
using Form = GltfBuilder::Form;

Scene loadOk(const GltfBuilder& b, Form form = Form::DataUri, const std::string& stem = "scene") {
  const std::string path = b.write(test::testDir(), stem, form);
  auto scene = loadGltf(path);
  EXPECT_TRUE(scene.ok()) << scene.error().describe();
  return scene.ok() ? std::move(*scene) : Scene{};
}

TEST(GltfLoader, IndicesOfEveryComponentType) {
  for (int type : {kUByte, kUShort, kUInt}) {
    GltfBuilder b;
    const int pos = b.trianglePositions();
    const std::vector<uint32_t> values = {2, 0, 1, 1, 2, 0};
    int idx = -1;
    if (type == kUByte) idx = b.data(std::vector<uint8_t>(values.begin(), values.end()), type, "SCALAR", 6);
    if (type == kUShort) idx = b.data(std::vector<uint16_t>(values.begin(), values.end()), type, "SCALAR", 6);
    if (type == kUInt) idx = b.data(values, type, "SCALAR", 6);
    b.mesh({{"POSITION", pos}}, idx);
    Scene s = loadOk(b);
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].primitives[0].indices, values) << "component type " << type;
  }
}

TEST(GltfLoader, NonIndexedStripAndFanBecomeTriangleLists) {
  GltfBuilder b;
  const int pos = b.data(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, kFloat, "VEC3", 4);
  b.mesh({{"POSITION", pos}});
  b.doc["meshes"][0]["primitives"].push_back({{"attributes", {{"POSITION", pos}}}, {"mode", 5}});
  b.doc["meshes"][0]["primitives"].push_back({{"attributes", {{"POSITION", pos}}}, {"mode", 6}});
  b.doc["meshes"][0]["primitives"][0]["mode"] = 4;
  b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = b.trianglePositions();
  Scene s = loadOk(b);
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.meshes[0].primitives.size(), 3u);
  EXPECT_EQ(s.meshes[0].primitives[0].indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(s.meshes[0].primitives[1].indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));  // strip, winding kept
  EXPECT_EQ(s.meshes[0].primitives[2].indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0}));  // fan around 0
}

TEST(GltfLoader, StrideAndOffsetAndComputedNormals) {
  GltfBuilder b;
  // Interleaved: 4 bytes padding, then per vertex xyz + one unused float (stride 16).
  std::vector<float> blob = {-7, 0, 0, 0, 9, 1, 0, 0, 9, 0, 1, 0, 9};
  const int view = b.view(blob, 16);
  const int pos = b.accessor(view, kFloat, "VEC3", 3, false, 4);
  b.mesh({{"POSITION", pos}});
  Scene s = loadOk(b);
  ASSERT_EQ(s.meshes.size(), 1u);
  const auto& p = s.meshes[0].primitives[0];
  ASSERT_EQ(p.positions.size(), 3u);
  EXPECT_EQ(p.positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(p.positions[2], glm::vec3(0, 1, 0));
  for (const auto& n : p.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));  // CCW triangle in z = 0
  EXPECT_EQ(p.uv0, std::vector<glm::vec2>(3, glm::vec2(0)));
}

TEST(GltfLoader, NormalizedTexcoordsJointsAndWeights) {
  GltfBuilder b;
  const int pos = b.trianglePositions();
  const int uv8 = b.data(std::vector<uint8_t>{0, 255, 51, 102, 255, 0}, kUByte, "VEC2", 3, true);
  const int joints16 = b.data(std::vector<uint16_t>{0, 1, 2, 3, 3, 2, 1, 0, 1, 1, 1, 1}, kUShort, "VEC4", 3);
  // Weights as normalized u16: (65535,0,0,0), (32768 twice -> halves), (4 x 9000 -> quarters after sum-1 scaling).
  const int w16 = b.data(std::vector<uint16_t>{65535, 0, 0, 0, 32768, 32768, 0, 0, 9000, 9000, 9000, 9000}, kUShort, "VEC4", 3,
                         true);
  b.mesh({{"POSITION", pos}, {"TEXCOORD_0", uv8}, {"JOINTS_0", joints16}, {"WEIGHTS_0", w16}});
  // A second primitive: u16 normalized texcoords, u8 joints, u8 normalized and float weights.
  const int uv16 = b.data(std::vector<uint16_t>{0, 65535, 13107, 0, 65535, 65535}, kUShort, "VEC2", 3, true);
  const int joints8 = b.data(std::vector<uint8_t>{4, 3, 2, 1, 0, 0, 0, 0, 9, 8, 7, 6}, kUByte, "VEC4", 3);
  const int w8 = b.data(std::vector<uint8_t>{255, 0, 0, 0, 0, 255, 0, 0, 51, 51, 51, 102}, kUByte, "VEC4", 3, true);
  b.doc["meshes"][0]["primitives"].push_back(
      {{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv16}, {"JOINTS_0", joints8}, {"WEIGHTS_0", w8}}}});
  Scene s = loadOk(b);
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.meshes[0].primitives.size(), 2u);
  const auto& p0 = s.meshes[0].primitives[0];
  const auto& p1 = s.meshes[0].primitives[1];
  EXPECT_EQ(p0.uv0[0], glm::vec2(0.0f, 1.0f));
  EXPECT_FLOAT_EQ(p0.uv0[1].x, 0.2f);  // 51/255
  EXPECT_FLOAT_EQ(p0.uv0[1].y, 0.4f);  // 102/255
  EXPECT_FLOAT_EQ(p1.uv0[1].x, 0.2f);  // 13107/65535
  EXPECT_EQ(p0.joints[1], glm::u16vec4(3, 2, 1, 0));
  EXPECT_EQ(p1.joints[2], glm::u16vec4(9, 8, 7, 6));
  EXPECT_EQ(p0.weights[0], glm::vec4(1, 0, 0, 0));
  EXPECT_FLOAT_EQ(p0.weights[1].x, 0.5f);
  EXPECT_FLOAT_EQ(p0.weights[2].w, 0.25f);
  EXPECT_FLOAT_EQ(p1.weights[2].w, 0.4f);  // 102 / (51*3 + 102)
  EXPECT_EQ(p1.weights[1], glm::vec4(0, 1, 0, 0));
}

TEST(GltfLoader, QuantizedPositionsAndNormalsMapPerSpec) {
  GltfBuilder b;
  b.doc["extensionsUsed"] = nlohmann::json::array({"KHR_mesh_quantization"});
  b.doc["extensionsRequired"] = nlohmann::json::array({"KHR_mesh_quantization"});
  // Signed normalized: -32768 -> -1 (clamped), 32767 -> 1, 16384 -> 16384/32767.
  const int pos = b.data(std::vector<int16_t>{-32768, 32767, 16384, 0, 0, 0, 32767, 0, 0, 0}, kShort, "VEC3", 3, true);
  // Normals as normalized bytes; -128 -> -1, 127 -> 1, -64 -> -64/127 (one pad byte per vertex is not
  // allowed without stride; use stride 4).
  const int nview = b.view(std::vector<int8_t>{0, 0, 127, 0, -128, 0, 0, 0, 0, -64, 0, 0}, 4);
  const int nor = b.accessor(nview, kByte, "VEC3", 3, true);
  // Integer (non-normalized) texcoords under quantization: the value itself.
  const int uv = b.data(std::vector<uint16_t>{3, 7, 0, 1, 65535, 2}, kUShort, "VEC2", 3);
  b.mesh({{"POSITION", pos}, {"NORMAL", nor}, {"TEXCOORD_0", uv}});
  Scene s = loadOk(b);
  ASSERT_EQ(s.meshes.size(), 1u);
  const auto& p = s.meshes[0].primitives[0];
  EXPECT_EQ(p.positions[0].x, -1.0f);
  EXPECT_EQ(p.positions[0].y, 1.0f);
  EXPECT_FLOAT_EQ(p.positions[0].z, float(16384.0 / 32767.0));
  EXPECT_EQ(p.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(p.normals[1], glm::vec3(-1, 0, 0));
  EXPECT_FLOAT_EQ(p.normals[2].y, float(-64.0 / 127.0));
  EXPECT_EQ(p.uv0[2], glm::vec2(65535, 2));
}

TEST(GltfLoader, SparseOverBaseAndOverZeros) {
  GltfBuilder b;
  const int base = b.trianglePositions();
  const int sparseIdx = b.view(std::vector<uint16_t>{0, 2});
  const int sparseVal = b.view(std::vector<float>{5, 5, 5, 7, 7, 7});
  b.doc["accessors"][base]["sparse"] = {{"count", 2},
                                        {"indices", {{"bufferView", sparseIdx}, {"componentType", kUShort}}},
                                        {"values", {{"bufferView", sparseVal}}}};
  b.mesh({{"POSITION", base}});
  // Morph target: a sparse accessor without a base view (zeros elsewhere).
  const int tIdx = b.view(std::vector<uint8_t>{1, 0, 0, 0});
  const int tVal = b.view(std::vector<float>{0, 0, 2});
  const int target = b.accessor(-1, kFloat, "VEC3", 3);
  b.doc["accessors"][target]["sparse"] = {{"count", 1},
                                          {"indices", {{"bufferView", tIdx}, {"componentType", kUByte}}},
                                          {"values", {{"bufferView", tVal}}}};
  b.doc["meshes"][0]["primitives"][0]["targets"] = nlohmann::json::array({{{"POSITION", target}}});
  b.doc["meshes"][0]["weights"] = nlohmann::json::array({0.5});
  Scene s = loadOk(b);
  ASSERT_EQ(s.meshes.size(), 1u);
  const auto& p = s.meshes[0].primitives[0];
  EXPECT_EQ(p.positions[0], glm::vec3(5));
  EXPECT_EQ(p.positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(p.positions[2], glm::vec3(7));
  ASSERT_EQ(p.targets.size(), 1u);
  EXPECT_EQ(p.targets[0].positions, (std::vector<glm::vec3>{glm::vec3(0), glm::vec3(0, 0, 2), glm::vec3(0)}));
  EXPECT_EQ(p.targets[0].normals, std::vector<glm::vec3>(3, glm::vec3(0)));
  EXPECT_EQ(s.meshes[0].weights, std::vector<float>{0.5f});
}

// A 1x2 24-bit BMP (stored bottom-up): top pixel red, bottom pixel green.
std::vector<uint8_t> tinyBmp() {
  std::vector<uint8_t> f = {'B', 'M', 62, 0, 0, 0, 0, 0, 0, 0, 54, 0, 0, 0,  // file header, 62 bytes, data at 54
                            40, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 1, 0, 24, 0,  // width 1, height 2, 24 bpp
                            0, 0, 0, 0, 8, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const uint8_t rows[] = {0, 255, 0, 0, 0, 0, 255, 0};  // BGR + pad: bottom green, then top red
  f.insert(f.end(), rows, rows + 8);
  return f;
}

TEST(GltfLoader, MaterialsTexturesAndExtras) {
  GltfBuilder b;
  b.mesh({{"POSITION", b.trianglePositions()}});
  b.doc["meshes"][0]["primitives"][0]["material"] = 1;
  b.doc["images"] = nlohmann::json::array({{{"uri", "data:image/bmp;base64," + test::base64(tinyBmp())}}});
  b.doc["textures"] = nlohmann::json::array({{{"source", 0}}});
  b.doc["extensionsUsed"] = nlohmann::json::array({"KHR_materials_emissive_strength"});
  b.doc["materials"] = nlohmann::json::parse(R"([{"name": "plain"},
    {"name": "hot", "doubleSided": true, "emissiveFactor": [1, 0.5, 0.25], "emissiveTexture": {"index": 0},
     "pbrMetallicRoughness": {"baseColorFactor": [0.1, 0.2, 0.3, 0.4], "baseColorTexture": {"index": 0}},
     "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 6.5}},
     "extras": {"postfx": {"heat": 0.75, "glass": 0.5, "fire": 1}}}])");
  Scene s = loadOk(b);
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].baseColorFactor, glm::vec4(1));
  EXPECT_EQ(s.materials[0].baseColorTexture, -1);
  const Material& m = s.materials[1];
  EXPECT_EQ(m.name, "hot");
  EXPECT_TRUE(m.doubleSided);
  EXPECT_EQ(m.baseColorFactor, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_EQ(m.emissiveFactor, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(m.baseColorTexture, 0);
  EXPECT_EQ(m.emissiveTexture, 0);
  EXPECT_EQ(m.emissiveStrength, 6.5f);
  EXPECT_EQ(m.heat, 0.75f);
  EXPECT_EQ(m.glass, 0.5f);
  EXPECT_EQ(m.fire, 1.0f);
  EXPECT_EQ(s.meshes[0].primitives[0].material, 1);
  ASSERT_EQ(s.images.size(), 1u);
  EXPECT_EQ(s.images[0].width, 1u);
  EXPECT_EQ(s.images[0].height, 2u);
  EXPECT_EQ(s.images[0].pixels, (std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255}));  // row 0 = top
}

// Nodes (TRS, matrix, hierarchy), a camera of each kind, a skin, an animation
// of each interpolation and a morph-weights channel; the same in all forms.
GltfBuilder richDocument() {
  GltfBuilder b;
  const int pos = b.trianglePositions();
  const int joints = b.data(std::vector<uint8_t>{0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}, kUByte, "VEC4", 3);
  const int weights = b.data(std::vector<float>{0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0}, kFloat, "VEC4", 3);
  const int target = b.data(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, kFloat, "VEC3", 3);
  b.mesh({{"POSITION", pos}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}});
  b.doc["meshes"][0]["primitives"][0]["targets"] = nlohmann::json::array({{{"POSITION", target}}});
  std::vector<float> ibm(32, 0.0f);
  for (int j = 0; j < 2; ++j)
    for (int d = 0; d < 4; ++d) ibm[size_t(16 * j + 5 * d)] = 1.0f;
  ibm[12] = 3.0f;  // joint 0: translation x = 3 (column-major)
  const int ibmAcc = b.data(ibm, kFloat, "MAT4", 2);
  const int times = b.data(std::vector<float>{0.0f, 0.5f, 2.0f}, kFloat, "SCALAR", 3);
  const int trans = b.data(std::vector<float>{0, 0, 0, 1, 0, 0, 2, 0, 0}, kFloat, "VEC3", 3);
  const int rot = b.data(std::vector<int16_t>{0, 0, 0, 32767, 0, 0, 0, 32767, 0, 32767, 0, 0}, kShort, "VEC4", 3,
                         true);
  std::vector<float> cubic(27, 1.0f);  // 3 keys x (in, value, out) x VEC3
  const int scale = b.data(cubic, kFloat, "VEC3", 9);
  const int morph = b.data(std::vector<float>{0, 1, 0}, kFloat, "SCALAR", 3);
  b.doc["nodes"][0]["children"] = {1, 2};
  b.doc["nodes"][0]["skin"] = 0;
  b.doc["nodes"][0]["weights"] = nlohmann::json::array({0.25});
  b.doc["nodes"].push_back({{"name", "joint0"}, {"translation", {1, 2, 3}}, {"rotation", {0, 0, 0.7071068, 0.7071068}},
                            {"scale", {2, 2, 2}}, {"children", nlohmann::json::array({3})}});
  b.doc["nodes"].push_back({{"name", "cam"}, {"camera", 1},
                            {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1}}});
  b.doc["nodes"].push_back({{"name", "joint1"}, {"camera", 0}});
  b.doc["skins"] = nlohmann::json::array({{{"joints", {1, 3}}, {"inverseBindMatrices", ibmAcc}, {"skeleton", 1}}});
  b.doc["cameras"] = nlohmann::json::parse(R"([
    {"type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.05, "aspectRatio": 1.5}},
    {"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 3, "znear": 0.5, "zfar": 50}}])");
  b.doc["animations"] = nlohmann::json::array({{{"name", "all"},
                          {"samplers",
                           {{{"input", times}, {"output", trans}},
                            {{"input", times}, {"output", rot}, {"interpolation", "STEP"}},
                            {{"input", times}, {"output", scale}, {"interpolation", "CUBICSPLINE"}},
                            {{"input", times}, {"output", morph}}}},
                          {"channels",
                           {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}},
                            {{"sampler", 1}, {"target", {{"node", 1}, {"path", "rotation"}}}},
                            {{"sampler", 2}, {"target", {{"node", 3}, {"path", "scale"}}}},
                            {{"sampler", 3}, {"target", {{"node", 0}, {"path", "weights"}}}}}}}});
  return b;
}

void expectRich(const Scene& s) {
  ASSERT_EQ(s.nodes.size(), 4u);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.roots, std::vector<int>{0});
  EXPECT_EQ(s.nodes[1].parent, 0);
  EXPECT_EQ(s.nodes[3].parent, 1);
  EXPECT_EQ(s.nodes[0].children, (std::vector<int>{1, 2}));
  EXPECT_EQ(s.nodes[1].translation, glm::vec3(1, 2, 3));
  EXPECT_NEAR(s.nodes[1].rotation.w, 0.7071068f, 1e-6f);  // glm w,x,y,z from glTF x,y,z,w
  EXPECT_NEAR(s.nodes[1].rotation.z, 0.7071068f, 1e-6f);
  EXPECT_EQ(s.nodes[1].scale, glm::vec3(2));
  EXPECT_TRUE(s.nodes[2].hasMatrix);
  EXPECT_EQ(s.nodes[2].matrix[3], glm::vec4(4, 5, 6, 1));
  EXPECT_EQ(s.nodes[0].weights, std::vector<float>{0.25f});
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_TRUE(s.cameras[0].perspective);
  EXPECT_FLOAT_EQ(s.cameras[0].yfov, 0.9f);
  EXPECT_FLOAT_EQ(s.cameras[0].aspectRatio, 1.5f);
  EXPECT_EQ(s.cameras[0].zfar, 0.0f);
  EXPECT_FALSE(s.cameras[1].perspective);
  EXPECT_EQ(s.cameras[1].ymag, 3.0f);
  EXPECT_EQ(s.cameras[1].zfar, 50.0f);
  ASSERT_EQ(s.skins.size(), 1u);
  EXPECT_EQ(s.skins[0].joints, (std::vector<int>{1, 3}));
  EXPECT_EQ(s.skins[0].skeleton, 1);
  EXPECT_EQ(s.skins[0].inverseBind[0][3], glm::vec4(3, 0, 0, 1));
  EXPECT_EQ(s.skins[0].inverseBind[1], glm::mat4(1.0f));
  EXPECT_EQ(s.meshes[0].primitives[0].weights[2], glm::vec4(1, 0, 0, 0));  // 2 -> normalised to 1
  ASSERT_EQ(s.animations.size(), 1u);
  const Animation& a = s.animations[0];
  EXPECT_EQ(a.duration, 2.0f);
  ASSERT_EQ(a.samplers.size(), 4u);
  EXPECT_EQ(a.samplers[0].components, 3u);
  EXPECT_EQ(a.samplers[1].interpolation, Interpolation::Step);
  EXPECT_EQ(a.samplers[1].components, 4u);
  EXPECT_EQ(a.samplers[1].output[7], 1.0f);  // normalized short 32767
  EXPECT_EQ(a.samplers[2].interpolation, Interpolation::CubicSpline);
  EXPECT_EQ(a.samplers[2].output.size(), 27u);
  EXPECT_EQ(a.samplers[3].components, 1u);  // one morph target
  ASSERT_EQ(a.channels.size(), 4u);
  EXPECT_EQ(a.channels[3].path, AnimPath::Weights);
  EXPECT_EQ(a.channels[2].node, 3);
}

TEST(GltfLoader, NodesCamerasSkinsAnimations) { expectRich(loadOk(richDocument())); }

TEST(GltfLoader, ExternalBinAndGlbGiveTheSameScene) {
  const GltfBuilder b = richDocument();
  const Scene uri = loadOk(b, Form::DataUri);
  for (Form form : {Form::ExternalBin, Form::Glb}) {
    const Scene s = loadOk(b, form);
    ASSERT_NO_FATAL_FAILURE(expectRich(s));
    ASSERT_NO_FATAL_FAILURE(expectRich(uri));
    EXPECT_EQ(s.meshes[0].primitives[0].positions, uri.meshes[0].primitives[0].positions);
    EXPECT_EQ(s.animations[0].samplers[1].output, uri.animations[0].samplers[1].output);
    EXPECT_EQ(s.skins[0].inverseBind, uri.skins[0].inverseBind);
  }
}

TEST(GltfLoader, DefaultSceneChoosesTheRoots) {
  GltfBuilder b;
  b.mesh({{"POSITION", b.trianglePositions()}});
  b.doc["nodes"].push_back({{"name", "other"}});
  b.doc["scenes"].push_back({{"nodes", {1, 0}}});
  b.doc["scene"] = 1;
  EXPECT_EQ(loadOk(b).roots, (std::vector<int>{1, 0}));
  b.doc.erase("scene");  // no default: scene 0
  EXPECT_EQ(loadOk(b, Form::DataUri, "nodefault").roots, std::vector<int>{0});
}

}  // namespace
}  // namespace postfx::demo
