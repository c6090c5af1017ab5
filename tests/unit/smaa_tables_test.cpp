// smaa's generated tables without a GPU (definitions in generators.hpp):
// the area of orthogonal lines checked against hand-computed values, against
// a numerical integration of the definition, and for its symmetries; the
// table's layout; the search table's decode and its known steps.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "postfx/effect.hpp"
#include "postfx/generators.hpp"

using namespace postfx;

namespace {

constexpr int kNone = kSmaaCrossingNone, kDown = kSmaaCrossingDown, kUp = kSmaaCrossingUp, kBoth = kSmaaCrossingBoth;

int mirrored(int code) { return code == kDown ? kUp : code == kUp ? kDown : code; }

// The definition again, as a point function: y(t) of the reconstructed line
// (NAN where there is none), integrated below by the midpoint rule.
double lineAt(int cl, int cr, double d, double t) {
  const auto single = [](int c) { return c == kDown || c == kUp; };
  const auto side = [](int c) { return c == kDown ? -0.5 : 0.5; };
  const auto lerp = [](double a, double b, double f) { return a + (b - a) * f; };
  if (single(cl) && single(cr) && cl == cr) return t < d / 2 ? lerp(side(cl), 0, t / (d / 2)) : lerp(0, side(cr), (t - d / 2) / (d / 2));
  if (single(cl) && cr != kNone) return lerp(side(cl), -side(cl), t / d);
  if (single(cr) && cl != kNone) return lerp(-side(cr), side(cr), t / d);
  if (single(cl)) return t < d / 2 ? lerp(side(cl), 0, t / (d / 2)) : NAN;
  if (single(cr)) return t > d / 2 ? lerp(0, side(cr), (t - d / 2) / (d / 2)) : NAN;
  return NAN;
}

}  // namespace

TEST(SmaaArea, HandComputedValues) {
  // L down over one pixel: the triangle under (0, −½)→(½, 0), ½·½·½.
  EXPECT_DOUBLE_EQ(smaaOrthogonalArea(kDown, kNone, 0, 0).own, 0.125);
  EXPECT_DOUBLE_EQ(smaaOrthogonalArea(kDown, kNone, 0, 0).across, 0.0);
  // L down, the first of two pixels: (0, −½)→(1, 0) over [0, 1], ¼.
  EXPECT_DOUBLE_EQ(smaaOrthogonalArea(kDown, kNone, 0, 1).own, 0.25);
  EXPECT_DOUBLE_EQ(smaaOrthogonalArea(kDown, kNone, 1, 0).own, 0.0);  // the second half has no line
  // Z up→down over one pixel: a triangle on each side, ⅛ each.
  EXPECT_DOUBLE_EQ(smaaOrthogonalArea(kUp, kDown, 0, 0).own, 0.125);
  EXPECT_DOUBLE_EQ(smaaOrthogonalArea(kUp, kDown, 0, 0).across, 0.125);
  // U down, the middle one of three pixels: two triangles of ½·½·⅙.
  EXPECT_NEAR(smaaOrthogonalArea(kDown, kDown, 1, 1).own, 1.0 / 12.0, 1e-15);
  // Up: the neighbour's side.
  EXPECT_DOUBLE_EQ(smaaOrthogonalArea(kUp, kNone, 0, 0).across, 0.125);
}

TEST(SmaaArea, NoLineMeansNoArea) {
  for (const auto& [cl, cr] : {std::pair{kNone, kNone}, {kBoth, kBoth}, {kNone, kBoth}, {kBoth, kNone}})
    for (int l = 0; l < 40; ++l)
      for (int r = 0; r < 40; ++r) {
        const SmaaArea a = smaaOrthogonalArea(cl, cr, l, r);
        ASSERT_EQ(a.own, 0.0) << cl << cr << " " << l << "," << r;
        ASSERT_EQ(a.across, 0.0) << cl << cr << " " << l << "," << r;
      }
}

TEST(SmaaArea, SymmetriesAndTotals) {
  double worst = 0;
  for (int cl = 0; cl < 4; ++cl)
    for (int cr = 0; cr < 4; ++cr)
      for (int l = 0; l < 30; ++l)
        for (int r = 0; r < 30; ++r) {
          const SmaaArea a = smaaOrthogonalArea(cl, cr, l, r);
          // The line read backwards: the pattern and the distances swap.
          const SmaaArea back = smaaOrthogonalArea(cr, cl, r, l);
          // The line seen from across the border: down and up swap, and so do the sides.
          const SmaaArea across = smaaOrthogonalArea(mirrored(cl), mirrored(cr), l, r);
          worst = std::max({worst, std::fabs(a.own - back.own), std::fabs(a.across - back.across),
                            std::fabs(a.own - across.across), std::fabs(a.across - across.own)});
          ASSERT_GE(a.own, 0.0);
          ASSERT_GE(a.across, 0.0);
          ASSERT_LE(a.own + a.across, 0.5);
        }
  EXPECT_LE(worst, 1e-15);
  // A Z line of d pixels leaves d/8 on each side, an L line d/8 on its side
  // (a triangle of height ½ over d/2), a U line d/4.
  for (int d = 1; d < 60; ++d) {
    double zOwn = 0, zAcross = 0, lOwn = 0, uOwn = 0;
    for (int l = 0; l < d; ++l) {
      zOwn += smaaOrthogonalArea(kUp, kDown, l, d - 1 - l).own, zAcross += smaaOrthogonalArea(kUp, kDown, l, d - 1 - l).across;
      lOwn += smaaOrthogonalArea(kDown, kNone, l, d - 1 - l).own, uOwn += smaaOrthogonalArea(kDown, kDown, l, d - 1 - l).own;
    }
    EXPECT_NEAR(zOwn, d / 8.0, 1e-12) << d;
    EXPECT_NEAR(zAcross, d / 8.0, 1e-12) << d;
    EXPECT_NEAR(lOwn, d / 8.0, 1e-12) << d;
    EXPECT_NEAR(uOwn, d / 4.0, 1e-12) << d;
  }
}

TEST(SmaaArea, MatchesANumericalIntegrationOfTheDefinition) {
  double worst = 0;
  constexpr int kSamples = 4000;
  for (int cl = 0; cl < 4; ++cl)
    for (int cr = 0; cr < 4; ++cr)
      for (int l = 0; l < 7; ++l)
        for (int r = 0; r < 7; ++r) {
          const double d = l + r + 1;
          double own = 0, across = 0;
          for (int i = 0; i < kSamples; ++i) {
            const double y = lineAt(cl, cr, d, l + (i + 0.5) / kSamples);
            if (std::isnan(y)) continue;
            (y < 0 ? own : across) += std::fabs(y) / kSamples;
          }
          const SmaaArea a = smaaOrthogonalArea(cl, cr, l, r);
          worst = std::max({worst, std::fabs(a.own - own), std::fabs(a.across - across)});
        }
  // The midpoint rule is exact on linear pieces except the sample cells
  // holding a kink or a sign change: ≤ 2 · ½ · (1/kSamples) · ½.
  std::cout << "  [smaa_area] largest difference from the midpoint rule (" << kSamples << " samples): " << worst << "\n";
  EXPECT_LE(worst, 1.0 / kSamples);
}

TEST(SmaaArea, TableHoldsTheAreasInItsLayout) {
  const Generator* g = findGenerator("smaa_area");
  ASSERT_NE(g, nullptr);
  ResourceDesc r;
  r.width = 4 * kSmaaAreaTile + 4 * kSmaaDiagTile;
  r.height = 4 * kSmaaAreaTile;
  std::vector<float> rgba(size_t(r.width) * r.height * 4, -1.0f);
  g->generate(EffectDescription{}, r, {}, rgba);
  for (int cf = 0; cf < 4; ++cf)
    for (int cl = 0; cl < 4; ++cl)
      for (int f : {0, 3, 20})
        for (int l : {0, 5, 20}) {
          const size_t at = (size_t(cl * kSmaaDiagTile + l) * r.width + 4 * kSmaaAreaTile + size_t(cf * kSmaaDiagTile + f)) * 4;
          const SmaaArea a = smaaDiagonalArea(cf, cl, f, l);
          EXPECT_EQ(rgba[at], float(a.own));
          EXPECT_EQ(rgba[at + 1], float(a.across));
        }
  EXPECT_EQ(rgba[(size_t(4 * kSmaaDiagTile) * r.width + 4 * kSmaaAreaTile) * 4], 0.0f);  // below the diagonal tiles
  for (int cl = 0; cl < 4; ++cl)
    for (int cr = 0; cr < 4; ++cr)
      for (int l : {0, 1, 7, 31, 63, 64})
        for (int rr : {0, 2, 16, 63, 64}) {
          const size_t at = (size_t(cr * kSmaaAreaTile + rr) * r.width + size_t(cl * kSmaaAreaTile + l)) * 4;
          const SmaaArea a = smaaOrthogonalArea(cl, cr, l, rr);
          EXPECT_EQ(rgba[at], float(a.own));
          EXPECT_EQ(rgba[at + 1], float(a.across));
          EXPECT_EQ(rgba[at + 2], 0.0f);
        }
}

TEST(SmaaSearch, EveryPairHasItsOwnCode) {
  std::vector<int> seen(33, 0);
  for (int bits = 0; bits < 16; ++bits) {
    const int code = 21 * (bits & 1) + 7 * (bits >> 1 & 1) + 3 * (bits >> 2 & 1) + (bits >> 3 & 1);
    ++seen[size_t(code)];
    SmaaPairBits b;
    ASSERT_TRUE(smaaDecodePair(code, b));
    EXPECT_EQ(b.nearMain, bool(bits & 1));
    EXPECT_EQ(b.farMain, bool(bits & 2));
    EXPECT_EQ(b.nearOther, bool(bits & 4));
    EXPECT_EQ(b.farOther, bool(bits & 8));
  }
  for (int code = 0; code <= 32; ++code) {
    SmaaPairBits b;
    EXPECT_EQ(smaaDecodePair(code, b), seen[size_t(code)] == 1) << code;
  }
}

TEST(SmaaSearch, KnownStepsAndTheTable) {
  const auto step = [](int line, int crossing) { return smaaSearchStep(line, crossing); };
  // Both texels carry the line, no crossing: both count, either way.
  EXPECT_EQ(step(28, 0).towardsNegative, 2);
  EXPECT_EQ(step(28, 0).towardsPositive, 2);
  // Only the near one (the other row's bits do not matter).
  EXPECT_EQ(step(21, 0).towardsNegative, 1);
  EXPECT_EQ(step(21 + 3 + 1, 0).towardsPositive, 1);
  // Only the far one: the line ended before the pair.
  EXPECT_EQ(step(7, 0).towardsNegative, 0);
  EXPECT_EQ(step(7, 0).towardsPositive, 0);
  // A crossing on the near texel's border (either row): towards − it lies
  // between near and far; towards + before the near texel.
  for (int crossing : {21, 3}) {
    EXPECT_EQ(step(28, crossing).towardsNegative, 1) << crossing;
    EXPECT_EQ(step(28, crossing).towardsPositive, 0) << crossing;
  }
  // A crossing on the far texel's border: towards + between near and far.
  EXPECT_EQ(step(28, 7).towardsPositive, 1);
  EXPECT_EQ(step(28, 1).towardsNegative, 2);
  // Codes no pair gives are 0.
  EXPECT_EQ(step(2, 0).towardsNegative, 0);
  EXPECT_EQ(step(28, 5).towardsPositive, 0);

  const Generator* g = findGenerator("smaa_search");
  ASSERT_NE(g, nullptr);
  ResourceDesc r;
  r.width = r.height = 33;
  std::vector<float> rgba(33 * 33 * 4, -1.0f);
  g->generate(EffectDescription{}, r, {}, rgba);
  for (int line = 0; line <= 32; ++line)
    for (int crossing = 0; crossing <= 32; ++crossing) {
      const size_t at = (size_t(line) * 33 + size_t(crossing)) * 4;
      EXPECT_EQ(rgba[at], float(step(line, crossing).towardsNegative));
      EXPECT_EQ(rgba[at + 1], float(step(line, crossing).towardsPositive));
    }
}

TEST(SmaaDiagonalArea, HandComputedValues) {
  constexpr int kInto = kSmaaDiagInto, kAway = kSmaaDiagAway;
  // No bend at either end (or both ways): the 45° line through the steps'
  // midpoints cuts ½·½·½ off the pixel's corner and as much off the pixel across.
  for (int f : {0, 4, 20})
    for (int c : {kSmaaDiagNone, 3}) {
      EXPECT_DOUBLE_EQ(smaaDiagonalArea(c, c, f, 7).own, 0.125);
      EXPECT_DOUBLE_EQ(smaaDiagonalArea(c, c, f, 7).across, 0.125);
    }
  // Z into → away over 4 pixels, the first: o = ½ − ⅛ = ⅜, s = ⅞.
  EXPECT_DOUBLE_EQ(smaaDiagonalArea(kInto, kAway, 0, 3).own, 0.875 * 0.875 / 2);
  EXPECT_DOUBLE_EQ(smaaDiagonalArea(kInto, kAway, 0, 3).across, 0.125 * 0.125 / 2);
  // Its middle (u = n/2 between pixels 1 and 2): s = ½ ± ⅛.
  EXPECT_DOUBLE_EQ(smaaDiagonalArea(kInto, kAway, 1, 2).own, 0.625 * 0.625 / 2);
  // L from the first end: past the middle the 45° line.
  EXPECT_DOUBLE_EQ(smaaDiagonalArea(kAway, kSmaaDiagNone, 3, 0).own, 0.125);
  EXPECT_DOUBLE_EQ(smaaDiagonalArea(kAway, kSmaaDiagNone, 0, 3).own, 0.125 * 0.125 / 2);
  // U away at both ends over 5 pixels: the middle one on the 45° line.
  EXPECT_DOUBLE_EQ(smaaDiagonalArea(kAway, kAway, 2, 2).own, 0.125);
}

TEST(SmaaDiagonalArea, Symmetries) {
  double worst = 0;
  const auto mirrored = [](int c) { return c == kSmaaDiagInto ? kSmaaDiagAway : c == kSmaaDiagAway ? kSmaaDiagInto : c; };
  for (int cf = 0; cf < 4; ++cf)
    for (int cl = 0; cl < 4; ++cl)
      for (int f = 0; f <= 20; ++f)
        for (int l = 0; l <= 20; ++l) {
          const SmaaArea a = smaaDiagonalArea(cf, cl, f, l), back = smaaDiagonalArea(cl, cf, l, f);
          const SmaaArea other = smaaDiagonalArea(mirrored(cf), mirrored(cl), f, l);
          worst = std::max({worst, std::fabs(a.own - back.own), std::fabs(a.across - back.across),
                            std::fabs(a.own - other.across), std::fabs(a.across - other.own)});
          ASSERT_GE(a.own, 0.0);
          ASSERT_LE(a.own, 0.5);
          ASSERT_GE(a.across, 0.0);
          ASSERT_LE(a.across, 0.5);
        }
  EXPECT_LE(worst, 1e-15);
}
