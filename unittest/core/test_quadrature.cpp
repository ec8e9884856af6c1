// Gauss-Legendre quadrature on one segment (quadrature.h) against closed-form integrals.
#include "quadrature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace planedem;

// Three-point Gauss-Legendre against closed-form integrals: exact for every polynomial of degree
// <= 5 on any segment (so for the products of two quadratics the law integrates), and for t^6
// short by exactly the rule's error term; the nodes those of Legendre's P_3, the weights 5/9,
// 8/9, 5/9 of the half-width.
TEST(Quadrature, GaussLegendreIsExactToTheFifthDegree)
{
  std::mt19937_64 rng(49);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    const double a = 1e-3 * U(rng), b = a + 1e-3 * (1.1 + U(rng));
    for (int degree = 0; degree <= 5; ++degree) {
      const double got = detail::gauss3(a, b, [&](double t) { return std::pow(t, degree); });
      const double exact = static_cast<double>((std::pow(static_cast<long double>(b), degree + 1) -
                                                std::pow(static_cast<long double>(a), degree + 1)) /
                                               (degree + 1));
      const double size = (b - a) * std::pow(std::max(std::fabs(a), std::fabs(b)), degree);
      EXPECT_NEAR(got, exact, 1e-14 * size) << "degree " << degree;
    }
    // a product of two quadratics, expanded by hand
    const double p[3] = {U(rng), 1e3 * U(rng), 1e6 * U(rng)}, q[3] = {U(rng), 1e3 * U(rng), 0.0};
    const double got = detail::gauss3(
        a, b, [&](double t) { return (p[0] + p[1] * t + p[2] * t * t) * (q[0] + q[1] * t); });
    const double c[4] = {p[0] * q[0], p[0] * q[1] + p[1] * q[0], p[1] * q[1] + p[2] * q[0],
                         p[2] * q[1]};
    long double exact = 0.0;
    double size = 0.0;
    for (int k = 0; k < 4; ++k) {
      const long double la = a, lb = b;
      exact += c[k] * (std::pow(lb, k + 1) - std::pow(la, k + 1)) / (k + 1);
      size += std::fabs(c[k]) * (b - a) * std::pow(std::max(std::fabs(a), std::fabs(b)), k);
    }
    EXPECT_NEAR(got, static_cast<double>(exact), 1e-14 * size);
  }
  // t^6 on [-1, 1]: 2/7 exactly, the rule gives 2 (5/9) (3/5)^3
  EXPECT_NEAR(detail::gauss3(-1.0, 1.0, [](double t) { return std::pow(t, 6); }),
              2.0 * 5.0 / 9.0 * 0.216, 1e-15);
  const detail::GaussNodes g = detail::gauss_nodes(2.0, 6.0);    // centre 4, half-width 2
  EXPECT_NEAR(g.t[0], 4.0 - 2.0 * std::sqrt(0.6), 1e-15);
  EXPECT_EQ(g.t[1], 4.0);
  EXPECT_NEAR(g.t[2], 4.0 + 2.0 * std::sqrt(0.6), 1e-15);
  EXPECT_NEAR(g.w[0], 2.0 * 5.0 / 9.0, 1e-15);
  EXPECT_NEAR(g.w[1], 2.0 * 8.0 / 9.0, 1e-15);
  EXPECT_NEAR(g.w[2], 2.0 * 5.0 / 9.0, 1e-15);
}
