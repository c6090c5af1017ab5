// Texture perturbation (EFFECTS.md §6) on every backend against the double
// references (reference_perturbation.cpp): heat shimmer with a soft alpha
// mask at several times, mask off; zero mask is the identity exactly; the
// plan says the effect reads time; amount 0 is culled.
//
// Tolerance: RGBA8 2 LSB. The GPU's sin/cos (Mesa's polynomial, ~1e-6 rad)
// moves an offset by ~1e-5 px at amount 3; the sampler's 8-bit sub-texel
// weights move each bilinear fetch by ≤ 1/512 of the local contrast (≤ 0.5
// LSB); then the write rounds.
#include <gtest/gtest.h>

#include <cmath>

#include "postfx/support/test_images.hpp"
#include "reference/reference_perturbation.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

class PerturbationTest : public BackendTest {
 protected:
  Image run(const Image& in, const ParamOverrides& params, double time) {
    Chain chain(device(), testRegistry());
    EXPECT_TRUE(chain.insert("heat_shimmer", params).ok());
    const TextureHandle t = upload(in);
    auto out = chain.apply({t, time, 1.0 / 60});
    EXPECT_TRUE(out.ok()) << out.error().describe();
    Image img = out.ok() ? download(*out) : Image{};
    device().destroyTexture(t);
    return img;
  }

};


// The photo-like image with a soft heat mask in alpha: a Gaussian blob.
PixelsD withHeatMask(PixelsD p) {
  for (uint32_t y = 0; y < p.height; ++y)
    for (uint32_t x = 0; x < p.width; ++x) {
      const double dx = (x - p.width * 0.5) / (p.width * 0.25), dy = (y - p.height * 0.6) / (p.height * 0.25);
      p.at(x, y)[3] = std::exp(-(dx * dx + dy * dy));
    }
  return p;
}

TEST_P(PerturbationTest, HeatShimmerMatchesReference) {
  const Image in = encode(withHeatMask(support::photoLike(96, 64)), Format::RGBA8_UNORM);
  for (const double time : {0.0, 0.37, 2.5}) {
    for (const char* mask : {"alpha", "none"}) {
      const Image gpu = run(in, {{"mask", std::string(mask)}, {"amount", 4.0}}, time);
      reference::HeatShimmerParams rp;
      rp.mask = mask;
      rp.amount = 4.0;
      const Difference d = compare(gpu, encode(reference::heatShimmer(decode(in), rp, time), Format::RGBA8_UNORM));
      std::cout << "  t=" << time << " mask " << mask << ": " << describe(d) << "\n";
      EXPECT_LE(d.maxLsb, 2.0) << describe(d);
    }
  }
}

TEST_P(PerturbationTest, ZeroMaskIsTheIdentityExactly) {
  PixelsD p = support::photoLike(64, 40);
  for (size_t i = 3; i < p.rgba.size(); i += 4) p.rgba[i] = 0.0;
  const Image in = encode(p, Format::RGBA8_UNORM);
  EXPECT_TRUE(run(in, {}, 1.25).bytes == in.bytes);
}

TEST_P(PerturbationTest, ReadsTimeAndAmountZeroIsCulled) {
  Chain chain(device(), testRegistry());
  auto h = chain.insert("heat_shimmer");
  ASSERT_TRUE(h.ok());
  auto plan = chain.plan({32, 16, Format::RGBA8_UNORM});
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->inputs.time);
  ASSERT_TRUE(chain.setParam(*h, "amount", 0.0).ok());
  plan = chain.plan({32, 16, Format::RGBA8_UNORM});
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->passes.empty());
}

INSTANTIATE_TEST_SUITE_P(Backends, PerturbationTest, ::testing::ValuesIn(backendNames()), backendParamName);

}  // namespace
}  // namespace postfx::testing
