// The piecewise slip offset (slip_profile.h): moving its origin, mirroring and adding to it keep
// its values point by point; the builder keeps neighbours with the same quadratic as one piece,
// stores up to the capacity exactly, and beyond it merges the two neighbours that one quadratic
// fits best into their least-squares quadratic (checked against a closed form).
#include "slip_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace planedem;

namespace {

SlipProfile random_profile(std::mt19937_64 &rng)
{
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  SlipProfile s;
  s.cuts = static_cast<int>(2.5 * (U(rng) + 1.0));
  double v = -2e-3;
  s.lo = v += 2e-4 * (U(rng) + 1.1);
  for (int m = 0; m < s.cuts; ++m) s.cut[m] = v += 2e-4 * (U(rng) + 1.1);
  s.hi = v += 2e-4 * (U(rng) + 1.1);
  for (int m = 0; m <= s.cuts; ++m)
    s.piece[m] = Quadratic::of(1e-6 * U(rng), 1e-3 * U(rng), U(rng));
  return s;
}

// t is not within round-off of a cut of s
bool away_from_cuts(const SlipProfile &s, double t)
{
  for (int m = 0; m < s.cuts; ++m)
    if (std::fabs(t - s.cut[m]) < 1e-12) return false;
  return true;
}

}    // namespace

TEST(SlipProfile, RecentreMirrorAndAddKeepTheValues)
{
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 500; ++n) {
    const SlipProfile s = random_profile(rng);
    const double d = 1e-3 * U(rng);
    SlipProfile moved = s, mirrored = s, added = s;
    moved.recentre(d);
    mirrored.mirror();
    const Quadratic q = Quadratic::of(1e-6 * U(rng), 1e-3 * U(rng), 0.0);
    added.add(q);
    SlipProfile twice = mirrored;
    twice.mirror();
    for (int k = 0; k <= 200; ++k) {
      const double t = -3e-3 + 6e-3 * k / 200 + 1e-7 * U(rng);
      if (!away_from_cuts(s, t)) continue;
      const double scale = 1e-6 + 1e-3 * 3e-3 + 9e-6;
      EXPECT_NEAR(moved(t - d), s(t), 1e-15 * scale) << n << " " << t;
      EXPECT_NEAR(mirrored(-t), s(t), 1e-15 * scale) << n << " " << t;
      EXPECT_NEAR(added(t), s(t) + q(t), 1e-15 * scale) << n << " " << t;
      EXPECT_EQ(twice(t), s(t));
      EXPECT_EQ(moved.covers(t - d), s.covers(t)) << t;
      EXPECT_EQ(mirrored.covers(-t), s.covers(t)) << t;
    }
  }
}

TEST(SlipProfile, AHistoryOfZerosIsOneZeroPieceWithoutExtent)
{
  const SlipProfile s;
  EXPECT_TRUE(s.zero());
  EXPECT_FALSE(s.covers(0.0));
  EXPECT_EQ(s(1.0), 0.0);
  EXPECT_EQ(s.piece_at(-1e300), 0);
}

// Segments with the same quadratic are one piece (also across a gap of the region); different
// ones are kept exactly up to the capacity, cut where they meet (or in the middle of a gap), and
// the extent runs from the first segment to the last.
TEST(SlipBuilder, KeepsUpToTheCapacityExactly)
{
  const Quadratic a = Quadratic::of(1, 2, 3), b = Quadratic::of(-1, 0, 5);
  detail::SlipBuilder sb(0.35, 0.35);    // the centre and half the extent of the segments
  sb.add(0.0, 0.1, a);
  sb.add(0.1, 0.3, a);
  sb.add(0.3, 0.4, b);
  sb.add(0.5, 0.6, b);    // across a gap: still b's piece
  sb.add(0.6, 0.7, a);
  const SlipProfile s = sb.profile();
  ASSERT_EQ(s.cuts, 2);
  EXPECT_EQ(s.cut[0], 0.3);
  EXPECT_EQ(s.cut[1], 0.6);
  EXPECT_EQ(s.lo, 0.0);
  EXPECT_EQ(s.hi, 0.7);
  for (double t : {0.05, 0.2, 0.35, 0.45, 0.55, 0.65})
    EXPECT_EQ(s(t), (t > 0.3 && t < 0.6 ? b : a)(t)) << t;

  detail::SlipBuilder full(0.25, 0.25);
  for (int m = 0; m < SlipProfile::capacity; ++m)
    full.add(0.1 * m, 0.1 * (m + 1), Quadratic::of(m, 0, 0));
  const SlipProfile f = full.profile();
  ASSERT_EQ(f.cuts, SlipProfile::capacity - 1);
  for (int m = 0; m < SlipProfile::capacity; ++m) EXPECT_EQ(f(0.1 * m + 0.05), m);
  // no segment: no offset and no extent
  EXPECT_TRUE(detail::SlipBuilder(0.0, 1.0).profile().zero());
}

// One piece too many: the two neighbours that differ least are merged, the others kept. Merging
// s = +1 on [0, 1] and -1 on [1, 2] gives their least-squares quadratic, by symmetry odd about
// t = 1: c (t - 1) with c = int s (t - 1) / int (t - 1)^2 = -1 / (2/3) = -1.5.
TEST(SlipBuilder, BeyondTheCapacityMergesTheBestFitNeighbours)
{
  const int n = SlipProfile::capacity + 1;
  detail::SlipBuilder sb(0.5 * n, 0.5 * n);
  // neighbours 1 and 2 are +1 and -1 on unit segments; every other pair differs by 100 or more
  for (int m = 0; m < n; ++m) {
    const double value = m == 1 ? 1.0 : (m == 2 ? -1.0 : 100.0 * (m + 1) * (m % 2 ? 1 : -1));
    sb.add(m, m + 1.0, Quadratic::of(value, 0, 0));
  }
  const SlipProfile s = sb.profile();
  ASSERT_EQ(s.cuts, SlipProfile::capacity - 1);
  const Quadratic &merged = s.piece[1];
  for (double t : {1.0, 1.5, 2.0, 2.5, 3.0}) EXPECT_NEAR(merged(t), -1.5 * (t - 2.0), 1e-12) << t;
  EXPECT_EQ(s.cut[0], 1.0);
  EXPECT_EQ(s.cut[1], 3.0);
  EXPECT_EQ(s(0.5), -100.0);
  EXPECT_EQ(s(3.5), 400.0);
}

// Merging two pieces of one quadratic (here split only by a round-off difference) gives it back.
TEST(SlipBuilder, MergingOneQuadraticGivesItBack)
{
  const Quadratic q = Quadratic::of(2e-7, -3e-4, 0.8);
  const int n = SlipProfile::capacity + 1;
  detail::SlipBuilder sb(0.5e-4 * n, 0.5e-4 * n);
  for (int m = 0; m < n; ++m) {
    Quadratic p = m == 3 ? Quadratic::of(q.c[0] * (1 + 1e-15), q.c[1], q.c[2])
                         : Quadratic::of(1e-6 * (m + 1), 0, 0);
    if (m == 2) p = q;
    sb.add(1e-4 * m, 1e-4 * (m + 1), p);
  }
  const SlipProfile s = sb.profile();
  ASSERT_EQ(s.cuts, SlipProfile::capacity - 1);
  for (double t : {2.1e-4, 2.5e-4, 3.5e-4, 3.9e-4}) EXPECT_NEAR(s(t), q(t), 1e-18) << t;
}
