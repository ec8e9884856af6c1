// The plane contact law as a whole (plane_contact.h: evaluate and its stages together) against
// closed forms (docs/model.md) and an independent point-wise reference (reference.h): the
// 3/2-power law, pull-off and bending, every resultant and energy against quadrature, the view
// from the other element, objectivity, re-evaluation and the limits of validity. The plain
// result structs of contact_result.h are checked here, through what evaluate returns.
#include "driver.h"
#include "plane_contact.h"
#include "reference.h"
#include "trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace planedem;
using test_support::Driver;
using test_support::geometry_of;
using test_support::logu_spread;
using test_support::params;
using test_support::random_trajectory;
using test_support::rel;
using test_support::Trajectory;

namespace {

using Full = Features<true, true, true, true>;            // everything on, plastic slip
using FullElastic = Features<true, true, true, false>;    // the paper's literal cap
using Undamped = Features<false, true, true, true>;
using Plain = Features<false, false, false, false>;    // normal springs only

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
    // the tangential offset: plastic slip and what re-anchoring moved out of the rotations;
    // material outside the extent it was left on joins unstrained (slip plastic)
    law.offset = [&](double x) {
      const double t = x - advanced.origin;
      if (F::plastic && !advanced.slip_prev.covers(t))
        return reference::u_s(k, x, k.delta, k.ti, k.tj);
      return advanced.slip_prev(t);
    };
    const IntervalSet region_now = region_in_plane(d.s), region_before = region_in_plane(advanced);
    // the region split where the offset jumps (its cuts, where material joins), so that the
    // midpoint rule sees no jump inside a part
    std::vector<std::pair<double, double>> parts;
    {
      const SlipProfile &sp = advanced.slip_prev;
      std::vector<double> jumps = {sp.lo, sp.hi};
      for (int m = 0; m < sp.cuts; ++m) jumps.push_back(sp.cut[m]);
      for (int m = 0; m < region_now.n; ++m) {
        std::vector<double> ends = {region_now.piece[m].lo};
        for (double j : jumps)
          if (j + advanced.origin > ends[0] && j + advanced.origin < region_now.piece[m].hi)
            ends.push_back(j + advanced.origin);
        std::sort(ends.begin() + 1, ends.end());
        ends.push_back(region_now.piece[m].hi);
        for (size_t q = 0; q + 1 < ends.size(); ++q) parts.emplace_back(ends[q], ends[q + 1]);
      }
    }
    double Fn = 0, M = 0, Fs = 0, En = 0, Es = 0, Dd = 0, Dslip = 0;
    for (const auto &part : parts) {
      const double a = part.first, e = part.second;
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
    ASSERT_EQ(t.slip.cuts, b.s.slip.cuts);
    for (double x : {t.slip.lo, 0.5 * (t.slip.lo + t.slip.hi), t.slip.hi})
      EXPECT_NEAR(t.slip(x), b.s.slip(x), 1e-9 * (std::fabs(b.s.slip(x)) + 1e-12)) << x;
    EXPECT_NEAR(t.slip.lo, b.s.slip.lo, 1e-15);
    EXPECT_NEAR(t.slip.hi, b.s.slip.hi, 1e-15);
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
  const double arm_i = ri - delta * rj / (ri + rj), arm_j = rj - delta * ri / (ri + rj);
  int reanchored = 0;
  for (int k = 0; k < 150; ++k) {
    const double dtj = -dti * arm_i / arm_j * (1 + 0.1 * std::sin(0.3 * k));    // some slip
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

// ---------------------------------------------------------------- re-evaluation, validity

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
  EXPECT_EQ(again.slip(0.0), d.s.slip(0.0));
  EXPECT_EQ(again.slip.cuts, d.s.slip.cuts);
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
