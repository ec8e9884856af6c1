// Unit tests of the LAMMPS-free plane contact law against closed forms (MODEL.md) and an
// independent point-wise reference (reference.h), and its objectivity on random trajectories.
#include "driver.h"
#include "plane_contact.h"
#include "reference.h"
#include "trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace planedem;
using test_support::Driver;
using test_support::geometry_of;
using test_support::logu_spread;
using test_support::params;
using test_support::random_trajectory;
using test_support::Trajectory;

namespace {

using Full = Features<true, true, true, true>;            // everything on, plastic slip
using FullElastic = Features<true, true, true, false>;    // the paper's literal cap
using Undamped = Features<false, true, true, true>;
using Plain = Features<false, false, false, false>;    // normal springs only

double rel(double a, double b)
{
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

}    // namespace

// ---------------------------------------------------------------- closed forms

TEST(ClosedForm, ThreeHalvesPowerLaw)
{
  for (double ratio : {1.0, 3.0, 100.0}) {
    const double ri = 0.01, rj = 0.01 * ratio, kn = 1e7;
    const double kappa = (ri + rj) / (ri * rj);
    Driver<Plain> d(params(kn), ri, rj);
    for (double delta : {1e-7, 1e-5, 2e-4}) {
      d = Driver<Plain>(params(kn), ri, rj);
      const ContactResult r = d.step(delta);
      const double a = std::sqrt(2 * delta / kappa);
      EXPECT_LT(rel(r.width, 2 * a), 1e-12) << ratio;
      EXPECT_LT(rel(r.Fn, 4.0 / 3.0 * kn * std::sqrt(2 / kappa) * std::pow(delta, 1.5)), 1e-12);
      EXPECT_NEAR(r.M, 0.0, 1e-12 * r.Fn * a);
      EXPECT_EQ(r.Fs, 0.0);
      // stored energy: integral of F_n d(delta) = (8/15) kn sqrt(2/kappa) delta^(5/2)
      EXPECT_LT(rel(r.energy, 8.0 / 15.0 * kn * std::sqrt(2 / kappa) * std::pow(delta, 2.5)),
                1e-10);
    }
  }
}

TEST(Work, TheWorkOfACentralLoadCycleIsTheStoredEnergy)
{
  // load to delta_max and unload again, no damping: the work the discs did on the contact is
  // the stored energy (8/15) kn sqrt(2/kappa) delta^(5/2) on the way in, zero after the cycle
  const double r = 0.01, kn = 1e8, dmax = 2e-5, kappa = 2 / r;
  Driver<Undamped> d(params(kn), r, r);
  const int n = 4000;
  double work = 0.0;
  for (int k = 0; k <= n; ++k) work += d.step(dmax * k / n).work;
  const double E = 8.0 / 15.0 * kn * std::sqrt(2 / kappa) * std::pow(dmax, 2.5);
  EXPECT_LT(rel(work, E), 1e-6);
  for (int k = n - 1; k >= 0; --k) work += d.step(dmax * k / n).work;
  EXPECT_LT(std::fabs(work), 1e-6 * E);
}

TEST(ClosedForm, PullOffForceAndDistance)
{
  const double r = 0.005, kn = 2e8, T = 4e4;    // tensile limit T (c = -T)
  const double kappa = 2 / r;
  Driver<Undamped> d(params(kn, 0.0, 0.0, 0.0, T), r, r);
  const double dmax = T / kn;    // >= T / (2 kn): MODEL.md's condition for the closed form
  const int n = 20000;
  double fmin = 0.0, delta_at_min = 0.0, pulloff = 0.0;
  for (int k = 0; k <= n; ++k) d.step(dmax * k / n);
  for (int k = 0; k <= 3 * n; ++k) {
    const double delta = dmax - 2.1 * dmax * k / (3 * n);
    const ContactResult res = d.step(delta);
    // region while pulling: |x| <= min(a_max, sqrt(2 (delta + T/kn) / kappa))
    const double amax = std::sqrt(2 * dmax / kappa);
    const double arg = 2 * (delta + T / kn) / kappa;
    const double expect = arg > 0 ? 2 * std::min(amax, std::sqrt(arg)) : 0.0;
    ASSERT_NEAR(res.width, expect, 1e-9 * amax) << delta;
    if (res.Fn < fmin) {
      fmin = res.Fn;
      delta_at_min = delta;
    }
    if (!res.alive && pulloff == 0.0) {
      pulloff = delta;
      EXPECT_TRUE(res.broken);
    }
  }
  const double fmax_closed = 4.0 / 3.0 * T * std::sqrt(T / (kn * kappa));
  EXPECT_LT(rel(-fmin, fmax_closed), 1e-6);
  EXPECT_NEAR(delta_at_min, -T / (2 * kn), 2.1 * dmax / (3 * n));
  EXPECT_NEAR(pulloff, -T / kn, 2.1 * dmax / (3 * n) * 1.01);
}

TEST(ClosedForm, BendingMoment)
{
  const double r = 0.01, kn = 1e8, T = 1e12;    // strong bond keeps the tensile edge intact
  const double kappa = 2 / r, delta = 1e-5;
  for (double theta : {1e-6, 1e-5}) {
    Driver<Undamped> d(params(kn, 0.0, 0.0, 0.0, T), r, r);
    d.step(delta);
    const ContactResult res = d.step(delta, theta, -theta);
    const double a = std::sqrt(2 * delta / kappa);
    ASSERT_LT(2 * kn * theta * a, T);
    EXPECT_LT(rel(res.M, -4.0 / 3.0 * kn * a * a * a * theta), 1e-3) << theta;
    // the moment turns i back: opposite sign to its rotation
    EXPECT_LT(res.M * theta, 0.0);
  }
}

// ---------------------------------------------------------------- the region rule

namespace {

struct RegionCase {
  double ri, rj, kn, T;
  std::vector<std::array<double, 3>> steps;    // delta, dtheta_i, dtheta_j
};

// Runs the core and the grid rule side by side and compares the regions at every step.
// Returns the largest number of pieces seen.
int compare_regions(const RegionCase &c)
{
  Driver<Undamped> d(params(c.kn, 0.0, 0.0, 0.0, c.T), c.ri, c.rj);
  const double rmin = std::min(c.ri, c.rj);
  reference::RegionGrid grid(-rmin, rmin, 200000);
  reference::Kinematics k{c.ri, c.rj, 0, 0, 0, 0, 0, 0};
  reference::Law law{c.kn, 0, 0, 0, 1, 0, 0};
  int most = 0;
  for (size_t n = 0; n < c.steps.size(); ++n) {
    const auto &st = c.steps[n];
    const double moved = reanchor_of<Undamped>(d.p, c.ri, c.rj, d.s).shift;
    const ContactResult r = d.step(st[0], st[1], st[2]);
    grid.shift(moved);    // a re-anchored bond's region moves with its material
    k.delta = st[0];
    k.ti = d.s.theta_i;    // the rotations the law used in this step (re-anchoring included)
    k.tj = d.s.theta_j;
    double N[3];    // and the normal offset of a bond that rolled off
    offset_in_plane(d.s, d.s.normal, N);
    grid.step(
        [&](double x) {
          return reference::f_n(k, law, x) + c.kn * (N[0] + N[1] * x + N[2] * x * x);
        },
        c.T);
    const auto pieces = grid.pieces();
    const IntervalSet region = region_in_plane(d.s);
    EXPECT_NEAR(r.width, grid.width(), 4 * grid.h()) << "step " << n;
    EXPECT_EQ(region.n, static_cast<int>(pieces.size())) << "step " << n;
    if (region.n == static_cast<int>(pieces.size()))
      for (int m = 0; m < region.n; ++m) {
        EXPECT_NEAR(region.piece[m].lo, pieces[m].first, 2 * grid.h()) << n << " " << m;
        EXPECT_NEAR(region.piece[m].hi, pieces[m].second, 2 * grid.h()) << n << " " << m;
      }
    most = std::max(most, region.n);
  }
  return most;
}

}    // namespace

TEST(RegionRule, CompressionTensionWithinAndBeyondLimit)
{
  RegionCase c{0.01, 0.02, 1e8, 2e3, {}};
  for (int k = 0; k <= 10; ++k) c.steps.push_back({2e-5 * k / 10, 0, 0});           // compression
  for (int k = 0; k <= 10; ++k) c.steps.push_back({2e-5 - 3e-5 * k / 10, 0, 0});    // to tension
  c.steps.push_back({-1.5e-5, 0, 0});    // within the limit: T/kn = 2e-5
  c.steps.push_back({-2.5e-5, 0, 0});    // beyond: the region empties
  EXPECT_EQ(compare_regions(c), 1);
}

TEST(RegionRule, PartialBreakageAndReloading)
{
  RegionCase c{0.01, 0.01, 1e8, 2e3, {}};
  for (int k = 0; k <= 10; ++k) c.steps.push_back({2e-5 * k / 10, 0, 0});
  // bend under slight tension: one edge goes beyond the limit and tears off
  for (int k = 0; k < 20; ++k) c.steps.push_back({-5e-6, 2e-4, -2e-4});
  // unbend and compress again: I grows back over the torn part
  for (int k = 0; k < 20; ++k) c.steps.push_back({-5e-6 + 3e-5 * (k + 1) / 20, -2e-4, 2e-4});
  EXPECT_EQ(compare_regions(c), 1);
}

TEST(RegionRule, DisjointPieces)
{
  // bond a narrow region, hold it in tension within the limit, then turn the elements so that
  // a new compressed zone opens beside it: two pieces
  RegionCase c{0.01, 0.01, 1e8, 1e5, {}};
  c.steps.push_back({1e-7, 0, 0});
  c.steps.push_back({-1e-5, 0, 0});
  for (int k = 0; k < 10; ++k) c.steps.push_back({-1e-5, -4e-3, 0});
  c.steps.push_back({1e-6, 0, 0});
  c.steps.push_back({1e-6, 0, 0});
  EXPECT_EQ(compare_regions(c), 2);
}

// ---------------------------------------------------------------- closed forms vs quadrature

namespace {

struct Scenario {
  const char *name;
  double ri, rj, kn, ks, mu, c, T, zn, zs;
  std::vector<std::array<double, 3>> steps;
};

// Returns the largest |released| seen, so that callers can check the check was not vacuous.
template <class F> double check_against_quadrature(const Scenario &sc)
{
  double most_released = 0.0;
  Driver<F> d(params(sc.kn, sc.ks, sc.mu, sc.c, sc.T, sc.zn, sc.zs), sc.ri, sc.rj, 0.7, 1e-4);
  for (size_t n = 0; n < sc.steps.size(); ++n) {
    const auto &st = sc.steps[n];
    const ContactState before = d.s;    // the state the step starts from (after advance below)
    ContactState advanced = before;
    if (n > 0) advance<F>(d.p, sc.ri, sc.rj, advanced, st[1], st[2], 1.0, 0.0);
    const ContactResult r = d.step(st[0], st[1], st[2]);
    if (r.width == 0.0) continue;

    reference::Kinematics k{sc.ri,
                            sc.rj,
                            st[0],
                            advanced.theta_i,
                            advanced.theta_j,
                            n > 0 ? advanced.delta_prev : 0.0,
                            advanced.theta_i_prev,
                            advanced.theta_j_prev};
    if (n == 0) k.ti = k.tj = 0.0;
    k.common = advanced.common;
    double b = n > 0 ? advanced.width_prev : 0.0;
    if (!(b > 0)) {
      // no previous region: the core uses the width consistent with its own damping, which is
      // then the width of the region it returns (FirstTouch.* checks that property)
      b = r.width;
    }
    reference::Law law{sc.kn, sc.ks, 0.0, 0.0, d.g.dt, sc.mu, F::cohesion ? sc.c : 0.0};
    law.plastic = F::plastic;
    if (F::damping && b > 0) {
      law.eta_n = sc.zn * 2 * std::sqrt(d.g.mean_mass * sc.kn / b);
      law.eta_s = sc.zs * 2 * std::sqrt(d.g.mean_mass * sc.ks / b);
    }
    // the tangential offset: plastic slip and what re-anchoring moved out of the rotations
    law.slip0 = advanced.slip_prev[0];
    law.slip1 = advanced.slip_prev[1];
    law.slip2 = advanced.slip_prev[2];
    law.slip_origin = advanced.origin;
    const IntervalSet region_now = region_in_plane(d.s), region_before = region_in_plane(advanced);
    double Fn = 0, M = 0, Fs = 0, En = 0, Es = 0, Dd = 0, Dslip = 0;
    for (int m = 0; m < region_now.n; ++m) {
      const double a = region_now.piece[m].lo, e = region_now.piece[m].hi;
      using reference::quad;
      Fn += quad([&](double x) { return reference::f_n(k, law, x); }, a, e);
      M += quad([&](double x) { return x * reference::f_n(k, law, x); }, a, e);
      En += quad(
          [&](double x) {
            const double u = reference::u_n(k, x, k.delta, k.ti, k.tj);
            return 0.5 * sc.kn * u * u;
          },
          a, e);
      Dd += quad(
          [&](double x) {
            const double du = reference::u_n(k, x, k.delta, k.ti, k.tj) -
                              reference::u_n(k, x, k.delta0, k.ti0, k.tj0);
            return law.eta_n * du * du / law.dt;
          },
          a, e);
      if (F::tangential) {
        Fs += quad([&](double x) { return reference::f_s(k, law, x); }, a, e);
        Es += quad(
            [&](double x) {
              const double spring = reference::shear_spring(k, law, x);
              return 0.5 * spring * spring / sc.ks;
            },
            a, e);
        // dashpot work: all of it in the literal mode, the part within the cap when plastic
        Dd += quad(
            [&](double x) {
              const double du = reference::u_s(k, x, k.delta, k.ti, k.tj) -
                                reference::u_s(k, x, k.delta0, k.ti0, k.tj0);
              const double damper =
                  F::plastic ? reference::f_s(k, law, x) - reference::shear_spring(k, law, x)
                             : law.eta_s * du / law.dt;
              return damper * du;
            },
            a, e);
        if (F::plastic)
          Dslip += quad(
              [&](double x) {
                const double spring = reference::shear_spring(k, law, x);
                return spring * (reference::spring_trial(k, law, x) - spring) / sc.ks;
              },
              a, e);
      }
    }
    // normal spring energy the parts dropped from the region take away, minus what the parts
    // added bring without work: kn u0 u / 2 for both (u0, u: strain one step before, now)
    double released = 0.0;
    {
      std::vector<double> ends;
      auto inside = [](const IntervalSet &set, double x) {
        for (int m = 0; m < set.n; ++m)
          if (x > set.piece[m].lo && x < set.piece[m].hi) return true;
        return false;
      };
      for (const IntervalSet *set : {&region_before, &region_now})
        for (int m = 0; m < set->n; ++m) {
          ends.push_back(set->piece[m].lo);
          ends.push_back(set->piece[m].hi);
        }
      std::sort(ends.begin(), ends.end());
      auto spring_product = [&](double x) {
        // the normal offset N of a re-anchored bond is in u_n at both ends of the step
        double N[3];
        offset_in_plane(advanced, advanced.normal, N);
        const double off = N[0] + N[1] * x + N[2] * x * x;
        return 0.5 * sc.kn * (reference::u_n(k, x, k.delta0, k.ti0, k.tj0) + off) *
               (reference::u_n(k, x, k.delta, k.ti, k.tj) + off);
      };
      for (size_t m = 0; m + 1 < ends.size(); ++m) {
        const double a = ends[m], e = ends[m + 1], mid = 0.5 * (a + e);
        if (!(e > a)) continue;
        const bool before_in = inside(region_before, mid), now_in = inside(region_now, mid);
        if (before_in && !now_in) released += reference::quad(spring_product, a, e);
        if (now_in && !before_in) released -= reference::quad(spring_product, a, e);
      }
    }
    const double scaleF = std::fabs(Fn) + std::fabs(Fs) + 1e-300;
    const double w = r.width;
    EXPECT_LT(std::fabs(r.Fn - Fn) / scaleF, 1e-6) << sc.name << " step " << n;
    EXPECT_LT(std::fabs(r.M - M) / (scaleF * w), 1e-6) << sc.name << " step " << n;
    EXPECT_LT(std::fabs(r.Fs - Fs) / scaleF, 1e-6) << sc.name << " step " << n;
    const double scaleE = En + Es + Dd + Dslip + 1e-300;
    EXPECT_LT(std::fabs(r.energy - (En + Es)) / scaleE, 1e-6) << sc.name << " step " << n;
    EXPECT_LT(std::fabs(r.dissipated_damping - Dd) / scaleE, 1e-6) << sc.name << " step " << n;
    EXPECT_LT(std::fabs(r.dissipated_slip - Dslip) / scaleE, 1e-6) << sc.name << " step " << n;
    EXPECT_LT(std::fabs(r.released - released) / (scaleE + std::fabs(released)), 1e-6)
        << sc.name << " step " << n;
    most_released = std::max(most_released, std::fabs(released));
    EXPECT_GE(r.dissipated_damping, 0.0);
    EXPECT_GE(r.dissipated_slip, 0.0);
    // Newton's third law is built into the resultants; angular momentum needs r'_i + r'_j = d
    const double dist = sc.ri + sc.rj - st[0];
    EXPECT_LT(std::fabs(r.Ti + r.Tj - dist * r.Fs), 1e-12 * (std::fabs(r.Fs) * dist + 1e-300));
  }
  return most_released;
}

std::vector<Scenario> scenarios()
{
  std::vector<Scenario> out;
  {
    Scenario s{"compress-shear", 0.01, 0.015, 1e8, 5e7, 0.5, 1e3, 2e3, 0.3, 0.2, {}};
    for (int k = 0; k <= 8; ++k) s.steps.push_back({3e-5 * k / 8, 4e-4, 1e-4});
    for (int k = 0; k < 8; ++k) s.steps.push_back({3e-5, -6e-4, 3e-4});
    out.push_back(s);
  }
  {
    Scenario s{"bond-tension-bend", 0.01, 0.01, 1e8, 1e8, 0.3, 2e3, 3e3, 0.5, 0.5, {}};
    for (int k = 0; k <= 6; ++k) s.steps.push_back({2e-5 * k / 6, 0, 0});
    for (int k = 0; k < 10; ++k) s.steps.push_back({2e-5 - 3e-5 * (k + 1) / 10, 3e-4, -1e-4});
    out.push_back(s);
  }
  {
    Scenario s{"ratio-1-100", 0.001, 0.1, 1e9, 3e8, 0.8, 0.0, 0.0, 0.2, 0.2, {}};
    for (int k = 0; k <= 8; ++k) s.steps.push_back({1e-6 * k / 8, 1e-3, -2e-4});
    out.push_back(s);
  }
  return out;
}

}    // namespace

TEST(Quadrature, PlasticSlipWithDamping)
{
  double released = 0.0;
  for (const auto &s : scenarios())
    released = std::max(released, check_against_quadrature<Full>(s));
  EXPECT_GT(released, 0.0);    // some step dropped or added part of a region
}

TEST(Quadrature, ElasticCapWithDamping)
{
  for (const auto &s : scenarios()) check_against_quadrature<FullElastic>(s);
}

TEST(Quadrature, UndampedAndNoCohesion)
{
  for (const auto &s : scenarios()) {
    check_against_quadrature<Undamped>(s);
    check_against_quadrature<Features<true, false, true, true>>(s);
  }
}

// ---------------------------------------------------------------- friction and cohesion cap

TEST(Cap, FullySlidingCompressionAndTension)
{
  // opposite equal rotations of the n axis (rigid sliding of j around i): u_s uniform; push
  // it far past the cap; F_s must equal |c| b + mu * (integral of f_n over the compressed part)
  const double r = 0.01, kn = 1e8, ks = 1e8, mu = 0.4, c = 500.0, T = 3e3;
  for (double delta : {2e-5, -5e-6}) {    // compressed centre, or all in tension
    Driver<Undamped> d(params(kn, ks, mu, c, T), r, r);
    for (int k = 0; k <= 10; ++k) d.step(2e-5 * k / 10);
    ContactResult res;
    for (int k = 0; k < 5; ++k) res = d.step(delta, -2e-3, -2e-3);
    const double kappa = 2 / r;
    double compressed = 0;    // integral of f_n over f_n > 0 (no damping, n1 = 0)
    const double n0 = delta - 2 * (r - delta / 2) * (1 - std::cos(d.s.theta_i));
    if (n0 > 0) compressed = 4.0 / 3.0 * kn * std::sqrt(2 * n0 / kappa) * n0;
    // u_s = -(r'_i + r'_j) sin(theta) > 0 for theta < 0: force on i along +t
    EXPECT_GT(res.Fs, 0.0);
    EXPECT_LT(rel(res.Fs, c * res.width + mu * compressed), 1e-9) << delta;
    if (delta < 0) {
      EXPECT_LT(rel(res.Fs, c * res.width), 1e-12);
    }
  }
}

TEST(Slip, PlasticDissipatesAndReversesAtOnceElasticDoesNot)
{
  const double r = 0.01, kn = 1e8, ks = 1e8, mu = 0.5, c = 200.0, T = 1e3, delta = 2e-5;
  Driver<Undamped> plastic(params(kn, ks, mu, c, T), r, r);
  Driver<Features<false, true, true, false>> elastic(params(kn, ks, mu, c, T), r, r);
  for (int k = 0; k <= 10; ++k) {
    plastic.step(delta * k / 10);
    elastic.step(delta * k / 10);
  }
  const double dth = -1e-4;    // sliding: per step u_s grows by about 2 r' |dth|
  const double rp = r - delta / 2;
  ContactResult p, e;
  double slip_work = 0.0, cap_work = 0.0;
  // a common turn re-anchors every step (docs/model.md), so each step slides the faces by
  // -2 r' sin(dth) from a plane that starts with no rotation
  const double du = -2 * rp * std::sin(dth);
  for (int k = 0; k < 40; ++k) {
    p = plastic.step(delta, dth, dth);
    e = elastic.step(delta, dth, dth);
    if (k >= 20) {    // sustained sliding: the force at the cap times the slip
      slip_work += p.dissipated_slip;
      cap_work += p.Fs * du;
    }
  }
  // not exact: the stored slip is a quadratic projection (docs/model.md)
  EXPECT_LT(rel(slip_work, cap_work), 5e-3);
  EXPECT_EQ(e.dissipated_slip, 0.0);
  EXPECT_LT(rel(e.Fs, p.Fs), 1e-6);    // both at the cap

  // reverse: plastic unloads at once by ks * b * du_step; elastic stays on the cap
  const ContactResult p2 = plastic.step(delta, -dth, -dth);
  const ContactResult e2 = elastic.step(delta, -dth, -dth);
  const double du_step = 2 * rp * std::fabs(dth);
  EXPECT_LT(rel(p.Fs - p2.Fs, ks * p2.width * du_step), 2e-2);
  EXPECT_LT(rel(e2.Fs, e.Fs), 1e-3);
  EXPECT_EQ(p2.dissipated_slip, 0.0);
}

// ---------------------------------------------------------------- symmetry and balance

TEST(Symmetry, SwappedViewGivesTheSameContact)
{
  const double ri = 0.01, rj = 0.025;
  const ContactParams p = params(1e8, 6e7, 0.4, 800, 2e3, 0.3, 0.3);
  Driver<Full> a(p, ri, rj), b(p, rj, ri);
  const double steps[][3] = {{0, 0, 0},           {1e-5, 3e-4, -1e-4}, {2e-5, 3e-4, 2e-4},
                             {2e-5, -5e-4, 1e-4}, {5e-6, 1e-4, -6e-4}, {-4e-6, 2e-4, 2e-4}};
  for (const auto &st : steps) {
    const ContactResult ra = a.step(st[0], st[1], st[2]);
    const ContactResult rb = b.step(st[0], st[2], st[1]);
    const double sF = std::fabs(ra.Fn) + std::fabs(ra.Fs) + 1e-300;
    EXPECT_LT(std::fabs(ra.Fn - rb.Fn) / sF, 1e-12);
    EXPECT_LT(std::fabs(ra.Fs - rb.Fs) / sF, 1e-12);
    EXPECT_LT(std::fabs(ra.M + rb.M) / (sF * ri), 1e-12);
    EXPECT_LT(std::fabs(ra.Ti - rb.Tj) / (sF * ri), 1e-12);
    EXPECT_LT(std::fabs(ra.Tj - rb.Ti) / (sF * ri), 1e-12);
    EXPECT_NEAR(ra.energy, rb.energy, 1e-12 * (ra.energy + 1e-300));
    // the history transfer: j's state is i's seen through swap_view (packed and unpacked)
    double h[full_state_size];
    pack<true, true>(a.s, h);
    ContactState t = unpack<true, true>(h);
    swap_view(t);
    t.nx = b.s.nx;    // both drivers keep n along +X; a real pair's n reverses
    t.ny = b.s.ny;
    EXPECT_NEAR(t.theta_i, b.s.theta_i, 1e-15);
    EXPECT_NEAR(t.theta_j, b.s.theta_j, 1e-15);
    EXPECT_NEAR(t.origin, b.s.origin, 1e-15);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(t.slip[k], b.s.slip[k], 1e-9 * (std::fabs(b.s.slip[k]) + 1e-12)) << k;
    ASSERT_EQ(t.region.n, b.s.region.n);
    for (int m = 0; m < t.region.n; ++m) {
      EXPECT_NEAR(t.region.piece[m].lo, b.s.region.piece[m].lo, 1e-15);
      EXPECT_NEAR(t.region.piece[m].hi, b.s.region.piece[m].hi, 1e-15);
    }
  }
}

TEST(Symmetry, ARolledOffBondLooksTheSameFromBothSides)
{
  // a bond between unequal discs rolls until it re-anchors several times, seen from i (a) and
  // from j (b): same forces, opposite moments, and the re-anchored state (normal offset,
  // shift of the region) mirrors
  const double ri = 0.01, rj = 0.02, delta = -1e-6, dti = 2e-3;
  const ContactParams p = params(1e8, 4e7, 0.5, 1e9, 1e5, 0.2, 0.2);
  Driver<Full> a(p, ri, rj), b(p, rj, ri);
  for (int k = 0; k <= 10; ++k) {
    a.step(2e-5 * k / 10);
    b.step(2e-5 * k / 10);
  }
  const double rpi = ri - delta * rj / (ri + rj), rpj = rj - delta * ri / (ri + rj);
  int reanchored = 0;
  for (int k = 0; k < 150; ++k) {
    const double dtj = -dti * rpi / rpj * (1 + 0.1 * std::sin(0.3 * k));    // some slip
    const ContactResult ra = a.step(delta, dti, dtj);
    const ContactResult rb = b.step(delta, dtj, dti);
    if (reanchor_of<Full>(p, ri, rj, a.s).shift != 0.0) ++reanchored;
    const double sF = std::fabs(ra.Fn) + std::fabs(ra.Fs) + 1e-300;
    ASSERT_LT(std::fabs(ra.Fn - rb.Fn) / sF, 1e-9) << k;
    ASSERT_LT(std::fabs(ra.Fs - rb.Fs) / sF, 1e-9) << k;
    ASSERT_LT(std::fabs(ra.M + rb.M) / (sF * ri), 1e-9) << k;
    ContactState t = a.s;
    swap_view(t);
    EXPECT_NEAR(reanchor_of<Full>(p, rj, ri, t).shift, reanchor_of<Full>(p, rj, ri, b.s).shift,
                1e-12)
        << k;
    for (int m = 0; m < 3; ++m)
      EXPECT_NEAR(t.normal[m], b.s.normal[m], 1e-9 * (std::fabs(b.s.normal[m]) + 1e-12)) << k;
  }
  EXPECT_GE(reanchored, 2);
}

TEST(Symmetry, NAxisIncrementAndSwappedFrame)
{
  const double a = 0.3, da = 0.05;
  EXPECT_NEAR(n_axis_increment(std::cos(a), std::sin(a), std::cos(a + da), std::sin(a + da)), da,
              1e-15);
  // the reversed n axis turns by the same angle
  EXPECT_NEAR(n_axis_increment(-std::cos(a), -std::sin(a), -std::cos(a + da), -std::sin(a + da)),
              da, 1e-15);
  ContactState s = first_touch(std::cos(a), std::sin(a), 0.0);
  advance(s, Reanchor{}, 0.02, -0.01, std::cos(a + da), std::sin(a + da));
  EXPECT_NEAR(s.theta_i, 0.02 - da, 1e-15);
  EXPECT_NEAR(s.theta_j, -0.01 - da, 1e-15);
}

// A contact turned rigidly (the n axis and both discs by the same angle each step) sees the same
// turns in its frame: the forces in that frame are the same as those of the contact at rest.
TEST(Objectivity, ARigidlyTurningContactGivesTheSameForcesInItsFrame)
{
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  using F = Features<true, true, true, true>;
  double worst = 0.0;
  for (int n = 0; n < 50; ++n) {
    const Trajectory t = random_trajectory(rng, n % 2 == 0);
    const double spin = (U(rng) - 0.5) * 1e-2;    // rigid turn per step
    PairGeometry g = geometry_of(t);
    ContactState a = first_touch(1.0, 0.0, t.delta[0] * 0.9), b = a;
    double scale = 0.0, dev = 0.0, phi = 0.0;
    for (size_t k = 0; k < t.delta.size(); ++k) {
      if (k > 0) {
        phi += spin;
        advance<F>(t.p, t.ri, t.rj, a, t.dti[k], t.dtj[k], 1.0, 0.0);
        advance<F>(t.p, t.ri, t.rj, b, t.dti[k] + spin, t.dtj[k] + spin, std::cos(phi),
                   std::sin(phi));
      }
      g.delta = t.delta[k];
      const ContactResult ra = evaluate<F>(t.p, g, a), rb = evaluate<F>(t.p, g, b);
      scale = std::max(scale, std::fabs(ra.Fn));
      const double r = std::min(t.ri, t.rj);
      for (double d : {ra.Fn - rb.Fn, ra.Fs - rb.Fs, (ra.Ti - rb.Ti) / r, (ra.Tj - rb.Tj) / r})
        dev = std::max(dev, std::fabs(d));
    }
    // the turns of the two runs differ by the round-off of the n axis's turn (1e-16 a step);
    // a force is sensitive to a turn by r / delta relative to itself
    const double rmin = std::min(t.ri, t.rj), dmin = t.delta[0] / logu_spread(t);
    if (scale > 0.0) worst = std::max(worst, dev / scale * dmin / rmin);
  }
  EXPECT_LT(worst, 1e-13);
}

// ---------------------------------------------------------------- first touch, re-evaluation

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

TEST(Reevaluation, SameStateSameForces)
{
  Driver<Full> d(params(1e8, 6e7, 0.4, 800, 2e3, 0.3, 0.3), 0.01, 0.02);
  for (int k = 0; k < 8; ++k) d.step(2e-5 * k / 8, 3e-4, -1e-4);
  const ContactResult r1 = d.step(1.5e-5, -4e-4, 2e-4);
  ContactState again = d.s;
  const ContactResult r2 = evaluate<Full>(d.p, d.g, again);
  EXPECT_EQ(r1.Fn, r2.Fn);
  EXPECT_EQ(r1.Fs, r2.Fs);
  EXPECT_EQ(r1.M, r2.M);
  EXPECT_EQ(again.slip[0], d.s.slip[0]);
  EXPECT_EQ(again.region.n, d.s.region.n);
}

TEST(Validity, TooDeepIsReported)
{
  Driver<Plain> d(params(1e8), 0.01, 0.01);
  const ContactResult r = d.step(0.021);    // r'_i < 0
  EXPECT_TRUE(r.flags & too_deep);
}

TEST(Validity, TooWideIsClippedAndReported)
{
  Driver<Plain> d(params(1e8), 0.01, 0.01);
  const ContactResult r = d.step(0.011);    // a = sqrt(2 delta / kappa) > r
  EXPECT_TRUE(r.flags & too_wide);
  EXPECT_LE(r.width, 0.02 + 1e-15);
}

// ---------------------------------------------------------------- re-anchoring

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
  // cap, F_s = ks * width * (-r' * n * dth) (to first order in the angle)
  const double rp = r - delta / 2;
  const double expect = ks * res.width * (-rp * n * dth);
  EXPECT_LT(rel(res.Fs, expect), 1e-3) << res.Fs << " " << expect;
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
  const double rpi = ri - delta * rj / (ri + rj), rpj = rj - delta * ri / (ri + rj);
  const double dti = 1e-4, a = std::sqrt(2 * delta / kappa);
  const double Fn0 = 4.0 / 3.0 * kn * a * delta;
  int restarts = 0;
  double sum_m = 0.0, most_m = 0.0, prev_m = 0.0, work = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const ContactResult res = d.step(delta, dti, -dti * rpi / rpj);
    work += res.work;
    const double ti = d.s.theta_i, tj = d.s.theta_j;
    const double xs = (std::sin(tj) - std::sin(ti)) / kappa;
    const double un_peak = delta - 0.5 * kappa * xs * xs - std::sin(ti) * xs -
                           rpi * (1 - std::cos(ti)) + std::sin(tj) * xs - rpj * (1 - std::cos(tj));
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
  const double relative_turn = n * dti * (1 + rpi / rpj);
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
  const double rpi = ri - delta * rj / (ri + rj), rpj = rj - delta * ri / (ri + rj);
  const double lift = rpi * (1 - std::cos(d.s.theta_i)) + rpj * (1 - std::cos(d.s.theta_j));
  const double Fn0 = kn * (2 * a * (delta - lift) - kappa * a * a * a / 3);
  EXPECT_NEAR(res.width, 2 * a, 1e-9);
  EXPECT_LT(rel(res.Fn, Fn0), 1e-3) << res.Fn << " " << Fn0;
  // the sliding stays in the tangential spring: the paper's u_s at the total turns (the
  // common turn is kept as an angle while nothing slips), uniform over the centred region
  const double us = -(rpi * std::sin(n * common) + rpj * std::sin(n * (common + rel_turn)));
  EXPECT_LT(rel(res.Fs, ks * res.width * us), 1e-3) << res.Fs << " " << ks * res.width * us;
  // the common turn kept as an angle, plus the one this step has not yet dropped
  EXPECT_NEAR(d.s.common + (rpi * d.s.theta_i + rpj * d.s.theta_j) / (rpi + rpj),
              n * (common + rpj / (rpi + rpj) * rel_turn), 1e-12);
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
  const double rpi = ri - delta * rj / (ri + rj), rpj = rj - delta * ri / (ri + rj);
  ContactResult res;
  int k = 0;
  for (; k < 200 && reanchor_of<Undamped>(d.p, ri, rj, d.s).shift == 0.0; ++k)
    res = d.step(delta, dti, -dti * rpi / rpj);
  ASSERT_LT(k, 200) << "never re-anchored";
  ASSERT_GT(res.tension_width, 0.0);
  EXPECT_GT(rpi * std::fabs(d.s.theta_i), res.width);                // rolled past the width
  EXPECT_LT(rpi * std::fabs(d.s.theta_i), res.width + rpi * dti);    // by less than a step
  const double m = 0.5 * (rpi * std::sin(d.s.theta_i) - rpj * std::sin(d.s.theta_j));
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
  const ContactResult next = d.step(delta, dti, -dti * rpi / rpj);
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
