// An effect file names its shaders and #includes relative to its own folder;
// the registry reads them only under that folder or a search path, as
// regular files, links followed (docs/security.md). Each escape gets an
// error naming the path; a host can opt out for effect files it trusts.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "postfx/registry.hpp"
#include "unit/effect_file_text.hpp"

using namespace postfx;
namespace fs = std::filesystem;

namespace {

using postfx::testing::effectJson;
using postfx::testing::kCopyShader;

class PathConfinement : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string id = std::to_string(::getpid());
    root_ = fs::temp_directory_path() / ("postfx_confine_" + id);
    fs::remove_all(root_);
    dir_ = root_ / "effects";
    outside_ = root_ / "outside";
    fs::create_directories(dir_ / "sub");
    fs::create_directories(outside_);
    write(outside_ / "secret.hlsl", kCopyShader);
    write(outside_ / "secret.hlsli", "// not the effect's\n");
    registry_.addSearchPath(dir_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

  Error refused(const std::string& name, ErrorCode code, const std::string& needle) {
    auto r = registry_.load(name);
    EXPECT_FALSE(r.ok()) << name << " was accepted";
    if (r.ok()) return {};
    std::cout << "  " << name << ": " << r.error().describe() << "\n";
    EXPECT_EQ(r.error().code, code) << r.error().describe();
    EXPECT_NE(r.error().describe().find(needle), std::string::npos) << r.error().describe();
    return r.error();
  }

  fs::path root_, dir_, outside_;
  Registry registry_ = Registry::withBuiltins();
};

}  // namespace

TEST_F(PathConfinement, AShaderOutsideTheFoldersIsRefused) {
  write(dir_ / "absolute.pfx", effectJson("absolute", (outside_ / "secret.hlsl").string()));
  const Error abs = refused("absolute", ErrorCode::FileNotFound, "is an absolute path");
  EXPECT_NE(abs.where.file.find("absolute.pfx"), std::string::npos);
  EXPECT_GT(abs.where.line, 0) << "located at the pass";
  write(dir_ / "dotdot.pfx", effectJson("dotdot", "../outside/secret.hlsl"));
  refused("dotdot", ErrorCode::FileNotFound, "outside the effect's folder and the registry's search paths");
  fs::create_symlink(outside_ / "secret.hlsl", dir_ / "link.hlsl");
  write(dir_ / "link.pfx", effectJson("link", "link.hlsl"));
  refused("link", ErrorCode::FileNotFound, "resolves to '" + (outside_ / "secret.hlsl").string());
  fs::create_symlink("/dev/zero", dir_ / "zero.hlsl");  // read forever before
  write(dir_ / "zero.pfx", effectJson("zero", "zero.hlsl"));
  refused("zero", ErrorCode::FileNotFound, "outside the effect's folder");
  ASSERT_EQ(::mkfifo((dir_ / "fifo.hlsl").c_str(), 0600), 0);  // blocked in open() before
  write(dir_ / "fifo.pfx", effectJson("fifo", "fifo.hlsl"));
  refused("fifo", ErrorCode::FileNotFound, "is not a regular file");
  fs::create_directories(dir_ / "folder.hlsl");
  write(dir_ / "folder.pfx", effectJson("folder", "folder.hlsl"));
  refused("folder", ErrorCode::FileNotFound, "is not a regular file");
}

TEST_F(PathConfinement, AnIncludeOutsideTheFoldersIsACompileErrorAtTheInclude) {
  write(dir_ / "inc.pfx", effectJson("inc", "inc.hlsl"));
  write(dir_ / "inc.hlsl", "// line 1\n#include \"../outside/secret.hlsli\"\n" + kCopyShader);
  const Error up = refused("inc", ErrorCode::CompileError, "outside the effect's folder");
  EXPECT_NE(up.where.file.find("inc.hlsl"), std::string::npos) << up.describe();
  EXPECT_EQ(up.where.line, 2);
  write(dir_ / "inc.hlsl", "#include \"" + (outside_ / "secret.hlsli").string() + "\"\n" + kCopyShader);
  refused("inc", ErrorCode::CompileError, "is an absolute path");
  // From a nested include too.
  write(dir_ / "sub" / "nested.hlsli", "#include \"../../outside/secret.hlsli\"\n");
  write(dir_ / "inc.hlsl", "#include \"sub/nested.hlsli\"\n" + kCopyShader);
  refused("inc", ErrorCode::CompileError, "outside the effect's folder");
}

TEST_F(PathConfinement, PathsThatStayInsideAndTheBuiltInHeadersStillWork) {
  // ".." that stays under the search path, a link that stays inside, a
  // built-in header.
  write(dir_ / "common.hlsli", "#include \"postfx/color.hlsli\"\n");
  write(dir_ / "sub" / "inside.hlsl", "#include \"../common.hlsli\"\n" + kCopyShader);
  write(dir_ / "sub" / "plain.hlsl", kCopyShader);
  fs::create_symlink(dir_ / "sub" / "plain.hlsl", dir_ / "inside_link.hlsl");
  write(dir_ / "sub" / "inside.pfx", effectJson("inside", "../sub/inside.hlsl"));
  auto viaPath = registry_.load((dir_ / "sub" / "inside.pfx").string());
  EXPECT_TRUE(viaPath.ok()) << viaPath.error().describe();
  write(dir_ / "inside_link.pfx", effectJson("inside_link", "inside_link.hlsl"));
  auto viaLink = registry_.load("inside_link");
  EXPECT_TRUE(viaLink.ok()) << viaLink.error().describe();
  // An effect loaded by path from a folder off the search path reads its own folder.
  write(outside_ / "own.pfx", effectJson("own", "secret.hlsl"));
  auto own = registry_.load((outside_ / "own.pfx").string());
  EXPECT_TRUE(own.ok()) << own.error().describe();
}

TEST_F(PathConfinement, AHostCanOptOutForTrustedFiles) {
  write(dir_ / "absolute.pfx", effectJson("absolute", (outside_ / "secret.hlsl").string()));
  write(dir_ / "inc.pfx", effectJson("inc", "inc.hlsl"));
  write(dir_ / "inc.hlsl", "#include \"../outside/secret.hlsli\"\n" + kCopyShader);
  registry_.allowPathsOutsideSearchPaths(true);
  auto abs = registry_.load("absolute");
  EXPECT_TRUE(abs.ok()) << abs.error().describe();
  auto inc = registry_.load("inc");
  EXPECT_TRUE(inc.ok()) << inc.error().describe();
}
