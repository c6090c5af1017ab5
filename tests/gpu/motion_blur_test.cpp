// The three motion blurs (catalogue §4) on every backend against the
// double-precision references (reference_motion_blur.cpp), over sequences of
// frames, and their hard cases: the feedback ghost reaches exactly 0 on
// black within its bound (the thesis's 8-bit trap shown to stall by the
// reference), a NaN pixel lasts one frame, zero velocity is the identity
// bit for bit, velocities are clamped, the plan asks for scene:velocity;
// camera motion reconstructed from depth (source depth, depth_and_buffer)
// against the double reference and an analytic reprojection, near/far up to
// 1e5, sky = rotation only, the plan per source, GL = Vulkan.
//
// Tolerances (tests/support/tolerances.hpp): RGBA8 1 LSB (fp32 arithmetic,
// one rounding at the write; the accumulation ring's rgba16f copies add
// ≤ 2^-12 relative, 0.06 LSB; the velocity blur's bilinear fetches read 8-bit
// sub-texel weights, ≤ 1/512 of the local contrast per fetch, so the
// unrounded average stays < 0.5 LSB off and the code ≤ 1 away); RGBA16F 2
// fp16 ulps (llvmpipe writes fp16 toward zero, plus the fp32 sum). Measured:
// 1 LSB, 1 fp16 ulp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "postfx/support/test_images.hpp"
#include "reference/reference_motion_blur.hpp"
#include "support/compare.hpp"
#include "support/gpu_backends.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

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
    expectSequence(gpu, reference::motionBlurFeedback(decoded, 0.7, 1.0 / 1024), f, tolerance::kRgba8Lsb,
                   tolerance::kRgba16fUlps, "feedback a=0.7");
  }
}

TEST_P(MotionBlurTest, FeedbackGhostReachesExactlyZeroWithinItsBound) {
  // White for 3 frames, then black: with a = 0.8 and snap = 2^-10 the history
  // is exactly 0 once 0.8^n <= 2^-10, n = 32 — bound ceil(log(snap)/log(a)).
  // The RGBA32F output is the GPU's rgba32f history itself (`show` copies
  // it), so the frame it reaches 0 is observed, not inferred.
  const double a = 0.8, snap = 1.0 / 1024;
  const int bound = int(std::ceil(std::log(snap) / std::log(a)));
  std::vector<PixelsD> frames(3, constant(8, 4, 1.0));
  for (int i = 0; i < bound + 4; ++i) frames.push_back(constant(8, 4, 0.0));
  const auto ref = reference::motionBlurFeedback(frames, a, snap);
  // Black frames seen when every colour channel of `img` is exactly 0 (-1: never).
  auto firstZeroOf = [](const std::vector<PixelsD>& seq) {
    for (size_t t = 3; t < seq.size(); ++t) {
      bool zero = true;
      for (size_t i = 0; i < seq[t].rgba.size(); ++i) zero = zero && (i % 4 == 3 || seq[t].rgba[i] == 0.0);
      if (zero) return int(t) - 3 + 1;
    }
    return -1;
  };
  for (const Format f : {Format::RGBA32F, Format::RGBA8_UNORM}) {
    const auto gpu = runFrames(encodeAll(frames, f), {{"motion_blur_feedback", {{"persistence", a}}}});
    std::vector<PixelsD> decoded;
    for (const Image& g : gpu) decoded.push_back(decode(g));
    const int gpuZero = firstZeroOf(decoded), refZero = firstZeroOf(ref);
    std::cout << "  " << toString(f) << " output exactly 0 after " << gpuZero << " black frame(s); reference history "
              << refZero << " (bound " << bound << ")\n";
    ASSERT_GT(gpuZero, 0) << toString(f) << ": the ghost never faded";
    if (f == Format::RGBA32F) {
      // The history: every frame within fp32 of the reference, exactly 0 at
      // the same frame as the reference's, and that frame is the bound.
      for (size_t t = 0; t < gpu.size(); ++t) {
        const double over =
            worstOverBound(gpu[t], encode(ref[t], f), [](double e) { return tolerance::rgba32fBound(e); });
        EXPECT_LE(over, 1.0) << "frame " << t;
      }
      EXPECT_EQ(gpuZero, refZero) << "the GPU history reaches 0 when the reference's does";
      EXPECT_EQ(gpuZero, bound) << "0.8^31 > 2^-10 >= 0.8^32";
    } else {
      EXPECT_LE(gpuZero, bound) << "the 8-bit output is 0 no later than the history";
      // The GPU's last frames are exactly 0 in every channel but alpha.
      for (size_t t = 3 + size_t(bound); t < gpu.size(); ++t)
        for (size_t i = 0; i < gpu[t].bytes.size(); i += 4) EXPECT_EQ(gpu[t].bytes[i], 0) << "frame " << t;
    }
  }
  // The thesis's trap, for contrast (printed, not asserted: it is arithmetic
  // of this test, not the product): the same recursion with an 8-bit history.
  int naive = 255;
  for (int k = 0; k < 500; ++k) naive = int(std::lround(0.2 * 0 + 0.8 * naive));
  std::cout << "  a naive 8-bit history of the same recursion stalls at " << naive << " LSB from 255 (0.5/(1-a) = "
            << 0.5 / (1 - a) << " LSB)\n";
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
    expectSequence(gpu, reference::motionBlurAccumulate(decoded, decay), Format::RGBA8_UNORM, tolerance::kRgba8Lsb, 0,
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
      expectSequence(gpu, {ref}, f, tolerance::kRgba8Lsb, tolerance::kRgba16fUlps,
                     "velocity, " + std::to_string(n) + " samples");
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

// --- motion_blur_velocity: camera motion from depth ------------------------------
//
// A camera in the project's clip convention (Vulkan: y down, z in [0, 1], w =
// view depth; view space x right, y up, +z forward). The "analytic" velocity
// of a pixel projects the world point its depth names (built from the view
// and projection, not from the inverse matrix) with both matrices in double.
// Bounds (measured, printed): the GPU works in fp32, whose ndc and
// reprojection round at ~2^-24 relative; the image is ≤ 64 px, so velocity
// errors measure ≤ 4e-5 px (bound 2e-4 px, far below what a blur could show;
// the blur's own sample positions are quantised to 1/256 px by the sampler).

using reference::Mat4;
using reference::Vec4;

struct Camera {
  std::array<double, 3> position{};
  double yaw = 0, pitch = 0;  // radians: about +y, then about +x
  double fovY = 1.0, aspect = 1.5, nearZ = 0.1, farZ = 100;

  // View → world rotation R (columns: the camera's right, up, forward).
  std::array<double, 9> rotation() const {
    const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
    // Ry(yaw) · Rx(pitch)
    return {cy, sy * sp, sy * cp, 0, cp, -sp, -sy, cy * sp, cy * cp};
  }
  Mat4 view() const {  // world → view: Rᵀ (x − C)
    const auto r = rotation();
    Mat4 v{};
    for (int i = 0; i < 3; ++i) {
      double t = 0;
      for (int k = 0; k < 3; ++k) {
        v[size_t(4 * i + k)] = r[size_t(3 * k + i)];
        t -= r[size_t(3 * k + i)] * position[size_t(k)];
      }
      v[size_t(4 * i + 3)] = t;
    }
    v[15] = 1;
    return v;
  }
  Mat4 projection() const {
    const double f = 1.0 / std::tan(fovY / 2), a = farZ / (farZ - nearZ);
    return {f / aspect, 0, 0, 0, 0, -f, 0, 0, 0, 0, a, -a * nearZ, 0, 0, 1, 0};
  }
  Mat4 viewProj() const { return reference::multiply(projection(), view()); }

  // The world point (w = 1) at depth d through pixel centre (px, py), or the
  // direction (w = 0) of the ray when d is not finite and positive.
  Vec4 worldAt(double px, double py, uint32_t w, uint32_t h, double d) const {
    const double f = 1.0 / std::tan(fovY / 2);
    const double nx = 2 * px / w - 1, ny = 2 * py / h - 1;
    const bool sky = !(d > 0 && std::isfinite(d));
    const double z = sky ? 1.0 : d;
    const std::array<double, 3> v = {nx * z * aspect / f, -ny * z / f, z};
    const auto r = rotation();
    Vec4 out{0, 0, 0, sky ? 0.0 : 1.0};
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) out[size_t(i)] += r[size_t(3 * i + k)] * v[size_t(k)];
      if (!sky) out[size_t(i)] += position[size_t(i)];
    }
    return out;
  }
};

// Analytic velocity of every pixel of `depth` moving from `prev` to `cur`.
PixelsD analyticVelocity(const PixelsD& depth, const Camera& cur, const Camera& prev) {
  PixelsD out{depth.width, depth.height, std::vector<double>(depth.rgba.size(), 0.0)};
  const Mat4 pvp = prev.viewProj();
  for (uint32_t y = 0; y < depth.height; ++y)
    for (uint32_t x = 0; x < depth.width; ++x) {
      const Vec4 p = reference::transform(pvp, cur.worldAt(x + 0.5, y + 0.5, depth.width, depth.height, depth.at(x, y)[0]));
      double* o = out.at(x, y);
      o[0] = (2 * (x + 0.5) / depth.width - 1 - p[0] / p[3]) * 0.5 * depth.width;
      o[1] = (2 * (y + 0.5) / depth.height - 1 - p[1] / p[3]) * 0.5 * depth.height;
      o[3] = 1;
    }
  return out;
}

// Planes facing the camera at 2, 8 and 40 units (thirds of the width), sky
// in the top rows (0, −1, NaN, +Inf: every kind of background).
PixelsD planesScene(uint32_t w, uint32_t h) {
  PixelsD d{w, h, std::vector<double>(size_t(w) * h * 4, 1.0)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double v = x < w / 3 ? 2.0 : x < 2 * w / 3 ? 8.0 : 40.0;
      if (y < h / 5) v = (x % 4 == 0) ? 0.0 : (x % 4 == 1) ? -1.0 : (x % 4 == 2) ? std::nan("") : INFINITY;
      d.at(x, y)[0] = v;
    }
  return d;
}

double maxError(const PixelsD& a, const PixelsD& b, int channels = 2) {
  double e = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4)
    for (int c = 0; c < channels; ++c) {
      const double d = std::fabs(a.rgba[i + size_t(c)] - b.rgba[i + size_t(c)]);
      e = std::max(e, std::isnan(d) ? INFINITY : d);
    }
  return e;
}

double maxMagnitude(const PixelsD& v) {
  double m = 0;
  for (size_t i = 0; i < v.rgba.size(); i += 4) m = std::max(m, std::hypot(v.rgba[i], v.rgba[i + 1]));
  return m;
}

// Runs motion_blur_velocity with `params` on `device`; depth/velocity optional.
Image runSceneEffect(Device& device, const ParamOverrides& params, const Image& color, const Image* depth,
                     const Image* velocity, Format outputFormat) {
  ChainOptions options;
  options.outputFormat = outputFormat;
  Chain chain(device, testRegistry(), options);
  auto h = chain.insert("motion_blur_velocity", params);
  EXPECT_TRUE(h.ok()) << h.error().describe();
  std::vector<TextureHandle> made;
  auto up = [&](const Image& img) {
    auto t = device.createTexture({img.width, img.height, img.format});
    EXPECT_TRUE(t.ok() && device.upload(*t, img.bytes).ok());
    made.push_back(*t);
    return *t;
  };
  FrameInputs frame{up(color)};
  if (depth) frame.depth = up(*depth);
  if (velocity) frame.velocity = up(*velocity);
  Image out(color.width, color.height, outputFormat);
  auto o = chain.apply(frame);
  EXPECT_TRUE(o.ok()) << o.error().describe();
  if (o.ok()) EXPECT_TRUE(device.download(*o, out.bytes).ok());
  for (TextureHandle t : made) device.destroyTexture(t);
  return out;
}

ParamOverrides depthParams(const Camera& cur, const Camera& prev, const char* source, const char* output) {
  return {{"source", std::string(source)},
          {"output", std::string(output)},
          {"inv_view_proj", reference::inverse(cur.viewProj())},
          {"prev_view_proj", prev.viewProj()}};
}

Camera movedCamera() {
  Camera c;
  c.position = {0.3, -0.2, 1.0};
  c.yaw = 0.05, c.pitch = -0.02;
  return c;
}
Camera previousCamera() {
  Camera c;
  c.position = {0.22, -0.17, 0.85};
  c.yaw = 0.035, c.pitch = -0.012;
  return c;
}

TEST_P(MotionBlurTest, DepthVelocityMatchesReferenceAndAnalytic) {
  const uint32_t w = 48, h = 32;
  const PixelsD depth = planesScene(w, h);
  const Camera cur = movedCamera(), prev = previousCamera();
  const Image color = encode(support::photoLike(w, h), Format::RGBA8_UNORM);
  const Image depthImg = encode(depth, Format::RGBA32F);
  const PixelsD gpu = decode(runSceneEffect(device(), depthParams(cur, prev, "depth", "velocity"), color, &depthImg,
                                            nullptr, Format::RGBA32F));
  const PixelsD ref = reference::cameraVelocityFromDepth(depth, reference::inverse(cur.viewProj()), prev.viewProj());
  const PixelsD analytic = analyticVelocity(depth, cur, prev);
  const double eRef = maxError(gpu, ref), eAnalytic = maxError(gpu, analytic), refVsAnalytic = maxError(ref, analytic);
  std::cout << "  " << GetParam() << " camera velocity (max " << maxMagnitude(analytic) << " px): |gpu − reference| "
            << eRef << " px, |gpu − analytic| " << eAnalytic << " px, |reference − analytic| " << refVsAnalytic << " px\n";
  EXPECT_GT(maxMagnitude(analytic), 2.0) << "the test moves the camera visibly";
  EXPECT_LE(eRef, tolerance::kCameraVelocityPx);
  EXPECT_LE(eAnalytic, tolerance::kCameraVelocityPx);
  // |reference − analytic| (printed) checks the reference, not the product.
  for (size_t i = 2; i < gpu.rgba.size(); i += 4) ASSERT_EQ(gpu.rgba[i], 0.0) << "z = 0: from depth";
}

TEST_P(MotionBlurTest, DepthRoundTripUpToNearFarRatio1e5) {
  // Near, geometric mid and far depths in columns; a small camera move. The
  // GPU's velocity against the analytic one, and (CPU, fp32 like the shader)
  // the reconstructed world point against the true one.
  for (const double ratio : {1e2, 1e3, 1e4, 1e5}) {
    Camera cur = movedCamera(), prev = previousCamera();
    cur.nearZ = prev.nearZ = 0.05;
    cur.farZ = prev.farZ = 0.05 * ratio;
    const double depths[3] = {cur.nearZ * 1.01, std::sqrt(cur.nearZ * cur.farZ), cur.farZ * 0.99};
    const uint32_t w = 24, h = 8;
    PixelsD depth{w, h, std::vector<double>(size_t(w) * h * 4, 1.0)};
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) depth.at(x, y)[0] = depths[x / 8];
    const Image depthImg = encode(depth, Format::RGBA32F);
    const Image color = encode(support::photoLike(w, h), Format::RGBA8_UNORM);
    const PixelsD gpu = decode(runSceneEffect(device(), depthParams(cur, prev, "depth", "velocity"), color,
                                              &depthImg, nullptr, Format::RGBA32F));
    const PixelsD analytic = analyticVelocity(depth, cur, prev);
    const Mat4 inv = reference::inverse(cur.viewProj());
    const PixelsD ref = reference::cameraVelocityFromDepth(depth, inv, prev.viewProj());
    std::cout << "  " << GetParam() << " far/near " << ratio << ":";
    for (int k = 0; k < 3; ++k) {
      double eVel = 0, eRef = 0, eWorld = 0;
      for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 8 * uint32_t(k); x < 8 * uint32_t(k) + 8; ++x) {
          for (int c = 0; c < 2; ++c) {
            eVel = std::max(eVel, std::fabs(gpu.at(x, y)[c] - analytic.at(x, y)[c]));
            eRef = std::max(eRef, std::fabs(gpu.at(x, y)[c] - ref.at(x, y)[c]));
          }
          // The shader's reconstruction emulated in fp32 on the CPU: printed
          // to explain the GPU's error, not asserted (it is not the product).
          const float d = float(depths[k]);
          const float nx = 2.0f * (float(x) + 0.5f) / float(w) - 1.0f, ny = 2.0f * (float(y) + 0.5f) / float(h) - 1.0f;
          float h0[4], h1[4];
          for (int i = 0; i < 4; ++i) {
            h0[i] = float(inv[size_t(4 * i)]) * nx + float(inv[size_t(4 * i + 1)]) * ny + float(inv[size_t(4 * i + 3)]);
            h1[i] = float(inv[size_t(4 * i + 2)]);
          }
          const float invD = 1.0f / d, z = (invD - h0[3]) / h1[3];
          const Vec4 truth = cur.worldAt(x + 0.5, y + 0.5, w, h, depths[k]);
          double err = 0, len = 0;
          for (int i = 0; i < 3; ++i) {
            const double world = double((h0[i] + z * h1[i]) * d);
            err += (world - truth[size_t(i)]) * (world - truth[size_t(i)]);
            len += (truth[size_t(i)] - cur.position[size_t(i)]) * (truth[size_t(i)] - cur.position[size_t(i)]);
          }
          eWorld = std::max(eWorld, std::sqrt(err / len));
        }
      std::cout << " d=" << depths[k] << ": velocity error " << eVel << " px (vs reference " << eRef
                << "), fp32 world error " << eWorld << " of the distance;";
      EXPECT_LE(eVel, tolerance::kCameraVelocityFarPx) << "far/near " << ratio << " depth " << depths[k];
      EXPECT_LE(eRef, tolerance::kCameraVelocityFarPx) << "far/near " << ratio << " depth " << depths[k];
    }
    std::cout << "\n";
  }
}

TEST_P(MotionBlurTest, SkyMovesWithTheCameraRotationOnly) {
  const uint32_t w = 32, h = 16;
  const PixelsD sky{w, h, std::vector<double>(size_t(w) * h * 4, 0.0)};
  const Image skyImg = encode(sky, Format::RGBA32F);
  const Image color = encode(support::photoLike(w, h), Format::RGBA8_UNORM);
  // A pure translation: the sky stays put.
  Camera cur = movedCamera(), translated = cur;
  translated.position = {-3.0, 2.0, -5.0};
  const PixelsD still = decode(runSceneEffect(device(), depthParams(cur, translated, "depth", "velocity"), color,
                                              &skyImg, nullptr, Format::RGBA32F));
  // A rotation (and a translation): the sky moves by the rotation alone.
  Camera rotated = translated;
  rotated.yaw += 0.03, rotated.pitch -= 0.02;
  Camera rotatedOnly = cur;
  rotatedOnly.yaw = rotated.yaw, rotatedOnly.pitch = rotated.pitch;
  const PixelsD turned = decode(runSceneEffect(device(), depthParams(cur, rotated, "depth", "velocity"), color,
                                               &skyImg, nullptr, Format::RGBA32F));
  const PixelsD analytic = analyticVelocity(sky, cur, rotatedOnly);
  std::cout << "  " << GetParam() << " sky: translation only max |v| " << maxMagnitude(still)
            << " px; rotation max |v| " << maxMagnitude(analytic) << " px, error vs rotation only "
            << maxError(turned, analytic) << " px\n";
  EXPECT_LE(maxMagnitude(still), tolerance::kCameraVelocityPx);
  EXPECT_GT(maxMagnitude(analytic), 1.0);
  EXPECT_LE(maxError(turned, analytic), tolerance::kCameraVelocityPx);
}

TEST_P(MotionBlurTest, DepthAndBufferTakesTheBufferWhereGeometryWasDrawn) {
  const uint32_t w = 48, h = 32;
  const PixelsD depth = planesScene(w, h);
  const Camera cur = movedCamera(), prev = previousCamera();
  PixelsD buffer{w, h, std::vector<double>(size_t(w) * h * 4, 0.0)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* v = buffer.at(x, y);
      const bool drawn = y >= h / 5 && x % 3 != 0;  // geometry, with holes the renderer cleared
      v[0] = drawn ? 3.0 + 0.1 * x : 77.0, v[1] = drawn ? -2.0 : -55.0, v[2] = drawn ? 1.0 : 0.0, v[3] = 1;
    }
  const Image depthImg = encode(depth, Format::RGBA32F), bufferImg = encode(buffer, Format::RGBA32F);
  const Image color = encode(support::photoLike(w, h), Format::RGBA8_UNORM);
  const PixelsD both = decode(runSceneEffect(device(), depthParams(cur, prev, "depth_and_buffer", "velocity"), color,
                                             &depthImg, &bufferImg, Format::RGBA32F));
  const PixelsD fromDepth = decode(runSceneEffect(device(), depthParams(cur, prev, "depth", "velocity"), color,
                                                  &depthImg, nullptr, Format::RGBA32F));
  const PixelsD bufferAsStored = decode(bufferImg);  // fp32
  const PixelsD refVel = reference::velocityDepthAndBuffer(
      reference::cameraVelocityFromDepth(depth, reference::inverse(cur.viewProj()), prev.viewProj()), bufferAsStored);
  std::cout << "  " << GetParam() << " depth_and_buffer velocity vs reference: " << maxError(both, refVel, 4)
            << " px\n";
  EXPECT_LE(maxError(both, refVel, 4), tolerance::kCameraVelocityPx) << "against the double reference";
  // And exactly: the buffer where z > 0, the depth pass's own output elsewhere.
  const PixelsD expected = reference::velocityDepthAndBuffer(fromDepth, bufferAsStored);
  EXPECT_EQ(maxError(both, expected, 4), 0.0) << "buffer where z > 0, the depth pass's value elsewhere, exactly";
  const PixelsD fromBuffer = decode(runSceneEffect(device(), {{"output", std::string("velocity")}}, color, nullptr,
                                                   &bufferImg, Format::RGBA32F));
  for (size_t i = 0; i < fromBuffer.rgba.size(); i += 4) {
    ASSERT_EQ(fromBuffer.rgba[i], bufferAsStored.rgba[i]);
    ASSERT_EQ(fromBuffer.rgba[i + 2], 1.0) << "source buffer: z = 1";
  }
  // The blur with the combined velocity against the reference blur.
  const Image blurred = runSceneEffect(device(), depthParams(cur, prev, "depth_and_buffer", "blur"), color, &depthImg,
                                       &bufferImg, Format::RGBA8_UNORM);
  const PixelsD ref = reference::motionBlurVelocity(decode(color), refVel, 8, 1.0, 32.0);
  const Difference d = compare(blurred, encode(ref, Format::RGBA8_UNORM));
  std::cout << "  " << GetParam() << " depth_and_buffer blur vs reference: " << describe(d) << "\n";
  EXPECT_LE(d.maxLsb, tolerance::kRgba8Lsb);  // as VelocityMatchesReferenceAndClamps
}

TEST_P(MotionBlurTest, ThePlanAsksOnlyForWhatTheSourceNeeds) {
  struct Case {
    const char* source;
    bool depth, velocity;
    size_t passes;
  } cases[] = {{"buffer", false, true, 1}, {"depth", true, false, 2}, {"depth_and_buffer", true, true, 3}};
  for (const Case& c : cases) {
    Chain chain(device(), testRegistry());
    ASSERT_TRUE(chain.insert("motion_blur_velocity", {{"source", std::string(c.source)}}).ok());
    auto plan = chain.plan({16, 8, Format::RGBA8_UNORM});
    ASSERT_TRUE(plan.ok()) << plan.error().describe();
    EXPECT_EQ(plan->inputs.depth, c.depth) << c.source;
    EXPECT_EQ(plan->inputs.velocity, c.velocity) << c.source;
    EXPECT_EQ(plan->passes.size(), c.passes) << c.source << "\n" << plan->describe();
  }
  for (const char* output : {"blur", "velocity"}) {
    Chain chain(device(), testRegistry());
    ASSERT_TRUE(chain.insert("motion_blur_velocity", {{"shutter", 0.0}, {"output", std::string(output)}}).ok());
    auto plan = chain.plan({16, 8, Format::RGBA8_UNORM});
    ASSERT_TRUE(plan.ok());
    EXPECT_EQ(plan->passes.empty(), std::string(output) == "blur")
        << "shutter 0 culls the blur, never the velocity output";
  }
}

// GL (both paths) = Vulkan for the reconstruction: fp32 evaluation order may
// differ between the drivers (mul() is dot products, the dot() trap), so the
// velocity output is bounded (kCrossBackendCameraVelocityPx), the blur exact.
TEST(CrossBackendMotionBlurVelocity, DepthVelocityGlMatchesVulkan) {
  const uint32_t w = 48, h = 32;
  const PixelsD depth = planesScene(w, h);
  const Image depthImg = encode(depth, Format::RGBA32F);
  const Image color = encode(support::photoLike(w, h), Format::RGBA8_UNORM);
  const ParamOverrides params = depthParams(movedCamera(), previousCamera(), "depth", "velocity");
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  const PixelsD a = decode(runSceneEffect(vk.device(), params, color, &depthImg, nullptr, Format::RGBA32F));
  const Image blurA = runSceneEffect(vk.device(), depthParams(movedCamera(), previousCamera(), "depth", "blur"), color,
                                     &depthImg, nullptr, Format::RGBA8_UNORM);
  for (const std::string gl : {"glspirv", "glglsl"}) {
    TestBackend& other = sharedBackend(gl);
    DebugMessageGuard glGuard(other);
    const PixelsD b = decode(runSceneEffect(other.device(), params, color, &depthImg, nullptr, Format::RGBA32F));
    const Image blurB = runSceneEffect(other.device(), depthParams(movedCamera(), previousCamera(), "depth", "blur"),
                                       color, &depthImg, nullptr, Format::RGBA8_UNORM);
    const Difference d = compare(blurB, blurA);
    std::cout << "  [cross] " << gl << " depth velocity max |Δ| " << maxError(a, b) << " px vs vulkan; blur "
              << describe(d) << "\n";
    EXPECT_LE(maxError(a, b), tolerance::kCrossBackendCameraVelocityPx);
    EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels) << describe(d);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, MotionBlurTest, ::testing::ValuesIn(backendNames()), backendParamName);

}  // namespace
}  // namespace postfx::testing
