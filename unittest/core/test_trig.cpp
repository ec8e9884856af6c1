// The sines of the contact's turns and the turn of the n axis (trig.h): the small-angle
// polynomials and the series of the turn against libm.
#include "trig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace planedem;

namespace {

double ulp_error(double a, double b)
{
  if (a == b) return 0.0;
  return std::fabs(a - b) / (std::fabs(b) * 2.220446049250313e-16);
}

}    // namespace

TEST(SmallAngle, SinAndOneMinusCosAgreeWithLibmToTwoUlp)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst_sin = 0.0, worst_omc = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double t = (U(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -12.0 + 11.6 * U(rng));
    const SinOmc f = sin_omc(t);
    const double h = std::sin(0.5 * t);
    worst_sin = std::max(worst_sin, ulp_error(f.sin, std::sin(t)));
    worst_omc = std::max(worst_omc, ulp_error(f.omc, 2.0 * h * h));
  }
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_omc, 4.0);    // the reference itself carries 2 roundings of sin and squaring
  // at and beyond the polynomials' range: libm
  for (double t : {small_angle, -small_angle, 1.0, -3.0, 100.0}) {
    EXPECT_EQ(sin_omc(t).sin, std::sin(t));
    EXPECT_EQ(sin_omc(t).omc, 2.0 * std::sin(0.5 * t) * std::sin(0.5 * t));
  }
}

TEST(SmallAngle, TurnOfTheNAxisAgreesWithAtan2)
{
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double a = 2.0 * M_PI * U(rng);
    const double d = (U(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -12.0 + 10.5 * U(rng));
    const double x0 = std::cos(a), y0 = std::sin(a), x1 = std::cos(a + d), y1 = std::sin(a + d);
    const double cross = x0 * y1 - y0 * x1, dot = x0 * x1 + y0 * y1;
    worst = std::max(worst, ulp_error(turn_angle(cross, dot), std::atan2(cross, dot)));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(turn_angle(0.5, 0.5), std::atan2(0.5, 0.5));    // large turns: atan2 itself
  EXPECT_EQ(turn_angle(1e-3, -1.0), std::atan2(1e-3, -1.0));
}
