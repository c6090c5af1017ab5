// The chain's plan on every backend: fusion, culling, scene inputs, size
// rules, pooled and shared targets, and that a second frame creates nothing.
#include <gtest/gtest.h>

#include <algorithm>

#include "postfx/support/test_images.hpp"
#include "support/compare.hpp"
#include "support/counting_device.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

class PlanTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    backend_ = &sharedBackend(GetParam());
    guard_.emplace(*backend_);
    counting_.emplace(backend_->device());
  }
  void TearDown() override { guard_.reset(); }
  Device& device() { return *counting_; }

  TextureHandle upload(const Image& img) {
    auto t = device().createTexture({img.width, img.height, img.format});
    EXPECT_TRUE(t.ok());
    EXPECT_TRUE(device().upload(*t, img.bytes).ok());
    return *t;
  }
  Image read(TextureHandle t) {
    auto d = device().describe(t);
    Image img(d->width, d->height, d->format);
    EXPECT_TRUE(device().download(t, img.bytes).ok());
    return img;
  }
  Plan planOf(Chain& chain, const TextureDesc& desc) {
    auto p = chain.plan(desc);
    EXPECT_TRUE(p.ok()) << p.error().describe();
    std::cout << "  plan: " << p->describe();
    return p.ok() ? *p : Plan{};
  }

  TestBackend* backend_ = nullptr;
  std::optional<DebugMessageGuard> guard_;
  std::optional<CountingDevice> counting_;
};

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }
const TextureDesc k64{64, 48, Format::RGBA8_UNORM};

TEST_P(PlanTest, SepiaAndMonochromeFuseIntoOnePass) {
  Chain fused(device(), testRegistry());
  ASSERT_TRUE(fused.insert("sepia").ok());
  ASSERT_TRUE(fused.insert("monochrome").ok());
  const Plan p = planOf(fused, k64);
  ASSERT_EQ(p.passes.size(), 1u);
  EXPECT_EQ(p.passes[0].label, "fused(sepia+monochrome)");
  EXPECT_EQ(p.fusedPasses, 1u);
  EXPECT_TRUE(p.targets.empty()) << "no intermediate target";

  ChainOptions apart;
  apart.fuse = false;
  Chain unfused(device(), testRegistry(), apart);
  ASSERT_TRUE(unfused.insert("sepia").ok());
  ASSERT_TRUE(unfused.insert("monochrome").ok());
  const Plan q = planOf(unfused, k64);
  EXPECT_EQ(q.passes.size(), 2u);
  EXPECT_EQ(q.targets.size(), 1u);
  EXPECT_EQ(q.targetBytes, 64u * 48 * 8) << "one rgba16f intermediate";

  // Fused equals apart up to the fp16 intermediate it skips.
  for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F}) {
    const Image in = encode(support::photoLike(64, 48, isFloat(f) ? 4.0 : 1.0), f);
    const TextureHandle t = upload(in);
    auto a = fused.apply({t});
    ASSERT_TRUE(a.ok()) << a.error().describe();
    const Image fa = read(*a);
    auto b = unfused.apply({t});
    ASSERT_TRUE(b.ok()) << b.error().describe();
    const Difference d = compare(fa, read(*b));
    std::cout << "  fused vs apart, " << toString(f) << ": " << describe(d) << "\n";
    if (isFloat(f)) EXPECT_LE(d.maxUlpHalf, tolerance::kRgba16fUlps);
    else EXPECT_LE(d.maxLsb, tolerance::kRgba8Lsb);
    device().destroyTexture(t);
  }
}

TEST_P(PlanTest, DisabledAndIdentityEffectsAreCulled) {
  Chain chain(device(), testRegistry());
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
  const Image in = encode(support::noise(64, 48), Format::RGBA8_UNORM);
  const TextureHandle t = upload(in);
  auto out = chain.apply({t});
  ASSERT_TRUE(out.ok());
  EXPECT_EQ(*out, t) << "a fully culled chain returns its input";
  device().destroyTexture(t);
}

TEST_P(PlanTest, UnreadPassesAreCulledAndSizesFollowTheRules) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("half_box").ok());
  const Plan p = planOf(chain, {3, 517, Format::RGBA8_UNORM});
  ASSERT_EQ(p.passes.size(), 2u);
  EXPECT_EQ(p.culled.at(0).what, "half_box.debug");
  EXPECT_EQ(p.passes[0].output.width, 2u) << "ceil(3 / 2)";
  EXPECT_EQ(p.passes[0].output.height, 259u) << "ceil(517 / 2)";
  EXPECT_EQ(p.passes[1].output.width, 3u);
  EXPECT_EQ(p.passes[1].output.height, 517u);
  const TextureHandle t = upload(encode(support::gradient(3, 517), Format::RGBA8_UNORM));
  auto out = chain.apply({t});
  ASSERT_TRUE(out.ok()) << out.error().describe();
  device().destroyTexture(t);
}

TEST_P(PlanTest, SceneInputsAreRequestedOnlyWhenRead) {
  Chain colourOnly(device(), testRegistry());
  ASSERT_TRUE(colourOnly.insert("sepia").ok());
  ASSERT_TRUE(colourOnly.insert("gaussian_blur").ok());
  Plan p = planOf(colourOnly, k64);
  EXPECT_FALSE(p.inputs.depth || p.inputs.normals || p.inputs.velocity || p.inputs.time);

  Chain scene(device(), testRegistry());
  ASSERT_TRUE(scene.insert("depth_probe").ok());
  ASSERT_TRUE(scene.insert("animated").ok());
  p = planOf(scene, k64);
  EXPECT_TRUE(p.inputs.depth);
  EXPECT_FALSE(p.inputs.velocity);
  EXPECT_TRUE(p.inputs.time);
  const TextureHandle t = upload(encode(support::noise(64, 48), Format::RGBA8_UNORM));
  auto missing = scene.apply({t});
  ASSERT_FALSE(missing.ok());
  std::cout << "  refused: " << missing.error().describe() << "\n";
  EXPECT_NE(missing.error().message.find("scene:depth"), std::string::npos);
  Image half(64, 48, Format::RGBA8_UNORM);
  for (size_t i = 0; i < half.bytes.size(); ++i) half.bytes[i] = 128;
  const TextureHandle depth = upload(half);
  FrameInputs frame{t, 0.5, 0.0};
  frame.depth = depth;
  auto out = scene.apply(frame);
  ASSERT_TRUE(out.ok()) << out.error().describe();
  device().destroyTexture(t);
  device().destroyTexture(depth);
}

TEST_P(PlanTest, TargetsAreSharedWhenLifetimesDoNotOverlap) {
  Chain chain(device(), testRegistry());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(chain.insert("gaussian_blur").ok());
  const Plan p = planOf(chain, k64);
  ASSERT_EQ(p.passes.size(), 6u);
  // 5 transient values (3 rgba32f horizontals, 2 rgba16f verticals) in 2 targets.
  EXPECT_EQ(p.targets.size(), 2u);
  EXPECT_EQ(p.unsharedBytes, 64u * 48 * (3 * 16 + 2 * 8));
  EXPECT_EQ(p.targetBytes, 64u * 48 * (16 + 8));
  std::cout << "  three blurs: " << p.targetBytes << " B shared vs " << p.unsharedBytes << " B unshared\n";
}

TEST_P(PlanTest, RemovingAnEffectFreesItsTargetsAndPipelines) {
  const TextureHandle t = upload(encode(support::noise(64, 48), Format::RGBA8_UNORM));
  {
    Chain chain(device(), testRegistry());
    auto blur = chain.insert("gaussian_blur");
    ASSERT_TRUE(chain.insert("sepia").ok());
    ASSERT_TRUE(chain.apply({t}).ok());
    const size_t withBlur = counting_->liveTextures.size();
    const size_t pipelinesWithBlur = counting_->livePipelines.size();
    ASSERT_TRUE(chain.remove(*blur).ok());
    ASSERT_TRUE(chain.apply({t}).ok());
    std::cout << "  live textures with blur " << withBlur << ", without " << counting_->liveTextures.size()
              << "; pipelines " << pipelinesWithBlur << " → " << counting_->livePipelines.size() << "\n";
    // Blur's two targets (rgba32f, rgba16f) and its taps lookup are gone.
    EXPECT_EQ(counting_->liveTextures.size(), withBlur - 3);
    EXPECT_LT(counting_->livePipelines.size(), pipelinesWithBlur);
  }
  EXPECT_EQ(counting_->liveTextures.size(), 1u) << "only the test's input is left";
  EXPECT_TRUE(counting_->livePipelines.empty());
  device().destroyTexture(t);
}

TEST_P(PlanTest, TheSecondFrameCreatesAndCompilesNothing) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("sepia").ok());
  ASSERT_TRUE(chain.insert("monochrome").ok());
  ASSERT_TRUE(chain.insert("gaussian_blur").ok());
  const TextureHandle t = upload(encode(support::noise(64, 48), Format::RGBA8_UNORM));
  ASSERT_TRUE(chain.apply({t}).ok());
  const Plan first = planOf(chain, k64);
  const size_t textures = counting_->textureCreations, pipelines = counting_->pipelineCreations;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(chain.apply({t, 0.1 * i, 0.1}).ok());
  EXPECT_EQ(counting_->textureCreations, textures);
  EXPECT_EQ(counting_->pipelineCreations, pipelines);
  EXPECT_EQ(planOf(chain, k64).compilations, first.compilations);
  device().destroyTexture(t);
}

TEST_P(PlanTest, FeedbackReadsThePreviousFrame) {
  for (bool last : {true, false}) {
    Chain chain(device(), testRegistry());
    auto fb = chain.insert("feedback_mix");
    ASSERT_TRUE(fb.ok()) << fb.error().describe();
    if (!last) {
      ASSERT_TRUE(chain.insert("sepia", {{"domain", std::string("linear")}, {"i", 0.0}}).ok());
    }
    const Plan p = planOf(chain, {4, 2, Format::RGBA8_UNORM});
    EXPECT_TRUE(p.inputs.previousFrames);
    Image white(4, 2, Format::RGBA8_UNORM), black(4, 2, Format::RGBA8_UNORM);
    for (auto& b : white.bytes) b = 200;
    for (size_t i = 3; i < black.bytes.size(); i += 4) black.bytes[i] = 200;
    const TextureHandle w = upload(white), k = upload(black);
    auto out = chain.apply({w});
    ASSERT_TRUE(out.ok()) << out.error().describe();
    EXPECT_EQ(read(*out).bytes[0], 200) << "first frame: no history yet";
    out = chain.apply({k});
    ASSERT_TRUE(out.ok());
    EXPECT_NEAR(read(*out).bytes[0], 100, last ? 0 : 1);
    out = chain.apply({k});
    ASSERT_TRUE(out.ok());
    EXPECT_NEAR(read(*out).bytes[0], 50, last ? 0 : 1);
    device().destroyTexture(w);
    device().destroyTexture(k);
  }
}

TEST_P(PlanTest, APassCanReadItsOwnPreviousOutput) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("frame_counter").ok());
  const Plan p = planOf(chain, {4, 2, Format::RGBA8_UNORM});
  EXPECT_TRUE(p.inputs.previousFrames);
  Image img(4, 2, Format::RGBA8_UNORM);
  const TextureHandle t = upload(img);
  for (int expected : {64, 128, 191, 255, 255}) {
    auto out = chain.apply({t});
    ASSERT_TRUE(out.ok()) << out.error().describe();
    EXPECT_EQ(read(*out).bytes[0], expected);
  }
  device().destroyTexture(t);
}

TEST_P(PlanTest, SkippedPassesForwardTheirInputAndDividedSizesFollowTheParameter) {
  Chain chain(device(), testRegistry());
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
  const TextureHandle t = upload(encode(support::gradient(3, 517), Format::RGBA8_UNORM));
  auto out = chain.apply({t});
  ASSERT_TRUE(out.ok()) << out.error().describe();
  device().destroyTexture(t);
}

INSTANTIATE_TEST_SUITE_P(Backends, PlanTest, ::testing::ValuesIn(backendNames()), backendName);

}  // namespace
}  // namespace postfx::testing
