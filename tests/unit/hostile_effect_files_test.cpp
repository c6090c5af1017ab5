// Effect files written as a hostile user would: each gets one located error
// (no crash, no hang, no exception out of the registry), and a broken file on
// the search path is listed with its problem instead of taking `available()`
// down or vanishing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "postfx/compiler.hpp"
#include "postfx/effect.hpp"
#include "postfx/registry.hpp"
#include "unit/effect_file_text.hpp"

using namespace postfx;
namespace fs = std::filesystem;

namespace {

using postfx::testing::effectJson;
using postfx::testing::kCopyShader;

class HostileEffectFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("postfx_hostile_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    registry_.addSearchPath(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name, std::ios::binary) << text; }

  // Loads `name`, expects a refusal with `code` whose text contains `needle`.
  Error refused(const std::string& name, ErrorCode code, const std::string& needle) {
    auto r = registry_.load(name);
    EXPECT_FALSE(r.ok()) << name << " was accepted";
    if (r.ok()) return {};
    std::cout << "  " << name << ": " << r.error().describe() << "\n";
    EXPECT_EQ(r.error().code, code) << r.error().describe();
    EXPECT_NE(r.error().describe().find(needle), std::string::npos) << r.error().describe();
    return r.error();
  }

  fs::path dir_;
  Registry registry_ = Registry::withBuiltins();
};

}  // namespace

TEST_F(HostileEffectFiles, ASymlinkLoopIsAFileErrorNotAnException) {
  fs::create_symlink("loop_b.pfx", dir_ / "loop_a.pfx");
  fs::create_symlink("loop_a.pfx", dir_ / "loop_b.pfx");
  refused("loop_a", ErrorCode::FileNotFound, "is not a regular file");
  refused((dir_ / "loop_a.pfx").string(), ErrorCode::FileNotFound, "not a regular file");
  std::vector<EffectSummary> list;
  ASSERT_NO_THROW(list = registry_.available());
  size_t listed = 0;
  for (const EffectSummary& e : list)
    if (e.origin.find("loop_") != std::string::npos) {
      ++listed;
      EXPECT_NE(e.problem.find("not a regular file"), std::string::npos) << e.origin;
    }
  EXPECT_EQ(listed, 2u) << "both links are listed, with their problem";
}

TEST_F(HostileEffectFiles, NumbersBeyondDoubleRangeAreLocated) {
  write("huge.pfx", "{\"name\": \"huge\",\n \"parameters\": {\"g\": {\"type\": \"float\", \"default\": 1e400}},\n" +
                        effectJson("x", "x.hlsl").substr(15));
  const Error e = refused("huge", ErrorCode::ParseError, "number overflow parsing '1e400'");
  EXPECT_EQ(e.where.line, 2);
  EXPECT_EQ(e.where.column, 51) << "at the number";
}

TEST_F(HostileEffectFiles, DeepNestingIsRefusedBeforeParsing) {
  const size_t depth = 200000;  // the JSON parser would recurse this deep
  write("deep.pfx", "{\"name\": \"deep\", \"x\": " + std::string(depth, '[') + std::string(depth, ']') + "}");
  const Error e = refused("deep", ErrorCode::ParseError, "nested deeper than 32 levels");
  EXPECT_EQ(e.where.line, 1);
  EXPECT_EQ(e.where.column, 23 + kMaxEffectJsonDepth - 1) << "at the first bracket past the limit";
  // Brackets inside strings do not count.
  auto inString = parseEffectDescription("s.pfx", R"({"name": "s", "description": ")" + std::string(100, '[') +
                                                      R"(", "passes": [{"name": "p", "shader": "s.hlsl"}]})");
  EXPECT_TRUE(inString.ok()) << inString.error().describe();
}

TEST_F(HostileEffectFiles, LongNamesAreRefusedByLength) {
  write("long_effect.pfx", effectJson(std::string(100000, 'a'), "x.hlsl"));
  refused("long_effect", ErrorCode::ParseError, "effect name of 100000 characters (at most 64)");
  write("long_param.pfx", R"({"name": "long_param", "parameters": {")" + std::string(100000, 'p') +
                              R"(": {"type": "float", "default": 0}}, "passes": [{"name": "p", "shader": "x.hlsl"}]})");
  refused("long_param", ErrorCode::ParseError, "parameter name of 100000 characters (at most 64)");
  auto at64 = parseEffectDescription("n.pfx", effectJson(std::string(kMaxEffectNameLength, 'n'), "x.hlsl"));
  EXPECT_TRUE(at64.ok()) << "64 characters are allowed: " << at64.error().describe();
}

TEST_F(HostileEffectFiles, IncludeCyclesStopAtTheDepthLimit) {
  write("self.pfx", effectJson("self", "self.hlsl"));
  write("self.hlsl", "#include \"self.hlsl\"\n" + kCopyShader);
  const Error self = refused("self", ErrorCode::CompileError, "nested deeper than 32 files");
  EXPECT_NE(self.where.file.find("self.hlsl"), std::string::npos);
  EXPECT_EQ(self.where.line, 1);
  write("cycle.pfx", effectJson("cycle", "cycle.hlsl"));
  write("cycle.hlsl", "#include \"cycle_a.hlsli\"\n" + kCopyShader);
  write("cycle_a.hlsli", "#include \"cycle_b.hlsli\"\n");
  write("cycle_b.hlsli", "#include \"cycle_a.hlsli\"\n");
  refused("cycle", ErrorCode::CompileError, "an include cycle?");
  // A legitimate chain of includes below the limit still compiles.
  std::string chain = kCopyShader;
  for (size_t i = 0; i < kMaxIncludeDepth - 1; ++i) {
    write("nest_" + std::to_string(i) + ".hlsli", i + 1 < kMaxIncludeDepth - 1 ? "#include \"nest_" + std::to_string(i + 1) + ".hlsli\"\n" : "");
  }
  write("nested.pfx", effectJson("nested", "nested.hlsl"));
  write("nested.hlsl", "#include \"nest_0.hlsli\"\n" + kCopyShader);
  auto nested = registry_.load("nested");
  EXPECT_TRUE(nested.ok()) << nested.error().describe();
}

TEST_F(HostileEffectFiles, OversizedFilesAreRefusedBeforeReading) {
  write("fat.pfx", effectJson("fat", "fat.hlsl") + std::string(kMaxEffectFileBytes, ' '));
  refused("fat", ErrorCode::InvalidArgument, "(at most 1048576)");
  write("fat_shader.pfx", effectJson("fat_shader", "fat_shader.hlsl"));
  write("fat_shader.hlsl", kCopyShader + std::string(kMaxShaderFileBytes, '\n'));
  refused("fat_shader", ErrorCode::InvalidArgument, "pass 'p': shader");
}

TEST_F(HostileEffectFiles, BrokenAndShadowedFilesAreListedWithTheirProblem) {
  write("good.pfx", effectJson("good", "good.hlsl"));
  write("good.hlsl", kCopyShader);
  write("bad.pfx", "{\"name\": \"bad\",\n \"passes\": [}");
  write("sepia.pfx", effectJson("sepia", "good.hlsl"));  // named like a built-in
  std::vector<EffectSummary> list;
  ASSERT_NO_THROW(list = registry_.available());
  bool good = false, bad = false, shadowed = false;
  for (const EffectSummary& e : list) {
    if (e.origin == "built-in") continue;
    std::cout << "  listed " << e.name << " [" << e.origin << "] " << (e.problem.empty() ? "ok" : e.problem) << "\n";
    if (e.name == "good") good = e.problem.empty();
    if (e.name == "bad") bad = e.problem.find("bad.pfx:2:") != std::string::npos;
    if (e.name == "sepia") shadowed = e.problem.find("shadowed") != std::string::npos;
  }
  EXPECT_TRUE(good);
  EXPECT_TRUE(bad) << "the broken file is listed with its located error";
  EXPECT_TRUE(shadowed) << "the user file named like a built-in is listed as shadowed";
  auto unknown = registry_.load("nonexistent");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message.find("bad,"), std::string::npos) << "the unknown-name list names loadable effects only";
}

TEST_F(HostileEffectFiles, IntValuesOutsideThe32BitRangeAreLocated) {
  // 2^64 - 1 used to be listed as -2^63; a shader int is 32 bits.
  const std::string passes = R"(, "passes": [{"name": "p", "shader": "x.hlsl"}]})";
  for (const std::string& decl :
       {std::string(R"("default": 18446744073709551615)"), std::string(R"("default": 2147483648)"),
        std::string(R"("default": 0, "min": -2147483649)"), std::string(R"("default": 0, "max": 1.5)")}) {
    const std::string text = R"({"name": "i", "parameters": {"n": {"type": "int", )" + decl + "}}" + passes;
    auto r = parseEffectDescription("i.pfx", text);
    ASSERT_FALSE(r.ok()) << decl << " was accepted";
    std::cout << "  " << decl << ": " << r.error().describe() << "\n";
    EXPECT_EQ(r.error().code, ErrorCode::ParseError);
    EXPECT_NE(r.error().describe().find("must be an integer in [-2147483648, 2147483647]"), std::string::npos);
    const size_t key = text.rfind('"', text.rfind(':', text.find("}}")) - 1) - 1;  // the last key's opening quote
    const size_t opening = text.rfind('"', key);
    EXPECT_EQ(r.error().where.column, int(opening) + 1) << "at the offending key";
  }
  auto ok = parseEffectDescription("i.pfx", R"({"name": "i", "parameters": {"n": {"type": "int", "default": 2147483647}})" + passes);
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
  EXPECT_EQ(ok->params[0].defaultValue[0], 2147483647.0);
  EXPECT_EQ(ok->params[0].min[0], -2147483648.0) << "an int's range defaults to the 32-bit range";
}

TEST_F(HostileEffectFiles, NamedScalesMustNameAnEnumOfScales) {
  const auto text = [](const std::string& param, const std::string& inputs) {
    return R"({"name": "s", "parameters": {"up": )" + param + R"(}, "passes": [{"name": "p", "shader": "x.hlsl", "inputs": [)" +
           inputs + R"(], "size": {"scale": "up"}}]})";
  };
  const std::string good = R"({"type": "enum", "choices": ["1", "1.5"], "default": "1"})";
  for (const std::string& bad : {std::string(R"({"type": "float", "default": 1})"),
                                 std::string(R"({"type": "enum", "choices": ["1", "0"], "default": "1"})"),
                                 std::string(R"({"type": "enum", "choices": ["1", "inf"], "default": "1"})"),
                                 std::string(R"({"type": "enum", "choices": ["1", "17"], "default": "1"})"),
                                 std::string(R"({"type": "enum", "choices": ["1", "x2"], "default": "1"})")}) {
    auto r = parseEffectDescription("s.pfx", text(bad, R"("input")"));
    ASSERT_FALSE(r.ok()) << bad << " was accepted as a scale";
    std::cout << "  " << bad << ": " << r.error().describe() << "\n";
    EXPECT_NE(r.error().describe().find("numbers in (0, 16]"), std::string::npos);
  }
  auto none = parseEffectDescription("s.pfx", text(good, ""));
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().describe().find("relative to the pass's first input"), std::string::npos) << none.error().describe();
  auto ok = parseEffectDescription("s.pfx", text(good, R"("input")"));
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
}

TEST_F(HostileEffectFiles, DivideByChoicesMustBeWholeDivisors) {
  for (const char* bad : {"inf", "nan", "2.5", "0", "1e9"}) {
    const std::string text = std::string(R"({"name": "d", "parameters": {"by": {"type": "enum", "choices": ["1", ")") + bad +
                             R"("], "default": "1"}}, "passes": [{"name": "p", "shader": "x.hlsl", "inputs": ["input"],)"
                             R"( "size": {"divide_by": "by"}}]})";
    auto r = parseEffectDescription("d.pfx", text);
    ASSERT_FALSE(r.ok()) << "choice '" << bad << "' was accepted as a divisor";
    std::cout << "  choice " << bad << ": " << r.error().describe() << "\n";
    EXPECT_NE(r.error().describe().find("whole numbers in [1, 16384]"), std::string::npos);
  }
}
