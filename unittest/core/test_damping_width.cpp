// The width b* the dashpots are taken from (damping_width.h): the width consistent with its own
// damping at first touch and for slivers, a sliver pushed back into compression, a fast first
// touch on a weak contact, and the root taken where there are several.
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace planedem;
using test_support::Driver;
using test_support::params;

namespace {

using Full = Features<true, true, true, true>;            // everything on, plastic slip

double rel(double a, double b)
{
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

}    // namespace

TEST(FirstTouch, DampingUsesTheSelfConsistentWidthAndStaysFinite)
{
  const double r = 0.01, kn = 1e8, zn = 0.5, m = 0.3, dt = 1e-6, kappa = 2 / r;
  for (double delta : {1e-9, 1e-7}) {
    Driver<Full> d(params(kn, 0, 0, 0, 0, zn, 0), r, r, m, dt);
    // the crossing step: approach delta one step before was 0
    const ContactResult res = d.step(delta);
    ASSERT_TRUE(std::isfinite(res.Fn));
    // b* = the width of the region that the damping with b* produces: f_n is a parabola of
    // height kn delta + eta delta / dt
    const double b = res.width;
    const double eta = zn * 2 * std::sqrt(m * kn / b);
    const double h = kn * delta + eta * delta / dt, aw = std::sqrt(2 * h / (kn * kappa));
    EXPECT_LT(rel(b, 2 * aw), 1e-9) << delta;
    EXPECT_LT(rel(res.Fn, 4.0 / 3.0 * h * aw), 1e-9) << delta;
    // the next step at the same approach rate keeps the width: no spike, no flicker
    const ContactResult next = d.step(2 * delta);
    EXPECT_LT(rel(next.width, res.width), 0.05) << delta;
  }
}

TEST(FirstTouch, ASliverOfRegionGetsTheSelfConsistentWidthToo)
{
  // a bond torn down to a sliver 1e-8 m wide, in tension, whose elements then turn against
  // each other fast (8e-4 rad in one step): with the lagged b* = 1e-8 the dashpot alone
  // would compress points across the open gap over most of the face
  const double ri = 0.00226, rj = 0.00242, kn = 1e10, T = 5e4, zn = 0.3, m = 0.036, dt = 5e-6;
  const ContactParams p = params(kn, 4e9, 0.5, T, T, zn, zn);
  PairGeometry g;
  g.ri = ri;
  g.rj = rj;
  g.mean_mass = m;
  g.dt = dt;
  g.delta = -3.3e-6;
  ContactState sliver = first_touch(1.0, 0.0, -3.3e-6);
  sliver.width_prev = 1e-8;
  sliver.region.unite_with({7.7e-5, 7.7e-5 + 1e-8});
  sliver.theta_i = -4e-4;
  sliver.theta_j = 4e-4;
  ContactState fresh = sliver;    // the same, as a contact that starts now
  fresh.width_prev = -1.0;
  fresh.region = IntervalSet();
  const ContactResult a = evaluate<Full>(p, g, sliver);
  const ContactResult b = evaluate<Full>(p, g, fresh);
  // what the lagged width would give: the width of {f_n >= 0}, f_n = kn u_n + eta du_n/dt
  const double kappa = (ri + rj) / (ri * rj), rpi = ri + 3.3e-6 * rj / (ri + rj);
  const double rpj = rj + 3.3e-6 * ri / (ri + rj);
  const double eta = zn * 2 * std::sqrt(m * kn / 1e-8);
  double lagged_width = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double x = -ri + (k + 0.5) * 2 * ri / n;
    const double un =
        g.delta - 0.5 * kappa * x * x + 2 * std::sin(4e-4) * x - (rpi + rpj) * (1 - std::cos(4e-4));
    const double dun = 2 * std::sin(4e-4) * x - (rpi + rpj) * (1 - std::cos(4e-4));
    if (kn * un + eta * dun / dt >= 0) lagged_width += 2 * ri / n;
  }
  EXPECT_GT(lagged_width, 0.5 * ri);    // the case the rule is for
  EXPECT_LT(a.width, 0.1 * lagged_width);
  EXPECT_NEAR(a.width, b.width, 1.01e-8);    // behaves as a fresh region, plus the sliver
  // the compressed part is the same; the sliver (still within the tensile limit) adds at
  // most T times its width
  EXPECT_NEAR(sliver.region.hi(), fresh.region.hi(), 1e-12);
  EXPECT_NEAR(a.Fn, b.Fn, T * 1e-8);
}
