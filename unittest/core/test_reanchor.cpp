// Re-anchoring (reanchor.h): the common turn dropped and the relative one kept, the paper's
// rolling moment of an unbonded disc that rolls on, a sliding bond that keeps its gap, a bond in
// tension that keeps its rotations, and a bond that rolled past its width moving with its
// material.
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace planedem;
using test_support::Driver;
using test_support::params;
using test_support::rel;

namespace {

using Undamped = Features<false, true, true, true>;

}    // namespace

TEST(Reanchor, UnbondedContactDropsItsCommonTurnAndKeepsItsForces)
{
  // a compressed, cohesionless contact; disc i turns on its own in small steps (half common
  // turn, half relative turn); friction high enough that no point slips
  const double r = 0.01, kn = 1e8, ks = 4e7, mu = 1e3, delta = 2e-5, kappa = 2 / r;
  const double dth = 4e-5;
  const int n = 20;
  Driver<Undamped> d(params(kn, ks, mu), r, r);
  d.step(delta);
  ContactResult res;
  for (int k = 0; k < n; ++k) res = d.step(delta, dth, 0.0);
  // the common turn is dropped every step, the relative turn kept (within the roll window)
  EXPECT_NEAR(d.s.theta_i + d.s.theta_j, dth, 1e-15);    // only the last increment's common
  EXPECT_NEAR(d.s.theta_i - d.s.theta_j, n * dth, 1e-12);
  // the normal force stays the 3/2-power value (the relative turn only tilts u_n)
  const double Fn0 = 4.0 / 3.0 * kn * std::sqrt(2 / kappa) * std::pow(delta, 1.5);
  EXPECT_LT(rel(res.Fn, Fn0), 1e-3);
  // the tangential spring accumulates all increments through the slip transfer: below the
  // cap, u_s = -r' k dth after k steps over the whole region, to first order in the angle. The
  // relative turn moves the region by dth / kappa a step, and the material that joins at step k
  // joins unstrained (its offset is u_s then), so
  // F_s = ks (-r' n dth width + sum_k (dth / kappa) r' k dth)
  const double rp = r - delta / 2;
  const double expect = ks * rp * dth * (-n * res.width + dth / kappa * n * (n + 1) / 2.0);
  EXPECT_LT(rel(res.Fs, expect), 2e-4) << res.Fs << " " << expect;
}

TEST(Rolling, AnUnbondedDiscRollingOnAnotherFeelsThePapersMomentAndStaysStable)
{
  // disc i rolls without slip on disc j (r'_i dti = -r'_j dtj) at a fixed approach, for 20
  // rad. Without tension the region is {u_n >= 0}, a parabola's superlevel set with vertex
  // x* = (sin tj - sin ti) / kappa and height delta' = u_n(x*): F_n = (4/3) kn a' delta' with
  // a' = sqrt(2 delta' / kappa), and M = F_n x*, which opposes the rolling. Past the region's
  // width the plane restarts (fresh material rolls in), so the moment is a sawtooth bounded
  // by about 2 F_n a, and F_n stays that of the gap of circles.
  const double ri = 0.01, rj = 0.02, kn = 1e9, delta = 2e-5, kappa = (ri + rj) / (ri * rj);
  Driver<Undamped> d(params(kn, 5e8, 0.5), ri, rj);
  d.step(delta);
  const double arm_i = ri - delta * rj / (ri + rj), arm_j = rj - delta * ri / (ri + rj);
  const double dti = 1e-4, a = std::sqrt(2 * delta / kappa);
  const double Fn0 = 4.0 / 3.0 * kn * a * delta;
  int restarts = 0;
  double sum_m = 0.0, most_m = 0.0, prev_m = 0.0, work = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const ContactResult res = d.step(delta, dti, -dti * arm_i / arm_j);
    work += res.work;
    const double ti = d.s.theta_i, tj = d.s.theta_j;
    const double xs = (std::sin(tj) - std::sin(ti)) / kappa;
    const double un_peak = delta - 0.5 * kappa * xs * xs - std::sin(ti) * xs -
                           arm_i * (1 - std::cos(ti)) + std::sin(tj) * xs -
                           arm_j * (1 - std::cos(tj));
    const double ap = std::sqrt(2 * un_peak / kappa);
    ASSERT_LT(rel(res.Fn, 4.0 / 3.0 * kn * ap * un_peak), 1e-9) << k;
    ASSERT_LT(std::fabs(res.M - res.Fn * xs), 1e-9 * res.Fn * a) << k;
    ASSERT_LT(rel(res.Fn, Fn0), 1e-2) << k;    // stable: the gap of circles, to 1%
    EXPECT_LE(res.M, 1e-12 * Fn0 * a);         // opposes rolling (i turns counter-clockwise)
    if (std::fabs(res.M) < 0.5 * std::fabs(prev_m)) ++restarts;
    prev_m = res.M;
    sum_m += res.M;
    most_m = std::max(most_m, -res.M);
  }
  EXPECT_GT(restarts, 50);
  EXPECT_LT(most_m, 2.1 * Fn0 * a);
  // the mean moment: half the sawtooth's peak, about F_n a
  EXPECT_NEAR(-sum_m / n / (Fn0 * a), 1.0, 0.1);
  // the work the rolling disc did on the contact is the moment's (no stored energy is left
  // over, no dashpot or slip): the mean moment times the relative turn, the rolling resistance
  const double relative_turn = n * dti * (1 + arm_i / arm_j);
  EXPECT_NEAR(work, -sum_m / n * relative_turn, 1e-3 * work);
  EXPECT_GT(work, 0.0);
}

TEST(Reanchor, ASlidingBondKeepsItsGapAndItsRelativeTurn)
{
  // a bond between unequal discs, held in slight tension, sheared by a common turn of both
  // discs (0.3 rad in all) plus a small relative turn; shear cohesion high enough that
  // nothing slips
  const double ri = 0.01, rj = 0.02, kn = 1e8, ks = 4e7, T = 1e5, kappa = (ri + rj) / (ri * rj);
  ContactParams p = params(kn, ks, 0.0, 1e9, T);
  Driver<Undamped> d(p, ri, rj);
  for (int k = 0; k <= 10; ++k) d.step(2e-5 * k / 10);
  const double delta = -2e-6, common = 1e-4, rel_turn = 2e-6;
  const int n = 3000;
  ContactResult res;
  for (int k = 0; k < n; ++k) {
    res = d.step(delta, common, common + rel_turn);
    ASSERT_GT(res.tension_width, 0.0) << k;
  }
  // the relative turn is kept whole, the common one dropped step by step
  EXPECT_NEAR(d.s.theta_j - d.s.theta_i, n * rel_turn, 1e-12);
  EXPECT_LT(std::fabs(d.s.theta_i) + std::fabs(d.s.theta_j), 2 * common + n * rel_turn);
  // the bonded width stays that of the compression, a = sqrt(2 delta_max / kappa), and the
  // normal force that of the gap of circles over it, less only the parting of the faces by
  // the small turns kept (the odd part of u_n integrates to zero): without re-anchoring the
  // common turn would part them by (r'_i + r'_j)(1 - cos 0.3) = 1.3e-3 m and break the bond
  const double a = std::sqrt(2 * 2e-5 / kappa);
  const double arm_i = ri - delta * rj / (ri + rj), arm_j = rj - delta * ri / (ri + rj);
  const double lift = arm_i * (1 - std::cos(d.s.theta_i)) + arm_j * (1 - std::cos(d.s.theta_j));
  const double Fn0 = kn * (2 * a * (delta - lift) - kappa * a * a * a / 3);
  EXPECT_NEAR(res.width, 2 * a, 1e-9);
  EXPECT_LT(rel(res.Fn, Fn0), 1e-3) << res.Fn << " " << Fn0;
  // the sliding stays in the tangential spring: the paper's u_s at the total turns (the
  // common turn is kept as an angle while nothing slips), uniform over the centred region
  const double us = -(arm_i * std::sin(n * common) + arm_j * std::sin(n * (common + rel_turn)));
  EXPECT_LT(rel(res.Fs, ks * res.width * us), 1e-3) << res.Fs << " " << ks * res.width * us;
  // the common turn kept as an angle, plus the one this step has not yet dropped
  EXPECT_NEAR(d.s.common + (arm_i * d.s.theta_i + arm_j * d.s.theta_j) / (arm_i + arm_j),
              n * (common + arm_j / (arm_i + arm_j) * rel_turn), 1e-12);
}

TEST(Reanchor, ABondInTensionKeepsItsRotations)
{
  const double r = 0.01, kn = 1e8, T = 1e5;
  Driver<Undamped> d(params(kn, 0.0, 0.0, T, T), r, r);
  for (int k = 0; k <= 10; ++k) d.step(2e-5 * k / 10);
  // bent, in tension, by less than rolls the faces over the region's width (2.8e-4 m)
  for (int k = 0; k < 20; ++k) {
    const ContactResult res = d.step(-2e-6, 1e-3, -1e-3);
    ASSERT_GT(res.tension_width, 0.0);
    EXPECT_FALSE(reanchor_of<Undamped>(d.p, r, r, d.s).active);
  }
  EXPECT_NEAR(d.s.theta_i, 0.02, 1e-12);
}

TEST(Reanchor, ABondThatRolledOffItsWidthMovesWithItsMaterial)
{
  // a bond between unequal discs rolls (no slip: r'_i dti = -r'_j dtj) until its faces have
  // rolled past the width of the region; then its reference moves to where its material is
  const double ri = 0.01, rj = 0.02, kn = 1e8, ks = 4e7, T = 1e5;
  Driver<Undamped> d(params(kn, ks, 0.0, 1e9, T), ri, rj);
  for (int k = 0; k <= 10; ++k) d.step(2e-5 * k / 10);
  const double delta = -1e-6, dti = 2e-3;
  const double arm_i = ri - delta * rj / (ri + rj), arm_j = rj - delta * ri / (ri + rj);
  ContactResult res;
  int k = 0;
  for (; k < 200 && reanchor_of<Undamped>(d.p, ri, rj, d.s).shift == 0.0; ++k)
    res = d.step(delta, dti, -dti * arm_i / arm_j);
  ASSERT_LT(k, 200) << "never re-anchored";
  ASSERT_GT(res.tension_width, 0.0);
  EXPECT_GT(arm_i * std::fabs(d.s.theta_i), res.width);                  // rolled past the width
  EXPECT_LT(arm_i * std::fabs(d.s.theta_i), res.width + arm_i * dti);    // by less than a step
  const double m = 0.5 * (arm_i * std::sin(d.s.theta_i) - arm_j * std::sin(d.s.theta_j));
  EXPECT_NEAR(reanchor_of<Undamped>(d.p, ri, rj, d.s).shift, m, 1e-15);
  const IntervalSet before = region_in_plane(d.s);
  // the same configuration from the new reference: no further turn, same approach
  const ContactResult again = d.step(delta, 0.0, 0.0);
  EXPECT_EQ(d.s.theta_i, 0.0);
  EXPECT_EQ(d.s.theta_j, 0.0);
  // every material point keeps its displacements: the same forces and stored energy, the
  // region moved by m, and the moment now taken about where the material is
  EXPECT_LT(rel(again.Fn, res.Fn), 1e-9);
  EXPECT_LT(rel(again.Fs, res.Fs), 1e-9);
  EXPECT_LT(rel(again.energy, res.energy), 1e-9);
  const IntervalSet after = region_in_plane(d.s);
  ASSERT_EQ(after.n, before.n);
  EXPECT_NEAR(after.lo(), before.lo() + m, 1e-12);
  EXPECT_NEAR(after.hi(), before.hi() + m, 1e-12);
  EXPECT_LT(std::fabs(again.M - (res.M + m * res.Fn)), 1e-9 * std::fabs(res.Fn) * res.width);
  // and it goes on rolling from there
  const ContactResult next = d.step(delta, dti, -dti * arm_i / arm_j);
  EXPECT_GT(next.tension_width, 0.0);
  EXPECT_NEAR(d.s.theta_i, dti, 1e-15);
  // pressed for a moment so hard that no point is in tension, it stays a bond: it keeps its
  // normal offset and its turns, so its forces and stored energy stay continuous (up to the
  // common turn that the new r' leaves: 7e-6 rad here)
  double N_before[3], N_after[3];
  offset_in_plane(d.s, d.s.normal, N_before);
  const ContactResult pressed = d.step(2e-4, 0.0, 0.0);
  ASSERT_EQ(pressed.tension_width, 0.0);
  const ContactResult again2 = d.step(2e-4, 0.0, 0.0);
  offset_in_plane(d.s, d.s.normal, N_after);
  EXPECT_NEAR(N_after[1], N_before[1], 1e-12 * std::fabs(N_before[1]));
  EXPECT_NEAR(d.s.theta_i, dti, 1e-5);
  EXPECT_LT(rel(again2.Fn, pressed.Fn), 1e-7);
  EXPECT_LT(std::fabs(again2.M - pressed.M), 1e-7 * std::fabs(pressed.Fn) * pressed.width);
  EXPECT_LT(rel(again2.energy, pressed.energy), 1e-7);
}
