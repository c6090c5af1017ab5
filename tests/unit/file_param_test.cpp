// File parameters (ParamType::File) and file-backed resources without a GPU:
// the effect-file schema around them, value checks, and the chain's
// contract on a NullDevice (a set reads the file at once; a file that does
// not load is refused and the effect keeps its table).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "postfx/chain.hpp"
#include "postfx/effect.hpp"
#include "postfx/null_device.hpp"
#include "unit/unit_registry.hpp"

using namespace postfx;

namespace {

std::string effectWith(const std::string& fileParam, const std::string& resource) {
  return R"({ "name": "l", "parameters": { "file": )" + fileParam + R"( },
    "resources": { "table": )" + resource + R"( },
    "passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input", "table"] } ] })";
}

void expectRefused(const std::string& text, int line, const std::string& what) {
  auto r = parseEffectDescription("fx/l.pfx", text);
  ASSERT_FALSE(r.ok()) << text;
  EXPECT_EQ(r.error().where.line, line) << r.error().describe();
  EXPECT_NE(r.error().message.find(what), std::string::npos) << r.error().describe();
}

}  // namespace

TEST(FileParam, SchemaOfFileParametersAndFileBackedResources) {
  auto ok = parseEffectDescription("fx/l.pfx", effectWith(R"({ "type": "file", "default": "" })",
                                                          R"({ "generator": "color_lut", "file": "file" })"));
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
  EXPECT_EQ(ok->params[0].type, ParamType::File);
  EXPECT_EQ(ok->resources[0].fileParam, "file");
  EXPECT_EQ(ok->resources[0].format, Format::RGBA32F);
  EXPECT_EQ(ok->resources[0].width, 4u);  // the identity table's texture, for the plan's estimates
  expectRefused(effectWith(R"({ "type": "file", "default": 3 })", R"({ "generator": "color_lut", "file": "file" })"),
                1, "default is \"\"");
  // An effect file may not name a file for postfx to read (docs/security.md).
  expectRefused(effectWith(R"({ "type": "file", "default": "/etc/passwd" })", R"({ "generator": "color_lut", "file": "file" })"),
                1, "the host or user sets a path");
  expectRefused(effectWith(R"({ "type": "file", "default": "", "max": 1 })", R"({ "generator": "color_lut", "file": "file" })"),
                1, "no min/max");
  expectRefused(effectWith(R"({ "type": "file", "default": "" })", R"({ "generator": "color_lut" })"), 2,
                "missing required key 'file'");
  expectRefused(effectWith(R"({ "type": "file", "default": "" })", R"({ "generator": "color_lut", "file": "file", "width": 4 })"),
                2, "takes its size from the file");
  expectRefused(effectWith(R"({ "type": "file", "default": "" })", R"({ "generator": "sepia_tone", "file": "file" })"), 2,
                "reads no file");
}

TEST(FileParam, ValuesAreStringsOfBoundedLength) {
  ParamDesc d;
  d.name = "file", d.type = ParamType::File, d.defaultPath = "a.cube";
  EXPECT_TRUE(checkParam(d, std::string("/luts/grade.cube")).ok());
  EXPECT_EQ(checkParam(d, 1.0).error().code, ErrorCode::WrongType);
  EXPECT_EQ(checkParam(d, std::string(kMaxParamPathLength + 1, 'a')).error().code, ErrorCode::OutOfRange);
  EXPECT_EQ(std::get<std::string>(*parseParamText(d, "x:y.cube")), "x:y.cube");
  EXPECT_EQ(std::get<std::string>(toValue(d, {})), "a.cube");
}

TEST(FileParam, ChainReadsAtSetAndKeepsTheTableOnRefusal) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "postfx_file_param_test";
  fs::create_directories(dir);
  const std::string good = (dir / "good.cube").string(), bad = (dir / "bad.cube").string();
  std::ofstream(good) << "LUT_1D_SIZE 2\n0 0 0\n1 1 1\n";
  std::ofstream(bad) << "LUT_1D_SIZE 2\n0 0 0\n1 1\n";
  NullDevice device;
  Chain chain(device, unitRegistry());
  auto refused = chain.insert("lut", {{"file", bad}});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().describe().rfind(bad + ":3:4: error[ParseError]", 0), 0u) << refused.error().describe();
  EXPECT_EQ(chain.size(), 0u);
  auto h = chain.insert("lut", {{"file", good}});
  ASSERT_TRUE(h.ok()) << h.error().describe();
  EXPECT_EQ(std::get<std::string>(*chain.param(*h, "file")), good);
  const Status s = chain.setParam(*h, "file", bad);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().where.line, 3);
  EXPECT_EQ(std::get<std::string>(*chain.param(*h, "file")), good);
  EXPECT_EQ(chain.setParam(*h, "file", 0.5).error().code, ErrorCode::WrongType);
  EXPECT_TRUE(chain.setParam(*h, "file", std::string()).ok());  // the identity table
  EXPECT_EQ(std::get<std::string>(*chain.param(*h, "file")), "");
  fs::remove_all(dir);
}
