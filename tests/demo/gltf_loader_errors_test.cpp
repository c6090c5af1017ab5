// Broken glTF files: each gives its error code and a message that starts with
// the file and names the offending object and index; none crashes. Run as one
// process with POSTFX_BAD_INPUT_ROWS=1 (the ctest bad_inputs.gltf), the cases'
// rows go into docs/testing.md's bad-input table (tests/support/bad_input_rows.hpp).
#include "gltf_test_builder.hpp"
#include "support/bad_input_rows.hpp"

#include "scene/gltf_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <map>

namespace postfx::demo {
namespace {

using test::GltfBuilder;
using test::kFloat, test::kUByte, test::kUShort;
using Form = GltfBuilder::Form;
using nlohmann::json;

std::vector<postfx::testing::BadInputRow>& tableRows() {
  static std::vector<postfx::testing::BadInputRow> rows;
  return rows;
}

// "BadSparseAccessors" -> "bad sparse accessors", numbered from its second case.
std::string caseName() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::string words;
  for (char c : test) {
    if (std::isupper(static_cast<unsigned char>(c)) && !words.empty()) words += ' ';
    words += char(std::tolower(static_cast<unsigned char>(c)));
  }
  static std::map<std::string, int> seen;
  const int n = ++seen[test];
  return n == 1 ? words : words + " (" + std::to_string(n) + ")";
}

// Writes the rows once every test of the process has run, when asked to.
class BadInputRowsWriter : public ::testing::Environment {
 public:
  void TearDown() override {
    const char* want = std::getenv("POSTFX_BAD_INPUT_ROWS");
    if (want && std::string(want) == "1") {
      EXPECT_TRUE(postfx::testing::writeBadInputRows("gltf", tableRows()));
    }
  }
};
[[maybe_unused]] ::testing::Environment* const kRowsWriter = ::testing::AddGlobalTestEnvironment(new BadInputRowsWriter);

void expectFailure(const std::string& path, ErrorCode code, const std::string& where) {
  auto r = loadGltf(path);
  ASSERT_FALSE(r.ok()) << path << " loaded";
  const std::string& msg = r.error().message;
  std::cout << "  [" << toString(r.error().code) << "] " << msg << "\n";
  EXPECT_EQ(r.error().code, code) << msg;
  EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << "message does not start with the file: " << msg;
  EXPECT_NE(msg.find(where), std::string::npos) << "message does not name '" << where << "': " << msg;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = (std::filesystem::temp_directory_path() / "postfx_gltf_tests" /
                           (std::string(info->test_suite_name()) + "." + info->name())).string();
  tableRows().push_back({"glTF file", caseName(), toString(code), postfx::testing::replaceAll(msg, dir, "DIR")});
}

void expectFailure(const GltfBuilder& b, ErrorCode code, const std::string& where, Form form = Form::DataUri) {
  expectFailure(b.write(test::testDir(), "broken", form), code, where);
}

// A valid one-triangle scene to break.
GltfBuilder triangle() {
  GltfBuilder b;
  const int pos = b.trianglePositions();
  b.mesh({{"POSITION", pos}}, b.data(std::vector<uint16_t>{0, 1, 2}, kUShort, "SCALAR", 3));
  return b;
}

TEST(GltfLoaderErrors, TheValidBaseLoads) {
  for (Form form : {Form::DataUri, Form::ExternalBin, Form::Glb})
    ASSERT_TRUE(loadGltf(triangle().write(test::testDir(), "ok", form)).ok());
}

TEST(GltfLoaderErrors, MissingFileAndWrongExtension) {
  const auto dir = test::testDir();
  expectFailure((dir / "absent.gltf").string(), ErrorCode::FileNotFound, "not found");
  std::ofstream(dir / "scene.obj") << "v 0 0 0";
  expectFailure((dir / "scene.obj").string(), ErrorCode::WrongExtension, ".gltf or .glb");
}

TEST(GltfLoaderErrors, InvalidJsonSurfacesTinygltfsError) {
  const auto dir = test::testDir();
  std::ofstream(dir / "bad.gltf") << "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [";
  expectFailure((dir / "bad.gltf").string(), ErrorCode::ParseError, "tinygltf");
}

TEST(GltfLoaderErrors, TruncatedGlb) {
  const auto dir = test::testDir();
  const std::string path = triangle().write(dir, "cut", Form::Glb);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 8);
  expectFailure(path, ErrorCode::ParseError, "truncated");
  // Header length fixed up to the cut size: the BIN chunk now runs past the end.
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  const auto size = uint32_t(std::filesystem::file_size(path));
  f.seekp(8);
  f.write(reinterpret_cast<const char*>(&size), 4);
  f.close();
  expectFailure(path, ErrorCode::ParseError, "chunk 1");
}

TEST(GltfLoaderErrors, TruncatedAndMissingBin) {
  const auto dir = test::testDir();
  const std::string path = triangle().write(dir, "scene", Form::ExternalBin);
  std::filesystem::resize_file(dir / "scene.bin", 10);
  expectFailure(path, ErrorCode::ParseError, "buffer 0");
  std::filesystem::remove(dir / "scene.bin");
  expectFailure(path, ErrorCode::FileNotFound, "buffer 0");
}

TEST(GltfLoaderErrors, AccessorPastItsBufferView) {
  GltfBuilder b = triangle();
  b.doc["accessors"][0]["count"] = 4;  // 48 bytes of a 36-byte view
  expectFailure(b, ErrorCode::ParseError, "accessor 0");
  b = triangle();
  b.doc["accessors"][0]["byteOffset"] = 4;
  expectFailure(b, ErrorCode::ParseError, "accessor 0");
}

TEST(GltfLoaderErrors, BufferViewPastItsBuffer) {
  GltfBuilder b = triangle();
  b.doc["bufferViews"][1]["byteLength"] = 400;
  expectFailure(b, ErrorCode::ParseError, "bufferView 1");
}

TEST(GltfLoaderErrors, IndexOutOfRange) {
  GltfBuilder b;
  b.mesh({{"POSITION", b.trianglePositions()}}, b.data(std::vector<uint8_t>{0, 1, 3, 0}, kUByte, "SCALAR", 3));
  expectFailure(b, ErrorCode::ParseError, "mesh 0 primitive 0: index 2");
}

TEST(GltfLoaderErrors, BadSparseAccessors) {
  auto sparse = [](std::vector<uint16_t> indices, int count) {
    GltfBuilder b = triangle();
    const int iv = b.view(indices);
    const int vv = b.view(std::vector<float>(indices.size() * 3, 1.0f));
    b.doc["accessors"][0]["sparse"] = {{"count", count},
                                       {"indices", {{"bufferView", iv}, {"componentType", kUShort}}},
                                       {"values", {{"bufferView", vv}}}};
    return b;
  };
  expectFailure(sparse({2, 1}, 2), ErrorCode::ParseError, "accessor 0: sparse indices are not strictly increasing");
  expectFailure(sparse({0, 3}, 2), ErrorCode::ParseError, "accessor 0: sparse index 1 is 3");
  expectFailure(sparse({0, 1}, 5), ErrorCode::ParseError, "accessor 0: sparse count 5");
  GltfBuilder b = sparse({0, 1}, 2);
  b.doc["accessors"][0]["sparse"]["values"]["bufferView"] = 9;
  expectFailure(b, ErrorCode::ParseError, "accessor 0: sparse values");
}

TEST(GltfLoaderErrors, UnknownRequiredExtension) {
  GltfBuilder b = triangle();
  b.doc["extensionsUsed"] = json::array({"KHR_materials_emissive_strength", "KHR_draco_mesh_compression"});
  b.doc["extensionsRequired"] = json::array({"KHR_materials_emissive_strength", "KHR_draco_mesh_compression"});
  expectFailure(b, ErrorCode::Unsupported, "extensionsRequired 1: 'KHR_draco_mesh_compression'");
}

TEST(GltfLoaderErrors, NodeCycleAndTwoParents) {
  GltfBuilder b = triangle();
  b.doc["nodes"].push_back({{"children", json::array({2})}});
  b.doc["nodes"].push_back({{"children", json::array({1})}});
  expectFailure(b, ErrorCode::ParseError, "is its own ancestor");
  b = triangle();
  b.doc["nodes"][0]["children"] = json::array({2});
  b.doc["nodes"].push_back({{"children", json::array({2})}});
  b.doc["nodes"].push_back({{"name", "shared"}});
  expectFailure(b, ErrorCode::ParseError, "node 2: has two parents (nodes 0 and 1)");
}

TEST(GltfLoaderErrors, NonFiniteNodeMatrixAndPositions) {
  GltfBuilder b = triangle();
  // JSON has no NaN; 1e300 is a finite double but an infinite float.
  b.doc["nodes"][0]["matrix"] = json::parse("[1,0,0,0, 0,1,0,0, 0,0,1,0, 1e300,0,0,1]");
  expectFailure(b, ErrorCode::ParseError, "node 0: matrix has a NaN or infinite element");
  // 1e999 overflows the JSON parser itself: tinygltf's error, with the file.
  const auto dir = test::testDir();
  std::string text = b.doc.dump();
  text.replace(text.find("1e+300"), 6, "1e999");
  std::ofstream(dir / "overflow.gltf") << text;
  expectFailure((dir / "overflow.gltf").string(), ErrorCode::ParseError, "tinygltf");
  b = GltfBuilder();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  b.mesh({{"POSITION", b.data(std::vector<float>{0, 0, 0, 1, nan, 0, 0, 1, 0}, kFloat, "VEC3", 3)}});
  expectFailure(b, ErrorCode::ParseError, "accessor 0: POSITION element 1 component 1 is NaN");
}

// A skinned triangle: joints 0..2 against a skin of `jointCount` joints.
GltfBuilder skinned(std::vector<float> weights, size_t jointCount) {
  GltfBuilder b = triangle();
  b.doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] =
      b.data(std::vector<uint8_t>{0, 0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0}, kUByte, "VEC4", 3);
  b.doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = b.data(weights, kFloat, "VEC4", 3);
  json joints = json::array();
  for (size_t j = 0; j < jointCount; ++j) {
    b.doc["nodes"][0]["children"].push_back(j + 1);
    b.doc["nodes"].push_back({{"name", "joint"}});
    joints.push_back(j + 1);
  }
  b.doc["nodes"][0]["skin"] = 0;
  b.doc["skins"] = json::array({{{"joints", joints}}});
  return b;
}

TEST(GltfLoaderErrors, JointOutOfRangeAndZeroWeights) {
  const std::vector<float> good = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  ASSERT_TRUE(loadGltf(skinned(good, 3).write(test::testDir(), "ok", Form::DataUri)).ok());
  expectFailure(skinned(good, 2), ErrorCode::ParseError, "mesh 0 primitive 0: vertex 2 uses joint 2 but skin 0");
  std::vector<float> zero = good;
  zero[4] = 0.0f;
  expectFailure(skinned(zero, 3), ErrorCode::ParseError, "mesh 0 primitive 0: vertex 1 skin weights");
  std::vector<float> nan = good;
  nan[9] = std::numeric_limits<float>::infinity();
  expectFailure(skinned(nan, 3), ErrorCode::ParseError, "mesh 0 primitive 0: vertex 2 weight 1");
}

TEST(GltfLoaderErrors, NonFiniteInverseBindMatrix) {
  GltfBuilder b = skinned({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, 1);
  b = skinned({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, 3);
  std::vector<float> ibm(48, 0.0f);
  ibm[20] = std::numeric_limits<float>::quiet_NaN();
  const int acc = b.data(ibm, kFloat, "MAT4", 3);
  b.doc["skins"][0]["inverseBindMatrices"] = acc;
  expectFailure(b, ErrorCode::ParseError, "accessor " + std::to_string(acc) + ": inverseBindMatrices element 1");
}

TEST(GltfLoaderErrors, EmptySceneListOrScene) {
  GltfBuilder b = triangle();
  b.doc["scenes"][0]["nodes"] = json::array();
  expectFailure(b, ErrorCode::ParseError, "scene 0: has no nodes: nothing to render");
  b.doc.erase("scenes");
  b.doc.erase("scene");
  expectFailure(b, ErrorCode::ParseError, "nothing to render");
}

TEST(GltfLoaderErrors, BadAnimationTimes) {
  auto animated = [](std::vector<float> times) {
    GltfBuilder b = triangle();
    const int in = b.data(times, kFloat, "SCALAR", times.size());
    const int out = b.data(std::vector<float>(times.size() * 3, 0.0f), kFloat, "VEC3", times.size());
    b.doc["animations"] = json::array({{{"samplers", json::array({{{"input", in}, {"output", out}}})},
                                        {"channels", json::array({{{"sampler", 0},
                                                                   {"target", {{"node", 0}, {"path", "translation"}}}}})}}});
    return b;
  };
  ASSERT_TRUE(loadGltf(animated({0, 1, 2}).write(test::testDir(), "ok", Form::DataUri)).ok());
  expectFailure(animated({0, 1, 1}), ErrorCode::ParseError, "animation 0 sampler 0: key times");
  expectFailure(animated({0, std::numeric_limits<float>::infinity(), 3}), ErrorCode::ParseError,
                "animation input element 1");
}

TEST(GltfLoaderErrors, MissingReferencesAndMorphTargetMismatch) {
  GltfBuilder b = triangle();
  b.doc["nodes"][0]["mesh"] = 5;
  expectFailure(b, ErrorCode::ParseError, "node 0: mesh refers to missing mesh 5");
  b = triangle();
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  expectFailure(b, ErrorCode::ParseError, "mesh 0 primitive 0: material refers to missing material 0");
  b = triangle();
  b.doc["materials"] = json::parse(R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 2}}}])");
  expectFailure(b, ErrorCode::ParseError, "material 0: baseColorTexture refers to missing texture 2");
  b = triangle();
  const int target = b.data(std::vector<float>(9, 0.0f), kFloat, "VEC3", 3);
  json prim = b.doc["meshes"][0]["primitives"][0];
  prim["targets"] = json::array({{{"POSITION", target}}});
  b.doc["meshes"][0]["primitives"].push_back(prim);
  expectFailure(b, ErrorCode::ParseError, "mesh 0 primitive 1: has 1 morph targets, primitive 0 has 0");
}

TEST(GltfLoaderErrors, WrongEncodingForSemanticAndUnsupportedMode) {
  GltfBuilder b;
  b.mesh({{"POSITION", b.data(std::vector<uint16_t>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0}, kUShort, "VEC3", 3)}});
  expectFailure(b, ErrorCode::ParseError, "accessor 0: POSITION (used by mesh 0 primitive 0) must be VEC3 of float");
  b = triangle();
  b.doc["meshes"][0]["primitives"][0]["mode"] = 1;  // LINES
  expectFailure(b, ErrorCode::Unsupported, "mesh 0 primitive 0: mode 1");
}

}  // namespace
}  // namespace postfx::demo

namespace postfx::demo {
namespace {

// No crash on any prefix of a .glb, nor on corrupted binary data: every cut
// is an error; corrupted bytes load or fail, but never crash.
TEST(GltfLoaderErrors, EveryTruncationAndByteFlipFailsCleanly) {
  const auto dir = test::testDir();
  GltfBuilder b = triangle();
  const std::string whole = b.write(dir, "whole", Form::Glb);
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = (dir / "cut.glb").string();
  for (size_t n = 0; n < bytes.size(); ++n) {
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(n));
    EXPECT_FALSE(loadGltf(cut).ok()) << n << " bytes loaded";
  }
  size_t failures = 0;
  uint32_t seed = 12345;
  for (int trial = 0; trial < 100; ++trial) {
    std::string flipped = bytes;
    for (int k = 0; k < 4; ++k) {
      seed = seed * 1664525u + 1013904223u;
      // Half the trials anywhere after the header, half inside the BIN payload.
      const size_t from = trial % 2 ? 20 : flipped.size() - b.bin.size();
      flipped[from + (seed >> 8) % (flipped.size() - from)] ^= char(1 + (seed & 0x7f));
    }
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(flipped.data(), std::streamsize(flipped.size()));
    failures += loadGltf(cut).ok() ? 0 : 1;
  }
  std::cout << "  100 corrupted copies: " << failures << " rejected, " << 100 - failures << " loaded\n";
}

}  // namespace
}  // namespace postfx::demo
