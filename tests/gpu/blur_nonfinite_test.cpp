// gaussian_blur with one NaN pixel, or one +Inf pixel, in a finite image
// (issue 3: "stay contained as documented"). The blur does not sanitise
// (docs/effects.md): a non-finite value spreads over exactly the pixels whose
// passes read it, and nowhere else. This test computes that footprint from the
// passes and checks, on every backend, RGBA16F and RGBA32F, discrete and linear
// sampling, downsample 1 and 2:
//   outside the footprint: every pixel bit-identical to the blur of the image
//     without the bad pixel (nothing leaks, not even through the fp32
//     intermediates);
//   in the footprint's core (the pixels that read the bad texel with a non-zero
//     weight): every channel non-finite (NaN for a NaN; for +Inf: +Inf with
//     discrete sampling at full resolution, where only positive weights meet
//     it; linear filtering may turn it into NaN, see below);
//   what lies between the core and the footprint is printed.
// The footprint along one axis, for a pixel at x (r = ceil(k·σ') the radius at
// the blur's resolution, σ' = σ / downsample):
//   down (downsample 2): the texel whose exact-partition block holds x;
//   horizontal/vertical, discrete: offsets -r..r along the pass's axis;
//   linear: each tap pair is one bilinear fetch at offset o (Rákos), which
//     reads texels floor(o) and floor(o) + 1 — for an integer o (the last
//     pair when r is odd: o = r, its partner's weight 0) that includes r + 1
//     at weight 0, and fp rounding of the coordinate may move it by one, so
//     {o - 1, o, o + 1} is counted; and across the pass's axis the fetch sits
//     on a texel centre, i.e. it also reads the next row/column at weight 0
//     (counted as -1..+1). 0 · NaN and 0 · Inf are NaN, so weight-0 reads are
//     part of the footprint: it is |dx| <= r (+1 with linear sampling) and
//     likewise dy, not |d| <= r;
//   up (downsample 2): every pixel whose bilinear fetch (weights 1/4, 3/4,
//     never 0) reads a texel of the above.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <tuple>

#include "postfx/support/test_images.hpp"
#include "reference/reference_effects.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

using Mask = std::vector<bool>;

// out[p] = in[clamp(p + d)] for any d of `offsets` (a pass reading those offsets).
Mask taps(const Mask& in, const std::vector<int>& offsets) {
  const int n = int(in.size());
  Mask out(in.size(), false);
  for (int p = 0; p < n; ++p)
    for (int d : offsets) out[size_t(p)] = out[size_t(p)] || in[size_t(std::clamp(p + d, 0, n - 1))];
  return out;
}

// resample.hlsl's `down`: texel p averages the block [floor(p·n/m), floor((p+1)·n/m)).
Mask down(const Mask& in, int m) {
  const int n = int(in.size());
  Mask out(size_t(m), false);
  for (int p = 0; p < m; ++p) {
    const int first = int(int64_t(p) * n / m);
    const int last = std::max(first + 1, std::min(int(int64_t(p + 1) * n / m), n));
    for (int q = first; q < last; ++q) out[size_t(p)] = out[size_t(p)] || in[size_t(q)];
  }
  return out;
}

// resample.hlsl's `up`: bilinear at the output texel's centre, both taps.
Mask up(const Mask& in, int n) {
  const int m = int(in.size());
  Mask out(size_t(n), false);
  for (int x = 0; x < n; ++x) {
    const double u = (x + 0.5) * m / double(n) - 0.5;
    const int i0 = std::clamp(int(std::floor(u)), 0, m - 1), i1 = std::clamp(int(std::floor(u)) + 1, 0, m - 1);
    out[size_t(x)] = in[size_t(i0)] || in[size_t(i1)];
  }
  return out;
}

struct Case {
  std::string sampling;
  int downsample;
  double sigma;
  std::string quality = "3sigma";
  int radius() const { return int(reference::gaussianWeights({sigma / downsample, quality}).size() / 2); }
  std::string id() const {
    std::ostringstream s;
    s << sampling << " downsample " << downsample << " sigma " << sigma << " (r = " << radius() << ")";
    return s.str();
  }
};

// The offsets along a pass's own axis it may read: all (`core` false) or only
// those read with a non-zero weight (`core` true, then -r..r for both samplings).
std::vector<int> alongOffsets(const Case& c, bool core) {
  const int r = c.radius();
  std::vector<int> d;
  for (int i = -r; i <= r; ++i) d.push_back(i);
  if (c.sampling != "linear" || core) return d;
  const double s = c.sigma / c.downsample;
  auto w = [&](int i) { return i > r ? 0.0 : std::exp(-double(i) * i / (2 * s * s)); };
  for (int i = 1; i <= r; i += 2) {  // the generator's pairs (i, i + 1)
    const double o = (i * w(i) + (i + 1) * w(i + 1)) / (w(i) + w(i + 1));
    const double f = std::floor(o);
    const bool integer = std::fabs(o - std::round(o)) < 1e-6;
    const std::vector<int> read = integer ? std::vector<int>{int(std::round(o)) - 1, int(std::round(o)), int(std::round(o)) + 1}
                                          : std::vector<int>{int(f), int(f) + 1};
    for (int k : read) d.push_back(k), d.push_back(-k);  // x - o reads floor(x - o) = -floor(o) - 1 and -floor(o)
  }
  return d;
}

// The pixels along one axis (of n) whose output may depend on pixel x.
Mask footprint(int x, int n, const Case& c, bool core) {
  Mask s(size_t(n), false);
  s[size_t(x)] = true;
  const int m = std::max(1, int(std::ceil(double(n) / c.downsample)));
  if (c.downsample > 1) s = down(s, m);
  s = taps(s, alongOffsets(c, core));
  if (c.sampling == "linear" && !core) s = taps(s, {-1, 0, 1});  // the other pass, across its axis
  if (c.downsample > 1) s = up(s, n);
  return s;
}

std::pair<int, int> extent(const Mask& m, int x) {
  int lo = x, hi = x;
  for (int i = 0; i < int(m.size()); ++i)
    if (m[size_t(i)]) lo = std::min(lo, i), hi = std::max(hi, i);
  return {lo - x, hi - x};
}

using Param = std::tuple<std::string, std::string>;  // backend, sampling
class BlurNonFinite : public ::testing::TestWithParam<Param> {
 protected:
  TestBackend& backend() { return sharedBackend(std::get<0>(GetParam())); }
  const std::string& sampling() { return std::get<1>(GetParam()); }
};

TEST_P(BlurNonFinite, OnePixelStaysInsideItsFootprint) {
  DebugMessageGuard guard(backend());
  constexpr uint32_t W = 64, H = 48;
  constexpr int PX = 31, PY = 23;
  const PixelsD clean = support::photoLike(W, H, 6.0);
  // sigma 1.5: r = 5 (odd: the linear path's last pair sits on a texel) at
  // full resolution, 3 at 1/2; sigma 4: r = 12, 6 (even).
  for (int downsample : {1, 2})
    for (double sigma : {1.5, 4.0})
      for (Format f : {Format::RGBA16F, Format::RGBA32F})
        for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
          const Case c{sampling(), downsample, sigma};
          const EffectStep step{"gaussian_blur",
                                {{"sigma", sigma}, {"sampling", sampling()}, {"downsample", std::to_string(downsample)}}};
          PixelsD dirty = clean;
          for (int k = 0; k < 4; ++k) dirty.at(PX, PY)[k] = bad;
          const Image a = runChain(backend().device(), testRegistry(), encode(clean, f), {step});
          const Image b = runChain(backend().device(), testRegistry(), encode(dirty, f), {step});
          ASSERT_FALSE(a.bytes.empty());
          ASSERT_FALSE(b.bytes.empty());
          const PixelsD pa = decode(a), pb = decode(b);
          const Mask fx = footprint(PX, W, c, false), fy = footprint(PY, H, c, false);
          const Mask cx = footprint(PX, W, c, true), cy = footprint(PY, H, c, true);
          const size_t bpp = bytesPerPixel(f);
          size_t outside = 0, leaked = 0, inside = 0, coreCount = 0, coreFinite = 0, nan = 0, posInf = 0, negInf = 0,
                 finiteChanged = 0, unchanged = 0, coreNotPosInf = 0;
          Mask changedX(W, false), changedY(H, false);
          for (uint32_t y = 0; y < H; ++y)
            for (uint32_t x = 0; x < W; ++x) {
              const bool same = std::memcmp(&a.bytes[(size_t(y) * W + x) * bpp], &b.bytes[(size_t(y) * W + x) * bpp], bpp) == 0;
              if (!same) changedX[x] = true, changedY[y] = true;
              if (!(fx[x] && fy[y])) {
                ++outside;
                if (!same && leaked++ < 5) ADD_FAILURE() << c.id() << " " << toString(f) << ": " << bad << " leaked to " << x << "," << y;
                continue;
              }
              ++inside;
              const double* v = pb.at(x, y);
              bool anyNaN = false, allPosInf = true, allFinite = true;
              for (int k = 0; k < 4; ++k) {
                anyNaN |= std::isnan(v[k]);
                allPosInf &= std::isinf(v[k]) && v[k] > 0;
                allFinite &= std::isfinite(v[k]);
                negInf += std::isinf(v[k]) && v[k] < 0;
              }
              nan += anyNaN;
              posInf += allPosInf;
              finiteChanged += allFinite && !same;
              unchanged += same;
              if (cx[x] && cy[y]) {
                ++coreCount;
                for (int k = 0; k < 4; ++k) {
                  if (std::isfinite(v[k]) && coreFinite++ < 5)
                    ADD_FAILURE() << c.id() << " " << toString(f) << ": " << bad << " at " << x << "," << y
                                  << " channel " << k << " came out finite (" << v[k] << ") in the core";
                  if (std::isnan(bad)) {
                    EXPECT_TRUE(std::isnan(v[k])) << c.id() << " at " << x << "," << y;
                  }
                }
                coreNotPosInf += !allPosInf;
              }
            }
          if (std::isinf(bad) && sampling() == "discrete" && downsample == 1) {
            EXPECT_EQ(coreNotPosInf, 0u) << c.id() << " " << toString(f) << ": +Inf meets positive weights only";
          }
          const auto [fx0, fx1] = extent(fx, PX);
          const auto [fy0, fy1] = extent(fy, PY);
          const auto [cx0, cx1] = extent(cx, PX);
          const auto [cy0, cy1] = extent(cy, PY);
          const auto [ox0, ox1] = extent(changedX, PX);
          const auto [oy0, oy1] = extent(changedY, PY);
          std::cout << "  [blur-nonfinite] " << std::get<0>(GetParam()) << " " << c.id() << " " << toString(f) << " "
                    << (std::isnan(bad) ? "NaN" : "+Inf") << ": footprint dx " << fx0 << ".." << fx1 << " dy " << fy0
                    << ".." << fy1 << " (" << inside << " px; core dx " << cx0 << ".." << cx1 << " dy " << cy0 << ".."
                    << cy1 << ", " << coreCount << " px), changed dx " << ox0 << ".." << ox1 << " dy " << oy0 << ".."
                    << oy1 << "; inside: NaN " << nan << ", +Inf " << posInf << ", -Inf channels " << negInf
                    << ", finite changed " << finiteChanged << ", unchanged " << unchanged << "; outside: " << leaked
                    << " of " << outside << " differ\n";
        }
}

std::string name(const ::testing::TestParamInfo<Param>& info) {
  return std::get<0>(info.param) + "_" + std::get<1>(info.param);
}

INSTANTIATE_TEST_SUITE_P(Backends, BlurNonFinite,
                         ::testing::Combine(::testing::ValuesIn(backendNames()),
                                            ::testing::Values(std::string("discrete"), std::string("linear"))),
                         name);

}  // namespace
}  // namespace postfx::testing
