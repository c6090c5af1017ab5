// Repeated passes (RepeatRule, effect.hpp) on every backend, with the test
// effect tests/effects/grow.pfx: each run adds 1/255 to red up to
// min(limit, x)/255, so after k runs pixel x holds min(k, limit, x) and the
// pass reaches its fixed point after `limit` runs; run limit+1 is the first
// that changes nothing. Checked: the run count and convergence the chain
// reports, the output after odd and even counts (ping-pong parity), the
// bound, check_every rounding, the fixed-count mode, the changed-pixel
// count, the plan's extra targets, and that parameters replan.
#include <gtest/gtest.h>

#include <algorithm>

#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

class RepeatTest : public BackendTest {
 protected:
  // Runs grow on a black w×h RGBA8 image; returns the output.
  Image run(Chain& chain, uint32_t w, uint32_t h) {
    Image black(w, h, Format::RGBA8_UNORM);
    auto tex = device().createTexture({w, h, Format::RGBA8_UNORM});
    EXPECT_TRUE(tex.ok());
    EXPECT_TRUE(device().upload(*tex, black.bytes).ok());
    auto out = chain.apply({*tex});
    EXPECT_TRUE(out.ok()) << out.error().describe();
    Image img(w, h, Format::RGBA8_UNORM);
    if (out.ok()) {
      EXPECT_TRUE(device().download(*out, img.bytes).ok());
    }
    device().destroyTexture(*tex);
    return img;
  }
  // Every pixel's red is min(runs, limit, x).
  void expectRuns(const Image& img, uint32_t runs, uint32_t limit) {
    size_t bad = 0;
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x)
        bad += img.bytes[(size_t(y) * img.width + x) * 4] != std::min({runs, limit, x});
    EXPECT_EQ(bad, 0u) << "pixels whose red is not min(" << runs << ", " << limit << ", x)";
  }
  IterationReport only(const Chain& chain) {
    EXPECT_EQ(chain.lastIterations().size(), 1u);
    if (chain.lastIterations().empty()) return {};
    const IterationReport r = chain.lastIterations()[0];
    std::cout << "  " << r.pass << ": " << r.iterations << " run(s) of at most " << r.bound << ", check every "
              << r.checkEvery << (r.converged ? ", converged" : ", not converged") << ", changed in the last check: "
              << r.changedLast << "\n";
    return r;
  }

};


TEST_P(RepeatTest, RunsUntilNothingChangesAndSaysSo) {
  for (const uint32_t limit : {5u, 6u}) {  // fixed point after an odd / even number of runs
    Chain chain(device(), testRegistry());
    ASSERT_TRUE(chain.insert("grow", {{"limit", int64_t(limit)}, {"check", int64_t(1)}}).ok());
    const Image out = run(chain, 37, 9);
    const IterationReport r = only(chain);
    EXPECT_EQ(r.pass, "grow.grow");
    EXPECT_EQ(r.iterations, limit + 1) << "limit runs change something, the next one nothing";
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.changedLast, 0u);
    EXPECT_EQ(r.bound, 64u);
    expectRuns(out, limit, limit);
  }
}

TEST_P(RepeatTest, ChecksOnlyEveryNthRun) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("grow", {{"limit", int64_t(5)}, {"check", int64_t(4)}}).ok());
  const Image out = run(chain, 37, 9);
  const IterationReport r = only(chain);
  EXPECT_EQ(r.iterations, 8u) << "checks after runs 4 (run 4 changed pixels) and 8 (run 8 changed none)";
  EXPECT_TRUE(r.converged);
  expectRuns(out, 8, 5);
}

TEST_P(RepeatTest, TheBoundStopsItAndTheReportSaysNotConverged) {
  for (const uint32_t bound : {3u, 4u}) {
    Chain chain(device(), testRegistry());
    ASSERT_TRUE(
        chain.insert("grow", {{"limit", int64_t(200)}, {"max_runs", int64_t(bound)}, {"check", int64_t(2)}}).ok());
    const Image out = run(chain, 300, 7);
    const IterationReport r = only(chain);
    EXPECT_EQ(r.iterations, bound);
    EXPECT_FALSE(r.converged);
    // The last run (checked because it is the last) changed every pixel with x >= bound.
    EXPECT_EQ(r.changedLast, uint64_t(300 - bound) * 7);
    expectRuns(out, bound, 200);
  }
}

TEST_P(RepeatTest, CheckEveryZeroRunsExactlyTheBound) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("grow", {{"limit", int64_t(2)}, {"max_runs", int64_t(7)}, {"check", int64_t(0)}}).ok());
  const Image out = run(chain, 16, 4);
  const IterationReport r = only(chain);
  EXPECT_EQ(r.iterations, 7u);
  EXPECT_EQ(r.checkEvery, 0u);
  EXPECT_FALSE(r.converged) << "never checked, so never known to be converged";
  expectRuns(out, 7, 2);
}

TEST_P(RepeatTest, CountsChangedPixelsExactlyAcrossDetectorLevels) {
  // 300×200: the detector goes 38×25 → 5×4 → 1×1; after run 10 (bound) the
  // pixels still changing are those with x >= 10 — 290·200 = 58,000.
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("grow", {{"limit", int64_t(255)}, {"max_runs", int64_t(10)}, {"check", int64_t(5)}}).ok());
  auto plan = chain.plan({300, 200, Format::RGBA8_UNORM});
  ASSERT_TRUE(plan.ok());
  std::cout << "  plan: " << plan->describe();
  ASSERT_EQ(plan->passes.size(), 2u);
  const PlanPass& grow = plan->passes[0];
  EXPECT_EQ(grow.maxIterations, 10u);
  EXPECT_EQ(grow.checkEvery, 5u);
  ASSERT_GE(grow.pingTarget, 0);
  EXPECT_NE(grow.pingTarget, grow.target) << "two ping-pong targets";
  ASSERT_EQ(grow.detectorTargets.size(), 3u);
  const TextureDesc levels[] = {{38, 25, Format::RGBA32F}, {5, 4, Format::RGBA32F}, {1, 1, Format::RGBA32F}};
  for (size_t i = 0; i < 3; ++i) {
    const TextureDesc& d = plan->targets[size_t(grow.detectorTargets[i])].desc;
    EXPECT_TRUE(d.width == levels[i].width && d.height == levels[i].height && d.format == Format::RGBA32F)
        << "level " << i << " is " << d.width << "x" << d.height;
  }
  run(chain, 300, 200);
  const IterationReport r = only(chain);
  EXPECT_EQ(r.iterations, 10u);
  EXPECT_EQ(r.changedLast, 58000u);
}

TEST_P(RepeatTest, ChangingTheBoundReplansAndTinyImagesWork) {
  Chain chain(device(), testRegistry());
  auto h = chain.insert("grow", {{"limit", int64_t(3)}, {"check", int64_t(1)}});
  ASSERT_TRUE(h.ok());
  for (const auto& [w, hgt] : {std::pair{1u, 1u}, std::pair{2u, 1u}, std::pair{3u, 517u}}) {
    const Image out = run(chain, w, hgt);
    const IterationReport r = only(chain);
    EXPECT_EQ(r.iterations, std::min(3u, w - 1) + 1) << w << "x" << hgt << ": the widest pixel needs min(3, w-1) runs";
    EXPECT_TRUE(r.converged);
    expectRuns(out, 3, 3);
  }
  ASSERT_TRUE(chain.setParam(*h, "max_runs", int64_t(2)).ok());
  const Image out = run(chain, 3, 517);
  const IterationReport r = only(chain);
  EXPECT_EQ(r.bound, 2u) << "the bound is read at planning time, so setting it replans";
  EXPECT_EQ(r.iterations, 2u);
  EXPECT_FALSE(r.converged);
  expectRuns(out, 2, 3);
}

TEST_P(RepeatTest, APassBetweenDoesNotOverwriteTheResult) {
  // limit 5, checked every run: 6 runs, so the result is in the second
  // ping-pong target; the rgba8 pass between may not be given that target.
  for (const uint32_t limit : {5u, 6u}) {
    Chain chain(device(), testRegistry());
    ASSERT_TRUE(chain.insert("grow_shared", {{"limit", int64_t(limit)}}).ok());
    auto plan = chain.plan({37, 9, Format::RGBA8_UNORM});
    ASSERT_TRUE(plan.ok());
    ASSERT_EQ(plan->passes.size(), 3u);
    EXPECT_NE(plan->passes[1].target, plan->passes[0].target);
    EXPECT_NE(plan->passes[1].target, plan->passes[0].pingTarget) << plan->describe();
    const Image out = run(chain, 37, 9);
    EXPECT_EQ(only(chain).iterations, limit + 1);
    expectRuns(out, limit, limit);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, RepeatTest, ::testing::ValuesIn(backendNames()), backendParamName);

}  // namespace
}  // namespace postfx::testing
