// The chain's plan without pixels, on the null device (moved from the GPU
// tests, which keep the pixel checks: tests/gpu/plan_test.cpp): fusion,
// culling, scene inputs, size rules, pooled and shared targets, what is
// freed on remove, and that a second frame creates and compiles nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <tuple>

#include "postfx/chain.hpp"
#include "postfx/null_device.hpp"
#include "unit/unit_registry.hpp"

namespace postfx {
namespace {

class PlanOnNullDevice : public ::testing::Test {
 protected:
  Device& device() { return device_; }
  TextureHandle upload(const TextureDesc& desc) {
    auto t = device().createTexture(desc);
    EXPECT_TRUE(t.ok());
    return t.ok() ? *t : TextureHandle{};
  }
  Plan planOf(Chain& chain, const TextureDesc& desc) {
    auto p = chain.plan(desc);
    EXPECT_TRUE(p.ok()) << p.error().describe();
    if (!p.ok()) return {};
    std::cout << "  plan: " << p->describe();
    return *p;
  }

  NullDevice device_;
};

const TextureDesc k64{64, 48, Format::RGBA8_UNORM};

TEST_F(PlanOnNullDevice, SepiaAndMonochromeFuseIntoOnePass) {
  Chain fused(device(), unitRegistry());
  ASSERT_TRUE(fused.insert("sepia").ok());
  ASSERT_TRUE(fused.insert("monochrome").ok());
  const Plan p = planOf(fused, k64);
  ASSERT_EQ(p.passes.size(), 1u);
  EXPECT_EQ(p.passes[0].label, "fused(sepia+monochrome)");
  EXPECT_EQ(p.fusedPasses, 1u);
  EXPECT_TRUE(p.targets.empty()) << "no intermediate target";

  ChainOptions apart;
  apart.fuse = false;
  Chain unfused(device(), unitRegistry(), apart);
  ASSERT_TRUE(unfused.insert("sepia").ok());
  ASSERT_TRUE(unfused.insert("monochrome").ok());
  const Plan q = planOf(unfused, k64);
  EXPECT_EQ(q.passes.size(), 2u);
  EXPECT_EQ(q.targets.size(), 1u);
  EXPECT_EQ(q.targetBytes, 64u * 48 * 8) << "one rgba16f intermediate";
  EXPECT_EQ(q.fusedPasses, 0u);
}

TEST_F(PlanOnNullDevice, DisabledAndIdentityEffectsAreCulled) {
  Chain chain(device(), unitRegistry());
  auto blur = chain.insert("gaussian_blur", {{"sigma", 0.0}});
  auto sepia = chain.insert("sepia");
  ASSERT_TRUE(blur.ok() && sepia.ok());
  Plan p = planOf(chain, k64);
  ASSERT_EQ(p.passes.size(), 1u);
  EXPECT_EQ(p.passes[0].label, "sepia.main");
  ASSERT_EQ(p.culled.size(), 1u);
  EXPECT_NE(p.culled[0].why.find("identity"), std::string::npos);
  ASSERT_TRUE(chain.setParam(*blur, "sigma", 2.0).ok());
  p = planOf(chain, k64);
  EXPECT_EQ(p.passes.size(), 3u) << "blur's two passes are back";
  ASSERT_TRUE(chain.setEnabled(*sepia, false).ok());
  p = planOf(chain, k64);
  EXPECT_EQ(p.passes.size(), 2u);
  EXPECT_TRUE(std::any_of(p.culled.begin(), p.culled.end(),
                          [](const PlanCulled& c) { return c.what == "sepia" && c.why == "disabled"; }));
  ASSERT_TRUE(chain.setEnabled(*blur, false).ok());
  p = planOf(chain, k64);
  EXPECT_TRUE(p.passes.empty());
  const TextureHandle t = upload(k64);
  auto out = chain.apply({t});
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(*out, t) << "a fully culled chain returns its input";
  device().destroyTexture(t);
}

TEST_F(PlanOnNullDevice, UnreadPassesAreCulledAndSizesFollowTheRules) {
  Chain chain(device(), unitRegistry());
  ASSERT_TRUE(chain.insert("half_box").ok());
  const Plan p = planOf(chain, {3, 517, Format::RGBA8_UNORM});
  ASSERT_EQ(p.passes.size(), 2u);
  EXPECT_EQ(p.culled.at(0).what, "half_box.debug");
  EXPECT_EQ(p.passes[0].output.width, 2u) << "ceil(3 / 2)";
  EXPECT_EQ(p.passes[0].output.height, 259u) << "ceil(517 / 2)";
  EXPECT_EQ(p.passes[1].output.width, 3u);
  EXPECT_EQ(p.passes[1].output.height, 517u);
}

TEST_F(PlanOnNullDevice, SceneInputsAreRequestedOnlyWhenRead) {
  Chain colourOnly(device(), unitRegistry());
  ASSERT_TRUE(colourOnly.insert("sepia").ok());
  ASSERT_TRUE(colourOnly.insert("gaussian_blur").ok());
  Plan p = planOf(colourOnly, k64);
  EXPECT_FALSE(p.inputs.depth || p.inputs.normals || p.inputs.velocity || p.inputs.time);

  Chain scene(device(), unitRegistry());
  ASSERT_TRUE(scene.insert("depth_probe").ok());
  ASSERT_TRUE(scene.insert("animated").ok());
  p = planOf(scene, k64);
  EXPECT_TRUE(p.inputs.depth);
  EXPECT_FALSE(p.inputs.velocity);
  EXPECT_TRUE(p.inputs.time);
  const TextureHandle t = upload(k64);
  auto missing = scene.apply({t});
  ASSERT_FALSE(missing.ok());
  std::cout << "  refused: " << missing.error().describe() << "\n";
  EXPECT_NE(missing.error().message.find("scene:depth"), std::string::npos);
  device().destroyTexture(t);
}

TEST_F(PlanOnNullDevice, TargetsAreSharedWhenLifetimesDoNotOverlap) {
  Chain chain(device(), unitRegistry());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(chain.insert("gaussian_blur").ok());
  const Plan p = planOf(chain, k64);
  ASSERT_EQ(p.passes.size(), 6u);
  // 5 transient values (3 rgba32f horizontals, 2 rgba16f verticals) in 2 targets.
  EXPECT_EQ(p.targets.size(), 2u);
  EXPECT_EQ(p.unsharedBytes, 64u * 48 * (3 * 16 + 2 * 8));
  EXPECT_EQ(p.targetBytes, 64u * 48 * (16 + 8));
  std::cout << "  three blurs: " << p.targetBytes << " B shared vs " << p.unsharedBytes << " B unshared\n";
}

TEST_F(PlanOnNullDevice, RemovingAnEffectFreesItsTargetsAndPipelines) {
  const TextureHandle t = upload(k64);
  {
    Chain chain(device(), unitRegistry());
    auto blur = chain.insert("gaussian_blur");
    ASSERT_TRUE(chain.insert("sepia").ok());
    ASSERT_TRUE(chain.apply({t}).ok());
    const size_t withBlur = device_.liveTextures();
    const size_t pipelinesWithBlur = device_.livePipelines();
    ASSERT_TRUE(chain.remove(*blur).ok());
    ASSERT_TRUE(chain.apply({t}).ok());
    std::cout << "  live textures with blur " << withBlur << ", without " << device_.liveTextures()
              << "; pipelines " << pipelinesWithBlur << " → " << device_.livePipelines() << "\n";
    // Blur's two targets (rgba32f, rgba16f) and its taps lookup are gone.
    EXPECT_EQ(device_.liveTextures(), withBlur - 3);
    EXPECT_LT(device_.livePipelines(), pipelinesWithBlur);
  }
  EXPECT_EQ(device_.liveTextures(), 1u) << "only the test's input is left";
  EXPECT_EQ(device_.livePipelines(), 0u);
  device().destroyTexture(t);
}

TEST_F(PlanOnNullDevice, TheSecondFrameCreatesAndCompilesNothing) {
  Chain chain(device(), unitRegistry());
  ASSERT_TRUE(chain.insert("sepia").ok());
  ASSERT_TRUE(chain.insert("monochrome").ok());
  ASSERT_TRUE(chain.insert("gaussian_blur").ok());
  const TextureHandle t = upload(k64);
  ASSERT_TRUE(chain.apply({t}).ok());
  const Plan first = planOf(chain, k64);
  const NullDevice::Counts counts = device_.counts();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(chain.apply({t, 0.1 * i, 0.1}).ok());
  EXPECT_EQ(device_.counts().textureCreations, counts.textureCreations);
  EXPECT_EQ(device_.counts().pipelineCreations, counts.pipelineCreations);
  EXPECT_EQ(planOf(chain, k64).compilations, first.compilations);
  device().destroyTexture(t);
}

TEST_F(PlanOnNullDevice, PreviousFrameInputsAreRequested) {
  for (bool last : {true, false}) {
    Chain chain(device(), unitRegistry());
    auto fb = chain.insert("feedback_mix");
    ASSERT_TRUE(fb.ok()) << fb.error().describe();
    if (!last) {
      ASSERT_TRUE(chain.insert("sepia", {{"domain", std::string("linear")}, {"i", 0.0}}).ok());
    }
    EXPECT_TRUE(planOf(chain, {4, 2, Format::RGBA8_UNORM}).inputs.previousFrames);
  }
  Chain counter(device(), unitRegistry());
  ASSERT_TRUE(counter.insert("frame_counter").ok());
  EXPECT_TRUE(planOf(counter, {4, 2, Format::RGBA8_UNORM}).inputs.previousFrames);
  Chain none(device(), unitRegistry());
  ASSERT_TRUE(none.insert("sepia").ok());
  EXPECT_FALSE(planOf(none, {4, 2, Format::RGBA8_UNORM}).inputs.previousFrames);
}

TEST_F(PlanOnNullDevice, SkippedPassesForwardTheirInputAndDividedSizesFollowTheParameter) {
  Chain chain(device(), unitRegistry());
  auto blur = chain.insert("gaussian_blur");
  ASSERT_TRUE(blur.ok());
  Plan p = planOf(chain, {3, 517, Format::RGBA8_UNORM});
  ASSERT_EQ(p.passes.size(), 2u) << "downsample 1: down and up skipped";
  EXPECT_EQ(p.passes[1].output.width, 3u);
  ASSERT_TRUE(chain.setParam(*blur, "downsample", std::string("4")).ok());
  p = planOf(chain, {3, 517, Format::RGBA8_UNORM});
  ASSERT_EQ(p.passes.size(), 4u);
  EXPECT_EQ(p.passes[0].label, "gaussian_blur.down");
  EXPECT_EQ(p.passes[0].output.width, 1u) << "ceil(3 / 4)";
  EXPECT_EQ(p.passes[0].output.height, 130u) << "ceil(517 / 4)";
  EXPECT_EQ(p.passes[2].output.height, 130u) << "the blur runs at the reduced size";
  EXPECT_EQ(p.passes[3].output.width, 3u);
  EXPECT_EQ(p.passes[3].output.height, 517u);
  EXPECT_EQ(p.passes[3].target, -1) << "up writes the chain output";
}

// cas's `upscale` names its pass's scale ({"scale": "upscale"}): the output
// grows with it (ceil), and changing it replans.
TEST_F(PlanOnNullDevice, NamedScalesFollowTheParameter) {
  Chain chain(device(), unitRegistry());
  auto cas = chain.insert("cas");
  ASSERT_TRUE(cas.ok());
  Plan p = planOf(chain, {97, 61, Format::RGBA8_UNORM});
  ASSERT_EQ(p.passes.size(), 1u);
  EXPECT_EQ(p.passes[0].output.width, 97u);
  for (const auto& [choice, w, h] : {std::tuple{"1.5", 146u, 92u}, std::tuple{"2", 194u, 122u}, std::tuple{"1.25", 122u, 77u}}) {
    ASSERT_TRUE(chain.setParam(*cas, "upscale", std::string(choice)).ok());
    p = planOf(chain, {97, 61, Format::RGBA8_UNORM});
    ASSERT_EQ(p.passes.size(), 1u);
    EXPECT_EQ(p.passes[0].output.width, w) << "ceil(97 * " << choice << ")";
    EXPECT_EQ(p.passes[0].output.height, h) << "ceil(61 * " << choice << ")";
  }
}

}  // namespace
}  // namespace postfx

namespace postfx {
namespace {

// Fusion closes a run before it would pass one pass's limits (textures,
// cbuffer bytes, effects: plan/fusion.hpp), so any count plans and compiles.
// Before: 16 lut sepias failed with "texture 'f15_tone' must be at
// register(t0)..register(t15)", 93 monochromes with a compile error.
TEST_F(PlanOnNullDevice, FusedRunsSplitAtThePassLimits) {
  struct Case {
    const char* effect;
    ParamOverrides params;
    size_t count;
    std::vector<size_t> fusedSizes;  // effects per pass
  };
  const std::vector<Case> cases = {
      {"sepia", {{"method", std::string("lut")}}, 16, {15, 1}},  // a tone texture each: 1 + 15 = 16 slots
      {"monochrome", {}, 93, {32, 32, 29}},                      // kMaxFusedEffects
      // The bound is the description's (sepia declares its tone texture in
      // every variant), so yiq sepias split at 15 too.
      {"sepia", {}, 40, {15, 15, 10}},
  };
  for (const Case& c : cases) {
    Chain chain(device(), unitRegistry());
    for (size_t i = 0; i < c.count; ++i) ASSERT_TRUE(chain.insert(c.effect, c.params).ok()) << c.effect << " #" << i;
    auto p = chain.plan(k64);
    ASSERT_TRUE(p.ok()) << c.count << " x " << c.effect << ": " << p.error().describe();
    std::vector<size_t> sizes;
    for (const PlanPass& pass : p->passes)
      sizes.push_back(size_t(std::count(pass.label.begin(), pass.label.end(), '+')) + 1);
    std::cout << "  " << c.count << " x " << c.effect << ": " << p->passes.size() << " fused passes\n";
    EXPECT_EQ(sizes, c.fusedSizes) << c.count << " x " << c.effect;
    const TextureHandle in = upload(k64);
    auto out = chain.apply({in});
    EXPECT_TRUE(out.ok()) << "pipelines for every fused pass: " << out.error().describe();
  }
}

}  // namespace
}  // namespace postfx

namespace postfx {
namespace {

// A chain of scaled passes grows past the device's largest texture: refused
// at plan, naming the pass and the limit (the size saturates instead of
// overflowing uint32).
TEST(PlanLimits, APassLargerThanTheDeviceAllowsIsRefusedByName) {
  NullDevice small(DeviceLimits{}, 1024);
  Chain chain(small, unitRegistry());
  ASSERT_TRUE(chain.insert("upscale16").ok());  // tests/effects/upscale16.pfx
  auto fits = chain.plan({64, 30, Format::RGBA8_UNORM});
  EXPECT_TRUE(fits.ok()) << "1024 x 480 fits: " << fits.error().describe();
  for (int i = 0; i < 9; ++i) ASSERT_TRUE(chain.insert("upscale16").ok());  // 16^10 x the input: past uint32
  auto p = chain.plan({64, 30, Format::RGBA8_UNORM});
  ASSERT_FALSE(p.ok());
  std::cout << "  " << p.error().describe() << "\n";
  EXPECT_EQ(p.error().code, ErrorCode::Unsupported);
  EXPECT_NE(p.error().message.find("pass 'upscale16.up' would be 16384x7680"), std::string::npos);
  EXPECT_NE(p.error().message.find("past the device's largest texture side (1024)"), std::string::npos);
}

}  // namespace
}  // namespace postfx
