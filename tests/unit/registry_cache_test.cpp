// The registry's shader cache and hot-reload change detection, without a GPU:
// effect files written to a fresh temporary folder per test; the compile
// counters say what was compiled.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>

#include "postfx/registry.hpp"
#include "postfx/shader_cache.hpp"

using namespace postfx;
namespace fs = std::filesystem;

namespace {

const uint32_t kNoVertexShader[1] = {0};

const char* kCopy = R"(Texture2D source : register(t0);
float4 main(float4 p : SV_Position) : SV_Target { return source.Load(int3(p.xy, 0)); }
)";
const char* kTinted = R"(#include "common.hlsli"
Texture2D source : register(t0);
float4 main(float4 p : SV_Position) : SV_Target { return tint(source.Load(int3(p.xy, 0))); }
)";

std::string effectJson(const std::string& name, const std::string& shader) {
  return R"({"name": ")" + name + R"(", "description": "d",
  "passes": [{"name": "main", "shader": ")" + shader + R"(", "inputs": ["input"]}]})";
}

class RegistryCache : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("postfx_cache_" + std::string(info->name()) + "_" + std::to_string(std::random_device{}()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `text` and moves its mtime forward, so the edit is seen even on
  // filesystems with coarse timestamps.
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    const bool existed = fs::exists(path);
    const auto before = existed ? fs::last_write_time(path) : fs::file_time_type{};
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    if (existed) fs::last_write_time(path, before + std::chrono::seconds(2));
    return path;
  }
  fs::path writeEffect(const std::string& name, const std::string& shaderText) {
    write(name + ".hlsl", shaderText);
    return write(name + ".pfx", effectJson(name, name + ".hlsl"));
  }
  Registry registry() const { return Registry(kNoVertexShader, kNoVertexShader); }

  fs::path dir_;
};

std::shared_ptr<const EffectDefinition> mustLoad(Registry& r, const fs::path& path) {
  auto def = r.load(path.string());
  EXPECT_TRUE(def.ok()) << def.error().describe();
  return def.ok() ? *def : nullptr;
}

}  // namespace

TEST_F(RegistryCache, SecondLoadCompilesNothing) {
  const fs::path fx = writeEffect("a", kCopy);
  Registry r = registry();
  auto first = mustLoad(r, fx);
  EXPECT_EQ(r.compileStats().compilations, 1u);
  auto second = mustLoad(r, fx);
  EXPECT_EQ(first.get(), second.get()) << "an unchanged file gives the same definition";
  EXPECT_EQ(r.compileStats().compilations, 1u);
}

TEST_F(RegistryCache, IdenticalShaderTextCompilesOnce) {
  Registry r = registry();
  auto a = mustLoad(r, writeEffect("a", kCopy));
  auto b = mustLoad(r, writeEffect("b", kCopy));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(r.compileStats().compilations, 1u);
  EXPECT_EQ(r.compileStats().memoryHits, 1u);
  EXPECT_EQ(a->passes[0].spirv, b->passes[0].spirv);
  EXPECT_EQ(b->passes[0].sourceText, kCopy) << "a hit carries the source text, like a compile";
  EXPECT_NE(b->dependencies[1].find("b.hlsl"), std::string::npos) << "dependencies are b's own paths";
}

TEST_F(RegistryCache, SameTextWithOtherIncludesIsNotShared) {
  write("x/common.hlsli", "float4 tint(float4 c) { return c * 0.5; }\n");
  write("y/common.hlsli", "float4 tint(float4 c) { return c * 0.25; }\n");
  write("x/fx.hlsl", kTinted);
  write("y/fx.hlsl", kTinted);
  Registry r = registry();
  auto x = mustLoad(r, write("x/fx.pfx", effectJson("fx", "fx.hlsl")));
  auto y = mustLoad(r, write("y/fx.pfx", effectJson("fx", "fx.hlsl")));
  ASSERT_TRUE(x && y);
  EXPECT_EQ(r.compileStats().compilations, 2u) << "the included texts differ";
  EXPECT_NE(x->passes[0].spirv, y->passes[0].spirv);
}

TEST_F(RegistryCache, RestartWithTheDiskCacheCompilesNothing) {
  const fs::path fx = writeEffect("a", kCopy);
  std::vector<uint32_t> words;
  {
    Registry r = registry();
    r.setDiskCache(dir_ / "cache");
    words = mustLoad(r, fx)->passes[0].spirv;
    EXPECT_EQ(r.compileStats().compilations, 1u);
  }
  Registry restarted = registry();
  restarted.setDiskCache(dir_ / "cache");
  auto def = mustLoad(restarted, fx);
  ASSERT_TRUE(def);
  EXPECT_EQ(restarted.compileStats().compilations, 0u);
  EXPECT_EQ(restarted.compileStats().diskHits, 1u);
  EXPECT_EQ(def->passes[0].spirv, words);
  EXPECT_EQ(def->passes[0].reflection.textureSlots, 1u) << "reflection comes back from the file too";
  EXPECT_EQ(def->passes[0].sourceText, kCopy);
}

TEST_F(RegistryCache, CorruptCacheFileIsIgnoredAndRewritten) {
  const fs::path fx = writeEffect("a", kCopy);
  const fs::path cacheDir = dir_ / "cache";
  {
    Registry r = registry();
    r.setDiskCache(cacheDir);
    mustLoad(r, fx);
  }
  fs::path file;
  for (const auto& e : fs::directory_iterator(cacheDir)) file = e.path();
  ASSERT_EQ(file.extension(), ".pfxspv");
  const auto size = fs::file_size(file);
  std::string good(size, '\0');
  std::ifstream(file, std::ios::binary).read(good.data(), std::streamsize(size));
  const std::vector<std::string> damaged = {
      "", "garbage", good.substr(0, size / 2),
      std::string(good).replace(size / 2, 1, 1, char(good[size / 2] ^ 0x40))};
  for (size_t i = 0; i < damaged.size(); ++i) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << damaged[i];
    Registry r = registry();
    r.setDiskCache(cacheDir);
    ASSERT_TRUE(mustLoad(r, fx)) << "damage " << i;
    EXPECT_EQ(r.compileStats().compilations, 1u) << "damage " << i;
    EXPECT_EQ(r.compileStats().diskHits, 0u) << "damage " << i;
    Registry again = registry();
    again.setDiskCache(cacheDir);
    mustLoad(again, fx);
    EXPECT_EQ(again.compileStats().diskHits, 1u) << "rewritten after damage " << i;
  }
}

TEST_F(RegistryCache, EditedShaderIsReloaded) {
  const fs::path fx = writeEffect("a", kCopy);
  Registry r = registry();
  auto old = mustLoad(r, fx);
  ASSERT_TRUE(old);
  auto same = r.reloadIfChanged(*old);
  ASSERT_TRUE(same.ok()) << same.error().describe();
  EXPECT_FALSE(same->has_value());
  write("a.hlsl", "Texture2D source : register(t0);\n"
                  "float4 main(float4 p : SV_Position) : SV_Target { return 1 - source.Load(int3(p.xy, 0)); }\n");
  auto changed = r.reloadIfChanged(*old);
  ASSERT_TRUE(changed.ok()) << changed.error().describe();
  ASSERT_TRUE(changed->has_value());
  EXPECT_NE(changed->value()->passes[0].spirv, old->passes[0].spirv);
  EXPECT_EQ(mustLoad(r, fx).get(), changed->value().get()) << "load() returns the new version from then on";
}

TEST_F(RegistryCache, EditedIncludeIsReloaded) {
  write("common.hlsli", "float4 tint(float4 c) { return c * 0.5; }\n");
  const fs::path fx = writeEffect("a", kTinted);
  Registry r = registry();
  auto old = mustLoad(r, fx);
  ASSERT_TRUE(old);
  ASSERT_EQ(old->stamps.size(), 3u) << "the .pfx, the shader, the include";
  write("common.hlsli", "float4 tint(float4 c) { return c * 0.75; }\n");
  auto changed = r.reloadIfChanged(*old);
  ASSERT_TRUE(changed.ok()) << changed.error().describe();
  ASSERT_TRUE(changed->has_value());
  EXPECT_EQ(r.compileStats().compilations, 2u);
}

TEST_F(RegistryCache, BrokenEditReturnsTheErrorAndKeepsTheOldDefinition) {
  const fs::path fx = writeEffect("a", kCopy);
  Registry r = registry();
  auto old = mustLoad(r, fx);
  ASSERT_TRUE(old);
  write("a.hlsl", "Texture2D source : register(t0);\n"
                  "float4 main(float4 p : SV_Position) : SV_Target { return undefined_name; }\n");
  auto broken = r.reloadIfChanged(*old);
  ASSERT_FALSE(broken.ok());
  std::cout << "  error seen: " << broken.error().describe() << "\n";
  EXPECT_EQ(broken.error().code, ErrorCode::CompileError);
  EXPECT_NE(broken.error().where.file.find("a.hlsl"), std::string::npos);
  EXPECT_EQ(broken.error().where.line, 2);
  EXPECT_FALSE(old->passes[0].spirv.empty()) << "the old definition is untouched";
  write("a.hlsl", kCopy);  // fixed again: back to the first text, a cache hit
  auto fixed = r.reloadIfChanged(*old);
  ASSERT_TRUE(fixed.ok()) << fixed.error().describe();
  EXPECT_EQ(r.compileStats().compilations, 2u) << "the fixed text was compiled before";
}

// A broken edit polled by hot reload compiled again on every poll; now the
// failure is remembered with its includes (found and missing) and the same
// error comes back without compiling, until a file it read or missed changes.
TEST_F(RegistryCache, ABrokenShaderPolledCompilesOnce) {
  write("common.hlsli", "float4 tint(float4 c) { return c * 0.5; }\n");
  const fs::path fx = writeEffect("a", kTinted);
  Registry r = registry();
  auto old = mustLoad(r, fx);
  ASSERT_TRUE(old);
  write("common.hlsli", "float4 tint(float4 c) { return undefined_name; }\n");
  std::string first;
  for (int poll = 0; poll < 4; ++poll) {
    auto broken = r.reloadIfChanged(*old);
    ASSERT_FALSE(broken.ok());
    if (poll == 0) first = broken.error().describe();
    EXPECT_EQ(broken.error().describe(), first) << "poll " << poll;
  }
  std::cout << "  error seen 4 times: " << first << "\n";
  EXPECT_EQ(r.compileStats().compilations, 2u) << "the broken text compiled once";
  EXPECT_EQ(r.compileStats().failureHits, 3u);
  // A missing include, then created: the remembered failure no longer holds.
  write("a.hlsl", std::string("#include \"extra.hlsli\"\n") + kCopy);
  for (int poll = 0; poll < 2; ++poll) EXPECT_FALSE(r.reloadIfChanged(*old).ok());
  EXPECT_EQ(r.compileStats().compilations, 3u);
  write("extra.hlsli", "// now here\n");
  auto fixed = r.reloadIfChanged(*old);
  ASSERT_TRUE(fixed.ok()) << fixed.error().describe();
  EXPECT_TRUE(fixed->has_value());
  EXPECT_EQ(r.compileStats().compilations, 4u);
}

TEST_F(RegistryCache, TouchWithoutChangeIsNotAReload) {
  const fs::path fx = writeEffect("a", kCopy);
  Registry r = registry();
  auto old = mustLoad(r, fx);
  ASSERT_TRUE(old);
  for (const auto& name : {"a.pfx", "a.hlsl"})
    fs::last_write_time(dir_ / name, fs::last_write_time(dir_ / name) + std::chrono::seconds(5));
  auto touched = r.reloadIfChanged(*old);
  ASSERT_TRUE(touched.ok()) << touched.error().describe();
  EXPECT_FALSE(touched->has_value());
  EXPECT_EQ(mustLoad(r, fx).get(), old.get());
  EXPECT_EQ(r.compileStats().compilations, 1u);
}

// An edit of the same size whose mtime is put back (touch -r, cp -p, tar
// extraction, or two writes in one tick of a coarse clock) was missed: only
// mtime and size were compared. The status-change time and the inode see it,
// and a stamp taken within kRacyWindow of a write is checked by content.
TEST_F(RegistryCache, SameSizeEditWithTheOldMtimeIsReloaded) {
  const fs::path fx = writeEffect("a", kCopy);
  const fs::path shader = dir_ / "a.hlsl";
  const auto mtime = fs::last_write_time(shader) - std::chrono::hours(1);  // not racy
  fs::last_write_time(shader, mtime);
  Registry r = registry();
  auto old = mustLoad(r, fx);
  ASSERT_TRUE(old);
  std::string edited = kCopy;
  edited.replace(edited.find("p.xy"), 4, "p.yx");  // same size, other content
  ASSERT_EQ(edited.size(), std::string(kCopy).size());
  std::ofstream(shader, std::ios::binary | std::ios::trunc) << edited;
  fs::last_write_time(shader, mtime);
  auto changed = r.reloadIfChanged(*old);
  ASSERT_TRUE(changed.ok()) << changed.error().describe();
  EXPECT_TRUE(changed->has_value()) << "the edit was missed";
  EXPECT_EQ(r.compileStats().compilations, 2u);

  // Replaced by a rename, same size and mtime: another inode.
  auto current = mustLoad(r, fx);
  const fs::path temp = dir_ / "a.hlsl.new";
  std::ofstream(temp, std::ios::binary | std::ios::trunc) << kCopy;
  fs::last_write_time(temp, mtime);
  fs::rename(temp, shader);
  auto renamed = r.reloadIfChanged(*current);
  ASSERT_TRUE(renamed.ok()) << renamed.error().describe();
  EXPECT_TRUE(renamed->has_value()) << "the replacement was missed";
}

// A stamp taken right after a write is racy and checked by content: an
// unchanged file must not read as changed (no reload, no compile).
TEST_F(RegistryCache, AFreshlyWrittenUnchangedFileIsNotAReload) {
  const fs::path fx = writeEffect("a", kCopy);
  Registry r = registry();
  auto old = mustLoad(r, fx);
  ASSERT_TRUE(old);
  auto same = r.reloadIfChanged(*old);
  ASSERT_TRUE(same.ok()) << same.error().describe();
  EXPECT_FALSE(same->has_value()) << "same content: not a reload";
  EXPECT_EQ(r.compileStats().compilations, 1u);
}

TEST_F(RegistryCache, BuiltinsNeverChange) {
  Registry r = Registry::withBuiltins();
  auto sepia = r.load("sepia");
  ASSERT_TRUE(sepia.ok()) << sepia.error().describe();
  auto reload = r.reloadIfChanged(**sepia);
  ASSERT_TRUE(reload.ok());
  EXPECT_FALSE(reload->has_value());
}

TEST(ShaderCacheFile, DecodesWhatItEncodes) {
  ShaderCache::Entry e;
  e.spirv = {0x07230203, 1, 2, 3};
  e.reflection.uniformBytes = 16;
  e.reflection.uniforms = {{"gain", UniformType::Float, 0, 4}};
  e.reflection.textureSlots = 1;
  e.reflection.textureNames = {"source"};
  e.includes = {{"common.hlsli", 0, 42}};
  const std::string bytes = ShaderCache::encodeEntry(7, e);
  auto back = ShaderCache::decodeEntry(7, bytes);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->spirv, e.spirv);
  EXPECT_EQ(back->reflection.uniforms[0].name, "gain");
  EXPECT_EQ(back->includes[0].textHash, 42u);
  EXPECT_FALSE(ShaderCache::decodeEntry(8, bytes)) << "another key's file";
  for (size_t n = 0; n < bytes.size(); ++n)
    EXPECT_FALSE(ShaderCache::decodeEntry(7, std::string_view(bytes).substr(0, n))) << "truncated to " << n;
}

TEST(ShaderCacheResult, IsWhatCompileShaderGives) {
  const std::string dir = POSTFX_TEST_EFFECTS_DIR;
  for (const std::string name : {"copy", "soft_vignette", "sampled_copy", "uv_probe"}) {
    Registry r(kNoVertexShader, kNoVertexShader);
    auto def = r.load(dir + "/" + name + ".pfx");
    ASSERT_TRUE(def.ok()) << def.error().describe();
    std::ifstream in(dir + "/" + name + ".hlsl", std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto direct = compileShader({dir + "/" + name + ".hlsl", text});
    ASSERT_TRUE(direct.ok()) << direct.error().describe();
    EXPECT_EQ(direct->spirv, (*def)->passes[0].spirv) << name;
    EXPECT_EQ(direct->source, (*def)->passes[0].sourceText) << name;
    const auto& deps = (*def)->dependencies;
    EXPECT_EQ(direct->dependencies, std::vector<std::string>(deps.begin() + 1, deps.end())) << name;
  }
}
