// The quadratics of the law (polynomial.h): the real roots against the roots a quadratic was
// built from.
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
