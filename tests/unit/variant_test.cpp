// Pass variants ("defines" in an effect file): the defines a parameter set
// selects, one compiled variant per value set chosen at plan time, cached so
// that switching back costs no compile and no pipeline, fusion with variants,
// the disk cache keyed by the defines, and the parse errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "postfx/chain.hpp"
#include "postfx/compiler.hpp"
#include "postfx/effect.hpp"
#include "postfx/null_device.hpp"

namespace postfx {
namespace {

const TextureDesc k64{64, 48, Format::RGBA16F};

std::string variantOf(Chain& chain, size_t pass = 0) {
  auto p = chain.plan(k64);
  EXPECT_TRUE(p.ok()) << p.error().describe();
  if (!p.ok() || p->passes.size() <= pass) return "<no pass>";
  return p->passes[pass].variant;
}

TEST(Variants, AParameterChangeSelectsAVariantCompiledOnceAndReusedAfter) {
  Registry registry = Registry::withBuiltins();
  NullDevice device;
  auto in = device.createTexture(k64);
  ASSERT_TRUE(in.ok());
  Chain chain(device, registry);
  auto tm = chain.insert("tonemap");
  ASSERT_TRUE(tm.ok());
  // The default (aces) is the embedded, build-time compiled variant.
  EXPECT_EQ(variantOf(chain), "CURVE=2");
  ASSERT_TRUE(chain.apply({*in}).ok());
  const uint64_t compiledAtStart = registry.compileStats().compilations;
  const size_t pipelinesAtStart = device.counts().pipelineCreations;

  ASSERT_TRUE(chain.setParam(*tm, "curve", std::string("reinhard")).ok());
  EXPECT_EQ(variantOf(chain), "CURVE=0");
  ASSERT_TRUE(chain.apply({*in}).ok());
  EXPECT_EQ(registry.compileStats().compilations, compiledAtStart + 1) << "the new variant, once";
  EXPECT_EQ(device.counts().pipelineCreations, pipelinesAtStart + 1);

  // Back to the default, then to reinhard again: lookups only.
  for (const char* curve : {"aces", "reinhard", "aces", "reinhard"}) {
    ASSERT_TRUE(chain.setParam(*tm, "curve", std::string(curve)).ok());
    ASSERT_TRUE(chain.apply({*in}).ok());
  }
  std::cout << "  compilations " << registry.compileStats().compilations - compiledAtStart << ", pipelines created "
            << device.counts().pipelineCreations - pipelinesAtStart << " over 5 curve changes\n";
  EXPECT_EQ(registry.compileStats().compilations, compiledAtStart + 1);
  EXPECT_EQ(device.counts().pipelineCreations, pipelinesAtStart + 1);
  // Steady frames draw without creating anything.
  const NullDevice::Counts before = device.counts();
  ASSERT_TRUE(chain.apply({*in}).ok());
  EXPECT_EQ(device.counts().pipelineCreations, before.pipelineCreations);
  EXPECT_EQ(device.counts().textureCreations, before.textureCreations);
}

TEST(Variants, FusedPassesCompileEachEffectsVariant) {
  Registry registry = Registry::withBuiltins();
  NullDevice device;
  auto in = device.createTexture({64, 48, Format::RGBA8_SRGB});
  ASSERT_TRUE(in.ok());
  Chain chain(device, registry);
  ASSERT_TRUE(chain.insert("sepia", {{"method", std::string("lut")}}).ok());
  auto mono = chain.insert("monochrome");
  ASSERT_TRUE(mono.ok());
  ASSERT_TRUE(chain.apply({*in}).ok());
  auto plan = chain.plan({64, 48, Format::RGBA8_SRGB});
  ASSERT_TRUE(plan.ok());
  ASSERT_EQ(plan->passes.size(), 1u);
  EXPECT_EQ(plan->passes[0].label, "fused(sepia+monochrome)");
  const uint64_t compiled = registry.compileStats().compilations;
  ASSERT_TRUE(chain.setParam(*mono, "weights", std::string("rec601")).ok());
  ASSERT_TRUE(chain.apply({*in}).ok());
  EXPECT_EQ(registry.compileStats().compilations, compiled + 2) << "monochrome's variant, then the fused pass";
  ASSERT_TRUE(chain.setParam(*mono, "weights", std::string("rec709")).ok());
  ASSERT_TRUE(chain.apply({*in}).ok());
  EXPECT_EQ(registry.compileStats().compilations, compiled + 2) << "the first fused pass is still cached";
}

TEST(Variants, TheDiskCacheServesVariantsToANewProcess) {
  const auto dir = std::filesystem::temp_directory_path() / "postfx-variant-disk-cache-test";
  std::filesystem::remove_all(dir);
  for (int run = 0; run < 2; ++run) {
    Registry registry = Registry::withBuiltins();
    registry.setDiskCache(dir);
    NullDevice device;
    Chain chain(device, registry);
    ASSERT_TRUE(chain.insert("sobel", {{"norm", std::string("l1")}, {"output", std::string("gradient")}}).ok());
    EXPECT_EQ(variantOf(chain), "NORM=1 OUTPUT=2");
    std::cout << "  run " << run << ": compilations " << registry.compileStats().compilations << ", disk hits "
              << registry.compileStats().diskHits << "\n";
    EXPECT_EQ(registry.compileStats().compilations, run == 0 ? 1u : 0u);
    EXPECT_EQ(registry.compileStats().diskHits, run == 0 ? 0u : 1u);
  }
  std::filesystem::remove_all(dir);
}

Result<EffectDescription> parseWithDefines(const std::string& defines) {
  const std::string text = R"({
  "name": "d",
  "parameters": {
    "mode": { "type": "enum", "choices": ["a", "b"], "default": "a" },
    "wide": { "type": "int", "default": 1, "min": 0, "max": 1000 },
    "amount": { "type": "float", "default": 1 }
  },
  "resources": { "tone": { "generator": "sepia_tone", "width": 16 } },
  "defines": )" + defines + R"(,
  "passes": [ { "name": "main", "shader": "d.hlsl", "inputs": ["input"] } ]
})";
  return parseEffectDescription("d.pfx", text);
}

TEST(Variants, DefineRulesAreCheckedWithTheirLocation) {
  auto good = parseWithDefines(R"({ "MODE": "mode" })");
  ASSERT_TRUE(good.ok()) << good.error().describe();
  ASSERT_EQ(good->passes[0].defines.size(), 1u);
  const auto values = defaultValues(*good);
  const auto defines = passDefines(*good, good->passes[0], values);
  ASSERT_EQ(defines.size(), 3u);
  EXPECT_EQ(defines[0], (ShaderDefine{"MODE", "0"}));
  EXPECT_EQ(defines[2], (ShaderDefine{"MODE_b", "1"}));
  const std::pair<const char*, const char*> bad[] = {
      {R"({ "mode": "mode" })", "upper case"},
      {R"({ "PFX_MODE": "mode" })", "PFX_"},
      {R"({ "MODE": "nothing" })", "not a parameter"},
      {R"({ "AMOUNT": "amount" })", "an enum, a bool or an int"},
      {R"({ "WIDE": "wide" })", "at most 256"},
      {R"({ "N": { "entries": "tone" } })", "counts its entries"},
      {R"({ "N": 3 })", "parameter's name"},
  };
  for (const auto& [defines, expected] : bad) {
    auto r = parseWithDefines(defines);
    ASSERT_FALSE(r.ok()) << defines;
    std::cout << "  " << r.error().describe() << "\n";
    EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().describe();
    EXPECT_EQ(r.error().where.line, 9) << "located at the define";
  }
}

}  // namespace
}  // namespace postfx
