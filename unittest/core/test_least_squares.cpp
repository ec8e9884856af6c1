// The least-squares quadratic of a point-wise profile over the region (least_squares.h), from
// moments integrated in closed form: a quadratic is its own projection, the residual of a cubic
// is orthogonal to every quadratic, nothing comes of an empty region.
#include "least_squares.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace planedem;

namespace {

// The integral over R of xi^k f(t) dt for a polynomial f = sum c[m] t^m (degree < 4), xi = (t -
// centre) / half: f rewritten in powers of xi (binomial expansion of t = centre + half xi) and
// integrated term by term in closed form, in long double.
long double xi_moment(const IntervalSet &R, const long double c[4], int k)
{
  const long double centre = 0.5L * (R.lo() + R.hi()), half = 0.5L * (R.hi() - R.lo());
  long double e[4] = {0, 0, 0, 0};    // f in powers of xi
  for (int m = 0; m < 4; ++m) {
    long double binom = 1;
    for (int j = 0; j <= m; ++j) {
      e[j] += c[m] * binom * std::pow(centre, m - j) * std::pow(half, j);
      binom = binom * (m - j) / (j + 1);
    }
  }
  long double sum = 0;
  for (int p = 0; p < R.n; ++p) {
    const long double a = (R.piece[p].lo - centre) / half, b = (R.piece[p].hi - centre) / half;
    for (int j = 0; j < 4; ++j)
      sum += e[j] * half * (std::pow(b, j + k + 1) - std::pow(a, j + k + 1)) / (j + k + 1);
  }
  return sum;
}

// one to three pieces, of widths from 5e-6 to 1e-4, centred within the region's half-extent of
// t = 0 (where the history keeps it: advance() recentres it)
IntervalSet random_region(std::mt19937_64 &rng)
{
  std::uniform_real_distribution<double> U(0.0, 1.0);
  IntervalSet R;
  double x = 0.0;
  R.n = 1 + static_cast<int>(3.0 * U(rng)) % 3;
  for (int m = 0; m < R.n; ++m) {
    const double lo = x + (m ? 1e-4 * U(rng) : 0.0), hi = lo + 1e-4 * (0.05 + U(rng));
    R.piece[m] = {lo, hi};
    x = hi;
  }
  const double half = 0.5 * (R.hi() - R.lo());
  R.shift(-0.5 * (R.lo() + R.hi()) + half * (2.0 * U(rng) - 1.0));
  return R;
}

// a bound on the terms of f = sum c[m] t^m over R: the width times sum |c[m]| max|t|^m
long double size_over(const IntervalSet &R, const long double c[4])
{
  const long double far = std::max(std::fabs(R.lo()), std::fabs(R.hi()));
  long double s = 0;
  for (int m = 0; m < 4; ++m) s += std::fabs(c[m]) * std::pow(far, m);
  return s * (R.hi() - R.lo());
}

}    // namespace

// A quadratic profile is its own least-squares quadratic, on regions of one to three pieces
// anywhere on the plane.
TEST(LeastSquares, AQuadraticIsItsOwnProjection)
{
  std::mt19937_64 rng(50);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    const IntervalSet R = random_region(rng);
    const long double c[4] = {1e-6L * U(rng), 1e-3L * U(rng), 1.0L * U(rng), 0};
    double S[3], out[3];
    for (int k = 0; k < 3; ++k) S[k] = static_cast<double>(xi_moment(R, c, k));
    detail::project_quadratic(R, S, out);
    const double scale = static_cast<double>(size_over(R, c) / (R.hi() - R.lo()));
    for (int m = 0; m <= 10; ++m) {
      const double t = R.lo() + (R.hi() - R.lo()) * m / 10;
      const double want = static_cast<double>(c[0] + c[1] * t + c[2] * t * t);
      EXPECT_NEAR(out[0] + out[1] * t + out[2] * t * t, want, 1e-12 * scale) << n << " " << m;
    }
  }
}

// For a cubic profile the projection is the quadratic whose residual is orthogonal to 1, t and
// t^2 over the region (the normal equations), the residual's moments integrated in closed form.
TEST(LeastSquares, TheResidualIsOrthogonalToEveryQuadratic)
{
  std::mt19937_64 rng(51);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    const IntervalSet R = random_region(rng);
    const long double c[4] = {1e-6L * U(rng), 1e-3L * U(rng), 1.0L * U(rng), 1e3L * U(rng)};
    double S[3], out[3];
    for (int k = 0; k < 3; ++k) S[k] = static_cast<double>(xi_moment(R, c, k));
    detail::project_quadratic(R, S, out);
    const long double residual[4] = {c[0] - out[0], c[1] - out[1], c[2] - out[2], c[3]};
    const long double size = size_over(R, c);    // |xi| <= 1 over R
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(std::fabs(xi_moment(R, residual, k)) / size, 1e-12L) << n << " moment " << k;
  }
}

// Nothing to project on an empty region or one of no width.
TEST(LeastSquares, AnEmptyRegionGivesNoOffset)
{
  const double S[3] = {1.0, 2.0, 3.0};
  double out[3] = {7.0, 7.0, 7.0};
  detail::project_quadratic(IntervalSet(), S, out);
  for (double v : out) EXPECT_EQ(v, 0.0);
  IntervalSet point;
  point.n = 1;
  point.piece[0] = {1e-3, 1e-3};
  out[0] = out[1] = out[2] = 7.0;
  detail::project_quadratic(point, S, out);
  for (double v : out) EXPECT_EQ(v, 0.0);
}
