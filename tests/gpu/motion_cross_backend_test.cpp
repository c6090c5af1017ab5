// GL (both shader paths) against Vulkan for the effects that move pixels in
// time or space, on the odd-size photo set (support::photoSet): the three
// motion blurs over a sequence of frames (motion_blur_velocity with a swirling
// velocity buffer, motion_blur_accumulate and motion_blur_feedback on a
// scrolling photo, every frame compared) and heat_shimmer (a soft heat mask in
// alpha, at a few times). RGBA8 on 451x300, 600x400, 97x61 and 3x517;
// RGBA16F and RGBA32F on 97x61 and 3x517 (the large ones cost minutes on
// llvmpipe and add no new path).
//
// Bound: tolerance::kCrossBackendDifferingPixels (0) in every format. The
// same SPIR-V runs on the same Mesa code generator; these passes sample at
// SV_Position-derived positions and compute no dot products, so nothing the
// drivers lower differently is left (docs/testing.md's two traps). The
// differing-pixel count is printed per case, format, image and frame.
#include <gtest/gtest.h>

#include <cmath>

#include "postfx/support/test_images.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

constexpr int kFrames = 3;

// Frame t of a photo scrolling right by 3 pixels per frame (clamped at the
// left edge), with a soft heat mask (a Gaussian blob) in alpha.
PixelsD scrolled(const PixelsD& photo, int t) {
  PixelsD f = photo;
  for (uint32_t y = 0; y < photo.height; ++y)
    for (uint32_t x = 0; x < photo.width; ++x) {
      const uint32_t sx = uint32_t(std::max(0, int(x) - 3 * t));
      for (int c = 0; c < 3; ++c) f.at(x, y)[c] = photo.at(sx, y)[c];
      const double dx = (x + 0.5 - photo.width * 0.5) / (photo.width * 0.3 + 1);
      const double dy = (y + 0.5 - photo.height * 0.6) / (photo.height * 0.3 + 1);
      f.at(x, y)[3] = std::exp(-(dx * dx + dy * dy));
    }
  return f;
}

// A swirl of up to ~9 px, a band of huge motion (clamped by max_length) at
// the top and a still band at the bottom; RGBA32F.
Image velocityField(uint32_t w, uint32_t h) {
  PixelsD v{w, h, std::vector<double>(size_t(w) * h * 4, 0.0)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* p = v.at(x, y);
      p[0] = 6.0 * std::sin(0.05 * y + 0.3), p[1] = 4.0 * std::cos(0.07 * x);
      if (y < h / 10) p[0] = 300.0, p[1] = -200.0;
      if (y >= h - h / 10) p[0] = p[1] = 0.0;
      p[3] = 1.0;
    }
  return encode(v, Format::RGBA32F);
}

struct MotionCase {
  std::string id;
  EffectStep step;
  bool velocity;  // reads scene:velocity
};

std::vector<MotionCase> motionCases() {
  return {
      {"velocity_8", {"motion_blur_velocity", {{"samples", int64_t(8)}}}, true},
      {"velocity_17_clamped", {"motion_blur_velocity", {{"samples", int64_t(17)}, {"max_length", 12.0}}}, true},
      {"accumulate", {"motion_blur_accumulate", {{"decay", 0.6}}}, false},
      {"feedback", {"motion_blur_feedback", {{"persistence", 0.7}}}, false},
      {"heat_shimmer_alpha", {"heat_shimmer", {{"mask", std::string("alpha")}, {"amount", 4.0}}}, false},
      {"heat_shimmer_none", {"heat_shimmer", {{"mask", std::string("none")}}}, false},
  };
}

// Runs `step` on every frame in turn (one chain: histories carry over), frame
// t at time 0.37 + t/60; returns the outputs.
std::vector<Image> runFrames(Device& device, const std::vector<Image>& frames, const EffectStep& step,
                             const Image* velocity) {
  std::vector<Image> out;
  Chain chain(device, testRegistry());
  auto h = chain.insert(step.name, step.params);
  EXPECT_TRUE(h.ok()) << (h.ok() ? "" : h.error().describe());
  if (!h.ok()) return out;
  TextureHandle vel;
  if (velocity) {
    auto t = device.createTexture({velocity->width, velocity->height, velocity->format});
    EXPECT_TRUE(t.ok() && device.upload(*t, velocity->bytes).ok());
    vel = *t;
  }
  for (size_t i = 0; i < frames.size(); ++i) {
    const Image& f = frames[i];
    auto in = device.createTexture({f.width, f.height, f.format});
    EXPECT_TRUE(in.ok() && device.upload(*in, f.bytes).ok());
    FrameInputs frame{*in, 0.37 + double(i) / 60, 1.0 / 60};
    frame.velocity = vel;
    auto o = chain.apply(frame);
    EXPECT_TRUE(o.ok()) << (o.ok() ? "" : o.error().describe());
    Image img(f.width, f.height, f.format);
    if (o.ok()) {
      EXPECT_TRUE(device.download(*o, img.bytes).ok());
    }
    out.push_back(std::move(img));
    device.destroyTexture(*in);
  }
  if (vel) device.destroyTexture(vel);
  return out;
}

class CrossBackendMotion : public ::testing::TestWithParam<size_t> {};

TEST_P(CrossBackendMotion, GlMatchesVulkanOnOddPhotos) {
  const MotionCase c = motionCases()[GetParam()];
  TestBackend& vk = sharedBackend("vulkan");
  DebugMessageGuard vkGuard(vk);
  for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F, Format::RGBA32F})
    for (const support::NamedImage& img : support::photoSet(isFloat(f) ? 6.0 : 1.0, f == Format::RGBA8_UNORM)) {
      std::vector<Image> frames;
      for (int t = 0; t < kFrames; ++t) frames.push_back(encode(scrolled(img.pixels, t), f));
      const Image velocity = velocityField(img.pixels.width, img.pixels.height);
      const std::vector<Image> a = runFrames(vk.device(), frames, c.step, c.velocity ? &velocity : nullptr);
      ASSERT_EQ(a.size(), frames.size()) << c.id;
      for (const std::string gl : {"glspirv", "glglsl"}) {
        TestBackend& other = sharedBackend(gl);
        DebugMessageGuard glGuard(other);
        const std::vector<Image> b = runFrames(other.device(), frames, c.step, c.velocity ? &velocity : nullptr);
        ASSERT_EQ(b.size(), a.size()) << gl << " " << c.id;
        size_t differing = 0, pixels = 0;
        double maxLsb = 0, maxAbs = 0;
        for (size_t t = 0; t < a.size(); ++t) {
          const Difference d = compare(b[t], a[t]);
          differing += d.differingPixels, pixels += d.pixels;
          maxLsb = std::max(maxLsb, d.maxLsb), maxAbs = std::max(maxAbs, d.maxAbs);
          EXPECT_EQ(d.nonFinite, 0u) << gl << " " << c.id << " " << img.id << " frame " << t;
          EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels)
              << gl << " " << c.id << " " << toString(f) << " " << img.id << " frame " << t << ": " << describe(d);
        }
        std::cout << "  [cross] " << gl << " " << c.id << " " << toString(f) << " " << img.id << " (" << a.size()
                  << " frames): " << differing << "/" << pixels << " px differ, max LSB " << maxLsb << ", max |err| "
                  << maxAbs << " (vs vulkan; bound " << tolerance::kCrossBackendDifferingPixels << ")\n";
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Effects, CrossBackendMotion, ::testing::Range(size_t(0), motionCases().size()),
                         [](const ::testing::TestParamInfo<size_t>& i) { return motionCases()[i.param].id; });

}  // namespace
}  // namespace postfx::testing
