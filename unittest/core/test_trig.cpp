// The sines of the contact's turns and the turn of the n axis (trig.h): the small-angle
// polynomials and the series of the turn against libm, and against long-double libm on both
// sides of every branch point.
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

// error in units of the last place of the long-double reference, rounded to double
double ulps_from(double got, long double ref)
{
  const double r = static_cast<double>(ref);
  if (r == 0.0) return got == 0.0 ? 0.0 : HUGE_VAL;
  return static_cast<double>(std::fabs(static_cast<long double>(got) - ref)) /
         (std::fabs(r) * 2.220446049250313e-16);
}

}    // namespace

TEST(SmallAngle, SinAndOneMinusCosAgreeWithLibmToTwoUlp)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst_sin = 0.0, worst_omc = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double t = (U(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -12.0 + 11.6 * U(rng));
    const TurnTrig f = turn_trig(t);
    const double h = std::sin(0.5 * t);
    worst_sin = std::max(worst_sin, ulp_error(f.sin, std::sin(t)));
    worst_omc = std::max(worst_omc, ulp_error(f.one_minus_cos, 2.0 * h * h));
  }
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_omc, 4.0);    // the reference itself carries 2 roundings of sin and squaring
  // at and beyond the polynomials' range: libm
  for (double t : {small_angle, -small_angle, 1.0, -3.0, 100.0}) {
    EXPECT_EQ(turn_trig(t).sin, std::sin(t));
    EXPECT_EQ(turn_trig(t).one_minus_cos, 2.0 * std::sin(0.5 * t) * std::sin(0.5 * t));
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

// sin t and 1 - cos t against long-double libm on both sides of each branch point (tiny_angle,
// small_angle), where the series change length or hand over to libm: accurate on each side, so
// continuous across; sin odd and 1 - cos even, exactly, in the polynomials' range.
TEST(Trig, SinOmcIsAccurateOnBothSidesOfItsBranchPoints)
{
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst_sin = 0.0, worst_omc = 0.0;
  for (double edge : {tiny_angle, small_angle}) {
    for (int k = 0; k < 20000; ++k) {
      const double t = edge * (1.0 + 1e-3 * U(rng));
      const TurnTrig f = turn_trig(t);
      const long double lt = t, h = std::sin(0.5L * lt);
      worst_sin = std::max(worst_sin, ulps_from(f.sin, std::sin(lt)));
      worst_omc = std::max(worst_omc, ulps_from(f.one_minus_cos, 2.0L * h * h));
      if (std::fabs(t) < small_angle) {
        const TurnTrig g = turn_trig(-t);
        EXPECT_EQ(g.sin, -f.sin) << t;
        EXPECT_EQ(g.one_minus_cos, f.one_minus_cos) << t;
      }
    }
  }
  EXPECT_LE(worst_sin, 1.5);
  EXPECT_LE(worst_omc, 1.5);
  EXPECT_EQ(turn_trig(0.0).sin, 0.0);
  EXPECT_EQ(turn_trig(0.0).one_minus_cos, 0.0);
}

// The series of turn_angle (|cross| < 1e-2 dot) and atan2 beyond it give the angle between two
// vectors of any length, on both sides of the switch and for turns past a quarter revolution.
TEST(Trig, TurnAngleIsTheAngleBetweenTwoVectorsOnBothSidesOfItsSwitch)
{
  std::mt19937_64 rng(45);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const double len = std::pow(10.0, 4.0 * U(rng) - 2.0);
    double d;
    if (k % 3 == 0)
      d = std::atan(1e-2) * (1.0 + 1e-3 * (2.0 * U(rng) - 1.0));    // at the switch
    else if (k % 3 == 1)
      d = 3.14 * U(rng);    // up to nearly half a revolution
    else
      d = std::pow(10.0, -10.0 + 8.0 * U(rng));
    if (U(rng) < 0.5) d = -d;
    // a vector at angle d to (len, 0): the angle itself is the reference
    const long double c = len * std::cos(static_cast<long double>(d)),
                      s = len * std::sin(static_cast<long double>(d));
    const double got = turn_angle(static_cast<double>(s), static_cast<double>(c));
    worst = std::max(worst, std::fabs(got - d) / (std::fabs(d) * 2.220446049250313e-16));
  }
  EXPECT_LE(worst, 2.0);
}
