// The chain's plans on every backend, the pixel side: a fused pass renders
// what the unfused passes do, "previous" inputs read the previous frame, and
// plans with odd sizes, skipped passes and scene inputs run. What the plans
// are (culling, fusion, sizes, pooling, inputs, what exists after insert and
// remove, a second frame creating nothing) is checked without pixels on the
// null device: tests/unit/plan_test.cpp.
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

  ChainOptions apart;
  apart.fuse = false;
  Chain unfused(device(), testRegistry(), apart);
  ASSERT_TRUE(unfused.insert("sepia").ok());
  ASSERT_TRUE(unfused.insert("monochrome").ok());
  ASSERT_EQ(planOf(unfused, k64).passes.size(), 2u);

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

// Odd sizes (ceil rounding down to 1 pixel wide), skipped passes and a scene
// buffer, drawn by the backend (its validation layer / KHR_debug watching).
TEST_P(PlanTest, PlansWithOddSizesSkippedPassesAndSceneInputsRun) {
  const TextureHandle odd = upload(encode(support::gradient(3, 517), Format::RGBA8_UNORM));
  auto expectOutputSize = [&](Chain& chain, const FrameInputs& frame, uint32_t w, uint32_t h) {
    auto out = chain.apply(frame);
    ASSERT_TRUE(out.ok()) << out.error().describe();
    auto desc = device().describe(*out);
    ASSERT_TRUE(desc.ok());
    EXPECT_EQ(desc->width, w);
    EXPECT_EQ(desc->height, h);
  };
  Chain boxes(device(), testRegistry());
  ASSERT_TRUE(boxes.insert("half_box").ok());
  ASSERT_EQ(planOf(boxes, {3, 517, Format::RGBA8_UNORM}).passes.size(), 2u);
  expectOutputSize(boxes, {odd}, 3, 517);

  Chain blurred(device(), testRegistry());
  auto blur = blurred.insert("gaussian_blur");
  ASSERT_TRUE(blur.ok());
  expectOutputSize(blurred, {odd}, 3, 517);
  ASSERT_TRUE(blurred.setParam(*blur, "downsample", std::string("4")).ok());
  ASSERT_EQ(planOf(blurred, {3, 517, Format::RGBA8_UNORM}).passes.size(), 4u);
  expectOutputSize(blurred, {odd}, 3, 517);

  Chain scene(device(), testRegistry());
  ASSERT_TRUE(scene.insert("depth_probe").ok());
  ASSERT_TRUE(scene.insert("animated").ok());
  const TextureHandle t = upload(encode(support::noise(64, 48), Format::RGBA8_UNORM));
  Image half(64, 48, Format::RGBA8_UNORM);
  for (size_t i = 0; i < half.bytes.size(); ++i) half.bytes[i] = 128;
  const TextureHandle depth = upload(half);
  FrameInputs frame{t, 0.5, 0.0};
  frame.depth = depth;
  expectOutputSize(scene, frame, 64, 48);
  device().destroyTexture(odd);
  device().destroyTexture(t);
  device().destroyTexture(depth);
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

INSTANTIATE_TEST_SUITE_P(Backends, PlanTest, ::testing::ValuesIn(backendNames()), backendName);

}  // namespace
}  // namespace postfx::testing
