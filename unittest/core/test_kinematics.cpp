// The kinematics of the plane (kinematics.h) against the paper's displacements written out in
// long double, point by point: u_n with the normal offset and its change over the step, the
// tangential spring trial at the faces' total turns and the change of u_s; and, through the law,
// a closed path below the cap that leaves no tangential force (u_s is a function of the approach
// and the turns).
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace planedem;
using test_support::Driver;
using test_support::params;

namespace {

using real = long double;

// The paper's displacements on the plane at x (docs/model.md), in long double: u_n at the turns
// (ti, tj) and u_s at the faces' total turns (ti + common, tj + common).
struct Paper {
  real ri, rj;
  real kappa() const { return (ri + rj) / (ri * rj); }
  real arm_i(real delta) const { return ri - delta * rj / (ri + rj); }
  real arm_j(real delta) const { return rj - delta * ri / (ri + rj); }
  real u_n(real x, real delta, real ti, real tj) const
  {
    return delta - kappa() * x * x / 2 - std::sin(ti) * x - arm_i(delta) * (1 - std::cos(ti)) +
           std::sin(tj) * x - arm_j(delta) * (1 - std::cos(tj));
  }
  real u_s(real x, real delta, real ti, real tj) const
  {
    return (1 - std::cos(ti)) * x - arm_i(delta) * std::sin(ti) - (1 - std::cos(tj)) * x -
           arm_j(delta) * std::sin(tj);
  }
};

real in_t(const double q[3], real t)
{
  return q[0] + q[1] * t + q[2] * t * t;
}

// a random pair and state: small turns mostly, some beyond small_angle; origin off the line of
// centres, offsets and a common turn
struct Case {
  PairGeometry g;
  ContactState s;
};

Case random_case(std::mt19937_64 &rng)
{
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Case c;
  c.g.ri = 0.0125 + 0.0075 * U(rng);
  c.g.rj = 0.0125 + 0.0075 * U(rng);
  c.g.delta = 1e-5 + 1.5e-5 * U(rng);
  ContactState &s = c.s;
  const double turn = U(rng) < 0.0 ? 1e-2 : 0.3;
  s.theta_i = turn * U(rng), s.theta_j = turn * U(rng);
  s.theta_i_prev = s.theta_i + 1e-3 * U(rng), s.theta_j_prev = s.theta_j + 1e-3 * U(rng);
  s.delta_prev = c.g.delta + 1e-6 * U(rng);
  s.origin = 1e-3 * U(rng);
  s.common = 0.05 * U(rng);
  for (int k = 0; k < 3; ++k) s.normal[k] = 1e-6 * U(rng) * std::pow(1e3, k);
  return c;
}

}    // namespace

TEST(Path, AClosedLoopBelowTheCapLeavesNoTangentialForce)
{
  // press, turn both discs together at delta0 (the faces slide past each other; nothing tilts
  // u_n, so the region gains no material while sheared), ease to delta0 / 2, turn back, press
  // again: a closed path in (delta, theta). The paper's u_s = -r'_i sin(theta_i) - r'_j
  // sin(theta_j) returns to zero. Shear cohesion keeps every point below the cap (no plastic
  // slip); an unbonded contact and a bond. (Material that joins while the contact is sheared
  // joins unstrained and keeps the loop's force: test_pointwise_history.cpp.)
  const double ri = 0.01, rj = 0.02, kn = 1e9, ks = 5e8, d0 = 2e-5, turn = 2e-3;
  for (double T : {0.0, 1e9}) {
    Driver<Features<false, true, true, true>> d(params(kn, ks, 0.5, 1e9, T, 0.0, 0.0), ri, rj, 0.8,
                                                1e-6);
    const int n = 20;
    double peak = 0.0;
    ContactResult res;
    for (int k = 0; k <= n; ++k) res = d.step(d0 * k / n);
    for (int k = 0; k < n; ++k) peak = std::max(peak, std::fabs(d.step(d0, turn / n, turn / n).Fs));
    for (int k = 1; k <= n; ++k) d.step(d0 * (1 - 0.5 * k / n));
    for (int k = 0; k < n; ++k) d.step(0.5 * d0, -turn / n, -turn / n);
    for (int k = 1; k <= n; ++k) res = d.step(d0 * (0.5 + 0.5 * k / n));
    ASSERT_GT(peak, 0.0);
    EXPECT_EQ(res.dissipated_slip, 0.0);
    EXPECT_LT(std::fabs(res.Fs), 1e-12 * peak) << "T " << T << ": " << res.Fs / peak;
  }
}

// Stage 1 against the paper's u_n, point by point over the plane: the arms, the curvature, the
// plane |x| <= r_min in t = x - origin, u_n with the normal offset, and its change over the
// step (the offset and the x^2 terms cancel there).
TEST(Kinematics, TheNormalDisplacementIsThePapersOnThePlane)
{
  std::mt19937_64 rng(47);
  for (int n = 0; n < 2000; ++n) {
    const Case c = random_case(rng);
    const PairGeometry &g = c.g;
    const ContactState &s = c.s;
    const detail::Kinematics k = detail::kinematics(g, s);
    const Paper paper{g.ri, g.rj};
    const double rmin = std::min(g.ri, g.rj);
    EXPECT_NEAR(k.kappa, static_cast<double>(paper.kappa()), 1e-14 * k.kappa);
    EXPECT_EQ(k.rmin, rmin);
    EXPECT_NEAR(k.arm_i, static_cast<double>(paper.arm_i(g.delta)), 1e-17);
    EXPECT_NEAR(k.arm_j0, static_cast<double>(paper.arm_j(s.delta_prev)), 1e-17);
    EXPECT_NEAR(k.plane.lo + s.origin, -rmin, 1e-17);
    EXPECT_NEAR(k.plane.hi + s.origin, rmin, 1e-17);
    for (int m = 0; m <= 20; ++m) {
      const real x = -rmin + 2 * rmin * m / 20, t = x - s.origin;
      const real overlap = paper.u_n(x, g.delta, s.theta_i, s.theta_j) + in_t(s.normal, t);
      const real overlap_before = paper.u_n(x, s.delta_prev, s.theta_i_prev, s.theta_j_prev);
      const real size = std::fabs(g.delta) + paper.kappa() * x * x +
                        (std::fabs(s.theta_i) + std::fabs(s.theta_j)) * (rmin + std::fabs(x));
      EXPECT_NEAR(k.overlap(static_cast<double>(t)), static_cast<double>(overlap),
                  static_cast<double>(1e-14 * size))
          << n << " x " << static_cast<double>(x);
      EXPECT_NEAR(k.overlap_change(static_cast<double>(t)),
                  static_cast<double>(overlap - in_t(s.normal, t) - overlap_before),
                  static_cast<double>(1e-14 * size))
          << n << " x " << static_cast<double>(x);
    }
  }
}

// The tangential displacement u_s and its change over the step, at the total turns (the kept
// ones plus the common turn).
TEST(Kinematics, TheShearDisplacementIsThePapersAtTheTotalTurns)
{
  std::mt19937_64 rng(48);
  for (int n = 0; n < 2000; ++n) {
    const Case c = random_case(rng);
    const PairGeometry &g = c.g;
    const ContactState &s = c.s;
    const detail::Kinematics k = detail::kinematics(g, s);
    const detail::ShearDisplacement us = detail::shear_displacement(k, s);
    const Paper paper{g.ri, g.rj};
    const double rmin = std::min(g.ri, g.rj);
    const real ci = s.theta_i + static_cast<real>(s.common),
               cj = s.theta_j + static_cast<real>(s.common);
    const real ci0 = s.theta_i_prev + static_cast<real>(s.common),
               cj0 = s.theta_j_prev + static_cast<real>(s.common);
    for (int m = 0; m <= 20; ++m) {
      const real x = -rmin + 2 * rmin * m / 20, t = x - s.origin;
      const real u = paper.u_s(x, g.delta, ci, cj), u0 = paper.u_s(x, s.delta_prev, ci0, cj0);
      const real size = (std::fabs(ci) + std::fabs(cj)) * (rmin + std::fabs(x));
      EXPECT_NEAR(us.us(static_cast<double>(t)), static_cast<double>(u),
                  static_cast<double>(1e-14 * size))
          << n << " x " << static_cast<double>(x);
      EXPECT_NEAR(us.dus(static_cast<double>(t)), static_cast<double>(u - u0),
                  static_cast<double>(1e-14 * size))
          << n << " x " << static_cast<double>(x);
    }
  }
  // the uniform part of u_s: -(r'_i sin ti + r'_j sin tj)
  EXPECT_EQ(turn_offset(2.0, 3.0, 0.5, -0.25), -(2.0 * 0.5 - 3.0 * 0.25));
}
