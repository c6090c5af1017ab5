// The demo as a whole, on both backends: the bundled scene's buffers against
// its analytic motion, exactly-zero velocity when nothing moves, "only what
// the chain asks for" counted on the renderer, GL against Vulkan for a full
// frame, the Khronos samples animating, and the headless run's files.
// Validation layer / KHR_debug on: any message fails the test.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "app/demo_args.hpp"
#include "postfx/color.hpp"
#include "app/demo_runs.hpp"
#include "app/demo_session.hpp"
#include "render/demo_backend.hpp"
#include "scene/frame_builder.hpp"
#include "scene/gltf_loader.hpp"
#include "scene_gen/bundled_scene_spec.hpp"

namespace fs = std::filesystem;
using namespace postfx;
using namespace postfx::demo;
namespace spec = postfx::demo::bundled;

namespace {

glm::dvec3 toVec(const spec::Vec3& v) { return {v[0], v[1], v[2]}; }

constexpr uint32_t kW = 160, kH = 96;

struct Rendered {
  std::vector<float> color, depth, normals, velocity, masks;
  std::vector<uint8_t> output;
  FrameDesc frame;
  RenderStats stats;
};

std::unique_ptr<DemoBackend> makeBackend(const std::string& name) {
  BackendOptions o;
  o.backend = name;
  o.validation = true;
  auto b = createBackend(o);
  EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().describe());
  return b.ok() ? std::move(*b) : nullptr;
}

const Scene& bundledScene() {
  static Scene scene = [] {
    auto s = loadGltf(bundledScenePath());
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().describe());
    return s.ok() ? std::move(*s) : Scene{};
  }();
  return scene;
}

// Renders one frame of `scene` with every buffer and an empty chain (or
// `effects`), reading back every buffer.
Rendered render(DemoBackend& backend, const Scene& scene, double time, double dt, const FrameOptions& options,
                const BufferSet& buffers, Chain& chain) {
  Rendered r;
  auto made = FrameBuilder::create(scene);
  EXPECT_TRUE(made.ok()) << (made.ok() ? "" : made.error().describe());
  if (!made.ok()) return r;
  FrameBuilder& builder = *made;
  EXPECT_TRUE(backend.setScene(builder.renderScene()).ok());
  builder.frame(time, dt, options, r.frame);
  auto result = backend.frame(r.frame, buffers, kW, kH, chain, time, dt);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().describe());
  if (!result.ok()) return r;
  EXPECT_TRUE(backend.readOutput(*result, r.output).ok());
  EXPECT_TRUE(backend.readBuffer(demo::SceneBuffer::Color, r.color).ok());
  if (buffers.depth) {
    EXPECT_TRUE(backend.readBuffer(demo::SceneBuffer::Depth, r.depth).ok());
  }
  if (buffers.normals) {
    EXPECT_TRUE(backend.readBuffer(demo::SceneBuffer::Normals, r.normals).ok());
  }
  if (buffers.velocity) {
    EXPECT_TRUE(backend.readBuffer(demo::SceneBuffer::Velocity, r.velocity).ok());
  }
  if (buffers.masks) {
    EXPECT_TRUE(backend.readBuffer(demo::SceneBuffer::Masks, r.masks).ok());
  }
  r.stats = backend.stats();
  return r;
}

FrameOptions optionsFor(bool stillScene, bool stillCamera) {
  FrameOptions o;
  o.aspect = float(kW) / float(kH);
  o.stillScene = stillScene;
  o.stillCamera = stillCamera;
  return o;
}

// World position of pixel (x, y)'s centre at linear view depth d, in double.
glm::dvec3 worldAt(const FrameDesc& f, uint32_t x, uint32_t y, double d) {
  const glm::dmat4 proj(f.proj), invView = glm::inverse(glm::dmat4(f.view));
  const double ndcX = 2.0 * (x + 0.5) / kW - 1.0, ndcY = 2.0 * (y + 0.5) / kH - 1.0;
  // Perspective: x_clip = P00 x_v + P02 z_v, w = -z_v = d (P has no shear here).
  const glm::dvec3 view((ndcX * d - proj[2][0] * -d) / proj[0][0], (ndcY * d - proj[2][1] * -d) / proj[1][1], -d);
  return glm::dvec3(invView * glm::dvec4(view, 1.0));
}

glm::dvec2 toPixels(const glm::dmat4& viewProj, const glm::dvec3& p) {
  const glm::dvec4 c = viewProj * glm::dvec4(p, 1.0);
  return {(c.x / c.w + 1.0) * 0.5 * kW, (c.y / c.w + 1.0) * 0.5 * kH};
}

class DemoSceneTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    backend_ = makeBackend(GetParam());
    ASSERT_TRUE(backend_);
    ASSERT_FALSE(bundledScene().nodes.empty());
  }
  void TearDown() override {
    if (!backend_) return;
    for (const auto& m : backend_->debugMessages()) ADD_FAILURE() << "debug message: " << m;
  }
  std::unique_ptr<DemoBackend> backend_;
  Registry registry_ = Registry::withBuiltins();
};

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

// Velocity of the mover (pure translation at kMoverSpeed along +X) and of the
// spinner (rotation about +Y at kSpinRate) from the renderer, against the
// motion the scene was built with, at every pixel they cover, camera still.
// Bound: the buffer is RGBA16F (llvmpipe rounds fp16 writes toward zero: one
// ulp = |v| * 2^-10 at most) plus fp32 NDC arithmetic in the shader (a few
// 1e-4 px at these sizes): |error| <= |v| * 2^-10 + 2e-3 px.
TEST_P(DemoSceneTest, VelocityMatchesAnalyticMotion) {
  Chain chain(backend_->device(), registry_);
  const double t = 1.25, dt = 1.0 / 30.0;
  BufferSet all{true, true, true, true};
  Rendered r = render(*backend_, bundledScene(), t, dt, optionsFor(false, true), all, chain);
  ASSERT_EQ(r.velocity.size(), size_t(kW) * kH * 4);
  const glm::dmat4 viewProj = glm::dmat4(r.frame.proj) * glm::dmat4(r.frame.view);
  const glm::dvec3 moverNow = toVec(spec::kMoverStart) + glm::dvec3(spec::kMoverSpeed * t, 0.0, 0.0);
  const glm::dvec3 spinnerCentre = toVec(spec::kSpinnerPosition);
  const double spinnerRadius = std::sqrt(std::pow(spec::kSpinnerBarLength / 2, 2) +
                                         std::pow(spec::kSpinnerStemLength, 2) +
                                         std::pow(spec::kSpinnerThickness, 2));
  size_t mover = 0, spinner = 0;
  double worst = 0.0, worstRatio = 0.0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const float* v = &r.velocity[(size_t(y) * kW + x) * 4];
      const double d = r.depth[(size_t(y) * kW + x) * 4];
      if (!(d > 0.0) || v[2] != 1.0f) continue;
      const glm::dvec3 p = worldAt(r.frame, x, y, d);
      glm::dvec3 prev;
      const glm::dvec3 m = glm::abs(p - moverNow);
      const double half = spec::kMoverSize / 2 + 1e-3;
      if (m.x <= half && m.y <= half && m.z <= half) {
        prev = p - glm::dvec3(spec::kMoverSpeed * dt, 0.0, 0.0);
        ++mover;
      } else if (glm::length(p - spinnerCentre) <= spinnerRadius + 1e-3) {
        const double a = -spec::kSpinRate * dt;  // rotate back by one frame about +Y
        const glm::dvec3 q = p - spinnerCentre;
        prev = spinnerCentre + glm::dvec3(std::cos(a) * q.x + std::sin(a) * q.z, q.y,
                                          -std::sin(a) * q.x + std::cos(a) * q.z);
        ++spinner;
      } else {
        continue;
      }
      const glm::dvec2 expected = toPixels(viewProj, p) - toPixels(viewProj, prev);
      const double err = glm::length(glm::dvec2(v[0], v[1]) - expected);
      const double bound = glm::length(expected) * std::ldexp(1.0, -10) + 2e-3;
      worst = std::max(worst, err);
      worstRatio = std::max(worstRatio, err / bound);
      ASSERT_LE(err, bound) << "pixel " << x << "," << y << " expected (" << expected.x << ", " << expected.y
                            << ") got (" << v[0] << ", " << v[1] << ")";
    }
  std::printf("[%s] analytic velocity: %zu mover px, %zu spinner px, max error %.3g px (%.2f of bound)\n",
              GetParam().c_str(), mover, spinner, worst, worstRatio);
  EXPECT_GT(mover, 20u);
  EXPECT_GT(spinner, 20u);
}

// Nothing moves and the camera is still: velocity is exactly 0 everywhere
// (current and previous matrices and vertices are bitwise equal).
TEST_P(DemoSceneTest, StillSceneAndCameraGiveZeroVelocity) {
  Chain chain(backend_->device(), registry_);
  Rendered r = render(*backend_, bundledScene(), 2.0, 1.0 / 30.0, optionsFor(true, true),
                      BufferSet{false, false, true, false}, chain);
  ASSERT_EQ(r.velocity.size(), size_t(kW) * kH * 4);
  size_t drawn = 0;
  for (size_t i = 0; i < r.velocity.size(); i += 4) {
    ASSERT_EQ(r.velocity[i], 0.0f) << "pixel " << i / 4;
    ASSERT_EQ(r.velocity[i + 1], 0.0f) << "pixel " << i / 4;
    drawn += r.velocity[i + 2] == 1.0f;
  }
  std::printf("[%s] still scene: %zu drawn px, velocity exactly 0\n", GetParam().c_str(), drawn);
  EXPECT_GT(drawn, size_t(kW) * kH / 4);
}

std::array<double, 16> rowMajor(const glm::dmat4& m) {
  std::array<double, 16> a{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a[size_t(r * 4 + c)] = m[c][r];  // glm indexes [column][row]
  return a;
}

// Camera motion reconstructed from depth (motion_blur_velocity, source =
// depth, output = velocity) against the renderer's velocity buffer, on the
// bundled scene frozen in place under its moving camera: the two compute the
// same motion two ways (the renderer from both frames' vertices and matrices,
// the effect from this frame's depth and the two view-projections).
// Bound: both are stored in RGBA16F (one truncated fp16 step each: |v| 2^-10)
// plus the reconstruction's fp32 error (3e-5 px measured by the effect's own
// tests): |error| <= |v| 2^-9 + 1e-3 px.
TEST_P(DemoSceneTest, CameraVelocityFromDepthMatchesTheBuffer) {
  auto made = FrameBuilder::create(bundledScene());
  ASSERT_TRUE(made.ok()) << made.error().describe();
  ASSERT_TRUE(backend_->setScene(made->renderScene()).ok());
  FrameDesc frame;
  const double t = 2.0, dt = 1.0 / 10.0;  // a long step: a few pixels of camera motion
  made->frame(t, dt, optionsFor(true, false), frame);
  const glm::dmat4 viewProj(viewProjOf(frame.proj, frame.view));
  Chain chain(backend_->device(), registry_);
  auto h = chain.insert("motion_blur_velocity",
                        {{"source", std::string("depth")},
                         {"output", std::string("velocity")},
                         {"inv_view_proj", rowMajor(glm::inverse(viewProj))},
                         {"prev_view_proj", rowMajor(glm::dmat4(frame.prevViewProj))}});
  ASSERT_TRUE(h.ok()) << h.error().describe();
  const BufferSet buffers{true, false, true, false};  // depth for the effect, velocity to compare
  auto result = backend_->frame(frame, buffers, kW, kH, chain, t, dt);
  ASSERT_TRUE(result.ok()) << result.error().describe();
  ASSERT_EQ(result->outputFormat, Format::RGBA16F);
  std::vector<uint8_t> bytes(size_t(kW) * kH * 8);
  ASSERT_TRUE(backend_->device().download(result->output, bytes).ok());
  std::vector<float> buffer;
  ASSERT_TRUE(backend_->readBuffer(demo::SceneBuffer::Velocity, buffer).ok());
  size_t compared = 0;
  double worst = 0.0, fastest = 0.0;
  for (size_t i = 0; i < size_t(kW) * kH; ++i) {
    if (buffer[i * 4 + 2] != 1.0f) continue;  // sky: the buffer has no motion to compare
    uint16_t hx, hy;
    std::memcpy(&hx, &bytes[i * 8], 2);
    std::memcpy(&hy, &bytes[i * 8 + 2], 2);
    const glm::dvec2 reconstructed(halfToFloat(hx), halfToFloat(hy));
    const glm::dvec2 rendered(buffer[i * 4], buffer[i * 4 + 1]);
    const double err = glm::length(reconstructed - rendered);
    const double bound = glm::length(rendered) * std::ldexp(1.0, -9) + 1e-3;
    worst = std::max(worst, err);
    fastest = std::max(fastest, glm::length(rendered));
    ++compared;
    ASSERT_LE(err, bound) << "pixel " << i % kW << "," << i / kW << ": buffer (" << rendered.x << ", "
                          << rendered.y << "), from depth (" << reconstructed.x << ", " << reconstructed.y << ")";
  }
  std::printf("[%s] camera velocity from depth vs buffer: %zu px, max |v| %.2f px, max error %.3g px\n",
              GetParam().c_str(), compared, fastest, worst);
  EXPECT_GT(compared, size_t(kW) * kH / 2);
  EXPECT_GT(fastest, 0.5);
}

// Depth: a ground pixel's depth puts it back on the ground plane (y = 0),
// and sky pixels hold 0 (the background convention). Bound: fp32 depth, 1e-5
// relative, times the distance.
TEST_P(DemoSceneTest, DepthPutsGroundPixelsOnTheGround) {
  Chain chain(backend_->device(), registry_);
  Rendered r = render(*backend_, bundledScene(), 0.5, 1.0 / 30.0, optionsFor(true, true),
                      BufferSet{true, true, false, true}, chain);
  ASSERT_EQ(r.depth.size(), size_t(kW) * kH * 4);
  size_t ground = 0, sky = 0;
  double worst = 0.0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const double d = r.depth[(size_t(y) * kW + x) * 4];
      const float* n = &r.normals[(size_t(y) * kW + x) * 4];
      if (d == 0.0) {
        ++sky;
        EXPECT_EQ(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 0.0f);
        continue;
      }
      const glm::dvec3 p = worldAt(r.frame, x, y, d);
      if (std::abs(p.y) > 0.02) continue;  // not the ground (objects stand on it; the hot plate is 0.05 high)
      // a ground pixel: the normal points up in world space
      const glm::dvec3 nv(n[0], n[1], n[2]);
      const glm::dvec3 nw = glm::transpose(glm::dmat3(r.frame.view)) * nv;
      if (nw.y < 0.99) continue;
      ++ground;
      worst = std::max(worst, std::abs(p.y) / d);
      EXPECT_LE(std::abs(p.y), 1e-5 * d + 1e-5) << x << "," << y;
    }
  std::printf("[%s] depth: %zu ground px back on y = 0 within %.3g of depth, %zu sky px = 0\n",
              GetParam().c_str(), ground, worst, sky);
  EXPECT_GT(ground, 100u);
}

// Only what the chain asks for: four chains, the renderer's attachments
// counted, and a change of chain at run time changes what is drawn.
TEST_P(DemoSceneTest, RendersOnlyTheBuffersTheChainAsksFor) {
  struct Case {
    const char* effect;
    std::vector<std::string> attachments;
  };
  const Case cases[] = {
      {"sepia", {"color", "zbuffer"}},
      {"depth_of_field", {"color", "depth", "zbuffer"}},
      {"motion_blur_velocity", {"color", "velocity", "zbuffer"}},
      {"edges_depth_normal", {"color", "depth", "normals", "zbuffer"}},
      {"heat_shimmer:mask=scene", {"color", "masks", "zbuffer"}},
  };
  auto made = FrameBuilder::create(bundledScene());
  ASSERT_TRUE(made.ok()) << made.error().describe();
  FrameBuilder& builder = *made;
  ASSERT_TRUE(backend_->setScene(builder.renderScene()).ok());
  FrameDesc frame;
  builder.frame(1.0, 1.0 / 30.0, optionsFor(false, false), frame);
  for (const Case& c : cases) {
    Chain chain(backend_->device(), registry_);
    auto spec = support::parseEffectSpec(c.effect);
    ASSERT_TRUE(spec.ok());
    auto inserted = support::insertEffectSpecs(chain, registry_, {*spec});
    ASSERT_TRUE(inserted.ok()) << inserted.error().describe();
    auto plan = chain.plan(TextureDesc{kW, kH, kColorFormat});
    ASSERT_TRUE(plan.ok());
    const BufferSet buffers = buffersFor(plan->inputs);
    const uint32_t createdBefore = backend_->stats().attachmentsCreated;
    auto result = backend_->frame(frame, buffers, kW, kH, chain, 1.0, 1.0 / 30.0);
    ASSERT_TRUE(result.ok()) << c.effect << ": " << result.error().describe();
    const RenderStats& st = backend_->stats();
    std::string drawn;
    for (const auto& a : st.attachments) drawn += a + " ";
    std::printf("[%s] chain %-24s -> attachments: %s(%u live, %u created this frame), %u pass(es), %u draws\n",
                GetParam().c_str(), c.effect, drawn.c_str(), st.attachmentsLive,
                st.attachmentsCreated - createdBefore, st.scenePasses, st.drawCalls);
    EXPECT_EQ(st.attachments, c.attachments) << c.effect;
    EXPECT_EQ(st.attachmentsLive, c.attachments.size()) << c.effect;
    EXPECT_EQ(st.scenePasses, 1u);
    // The same chain again: nothing is created.
    const uint32_t created = st.attachmentsCreated;
    ASSERT_TRUE(backend_->frame(frame, buffers, kW, kH, chain, 1.0, 1.0 / 30.0).ok());
    EXPECT_EQ(backend_->stats().attachmentsCreated, created) << c.effect;
  }
}

// The headless run as a user starts it: frames, contact sheet, PFM dumps.
TEST_P(DemoSceneTest, HeadlessRunWritesFramesSheetAndBuffers) {
  const fs::path out = fs::temp_directory_path() / ("postfx_demo_headless_" + GetParam());
  fs::remove_all(out);
  DemoArgs args;
  args.backend = GetParam();
  args.headless = true;
  args.frames = 3;
  args.width = 64;
  args.height = 40;
  args.out = out.string();
  args.dumpBuffers = true;
  args.validation = true;
  args.effects = {*support::parseEffectSpec("motion_blur_velocity"), *support::parseEffectSpec("depth_of_field")};
  backend_.reset();  // the run makes its own
  ASSERT_EQ(runHeadless(args), 0);
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%04d", i);
    EXPECT_TRUE(fs::exists(out / (std::string(name) + ".png"))) << name;
    for (const char* b : {"color", "depth", "velocity"}) {
      const fs::path pfm = out / (std::string(name) + "_" + b + ".pfm");
      ASSERT_TRUE(fs::exists(pfm)) << pfm;
      std::ifstream in(pfm, std::ios::binary);
      std::string magic;
      uint32_t w = 0, h = 0;
      double scale = 0;
      in >> magic >> w >> h >> scale;
      EXPECT_EQ(w, 64u);
      EXPECT_EQ(h, 40u);
      EXPECT_EQ(scale, -1.0);
      const size_t channels = std::string(b) == "depth" ? 1 : 3;
      EXPECT_EQ(fs::file_size(pfm), size_t(in.tellg()) + 1 + 64 * 40 * 4 * channels) << pfm;
    }
    EXPECT_FALSE(fs::exists(out / (std::string(name) + "_normals.pfm"))) << "normals were not asked for";
  }
  EXPECT_TRUE(fs::exists(out / "contact_sheet.png"));
}

// The Khronos samples (skinning, morphing, node animation) load, animate and
// render with non-zero velocity where they move. Skipped without the folder.
TEST_P(DemoSceneTest, SampleModelsAnimateWithVelocity) {
  const fs::path dir = POSTFX_SAMPLE_GLTF_DIR;
  if (!fs::exists(dir)) GTEST_SKIP() << "sample models not found at " << dir << " (set POSTFX_SAMPLE_GLTF_DIR to a folder of Khronos samples)";
  for (const char* file : {"BoxAnimated.gltf", "SimpleMorph.gltf", "SimpleSkin.gltf"}) {
    auto scene = loadGltf((dir / file).string());
    ASSERT_TRUE(scene.ok()) << scene.error().describe();
    Chain chain(backend_->device(), registry_);
    double maxSpeed = 0.0;
    for (double t : {0.3, 0.9}) {
      Rendered r = render(*backend_, *scene, t, 1.0 / 30.0, optionsFor(false, true), BufferSet{true, false, true, false},
                          chain);
      for (size_t i = 0; i < r.velocity.size(); i += 4)
        maxSpeed = std::max(maxSpeed, std::hypot(double(r.velocity[i]), double(r.velocity[i + 1])));
    }
    std::printf("[%s] %s: max |velocity| %.3f px/frame\n", GetParam().c_str(), file, maxSpeed);
    EXPECT_GT(maxSpeed, 0.05) << file;
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, DemoSceneTest, ::testing::Values("vulkan", "gl"), backendName);

// A full frame of the bundled scene through a chain that reads every buffer,
// on GL and on Vulkan: every scene buffer and the final output compared.
//
// The bound, and why it is not 0: the two renderers draw the same vertices
// with the same SPIR-V, matrices and state, and coverage is identical (the
// masks buffer, a pure per-material coverage value, matches bit for bit), but
// llvmpipe's GL and Vulkan front ends set up attribute interpolation
// differently: the same varying comes out one fp32 ulp apart on some pixels
// (measured for TEXCOORD0 by CrossBackendInterpolation). What that does to
// each buffer, and the bound asserted:
// - colour: the ground's texture coordinates reach 60 (the texture repeats),
//   where one fp32 ulp moves the sampler's 8-bit sub-texel weight by a step:
//   up to 1/256 of a texel difference (<= 1) plus one fp16 ulp: <= 2^-8;
// - depth: a few fp32 ulps of the interpolated view z: <= 2e-6 relative;
// - normals: one fp16 step of a unit vector's component: <= 2^-11;
// - velocity: one fp16 step at the scene's speeds (< 8 px): <= 2^-10 px;
// - masks: 0; the 8-bit output: <= 1 LSB on <= 2 % of the pixels.
TEST(DemoCrossBackend, FullFrameGlMatchesVulkan) {
  auto vk = makeBackend("vulkan"), gl = makeBackend("gl");
  ASSERT_TRUE(vk && gl);
  Registry registry = Registry::withBuiltins();
  const char* effects[] = {"motion_blur_velocity", "edges_depth_normal", "heat_shimmer:mask=scene",
                           "plasma_glass", "depth_of_field", "tonemap"};
  std::vector<support::EffectSpec> specs;
  for (const char* e : effects) specs.push_back(*support::parseEffectSpec(e));
  Chain vkChain(vk->device(), registry), glChain(gl->device(), registry);
  ASSERT_TRUE(support::insertEffectSpecs(vkChain, registry, specs).ok());
  ASSERT_TRUE(support::insertEffectSpecs(glChain, registry, specs).ok());
  const BufferSet all{true, true, true, true};
  Rendered a = render(*vk, bundledScene(), 1.5, 1.0 / 30.0, optionsFor(false, false), all, vkChain);
  Rendered b = render(*gl, bundledScene(), 1.5, 1.0 / 30.0, optionsFor(false, false), all, glChain);
  auto compare = [&](const char* what, const std::vector<float>& x, const std::vector<float>& y, double absBound,
                     double relBound) {
    ASSERT_EQ(x.size(), y.size()) << what;
    size_t differ = 0;
    double worst = 0.0, worstRatio = 0.0;
    for (size_t i = 0; i < x.size(); i += 4) {
      bool d = false;
      for (int c = 0; c < 4; ++c) {
        if (x[i + c] == y[i + c]) continue;
        d = true;
        const double e = std::abs(double(x[i + c]) - double(y[i + c]));
        const double bound = absBound + relBound * std::max(std::abs(double(x[i + c])), std::abs(double(y[i + c])));
        worst = std::max(worst, e);
        worstRatio = std::max(worstRatio, e / bound);
      }
      differ += d;
    }
    std::printf("GL vs Vulkan %-9s: %5zu of %zu px differ, max %.3g (%.2f of bound)\n", what, differ, x.size() / 4,
                worst, worstRatio);
    EXPECT_LE(worstRatio, 1.0) << what;
  };
  compare("color", a.color, b.color, std::ldexp(1.0, -8), 0.0);
  compare("depth", a.depth, b.depth, 0.0, 2e-6);
  compare("normals", a.normals, b.normals, std::ldexp(1.0, -11), 0.0);
  compare("velocity", a.velocity, b.velocity, std::ldexp(1.0, -10), 0.0);
  compare("masks", a.masks, b.masks, 1e-30, 0.0);
  ASSERT_EQ(a.output.size(), b.output.size());
  size_t differ = 0;
  int worst = 0;
  for (size_t i = 0; i < a.output.size(); i += 4) {
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a.output[i + c]) - int(b.output[i + c])));
    differ += d > 0;
    worst = std::max(worst, d);
  }
  std::printf("GL vs Vulkan output   : %5zu of %zu px differ, max %d LSB\n", differ, a.output.size() / 4, worst);
  EXPECT_LE(worst, 1);
  EXPECT_LE(differ, a.output.size() / 4 / 50);
  for (auto* be : {vk.get(), gl.get()})
    for (const auto& m : be->debugMessages()) ADD_FAILURE() << be->name() << " debug message: " << m;
}

// A broken scene file: one error naming the file, nothing rendered.
TEST(DemoSession, BrokenSceneIsRefusedWithItsName) {
  const fs::path bad = fs::temp_directory_path() / "postfx_demo_broken.gltf";
  std::ofstream(bad) << "{\"asset\": {\"version\": \"2.0\"}, \"scenes\": [";
  auto backend = makeBackend("vulkan");
  ASSERT_TRUE(backend);
  DemoArgs args;
  args.scene = bad.string();
  auto session = DemoSession::create(args, *backend);
  ASSERT_FALSE(session.ok());
  const std::string message = session.error().describe();
  std::printf("broken scene: %s\n", message.c_str());
  EXPECT_NE(message.find("postfx_demo_broken.gltf"), std::string::npos) << message;
}

}  // namespace
