// The normal force profile (normal_profile.h): f_n = k_n u_n + eta_n du_n / dt with the dashpots
// of the damping width, against the closed form of a central contact; a region that emptied
// re-forms only while the elements approach (the rule itself, and through the law).
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace planedem;
using test_support::Driver;
using test_support::params;

namespace {

using Full = Features<true, true, true, true>;    // everything on, plastic slip

}    // namespace

TEST(Dormant, AnEmptiedRegionReformsOnlyWhileApproaching)
{
  // no cohesion, heavy damping: separating fast empties the region while still overlapping
  Driver<Full> d(params(1e8, 0, 0, 0, 0, 2.0, 0), 0.01, 0.01, 0.3, 1e-6);
  for (int k = 1; k <= 10; ++k) d.step(1e-6 * k);
  ContactResult r = d.step(5e-7);    // pulled back fast
  EXPECT_EQ(r.width, 0.0);
  EXPECT_TRUE(r.alive);    // still overlapping: the contact goes on without a region
  r = d.step(4.9e-7);      // separating slowly: stays empty
  EXPECT_EQ(r.width, 0.0);
  r = d.step(6e-7);    // approaching again: the region re-forms
  EXPECT_GT(r.width, 0.0);
}

// Stage 3 on a central contact approaching at a steady rate: f_n = k_n u_n + eta_n du_n / dt,
// its value at the centre the closed form kn delta + eta_n (delta - delta_prev) / dt with
// eta = 2 zeta sqrt(m k / b*), the same for the tangential dashpot with k_s; a dormant
// region (emptied, not at first touch) re-forms only while approaching.
TEST(NormalProfile, TheProfileIsTheSpringAndTheDashpotOfTheDampingWidth)
{
  using F = Features<true, true, true, true>;
  const double r = 0.01, kn = 1e9, ks = 4e8, m = 0.1, dt = 1e-6, zn = 0.3, zs = 0.2;
  ContactParams p;
  p.kn = kn, p.ks = ks, p.zeta_n = zn, p.zeta_s = zs;
  PairGeometry g;
  g.ri = g.rj = r;
  g.mean_mass = m;
  g.dt = dt;
  g.delta = 2e-6;
  ContactState s = first_touch(1.0, 0.0, 1.8e-6);
  s.width_prev = 4e-4;
  s.region.unite_with({-2e-4, 2e-4});
  const detail::Kinematics k = detail::kinematics(g, s);
  const detail::NormalLaw law = detail::normal_law<F>(p, g, k, s);
  EXPECT_TRUE(law.regrow);
  ASSERT_GT(law.bstar, 0.0);
  const double eta_n = zn * 2.0 * std::sqrt(m * kn / law.bstar);
  const double eta_s = zs * 2.0 * std::sqrt(m * ks / law.bstar);
  EXPECT_NEAR(law.eta_n_dt, eta_n / dt, 1e-14 * eta_n / dt);
  EXPECT_NEAR(law.eta_s_dt, eta_s / dt, 1e-14 * eta_s / dt);
  const double centre = kn * 2e-6 + eta_n * 0.2e-6 / dt;
  EXPECT_NEAR(law.fn(0.0), centre, 1e-12 * centre);
  // the curvature of u_n: -kappa / 2 with kappa = 2 / r
  EXPECT_NEAR(law.fn(1e-4) - law.fn(0.0), -kn * 0.5 * (2.0 / r) * 1e-8, 1e-9 * centre);
  // dormant: an overlapping pair whose region emptied
  ContactState dormant = first_touch(1.0, 0.0, 2.2e-6);    // separating
  dormant.width_prev = 0.0;
  EXPECT_FALSE(detail::normal_law<F>(p, g, detail::kinematics(g, dormant), dormant).regrow);
  dormant.delta_prev = 1.8e-6;    // approaching
  EXPECT_TRUE(detail::normal_law<F>(p, g, detail::kinematics(g, dormant), dormant).regrow);
  ContactState fresh = first_touch(1.0, 0.0, 2.2e-6);    // first touch: b* = -1, not dormant
  EXPECT_TRUE(detail::normal_law<F>(p, g, detail::kinematics(g, fresh), fresh).regrow);
}
