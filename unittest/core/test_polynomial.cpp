// The quadratics of the law (polynomial.h): sums, differences, multiples and values against the
// coefficients written out; the real roots, the superlevel set of a concave quadratic and the
// roots inside an interval against the roots a quadratic was built from.
#include "polynomial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace planedem;

// Roots of a (x - r1)(x - r2), built from chosen roots: well separated, of very different size
// (where the textbook formula cancels), nearly double, and the linear and rootless cases.
TEST(Quadratic, RootsAreThoseItWasBuiltFrom)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double r[2];
  for (int trial = 0; trial < 10000; ++trial) {
    const double a = std::pow(10.0, 3 * u(rng)), r1 = u(rng), r2 = r1 + 0.5 + std::fabs(u(rng));
    ASSERT_EQ(real_roots(a, -a * (r1 + r2), a * r1 * r2, r), 2);
    EXPECT_NEAR(r[0], r1, 1e-14 * (std::fabs(r1) + std::fabs(r2)));
    EXPECT_NEAR(r[1], r2, 1e-14 * (std::fabs(r1) + std::fabs(r2)));
    // a small root next to a large one: 1e-8 and 1e8 (relative accuracy of the small one)
    const double small = 1e-8 * (1.5 + u(rng)), big = 1e8 * (1.5 + u(rng));
    ASSERT_EQ(real_roots(1.0, -(small + big), small * big, r), 2);
    EXPECT_NEAR(r[0], small, 1e-14 * small);
    EXPECT_NEAR(r[1], big, 1e-14 * big);
    // nearly double (roots 1 and 1 + eps): the roots move by sqrt of the rounding, the
    // polynomial's value at them stays at rounding level
    const double eps = std::pow(10.0, -4 - 4 * std::fabs(u(rng)));
    const double c1 = -(2.0 + eps), c0 = 1.0 + eps;
    const int n = real_roots(1.0, c1, c0, r);
    if (n == 2) {
      for (int k = 0; k < 2; ++k) EXPECT_LT(std::fabs((r[k] + c1) * r[k] + c0), 1e-15);
      EXPECT_NEAR(r[0], 1.0, 1e-7);
      EXPECT_NEAR(r[1], 1.0 + eps, 1e-7);
      EXPECT_LE(r[0], r[1]);
    }
  }
  ASSERT_EQ(real_roots(0.0, 2.0, -1.0, r), 1);
  EXPECT_EQ(r[0], 0.5);
  EXPECT_EQ(real_roots(1.0, 0.0, 1.0, r), 0);
  EXPECT_EQ(real_roots(0.0, 0.0, 0.0, r), 0);
}

// Sums, differences and multiples of quadratics, and their values, against the coefficients
// written out.
TEST(Quadratic, ArithmeticAndValues)
{
  const Quadratic p = Quadratic::of(1.5, -2.0, 0.25), q = Quadratic::of(-0.5, 4.0, 3.0);
  for (double t : {-3.0, -0.5, 0.0, 1.0, 2.5}) {
    EXPECT_DOUBLE_EQ(p(t), 1.5 - 2.0 * t + 0.25 * t * t);
    EXPECT_DOUBLE_EQ((p + q)(t), 1.0 + 2.0 * t + 3.25 * t * t);
    EXPECT_DOUBLE_EQ((p - q)(t), 2.0 - 6.0 * t - 2.75 * t * t);
    EXPECT_DOUBLE_EQ((-2.0 * q)(t), 1.0 - 8.0 * t - 6.0 * t * t);
  }
  EXPECT_EQ(Quadratic()(7.0), 0.0);
  const Quadratic l = detail::linear(3.0, -1.0);
  EXPECT_EQ(l.c[2], 0.0);
  EXPECT_EQ(l(2.0), 1.0);
}

// The superlevel set of a concave quadratic built from its roots, -a (t - r1)(t - r2) + level:
// [r1, r2] at that level, empty above its peak.
TEST(Quadratic, SuperlevelSetOfAConcaveQuadraticIsBetweenItsRoots)
{
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10000; ++trial) {
    const double a = std::pow(10.0, 3 * u(rng)), r1 = u(rng), r2 = r1 + 0.01 + std::fabs(u(rng));
    const double level = a * u(rng);
    const Quadratic p = Quadratic::of(-a * r1 * r2 + level, a * (r1 + r2), -a);
    const Interval s = detail::superlevel(p, level);
    // the round-off of the coefficients moves the roots by about eps (1 + |r|)^2 / (r2 - r1)
    const double moved = 1e-15 * std::pow(1.0 + std::fabs(r1) + std::fabs(r2), 2) / (r2 - r1);
    EXPECT_NEAR(s.lo, r1, 10.0 * moved);
    EXPECT_NEAR(s.hi, r2, 10.0 * moved);
    const double peak = level + a * 0.25 * (r2 - r1) * (r2 - r1);
    EXPECT_TRUE(detail::superlevel(p, peak + 1e-9 * (std::fabs(peak) + a)).empty());
  }
}

// add_roots appends the roots of a quadratic that lie strictly inside (a, b), and no others.
TEST(Quadratic, AddRootsKeepsTheRootsStrictlyInside)
{
  const Quadratic p = Quadratic::of(0.5, -2.5, 2.0);    // 2 (t - 0.25)(t - 1)
  double pts[4];
  int n = 0;
  detail::add_roots(p, 0.0, 2.0, pts, n);
  ASSERT_EQ(n, 2);
  EXPECT_DOUBLE_EQ(pts[0], 0.25);
  EXPECT_DOUBLE_EQ(pts[1], 1.0);
  n = 0;
  detail::add_roots(p, 0.5, 2.0, pts, n);
  ASSERT_EQ(n, 1);
  EXPECT_DOUBLE_EQ(pts[0], 1.0);
  n = 0;
  detail::add_roots(p, 0.25, 1.0, pts, n);    // roots at the ends: not inside
  EXPECT_EQ(n, 0);
  detail::add_roots(Quadratic::of(1.0, 0.0, 1.0), -5.0, 5.0, pts, n);    // no real root
  EXPECT_EQ(n, 0);
}
