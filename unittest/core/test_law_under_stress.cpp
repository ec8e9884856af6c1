// The contact law in states that stress it: friction after sliding stops, slivers of region,
// narrow regions far from the line of centres, region overflow, and the damping width.
// Reference values come from closed forms and from the long-double point-wise law
// (pointwise_reference.h), never from the core.
#include "driver.h"
#include "plane_contact.h"
#include "pointwise_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace planedem;
using test_support::Driver;
using test_support::params;

namespace {

using Full = Features<true, true, true, true>;
using FullElastic = Features<true, true, true, false>;

// The point-wise law on the region the core returned, for the step just taken.
template <class F> pointwise::Output pointwise_of(const Driver<F> &d, const ContactResult &r)
{
  return pointwise::integrate(test_support::pointwise_input<F>(d.p, d.g, d.before, d.s, r), 20000);
}

}    // namespace

// ---------------------------------------------------------------- friction after sliding

TEST(Friction, AfterSlidingStopsTheSpringHoldsTheCap)
{
  // a disc pressed on a fixed disc, slid at the cap at a steady speed, then stopped: static
  // friction holds the spring at the cap, in the direction of sliding (the dashpot that acted
  // while sliding must not be left in the spring)
  const double r = 0.01, kn = 1e9, ks = 5e8, mu = 0.5, delta = 2e-5, m = 0.8, dt = 1e-6;
  for (double speed : {0.1, 1.0}) {
    Driver<Full> d(params(kn, ks, mu, 0.0, 0.0, 0.0, 0.3), r, r, m, dt);
    for (int k = 0; k <= 20; ++k) d.step(delta * k / 20);
    const double rp = r - delta / 2;
    const double dth = -speed * dt / (2 * rp);    // both discs turn: u_s grows by speed * dt
    ContactResult sliding;
    for (int k = 0; k < 400; ++k) sliding = d.step(delta, dth, dth);
    const double cap = mu * sliding.Fn;    // no normal motion: Fn is the elastic one
    ASSERT_GT(sliding.Fs, 0.0);
    EXPECT_LT(std::fabs(sliding.Fs - cap), 1e-9 * cap) << speed;    // sliding at the cap
    ContactResult stopped;
    for (int k = 0; k < 5; ++k) {
      stopped = d.step(delta, 0.0, 0.0);
      EXPECT_LT(std::fabs(stopped.Fs - cap), 1e-9 * cap) << speed << " step " << k;
    }
    // and it unloads at once when the motion reverses
    const ContactResult back = d.step(delta, -dth, -dth);
    EXPECT_LT(back.Fs, cap * (1 - 1e-3)) << speed;
  }
}

TEST(Friction, TheLiteralModeKeepsThePapersClamp)
{
  // slip elastic: f_s = clamp(spring + dashpot) with no memory, as the paper writes it
  const double r = 0.01, kn = 1e9, ks = 5e8, mu = 0.5, delta = 2e-5, m = 0.8, dt = 1e-6;
  Driver<FullElastic> d(params(kn, ks, mu, 0.0, 0.0, 0.0, 0.3), r, r, m, dt);
  for (int k = 0; k <= 20; ++k) d.step(delta * k / 20);
  const double dth = -1.0 * dt / (2 * (r - delta / 2));
  ContactResult res;
  for (int k = 0; k < 400; ++k) res = d.step(delta, dth, dth);
  const pointwise::Output ref = pointwise_of(d, res);
  EXPECT_LT(std::fabs(res.Fs - static_cast<double>(ref.Fs)), 1e-6 * static_cast<double>(ref.scale));
  EXPECT_EQ(res.dissipated_slip, 0.0);
}

// ---------------------------------------------------------------- slivers

TEST(Sliver, PushedBackIntoCompressionItDampsLikeAFreshContact)
{
  // a bond torn down to a sliver 1e-8 m wide, in tension within its limit, whose faces are
  // pushed into compression within one step: the lagged b* = 1e-8 m would give a dashpot
  // 1/sqrt(1e-8) strong over a compressed face
  const double r = 0.0025, kn = 1e10, T = 5e4, zn = 0.3, m = 0.036, dt = 5e-6;
  const ContactParams p = params(kn, 4e9, 0.5, T, T, zn, zn);
  PairGeometry g;
  g.ri = g.rj = r;
  g.mean_mass = m;
  g.dt = dt;
  g.delta = 1e-7;
  ContactState sliver = first_touch(1.0, 0.0, -1e-6);
  sliver.width_prev = 1e-8;
  sliver.region.unite_with({-0.5e-8, 0.5e-8});
  ContactState fresh = first_touch(1.0, 0.0, -1e-6);
  const ContactResult a = evaluate<Full>(p, g, sliver);
  const ContactResult b = evaluate<Full>(p, g, fresh);
  ASSERT_GT(b.Fn, 0.0);
  // the sliver lies inside the fresh region: the same contact
  EXPECT_LT(std::fabs(a.Fn - b.Fn), 1e-9 * b.Fn) << a.Fn << " vs fresh " << b.Fn;
  EXPECT_NEAR(a.width, b.width, 1e-12);
}

// ---------------------------------------------------------------- narrow regions far out

TEST(LocalFrame, ASliverFarFromTheLineOfCentresMatchesThePointwiseLaw)
{
  // a weak bond between discs of radius ratio 1:13 whose tensile stretch T / kn (1 cm) exceeds
  // the small disc, torn down to a sliver 1e-6 m wide 2 mm (2000 widths) from the line of
  // centres; its faces slide at the cohesion cap and roll a little, so the sliver re-anchors
  // and wanders. Undamped, so that plastic slip is the same under every cap formulation: this
  // checks the numerics of offsets stored and integrated far from x = 0, to round-off.
  const double ri = 0.003, rj = 0.039, kn = 5e5, T = kn * 0.01, w = 1e-7, x0 = 2.5e-3;
  Driver<Features<false, true, true, true>> d(params(kn, 2.5e5, 0.5, T, T, 0.0, 0.0), ri, rj, 0.05,
                                              1e-4);
  d.s = first_touch(1.0, 0.0, -1e-3);
  d.s.delta = -1e-3;
  d.s.width_prev = w;
  d.s.region.unite_with({x0, x0 + w});
  d.started = true;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int far = 0;
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double common = 2e-3, roll = 2e-3 * U(rng);
    const ContactResult res = d.step(-1e-3, common + roll, common - roll * ri / rj);
    ASSERT_FALSE(d.s.region.empty()) << k;
    const IntervalSet region = region_in_plane(d.s);
    if (std::fabs(0.5 * (region.lo() + region.hi())) > 100 * res.width) ++far;
    const pointwise::Output ref = pointwise_of(d, res);
    const double scale = static_cast<double>(ref.scale) + 1e-300;
    worst = std::max(worst, std::fabs(res.Fs - static_cast<double>(ref.Fs)) / scale);
    EXPECT_LT(std::fabs(res.Fn - static_cast<double>(ref.Fn)) / scale, 1e-6) << "step " << k;
    ASSERT_LT(std::fabs(res.Fs - static_cast<double>(ref.Fs)) / scale, 1e-6)
        << "step " << k << ": Fs " << res.Fs << " vs " << static_cast<double>(ref.Fs);
    EXPECT_LE(std::fabs(res.Fs), T * res.width * (1 + 1e-9)) << k;    // the cohesion cap
    EXPECT_GE(res.energy, 0.0) << k;
  }
  EXPECT_GT(far, 150);    // the case the test is for
  // in the local frame round-off stays near machine precision (2e-16 here); offsets in global
  // powers of x lost four digits on this state (5e-12) and all of them on wilder ones
  EXPECT_LT(worst, 1e-12);
}

// ---------------------------------------------------------------- region overflow

TEST(Overflow, TheCompressedIntervalIsNeverDropped)
{
  // four narrow pieces fill the region; the compressed interval I, narrower still, arrives as
  // a fifth: one of the others goes, I stays (dropping the narrowest dropped I itself)
  IntervalSet R;
  for (int k = 0; k < IntervalSet::capacity; ++k) R.unite_with({k * 1.0, k * 1.0 + 0.1});
  const Interval I = {2.5, 2.52};
  R.unite_with(I);
  ASSERT_EQ(R.n, IntervalSet::capacity);
  bool held = false;
  for (int k = 0; k < R.n; ++k) held = held || (R.piece[k].lo <= I.lo && R.piece[k].hi >= I.hi);
  EXPECT_TRUE(held);
}

TEST(Overflow, ReportedOnceAndTheStateIsIdempotent)
{
  // a strong bond with four pieces in tension and a fresh compressed zone beside them
  const double r = 0.01, kn = 1e8, T = 1e9;
  const ContactParams p = params(kn, 0.0, 0.0, T, T, 0.0, 0.0);
  PairGeometry g;
  g.ri = g.rj = r;
  g.mean_mass = 1.0;
  g.dt = 1e-5;
  g.delta = 1e-8;    // I: |x| <= sqrt(2 delta / kappa) = 1e-5
  ContactState s = first_touch(1.0, 0.0, 1e-8);
  s.width_prev = 4e-6;
  for (double x0 : {-4e-3, -3e-3, 2e-3, 3e-3}) s.region.unite_with({x0, x0 + 3e-5});
  const ContactResult r1 = evaluate<Features<false, true, false, true>>(p, g, s);
  EXPECT_TRUE(r1.flags & region_overflow);
  EXPECT_GT(r1.width - r1.tension_width, 1.9e-5);    // I is in the region
  ContactState again = s;
  const ContactResult r2 = evaluate<Features<false, true, false, true>>(p, g, again);
  EXPECT_FALSE(r2.flags & region_overflow);    // nothing more to drop
  EXPECT_EQ(r2.Fn, r1.Fn);
  EXPECT_EQ(r2.width, r1.width);
}

// ---------------------------------------------------------------- the damping width

TEST(DampingWidth, AFastFirstTouchOnAWeakContactDoesNotSpike)
{
  // kn = 1e6, 1 m/s, zeta = 1: the width consistent with the damping is the whole plane
  // (2 r_min); falling back to the tiny elastic width gave a spike of 6 times the next step
  const double r = 0.01, kn = 1e6, m = 0.8, dt = 1e-5, v = 1.0;
  Driver<Full> d(params(kn, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0), r, r, m, dt);
  const ContactResult first = d.step(v * dt * 0.5, 0, 0, -v * dt * 0.5);
  const ContactResult next = d.step(v * dt * 1.5);
  ASSERT_GT(next.Fn, 0.0);
  EXPECT_LT(first.Fn, 1.5 * next.Fn) << first.Fn << " then " << next.Fn;
  EXPECT_LE(first.damping_width, 2 * r * (1 + 1e-12));
}

TEST(DampingWidth, TheRootTakenIsTheFirstAboveTheLaggedWidth)
{
  // turning slivers: the width a dashpot produces is not always monotone in b, and the
  // equation b = width(b) can have several roots. The core must take the first root above the
  // lagged width (where the region grows to from the step before). Roots found here by a fine
  // scan of the closed-form width of a concave parabola's superlevel set.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int multiple = 0;
  for (int trial = 0; trial < 20000 && multiple < 20; ++trial) {
    // compressed, separating slowly, turning: where several roots occur (about 5% here)
    const double r = 0.003 + 0.005 * U(rng), kn = std::pow(10.0, 9.5 + 0.5 * U(rng));
    const double m = 0.05, dt = std::pow(10.0, -5.2 + 1.2 * U(rng)), zn = 0.1 + 0.25 * U(rng);
    const double lagged = r * std::pow(10.0, -8 + 3 * U(rng));
    const double th = 0.14 * (U(rng) - 0.5), th0 = th - 0.008 * (U(rng) - 0.5);
    const double delta = r * 3e-4 * U(rng), delta0 = delta + r * 1.5e-4 * U(rng);
    PairGeometry g;
    g.ri = g.rj = r;
    g.mean_mass = m;
    g.dt = dt;
    g.delta = delta;
    ContactState s = first_touch(1.0, 0.0, delta0);
    s.width_prev = lagged;
    s.region.unite_with({-0.5 * lagged, 0.5 * lagged});
    s.theta_i = th;
    s.theta_j = -th;
    s.theta_i_prev = th0;
    s.theta_j_prev = -th0;
    const ContactParams p = params(kn, 0.0, 0.0, 1e30, 1e30, zn, 0.0);
    ContactState t = s;
    const ContactResult res = evaluate<Features<true, true, false, true>>(p, g, t);
    // the width {f_n >= 0} for a damping width b, independently: f_n = A + B x + C x^2
    const double kappa = 2 / r, rp = r - delta / 2, rp0 = r - delta0 / 2;
    const double un0 = delta - 2 * rp * (1 - std::cos(th)), un1 = -2 * std::sin(th);
    const double dn0 = un0 - (delta0 - 2 * rp0 * (1 - std::cos(th0))),
                 dn1 = un1 + 2 * std::sin(th0);
    auto width = [&](double b) {
      const double e = zn * 2 * std::sqrt(m * kn / b) / dt;
      const double A = kn * un0 + e * dn0, B = kn * un1 + e * dn1, C = -0.5 * kn * kappa;
      const double disc = B * B - 4 * A * C;
      if (disc <= 0) return 0.0;
      const double x1 = (-B + std::sqrt(disc)) / (2 * C), x2 = (-B - std::sqrt(disc)) / (2 * C);
      return std::max(0.0, std::min(std::max(x1, x2), r) - std::max(std::min(x1, x2), -r));
    };
    if (!(width(lagged) > 10 * lagged)) continue;    // the lagged width stands: no search
    std::vector<double> roots;
    double prev_b = lagged, prev_e = width(lagged) - lagged;
    for (int k = 1; k <= 20000; ++k) {
      const double b = lagged * std::pow(2 * r / lagged, k / 20000.0);
      const double e = width(b) - b;
      if ((prev_e > 0) != (e > 0)) roots.push_back(std::sqrt(b * prev_b));
      prev_b = b;
      prev_e = e;
    }
    ASSERT_FALSE(roots.empty());
    if (roots.size() >= 3) ++multiple;
    // the first root above the lagged width (within the scan's resolution)
    EXPECT_LT(std::fabs(std::log(res.damping_width / roots[0])), 2e-3)
        << "trial " << trial << " roots " << roots.size() << " core " << res.damping_width
        << " first " << roots[0];
  }
  EXPECT_GT(multiple, 0);    // cases with several roots were met
}

// ---------------------------------------------------------------- path independence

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
