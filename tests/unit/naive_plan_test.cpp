// ChainOptions::naive, the benchmarks' baseline (docs/benchmarks.md): each
// effect's passes as its definition runs them, nothing fused, culled or
// shared, rgba16f at full resolution between effects, every pass output its
// own target; and the traffic the plan reports (Plan::bytesWritten/Read).
#include <gtest/gtest.h>

#include <iostream>

#include "postfx/chain.hpp"
#include "postfx/null_device.hpp"

namespace postfx {
namespace {

Registry& registry() {
  static Registry r = Registry::withBuiltins();
  return r;
}

Plan planOf(const std::vector<std::pair<std::string, ParamOverrides>>& effects, ChainOptions options,
            const TextureDesc& input) {
  NullDevice device;
  Chain chain(device, registry(), options);
  for (const auto& [name, params] : effects) EXPECT_TRUE(chain.insert(name, params).ok()) << name;
  auto p = chain.plan(input);
  EXPECT_TRUE(p.ok()) << p.error().describe();
  if (!p.ok()) return {};
  std::cout << "  " << (options.naive ? "naive" : "planned") << ": " << p->describe();
  return *p;
}

const TextureDesc kInput{64, 48, Format::RGBA8_SRGB};

TEST(NaivePlan, RunsEveryEffectOnItsOwnWithRgba16fBetween) {
  const std::vector<std::pair<std::string, ParamOverrides>> effects = {
      {"sepia", {}}, {"monochrome", {}}, {"gaussian_blur", {{"sigma", 0.0}}}, {"vignette", {}}};
  ChainOptions naive;
  naive.naive = true;
  naive.intermediateFormat = Format::RGBA8_UNORM;  // naive overrides it: rgba16f between effects
  const Plan n = planOf(effects, naive, kInput);
  const Plan p = planOf(effects, {}, kInput);
  EXPECT_TRUE(n.naive);
  EXPECT_FALSE(p.naive);
  // Planned: sepia+monochrome fused, the identity blur culled. Naive: 1 + 1 + 2 + 1.
  EXPECT_EQ(p.passes.size(), 2u);
  ASSERT_EQ(n.passes.size(), 5u);
  EXPECT_EQ(n.fusedPasses, 0u);
  // Only the effects' own skip rules (the blur's down/up at downsample 1) leave passes out.
  for (const PlanCulled& c : n.culled) EXPECT_EQ(c.why.rfind("skipped:", 0), 0u) << c.what << ": " << c.why;
  for (size_t i = 0; i + 1 < n.passes.size(); ++i) {
    EXPECT_EQ(n.passes[i].output.width, kInput.width) << n.passes[i].label;
    EXPECT_EQ(n.passes[i].output.height, kInput.height) << n.passes[i].label;
  }
  // Between effects rgba16f (the blur's own horizontal pass keeps its declared rgba32f).
  for (size_t i : {0u, 1u, 3u}) EXPECT_EQ(n.passes[i].output.format, Format::RGBA16F) << n.passes[i].label;
  EXPECT_EQ(n.passes.back().output.format, kInput.format);
  // No target shared: one per pass output except the chain's output.
  EXPECT_EQ(n.targets.size(), n.passes.size() - 1);
  for (const PlanTarget& t : n.targets) EXPECT_EQ(t.sharedBy, 1u);
  EXPECT_EQ(n.targetBytes, n.unsharedBytes);
  // Traffic: the fused plan moves less.
  EXPECT_GT(n.bytesWritten, p.bytesWritten);
  EXPECT_GT(n.bytesRead, p.bytesRead);
}

TEST(NaivePlan, TrafficCountsEachPassOutputAndEachTextureItReadsOnce) {
  // One pass: writes the output once, reads the input once (whatever its taps).
  const Plan one = planOf({{"edges_color_difference", {}}}, {}, kInput);
  const uint64_t texels = uint64_t(kInput.width) * kInput.height;
  EXPECT_EQ(one.bytesWritten, texels * 4);
  EXPECT_EQ(one.bytesRead, texels * 4);
  // The blur at σ 2: rgba32f horizontal then the rgba8 output; reads the
  // input, the horizontal result and its taps table (257 × rgba32f) twice.
  const Plan blur = planOf({{"gaussian_blur", {}}}, {}, kInput);
  EXPECT_EQ(blur.bytesWritten, texels * 16 + texels * 4);
  EXPECT_EQ(blur.bytesRead, texels * 4 + texels * 16 + 2 * 257 * 16);
}

TEST(NaivePlan, SharesNoTargetWhereThePlannerDoes) {
  const std::vector<std::pair<std::string, ParamOverrides>> effects = {
      {"gaussian_blur", {}}, {"sobel", {}}, {"gaussian_blur", {{"sigma", 1.0}}}, {"edges_color_difference", {}}};
  ChainOptions naive;
  naive.naive = true;
  const Plan n = planOf(effects, naive, kInput);
  const Plan p = planOf(effects, {}, kInput);
  EXPECT_EQ(n.passes.size(), p.passes.size());  // nothing to fuse or cull here
  EXPECT_LT(p.targetBytes, p.unsharedBytes);     // the planner reuses targets...
  EXPECT_EQ(n.targetBytes, n.unsharedBytes);     // ...naive never does
}

}  // namespace
}  // namespace postfx
