// The three motion blurs (EFFECTS.md §4) on every backend against the
// double-precision references (reference_motion_blur.cpp), over sequences of
// frames, and their hard cases: the feedback ghost reaches exactly 0 on
// black within its bound (the thesis's 8-bit trap shown to stall by the
// reference), a NaN pixel lasts one frame, zero velocity is the identity
// bit for bit, velocities are clamped, the plan asks for scene:velocity.
//
// Tolerances: RGBA8 1 LSB (fp32 arithmetic, one rounding at the write; the
// accumulation ring's rgba16f copies add ≤ 2^-12 relative, 0.06 LSB);
// RGBA16F 2 fp16 ulps (llvmpipe writes fp16 toward zero, plus the fp32 sum);
// velocity blur RGBA8 2 LSB: each bilinear fetch's weights are quantised to
// the sampler's 8 sub-texel bits (TOOLCHAIN.md), ≤ 1/512 of the local
// contrast per fetch, on top of the write's rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "postfx/support/test_images.hpp"
#include "reference/reference_motion_blur.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

class MotionBlurTest : public BackendTest {
 protected:
  // Runs `steps` on every frame in turn (one chain, so histories carry over);
  // `velocity` (optional) is the scene buffer for every frame.
  std::vector<Image> runFrames(const std::vector<Image>& frames, const std::vector<EffectStep>& steps,
                               const Image* velocity = nullptr) {
    std::vector<Image> out;
    Chain chain(device(), testRegistry());
    for (const auto& s : steps) {
      auto h = chain.insert(s.name, s.params);
      EXPECT_TRUE(h.ok()) << h.error().describe();
      if (!h.ok()) return out;
    }
    TextureHandle vel;
    if (velocity) {
      auto t = device().createTexture({velocity->width, velocity->height, velocity->format});
      EXPECT_TRUE(t.ok() && device().upload(*t, velocity->bytes).ok());
      vel = *t;
    }
    for (size_t i = 0; i < frames.size(); ++i) {
      const Image& f = frames[i];
      auto in = device().createTexture({f.width, f.height, f.format});
      EXPECT_TRUE(in.ok() && device().upload(*in, f.bytes).ok());
      FrameInputs frame{*in, double(i) / 60, 1.0 / 60};
      frame.velocity = vel;
      auto o = chain.apply(frame);
      EXPECT_TRUE(o.ok()) << o.error().describe();
      Image img(f.width, f.height, f.format);
      if (o.ok()) {
        EXPECT_TRUE(device().download(*o, img.bytes).ok());
      }
      out.push_back(std::move(img));
      device().destroyTexture(*in);
    }
    if (vel) device().destroyTexture(vel);
    return out;
  }

};


PixelsD constant(uint32_t w, uint32_t h, double v) {
  PixelsD p{w, h, std::vector<double>(size_t(w) * h * 4, v)};
  for (size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] = 1.0;
  return p;
}

// A bright square moving right by `step` pixels per frame over noise.
std::vector<PixelsD> movingSquare(uint32_t w, uint32_t h, int frames, int step) {
  std::vector<PixelsD> out;
  const PixelsD bg = support::noise(w, h, 11);
  for (int t = 0; t < frames; ++t) {
    PixelsD f = bg;
    for (uint32_t y = h / 4; y < h * 3 / 4; ++y)
      for (uint32_t x = 0; x < w; ++x)
        if (int(x) >= 4 + t * step && int(x) < 14 + t * step) f.at(x, y)[0] = f.at(x, y)[1] = f.at(x, y)[2] = 0.95;
    for (size_t i = 3; i < f.rgba.size(); i += 4) f.rgba[i] = 1.0;
    out.push_back(std::move(f));
  }
  return out;
}

void expectSequence(const std::vector<Image>& gpu, const std::vector<PixelsD>& ref, Format format, double maxLsb,
                    double maxUlp, const std::string& what) {
  ASSERT_EQ(gpu.size(), ref.size());
  double worstLsb = 0, worstUlp = 0;
  for (size_t t = 0; t < gpu.size(); ++t) {
    const Difference d = compare(gpu[t], encode(ref[t], format));
    worstLsb = std::max(worstLsb, d.maxLsb);
    worstUlp = std::max(worstUlp, d.maxUlpHalf);
    EXPECT_EQ(d.nonFinite, 0u) << what << " frame " << t;
    if (format == Format::RGBA8_UNORM) EXPECT_LE(d.maxLsb, maxLsb) << what << " frame " << t << ": " << describe(d);
    else EXPECT_LE(d.maxUlpHalf, maxUlp) << what << " frame " << t << ": " << describe(d);
  }
  std::cout << "  " << what << " (" << toString(format) << ", " << gpu.size() << " frames): worst "
            << (format == Format::RGBA8_UNORM ? worstLsb : worstUlp)
            << (format == Format::RGBA8_UNORM ? " LSB" : " fp16 ulp") << "\n";
}

std::vector<Image> encodeAll(const std::vector<PixelsD>& frames, Format f) {
  std::vector<Image> out;
  for (const auto& p : frames) out.push_back(encode(p, f));
  return out;
}

// --- motion_blur_feedback ------------------------------------------------------

TEST_P(MotionBlurTest, FeedbackMatchesReference) {
  const auto frames = movingSquare(48, 24, 8, 3);
  for (const Format f : {Format::RGBA8_UNORM, Format::RGBA16F}) {
    const auto in = encodeAll(frames, f);
    std::vector<PixelsD> decoded;
    for (const auto& i : in) decoded.push_back(decode(i));
    const auto gpu = runFrames(in, {{"motion_blur_feedback", {{"persistence", 0.7}}}});
    expectSequence(gpu, reference::motionBlurFeedback(decoded, 0.7, 1.0 / 1024), f, 1, 2, "feedback a=0.7");
  }
}

TEST_P(MotionBlurTest, FeedbackGhostReachesExactlyZeroWithinItsBound) {
  // White for 3 frames, then black: with a = 0.8 and snap = 2^-10 the history
  // is exactly 0 once 0.8^n <= 2^-10, n = 32 — bound ceil(log(snap)/log(a)).
  const double a = 0.8, snap = 1.0 / 1024;
  const int bound = int(std::ceil(std::log(snap) / std::log(a)));
  std::vector<PixelsD> frames(3, constant(8, 4, 1.0));
  for (int i = 0; i < bound + 4; ++i) frames.push_back(constant(8, 4, 0.0));
  const auto gpu = runFrames(encodeAll(frames, Format::RGBA8_UNORM), {{"motion_blur_feedback", {{"persistence", a}}}});
  int firstZero = -1;
  for (size_t t = 3; t < gpu.size() && firstZero < 0; ++t) {
    bool zero = true;
    for (size_t i = 0; i < gpu[t].bytes.size(); i += 4) zero = zero && gpu[t].bytes[i] == 0 && gpu[t].bytes[i + 1] == 0;
    if (zero) firstZero = int(t) - 3 + 1;  // black frames seen when the output is 0
  }
  // When does the float history itself reach 0 (not just round to 0 in 8 bits)?
  const auto ref = reference::motionBlurFeedback(frames, a, snap);
  int refZero = -1;
  for (size_t t = 3; t < ref.size() && refZero < 0; ++t)
    if (ref[t].rgba[0] == 0.0) refZero = int(t) - 3 + 1;
  // The thesis's trap: the same recursion with an 8-bit history.
  int naive = 255;
  for (int k = 0; k < 500; ++k) naive = int(std::lround(0.2 * 0 + 0.8 * naive));
  std::cout << "  8-bit output is 0 after " << firstZero << " black frame(s); float history exactly 0 after " << refZero
            << " (bound " << bound << "); a naive 8-bit history of the same recursion stalls at " << naive
            << " LSB from 255 (0.5/(1-a) = " << 0.5 / (1 - a) << " LSB)\n";
  ASSERT_GT(firstZero, 0) << "the ghost never faded";
  EXPECT_LE(refZero, bound);
  EXPECT_EQ(refZero, bound) << "0.8^31 > 2^-10 >= 0.8^32";
  EXPECT_LE(firstZero, refZero);
  EXPECT_GT(naive, 0) << "the reference shows the trap the effect avoids";
  // The GPU's last frames are exactly 0 in every channel but alpha.
  for (size_t t = 3 + size_t(bound); t < gpu.size(); ++t)
    for (size_t i = 0; i < gpu[t].bytes.size(); i += 4) EXPECT_EQ(gpu[t].bytes[i], 0) << "frame " << t;
}

TEST_P(MotionBlurTest, FeedbackNanPixelLastsOneFrame) {
  std::vector<PixelsD> frames(4, constant(8, 4, 0.5));
  frames[1].at(3, 2)[0] = std::numeric_limits<double>::quiet_NaN();
  frames[1].at(5, 1)[1] = std::numeric_limits<double>::infinity();
  const auto gpu = runFrames(encodeAll(frames, Format::RGBA16F), {{"motion_blur_feedback", {}}});
  for (size_t t = 2; t < gpu.size(); ++t) {
    const PixelsD d = decode(gpu[t]);
    size_t bad = 0;
    for (double v : d.rgba) bad += !std::isfinite(v);
    EXPECT_EQ(bad, 0u) << "frame " << t << ": the NaN/Inf of frame 1 persisted";
    EXPECT_NEAR(d.at(3, 2)[0], 0.5, 1e-3) << "the bad pixel restarts from the current frame";
  }
}

TEST_P(MotionBlurTest, PersistenceZeroIsCulled) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("motion_blur_feedback", {{"persistence", 0.0}}).ok());
  auto plan = chain.plan({16, 8, Format::RGBA8_UNORM});
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->passes.empty());
}

// --- motion_blur_accumulate -----------------------------------------------------

TEST_P(MotionBlurTest, AccumulateMatchesReferenceFromTheFirstFrame) {
  const auto frames = movingSquare(48, 24, 7, 2);
  for (const double decay : {0.6, 1.0}) {
    const auto in = encodeAll(frames, Format::RGBA8_UNORM);
    std::vector<PixelsD> decoded;
    for (const auto& i : in) decoded.push_back(decode(i));
    const auto gpu = runFrames(in, {{"motion_blur_accumulate", {{"decay", decay}}}});
    expectSequence(gpu, reference::motionBlurAccumulate(decoded, decay), Format::RGBA8_UNORM, 1, 0,
                   "accumulate decay " + std::to_string(decay));
    EXPECT_TRUE(gpu[0].bytes == in[0].bytes) << "the first frame is the input exactly";
  }
  const auto in = encodeAll(frames, Format::RGBA8_UNORM);
  const auto gpu = runFrames(in, {{"motion_blur_accumulate", {{"decay", 0.0}}}});
  for (size_t t = 0; t < gpu.size(); ++t) EXPECT_TRUE(gpu[t].bytes == in[t].bytes) << "decay 0, frame " << t;
}

// --- motion_blur_velocity --------------------------------------------------------

Image velocityField(uint32_t w, uint32_t h, double scale) {
  PixelsD v{w, h, std::vector<double>(size_t(w) * h * 4, 0.0)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* p = v.at(x, y);
      // Swirl, plus a band of huge motion (clamped) and a still band.
      p[0] = scale * std::sin(0.21 * y) * 6.0;
      p[1] = scale * std::cos(0.17 * x) * 4.0;
      if (y < 3) p[0] = 500.0, p[1] = -300.0;
      if (y >= h - 3) p[0] = p[1] = 0.0;
    }
  v.at(5, 10)[0] = std::numeric_limits<double>::quiet_NaN();
  return encode(v, Format::RGBA32F);
}

TEST_P(MotionBlurTest, VelocityMatchesReferenceAndClamps) {
  const PixelsD img = support::photoLike(64, 40);
  const Image velocity = velocityField(64, 40, 1.0);
  for (const Format f : {Format::RGBA8_UNORM, Format::RGBA16F}) {
    const Image in = encode(img, f);
    for (const int n : {1, 8, 17}) {
      const auto gpu = runFrames({in}, {{"motion_blur_velocity", {{"samples", int64_t(n)}, {"max_length", 12.0}}}}, &velocity);
      const PixelsD ref = reference::motionBlurVelocity(decode(in), decode(velocity), n, 1.0, 12.0);
      expectSequence(gpu, {ref}, f, 2, 2, "velocity, " + std::to_string(n) + " samples");
    }
  }
}

TEST_P(MotionBlurTest, ZeroVelocityIsTheIdentityExactly) {
  const Image still = encode(PixelsD{64, 40, std::vector<double>(64 * 40 * 4, 0.0)}, Format::RGBA32F);
  for (const Format f : {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F}) {
    const Image in = encode(support::photoLike(64, 40), f);
    const auto gpu = runFrames({in}, {{"motion_blur_velocity", {}}}, &still);
    ASSERT_EQ(gpu.size(), 1u);
    EXPECT_TRUE(gpu[0].bytes == in.bytes) << toString(f);
  }
}

TEST_P(MotionBlurTest, ThePlanAsksForVelocity) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("motion_blur_velocity").ok());
  auto plan = chain.plan({16, 8, Format::RGBA8_UNORM});
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->inputs.velocity);
  EXPECT_FALSE(plan->inputs.depth);
  auto t = device().createTexture({16, 8, Format::RGBA8_UNORM});
  ASSERT_TRUE(t.ok());
  ASSERT_TRUE(device().upload(*t, Image(16, 8, Format::RGBA8_UNORM).bytes).ok());
  auto out = chain.apply({*t});
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("scene:velocity"), std::string::npos) << out.error().describe();
  device().destroyTexture(*t);
}

INSTANTIATE_TEST_SUITE_P(Backends, MotionBlurTest, ::testing::ValuesIn(backendNames()), backendParamName);

}  // namespace
}  // namespace postfx::testing
