// The kinematics of the plane (kinematics.h): u_s is the paper's function of the approach and
// the turns, so that a closed path below the cap leaves no tangential force.
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace planedem;
using test_support::Driver;
using test_support::params;

TEST(Path, AClosedLoopBelowTheCapLeavesNoTangentialForce)
{
  // press, turn disc i at delta0, ease to delta0 / 2, turn back, press again: a closed path
  // in (delta, theta). The paper's u_s = -r'_i sin(theta_i) - r'_j sin(theta_j) returns to
  // zero. Shear cohesion keeps every point below the cap (no plastic slip); an unbonded
  // contact and a bond.
  const double ri = 0.01, rj = 0.02, kn = 1e9, ks = 5e8, d0 = 2e-5, turn = 2e-3;
  for (double T : {0.0, 1e9}) {
    Driver<Features<false, true, true, true>> d(params(kn, ks, 0.5, 1e9, T, 0.0, 0.0), ri, rj, 0.8,
                                                1e-6);
    const int n = 20;
    double peak = 0.0;
    ContactResult res;
    for (int k = 0; k <= n; ++k) res = d.step(d0 * k / n);
    for (int k = 0; k < n; ++k) peak = std::max(peak, std::fabs(d.step(d0, turn / n).Fs));
    for (int k = 1; k <= n; ++k) d.step(d0 * (1 - 0.5 * k / n));
    for (int k = 0; k < n; ++k) d.step(0.5 * d0, -turn / n);
    for (int k = 1; k <= n; ++k) res = d.step(d0 * (0.5 + 0.5 * k / n));
    ASSERT_GT(peak, 0.0);
    EXPECT_EQ(res.dissipated_slip, 0.0);
    EXPECT_LT(std::fabs(res.Fs), 1e-12 * peak) << "T " << T << ": " << res.Fs / peak;
  }
}
