// Texture perturbation (catalogue §6) on every backend against the double
// references (reference_perturbation.cpp): heat shimmer (alpha, none, scene
// masks), fire (region, scene emitters), clouds (sky, everywhere), plasma
// glass; at 97x61 and 1x1, several times. Identities promised exactly: zero
// heat mask, pixels outside the fire / where the scene is not sky / with
// zero plasma coverage. The plan asks for scene buffers only for the variants
// that read them. The backends are also compared with each other.
//
// Tolerances (tests/support/tolerances.hpp).
// - heat shimmer, RGBA8: 1 LSB. The GPU's sin/cos (Mesa's polynomial, ~1e-6
//   rad) moves an offset by ~1e-5 px at amount 3; the sampler's 8-bit
//   sub-texel weights move each bilinear fetch by <= 1/512 of the local
//   contrast (< 0.5 LSB); two values less than 1 LSB apart round to codes at
//   most 1 apart. Measured: 1 LSB.
// - fire / clouds / plasma glass, RGBA16F in and out: 0.01 absolute. Noise
//   positions are fp32 (error ~1e-5 texel at these scales; the maps change by
//   < 0.2 per texel: < 1e-5); the flame and environment maps go through the
//   sampler's 8-bit sub-texel weights: <= 1/512 of a texel-to-texel step,
//   which reaches ~2.6 (flame colour ramp x intensity 2) and ~4 (the
//   environment's light strip), so <= 0.008; the fp16 output rounds by
//   <= 1/2 ulp (0.001 at 2, where the fire's values lie). Measured and
//   printed: at most 1 fp16 ulp everywhere (0.002 at the fire's ~2).
// - backends against each other: 0 differing pixels, except plasma_glass
//   (kCrossBackendPlasmaGlassUlps on kCrossBackendPlasmaGlassShare of the
//   pixels: dot()/normalize() in its reflection); printed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "postfx/support/test_images.hpp"
#include "reference/reference_perturbation.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

using tolerance::kPerturbationFloatAbs;

// Scene buffers of the tests.
struct Scene {
  Image masks, depth, normals;
};

// Runs `effect` on `in` with the scene buffers given; the output in the input's format.
Image runEffect(Device& device, const std::string& effect, const Image& in, const ParamOverrides& params, double time,
                const Scene* scene = nullptr) {
  Chain chain(device, testRegistry());
  auto h = chain.insert(effect, params);
  EXPECT_TRUE(h.ok()) << (h.ok() ? "" : h.error().describe());
  std::vector<TextureHandle> textures;
  auto upload = [&](const Image& img) -> TextureHandle {
    if (img.bytes.empty()) return {};
    auto t = device.createTexture({img.width, img.height, img.format});
    EXPECT_TRUE(t.ok() && device.upload(*t, img.bytes).ok());
    textures.push_back(*t);
    return *t;
  };
  FrameInputs frame{upload(in), time, 1.0 / 60};
  if (scene) frame.masks = upload(scene->masks), frame.depth = upload(scene->depth), frame.normals = upload(scene->normals);
  auto out = chain.apply(frame);
  EXPECT_TRUE(out.ok()) << (out.ok() ? "" : out.error().describe());
  Image img(in.width, in.height, in.format);
  if (out.ok()) EXPECT_TRUE(device.download(*out, img.bytes).ok());
  for (TextureHandle t : textures) device.destroyTexture(t);
  return img;
}

// The photo-like image with a soft heat mask in alpha: a Gaussian blob.
PixelsD withHeatMask(PixelsD p) {
  for (uint32_t y = 0; y < p.height; ++y)
    for (uint32_t x = 0; x < p.width; ++x) {
      const double dx = (x - p.width * 0.5) / (p.width * 0.25), dy = (y - p.height * 0.6) / (p.height * 0.25);
      p.at(x, y)[3] = std::exp(-(dx * dx + dy * dy));
    }
  return p;
}

// Masks: .r the same blob as withHeatMask's alpha; .g a soft plasma disc
// (exactly 0 outside radius 0.3 of the height); .b a fire emitter bar near
// the bottom (1 in the middle, fading at its ends). Depth: an object (z in
// [2, 3]) in the lower 60 % and one NaN pixel, background 0 elsewhere.
// Normals: a sphere's over the plasma disc, 0 elsewhere.
Scene makeScene(uint32_t w, uint32_t h) {
  PixelsD masks{w, h, std::vector<double>(size_t(w) * h * 4, 0.0)};
  PixelsD depth = masks, normals = masks;
  const PixelsD heat = withHeatMask(support::gradient(w, h));
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* m = masks.at(x, y);
      m[0] = heat.at(x, y)[3];
      const double dx = (x + 0.5 - w * 0.4) / (h * 0.3), dy = (y + 0.5 - h * 0.45) / (h * 0.3);
      const double r2 = dx * dx + dy * dy;
      m[1] = r2 < 1 ? std::min(1.0, 2.0 * (1.0 - r2)) : 0.0;
      const double bar = 1.0 - std::abs(x + 0.5 - w * 0.6) / (w * 0.25);
      m[2] = (y >= h * 0.8 && y < h * 0.85) || h == 1 ? std::max(0.0, std::min(1.0, 3.0 * bar)) : 0.0;
      m[3] = 1.0;
      depth.at(x, y)[0] = y >= h * 0.4 ? 2.0 + double(x) / w : 0.0;
      if (r2 < 1) {
        double* n = normals.at(x, y);
        n[0] = dx, n[1] = -dy, n[2] = std::sqrt(1.0 - r2);
      }
    }
  if (w > 10 && h > 10) depth.at(5, h - 3)[0] = std::numeric_limits<double>::quiet_NaN();
  return {encode(masks, Format::RGBA8_UNORM), encode(depth, Format::RGBA32F), encode(normals, Format::RGBA16F)};
}

class PerturbationTest : public BackendTest {
 protected:
  // GPU against the reference (decoded scene buffers, as the GPU reads them).
  void checkFloat(const std::string& what, const std::string& effect, const ParamOverrides& params, double time,
                  const Image& in, const Scene& scene, const PixelsD& expected) {
    const Image gpu = runEffect(device(), effect, in, params, time, &scene);
    const Difference d = compare(gpu, encode(expected, in.format));
    std::cout << "  " << what << " t=" << time << ": " << describe(d) << "\n";
    EXPECT_LE(d.maxAbs, kPerturbationFloatAbs) << what << ": " << describe(d);
    EXPECT_EQ(d.nonFinite, 0u) << what;
  }
};

TEST_P(PerturbationTest, HeatShimmerMatchesReference) {
  for (const auto [w, h] : {std::pair{97u, 61u}, std::pair{1u, 1u}}) {
  const Image in = encode(withHeatMask(support::photoLike(w, h)), Format::RGBA8_UNORM);
  const Scene scene = makeScene(w, h);
  const PixelsD masks = decode(scene.masks);
  for (const double time : {0.0, 0.37, 2.5}) {
    for (const char* mask : {"alpha", "none", "scene"}) {
      const Image gpu = runEffect(device(), "heat_shimmer", in, {{"mask", std::string(mask)}, {"amount", 4.0}}, time, &scene);
      reference::HeatShimmerParams rp;
      rp.mask = mask;
      rp.amount = 4.0;
      const Difference d = compare(gpu, encode(reference::heatShimmer(decode(in), rp, time, &masks), Format::RGBA8_UNORM));
      std::cout << "  " << w << "x" << h << " t=" << time << " mask " << mask << ": " << describe(d) << "\n";
      EXPECT_LE(d.maxLsb, tolerance::kRgba8Lsb) << describe(d);
    }
  }
  }
}

// masks .r holds the same bytes as the input's alpha, so mask = scene must
// give exactly what mask = alpha gives.
TEST_P(PerturbationTest, HeatShimmerSceneMaskEqualsAlphaMaskBitForBit) {
  const Image in = encode(withHeatMask(support::photoLike(97, 61)), Format::RGBA8_UNORM);
  const Scene scene = makeScene(97, 61);
  for (size_t i = 0; i < size_t(97) * 61; ++i) ASSERT_EQ(in.bytes[i * 4 + 3], scene.masks.bytes[i * 4]);
  const Image alpha = runEffect(device(), "heat_shimmer", in, {{"mask", std::string("alpha")}}, 0.8, &scene);
  const Image fromScene = runEffect(device(), "heat_shimmer", in, {{"mask", std::string("scene")}}, 0.8, &scene);
  EXPECT_TRUE(alpha.bytes == fromScene.bytes) << describe(compare(fromScene, alpha));
}

TEST_P(PerturbationTest, ZeroMaskIsTheIdentityExactly) {
  PixelsD p = support::photoLike(64, 40);
  for (size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] = 0.0;
  const Image in = encode(p, Format::RGBA8_UNORM);
  EXPECT_TRUE(runEffect(device(), "heat_shimmer", in, {}, 1.25).bytes == in.bytes);
  Scene blank = makeScene(64, 40);
  std::fill(blank.masks.bytes.begin(), blank.masks.bytes.end(), uint8_t(0));
  EXPECT_TRUE(runEffect(device(), "heat_shimmer", in, {{"mask", std::string("scene")}}, 1.25, &blank).bytes == in.bytes);
}

TEST_P(PerturbationTest, FireMatchesReference) {
  for (const auto [w, h] : {std::pair{97u, 61u}, std::pair{1u, 1u}}) {
    const Image in = encode(support::photoLike(w, h), Format::RGBA16F);
    const Scene scene = makeScene(w, h);
    const PixelsD masks = decode(scene.masks);
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    for (const double time : {0.0, 0.61, 3.2}) {
      reference::FireParams rp;
      if (w == 1) rp.region = {0.0, 0.0, 1.0, 1.0};
      checkFloat("fire region " + size, "fire",
                 {{"region", ParamValue(std::array<double, 4>{rp.region[0], rp.region[1], rp.region[2], rp.region[3]})}},
                 time, in, scene, reference::fire(decode(in), rp, time));
      rp.mask = "scene";
      rp.height = 25;
      checkFloat("fire scene " + size, "fire", {{"mask", std::string("scene")}, {"height", int64_t(25)}}, time, in, scene,
                 reference::fire(decode(in), rp, time, &masks));
    }
  }
}

TEST_P(PerturbationTest, FireOutsideItsRegionIsTheInputExactly) {
  const Image in = encode(support::photoLike(97, 61), Format::RGBA16F);
  const Image out = runEffect(device(), "fire", in, {}, 1.0);
  size_t changedInside = 0;
  for (uint32_t y = 0; y < 61; ++y)
    for (uint32_t x = 0; x < 97; ++x) {
      const double qx = (x + 0.5) / 97, qy = (y + 0.5) / 61;
      const bool inside = qx >= 0.35 && qx <= 0.65 && qy >= 0.45;
      const size_t at = (size_t(y) * 97 + x) * 8;
      const bool same = std::equal(out.bytes.begin() + at, out.bytes.begin() + at + 8, in.bytes.begin() + at);
      if (!inside) EXPECT_TRUE(same) << x << "," << y;
      changedInside += inside && !same;
    }
  EXPECT_GT(changedInside, 100u) << "the fire burns inside its region";
}

TEST_P(PerturbationTest, CloudsMatchReference) {
  for (const auto [w, h] : {std::pair{97u, 61u}, std::pair{1u, 1u}}) {
    const Image in = encode(support::photoLike(w, h), Format::RGBA16F);
    const Scene scene = makeScene(w, h);
    const PixelsD depth = decode(scene.depth);
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    for (const double time : {0.0, 1.7, 40.0}) {
      reference::CloudsParams rp;
      checkFloat("clouds sky " + size, "clouds", {}, time, in, scene, reference::clouds(decode(in), rp, time, &depth));
      rp.where = "everywhere";
      rp.opacity = 0.7;
      checkFloat("clouds everywhere " + size, "clouds", {{"where", std::string("everywhere")}, {"opacity", 0.7}}, time,
                 in, scene, reference::clouds(decode(in), rp, time));
    }
  }
}

TEST_P(PerturbationTest, CloudsLeaveTheSceneExactly) {
  const Image in = encode(support::photoLike(97, 61), Format::RGBA16F);
  const Scene scene = makeScene(97, 61);
  const PixelsD depth = decode(scene.depth);
  const Image out = runEffect(device(), "clouds", in, {}, 0.5, &scene);
  size_t sky = 0, skyChanged = 0;
  for (size_t i = 0; i < size_t(97) * 61; ++i) {
    const bool background = !(depth.rgba[i * 4] > 0);
    const bool same = std::equal(out.bytes.begin() + i * 8, out.bytes.begin() + i * 8 + 8, in.bytes.begin() + i * 8);
    if (!background) EXPECT_TRUE(same) << "pixel " << i;
    sky += background, skyChanged += background && !same;
  }
  EXPECT_EQ(skyChanged, sky) << "every background pixel (the NaN one included) gets sky";
}

TEST_P(PerturbationTest, PlasmaGlassMatchesReference) {
  for (const auto [w, h] : {std::pair{97u, 61u}, std::pair{1u, 1u}}) {
    const Image in = encode(support::photoLike(w, h), Format::RGBA16F);
    Scene scene = makeScene(w, h);
    const PixelsD masks = decode(scene.masks), normals = decode(scene.normals);
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    for (const double time : {0.0, 0.9, 12.5}) {
      reference::PlasmaGlassParams rp;
      checkFloat("plasma glass " + size, "plasma_glass", {}, time, in, scene,
                 reference::plasmaGlass(decode(in), masks, normals, rp, time));
      rp.f0 = 0.5, rp.fovY = 100.0, rp.bend = 0.0;
      checkFloat("plasma glass f0 0.5 fov 100 bend 0 " + size, "plasma_glass",
                 {{"f0", 0.5}, {"fov_y", 100.0}, {"bend", 0.0}}, time, in, scene,
                 reference::plasmaGlass(decode(in), masks, normals, rp, time));
    }
  }
}

TEST_P(PerturbationTest, ZeroCoverageIsTheIdentityExactly) {
  const Image in = encode(support::photoLike(97, 61), Format::RGBA16F);
  Scene scene = makeScene(97, 61);
  for (size_t i = 0; i < scene.masks.bytes.size(); i += 4) scene.masks.bytes[i + 1] = 0;
  EXPECT_TRUE(runEffect(device(), "plasma_glass", in, {}, 2.0, &scene).bytes == in.bytes);
}

// Only the variants that read a scene buffer make the plan ask for it.
TEST_P(PerturbationTest, PlansAskForSceneBuffersOnlyWhenRead) {
  struct Case {
    const char* effect;
    ParamOverrides params;
    bool depth, normals, masks;
  };
  const Case cases[] = {
      {"heat_shimmer", {}, false, false, false},
      {"heat_shimmer", {{"mask", std::string("none")}}, false, false, false},
      {"heat_shimmer", {{"mask", std::string("scene")}}, false, false, true},
      {"fire", {}, false, false, false},
      {"fire", {{"mask", std::string("scene")}}, false, false, true},
      {"clouds", {}, true, false, false},
      {"clouds", {{"where", std::string("everywhere")}}, false, false, false},
      {"plasma_glass", {}, false, true, true},
  };
  for (const Case& c : cases) {
    Chain chain(device(), testRegistry());
    ASSERT_TRUE(chain.insert(c.effect, c.params).ok()) << c.effect;
    auto plan = chain.plan({33, 17, Format::RGBA16F});
    ASSERT_TRUE(plan.ok()) << plan.error().describe();
    EXPECT_TRUE(plan->inputs.time) << c.effect;
    EXPECT_EQ(plan->inputs.depth, c.depth) << c.effect;
    EXPECT_EQ(plan->inputs.normals, c.normals) << c.effect;
    EXPECT_EQ(plan->inputs.masks, c.masks) << c.effect;
    EXPECT_EQ(plan->passes.size(), 1u) << c.effect << ": one pass runs, the other variant's is skipped";
  }
}

TEST_P(PerturbationTest, ZeroAmountsAreCulled) {
  for (const auto& [effect, param] : {std::pair{"heat_shimmer", "amount"}, std::pair{"fire", "intensity"},
                                      std::pair{"clouds", "opacity"}}) {
    Chain chain(device(), testRegistry());
    auto h = chain.insert(effect, {{param, 0.0}});
    ASSERT_TRUE(h.ok());
    auto plan = chain.plan({32, 16, Format::RGBA8_UNORM});
    ASSERT_TRUE(plan.ok());
    EXPECT_TRUE(plan->passes.empty()) << effect;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, PerturbationTest, ::testing::ValuesIn(backendNames()), backendParamName);

// Every backend against the first (Vulkan), for every effect and variant.
TEST(PerturbationCrossBackend, BackendsAgree) {
  const Image in8 = encode(withHeatMask(support::photoLike(97, 61)), Format::RGBA8_UNORM);
  const Image in16 = encode(support::photoLike(97, 61), Format::RGBA16F);
  const Scene scene = makeScene(97, 61);
  struct Case {
    const char* effect;
    ParamOverrides params;
  };
  const Case cases[] = {
      {"heat_shimmer", {}}, {"heat_shimmer", {{"mask", std::string("scene")}}},
      {"fire", {}}, {"fire", {{"mask", std::string("scene")}}},
      {"clouds", {}}, {"clouds", {{"where", std::string("everywhere")}}},
      {"plasma_glass", {}},
  };
  for (const Case& c : cases) {
    const Image& in = std::string(c.effect) == "heat_shimmer" ? in8 : in16;
    std::vector<Image> outs;
    for (const auto& name : backendNames()) {
      TestBackend& backend = sharedBackend(name);
      DebugMessageGuard guard(backend);
      outs.push_back(runEffect(backend.device(), c.effect, in, c.params, 1.3, &scene));
    }
    for (size_t b = 1; b < outs.size(); ++b) {
      const Difference d = compare(outs[b], outs[0]);
      std::cout << "  " << c.effect << " " << backendNames()[b] << " vs vulkan: " << describe(d) << "\n";
      EXPECT_EQ(d.nonFinite, 0u) << c.effect;
      if (std::string(c.effect) == "plasma_glass") {
        EXPECT_LE(d.maxUlpHalf, tolerance::kCrossBackendPlasmaGlassUlps) << c.effect;
        EXPECT_LE(double(d.differingPixels), tolerance::kCrossBackendPlasmaGlassShare * double(d.pixels)) << c.effect;
      } else {
        EXPECT_EQ(d.differingPixels, tolerance::kCrossBackendDifferingPixels) << c.effect << ": " << describe(d);
      }
    }
  }
}

}  // namespace
}  // namespace postfx::testing
