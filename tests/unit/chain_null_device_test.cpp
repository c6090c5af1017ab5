// The chain's logic on the null device (no GPU, no pixels): what the planner
// culls, fuses and pools, which device objects exist after insert and
// remove, that a steady frame creates nothing, and that refused calls leave
// the chain and the device as they were. The GPU tests keep the pixel checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "postfx/chain.hpp"
#include "postfx/null_device.hpp"
#include "unit/unit_registry.hpp"

namespace postfx {
namespace {

const TextureDesc k64{64, 48, Format::RGBA8_UNORM};

Plan planOf(Chain& chain, const TextureDesc& desc) {
  auto p = chain.plan(desc);
  EXPECT_TRUE(p.ok()) << p.error().describe();
  if (!p.ok()) return {};
  std::cout << "  plan: " << p->describe();
  return *p;
}

TEST(ChainOnNullDevice, PlanningCreatesAndDrawsNothing) {
  NullDevice device;
  Chain chain(device, unitRegistry());
  ASSERT_TRUE(chain.insert("gaussian_blur").ok());
  ASSERT_TRUE(chain.insert("sepia").ok());
  ASSERT_TRUE(chain.insert("monochrome").ok());
  const NullDevice::Counts before = device.counts();
  const Plan p = planOf(chain, {1920, 1080, Format::RGBA8_SRGB});
  EXPECT_EQ(p.passes.size(), 3u) << "blur's two passes, then sepia+monochrome fused";
  EXPECT_EQ(p.passes.back().label, "fused(sepia+monochrome)");
  EXPECT_EQ(device.counts().textureCreations, before.textureCreations);
  EXPECT_EQ(device.counts().pipelineCreations, before.pipelineCreations);
  EXPECT_EQ(device.counts().draws, 0u);
}

TEST(ChainOnNullDevice, DisabledAndIdentityEffectsAreCulled) {
  NullDevice device;
  Chain chain(device, unitRegistry());
  auto blur = chain.insert("gaussian_blur", {{"sigma", 0.0}});
  auto sepia = chain.insert("sepia");
  ASSERT_TRUE(blur.ok() && sepia.ok());
  Plan p = planOf(chain, k64);
  ASSERT_EQ(p.passes.size(), 1u);
  EXPECT_EQ(p.passes[0].label, "sepia.main");
  ASSERT_EQ(p.culled.size(), 1u);
  EXPECT_NE(p.culled[0].why.find("identity"), std::string::npos);
  ASSERT_TRUE(chain.setParam(*blur, "sigma", 2.0).ok());
  EXPECT_EQ(planOf(chain, k64).passes.size(), 3u) << "blur's two passes are back";
  ASSERT_TRUE(chain.setEnabled(*sepia, false).ok());
  p = planOf(chain, k64);
  EXPECT_EQ(p.passes.size(), 2u);
  EXPECT_TRUE(std::any_of(p.culled.begin(), p.culled.end(),
                          [](const PlanCulled& c) { return c.what == "sepia" && c.why == "disabled"; }));
  ASSERT_TRUE(chain.setEnabled(*blur, false).ok());
  EXPECT_TRUE(planOf(chain, k64).passes.empty());
  auto in = device.createTexture(k64);
  ASSERT_TRUE(in.ok());
  auto out = chain.apply({*in});
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(*out, *in) << "a fully culled chain returns its input";
  EXPECT_EQ(device.counts().draws, 0u);
}

TEST(ChainOnNullDevice, UnreadAndSkippedPassesAreCulledAndSizesFollowTheRules) {
  NullDevice device;
  Chain boxes(device, unitRegistry());
  ASSERT_TRUE(boxes.insert("half_box").ok());
  Plan p = planOf(boxes, {3, 517, Format::RGBA8_UNORM});
  ASSERT_EQ(p.passes.size(), 2u);
  EXPECT_EQ(p.culled.at(0).what, "half_box.debug");
  EXPECT_EQ(p.passes[0].output.width, 2u) << "ceil(3 / 2)";
  EXPECT_EQ(p.passes[0].output.height, 259u) << "ceil(517 / 2)";

  Chain chain(device, unitRegistry());
  auto blur = chain.insert("gaussian_blur");
  ASSERT_TRUE(blur.ok());
  EXPECT_EQ(planOf(chain, {3, 517, Format::RGBA8_UNORM}).passes.size(), 2u) << "downsample 1: down and up skipped";
  ASSERT_TRUE(chain.setParam(*blur, "downsample", std::string("4")).ok());
  p = planOf(chain, {3, 517, Format::RGBA8_UNORM});
  ASSERT_EQ(p.passes.size(), 4u);
  EXPECT_EQ(p.passes[0].label, "gaussian_blur.down");
  EXPECT_EQ(p.passes[0].output.width, 1u) << "ceil(3 / 4)";
  EXPECT_EQ(p.passes[0].output.height, 130u) << "ceil(517 / 4)";
  EXPECT_EQ(p.passes[3].target, -1) << "up writes the chain output";
}

TEST(ChainOnNullDevice, TargetsAreSharedWhenLifetimesDoNotOverlap) {
  NullDevice device;
  Chain chain(device, unitRegistry());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(chain.insert("gaussian_blur").ok());
  const Plan p = planOf(chain, k64);
  ASSERT_EQ(p.passes.size(), 6u);
  // 5 transient values (3 rgba32f horizontals, 2 rgba16f verticals) in 2 targets.
  EXPECT_EQ(p.targets.size(), 2u);
  EXPECT_EQ(p.unsharedBytes, 64u * 48 * (3 * 16 + 2 * 8));
  EXPECT_EQ(p.targetBytes, 64u * 48 * (16 + 8));
}

TEST(ChainOnNullDevice, SceneInputsAreRequestedOnlyWhenReadAndMissingOnesAreRefused) {
  NullDevice device;
  Chain colourOnly(device, unitRegistry());
  ASSERT_TRUE(colourOnly.insert("sepia").ok());
  Plan p = planOf(colourOnly, k64);
  EXPECT_FALSE(p.inputs.depth || p.inputs.normals || p.inputs.velocity || p.inputs.time);
  Chain scene(device, unitRegistry());
  ASSERT_TRUE(scene.insert("depth_probe").ok());
  ASSERT_TRUE(scene.insert("animated").ok());
  p = planOf(scene, k64);
  EXPECT_TRUE(p.inputs.depth && p.inputs.time);
  EXPECT_FALSE(p.inputs.velocity);
  auto in = device.createTexture(k64);
  auto depth = device.createTexture(k64);
  ASSERT_TRUE(in.ok() && depth.ok());
  auto missing = scene.apply({*in});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("scene:depth"), std::string::npos);
  FrameInputs frame{*in, 0.5, 0.0};
  frame.depth = *depth;
  EXPECT_TRUE(scene.apply(frame).ok());
}

TEST(ChainOnNullDevice, PipelinesFollowInsertAndRemoveAndAllIsFreedAtTheEnd) {
  NullDevice device;
  auto in = device.createTexture(k64);
  ASSERT_TRUE(in.ok());
  {
    Chain chain(device, unitRegistry());
    auto blur = chain.insert("gaussian_blur");
    ASSERT_TRUE(blur.ok());
    const std::vector<std::string> afterBlur = device.pipelineNames();
    // One pipeline per pass at insert, so that backend errors surface there.
    EXPECT_EQ(afterBlur.size(), 4u);
    EXPECT_NE(std::find(afterBlur.begin(), afterBlur.end(), "gaussian_blur.horizontal"), afterBlur.end());
    ASSERT_TRUE(chain.insert("sepia").ok());
    ASSERT_TRUE(chain.insert("monochrome").ok());
    ASSERT_TRUE(chain.apply({*in}).ok());
    const std::vector<std::string> running = device.pipelineNames();
    EXPECT_NE(std::find(running.begin(), running.end(), "fused"), running.end());
    const size_t textures = device.liveTextures();
    ASSERT_TRUE(chain.remove(*blur).ok());
    ASSERT_TRUE(chain.apply({*in}).ok());
    const std::vector<std::string> without = device.pipelineNames();
    std::cout << "  pipelines with blur " << running.size() << ", without " << without.size() << "; textures "
              << textures << " → " << device.liveTextures() << "\n";
    EXPECT_TRUE(std::none_of(without.begin(), without.end(),
                             [](const std::string& n) { return n.rfind("gaussian_blur.", 0) == 0; }));
    // Blur's two targets (rgba32f, rgba16f) and its taps lookup are gone.
    EXPECT_EQ(device.liveTextures(), textures - 3);
    EXPECT_EQ(device.lastFrame(), std::vector<std::string>{"fused"});
  }
  EXPECT_EQ(device.liveTextures(), 1u) << "only the test's input is left";
  EXPECT_EQ(device.livePipelines(), 0u);
}

TEST(ChainOnNullDevice, SteadyFramesCreateNothingAndDrawTheSame) {
  NullDevice device;
  Chain chain(device, unitRegistry());
  ASSERT_TRUE(chain.insert("sepia").ok());
  ASSERT_TRUE(chain.insert("monochrome").ok());
  ASSERT_TRUE(chain.insert("gaussian_blur").ok());
  auto in = device.createTexture(k64);
  ASSERT_TRUE(in.ok());
  ASSERT_TRUE(chain.apply({*in}).ok());
  const NullDevice::Counts first = device.counts();
  const uint32_t compilations = planOf(chain, k64).compilations;
  const std::vector<std::string> frame = device.lastFrame();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(chain.apply({*in, 0.1 * i, 0.1}).ok());
  EXPECT_EQ(device.counts().textureCreations, first.textureCreations);
  EXPECT_EQ(device.counts().pipelineCreations, first.pipelineCreations);
  EXPECT_EQ(device.counts().draws, first.draws * 4);
  EXPECT_EQ(device.lastFrame(), frame);
  EXPECT_EQ(planOf(chain, k64).compilations, compilations);
}

TEST(ChainOnNullDevice, RefusedCallsLeaveTheChainAndTheDeviceAsTheyWere) {
  // A device that takes one texture per pass: gaussian_blur's passes read two.
  NullDevice narrow(DeviceLimits{1, 16384});
  Chain chain(narrow, unitRegistry());
  ASSERT_TRUE(chain.insert("copy").ok());
  const size_t textures = narrow.liveTextures(), pipelines = narrow.livePipelines();
  const Plan before = planOf(chain, k64);
  auto refused = chain.insert("gaussian_blur");
  ASSERT_FALSE(refused.ok());
  std::cout << "  refused: " << refused.error().describe() << "\n";
  EXPECT_EQ(refused.error().code, ErrorCode::Unsupported);
  EXPECT_EQ(chain.size(), 1u);
  EXPECT_EQ(narrow.liveTextures(), textures) << "the blur's taps lookup was released";
  EXPECT_EQ(narrow.livePipelines(), pipelines);
  EXPECT_FALSE(chain.insert("sepai").ok());
  EXPECT_FALSE(chain.insert("monochrome", {{"nonexistent", 5.0}}).ok());
  EXPECT_EQ(chain.insert("copy", {}, Position::at(7)).error().code, ErrorCode::InvalidArgument);
  EXPECT_EQ(chain.remove(EffectHandle{99}).error().code, ErrorCode::InvalidHandle);
  EXPECT_EQ(chain.size(), 1u);
  EXPECT_EQ(planOf(chain, k64).describe(), before.describe());
}

TEST(ChainOnNullDevice, CannyRefusesALowThresholdAboveTheHighOne) {
  NullDevice device;
  Chain chain(device, unitRegistry());
  auto crossed = chain.insert("canny", {{"low_threshold", 0.6}, {"high_threshold", 0.3}});
  ASSERT_FALSE(crossed.ok());
  std::cout << "  refused: " << crossed.error().describe() << "\n";
  EXPECT_EQ(crossed.error().code, ErrorCode::OutOfRange);
  EXPECT_NE(crossed.error().message.find("low_threshold (0.6) must not exceed high_threshold (0.3)"), std::string::npos);
  EXPECT_EQ(chain.size(), 0u);
  EXPECT_EQ(device.liveTextures(), 0u) << "nothing of the refused insert is left";

  auto canny = chain.insert("canny", {{"low_threshold", 0.3}, {"high_threshold", 0.3}});
  ASSERT_TRUE(canny.ok()) << "equal thresholds are allowed: " << canny.error().describe();
  auto above = chain.setParam(*canny, "low_threshold", 0.4);
  ASSERT_FALSE(above.ok());
  EXPECT_EQ(above.error().code, ErrorCode::OutOfRange);
  EXPECT_EQ(std::get<double>(*chain.param(*canny, "low_threshold")), 0.3) << "the refused value left no trace";
  EXPECT_FALSE(chain.setParam(*canny, "high_threshold", 0.2).ok());
  EXPECT_EQ(std::get<double>(*chain.param(*canny, "high_threshold")), 0.3);
  // Raising both works in the order that keeps low <= high.
  EXPECT_TRUE(chain.setParam(*canny, "high_threshold", 0.9).ok());
  EXPECT_TRUE(chain.setParam(*canny, "low_threshold", 0.8).ok());
}

TEST(NullDevice, ValidatesLikeTheBackends) {
  NullDevice device;
  EXPECT_EQ(device.createTexture({0, 4, Format::RGBA8_UNORM}).error().code, ErrorCode::InvalidArgument);
  auto a = device.createTexture({4, 4, Format::RGBA8_UNORM});
  auto b = device.createTexture({4, 4, Format::RGBA16F});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(device.upload(*a, std::vector<uint8_t>(3)).error().code, ErrorCode::InvalidArgument);
  EXPECT_EQ(device.describe(TextureHandle{77}).error().code, ErrorCode::InvalidHandle);
  PipelineDesc bad;
  bad.debugName = "empty";
  EXPECT_EQ(device.createPipeline(bad).error().code, ErrorCode::InvalidArgument) << "no SPIR-V";
  PassDesc pass;
  pass.pipeline = PipelineHandle{5};
  pass.target = *a;
  auto drawn = device.draw(pass);
  ASSERT_FALSE(drawn.ok());
  std::cout << "  refused: " << drawn.error().describe() << "\n";
  EXPECT_EQ(drawn.error().code, ErrorCode::InvalidHandle);
  EXPECT_EQ(device.counts().draws, 0u);
}

}  // namespace
}  // namespace postfx
