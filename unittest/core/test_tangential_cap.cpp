// The tangential part of the law (tangential_cap.h): the point-wise cap over a fully sliding
// contact, plastic slip against the paper's elastic clamp, the spring held at the cap after
// sliding stops, the stuck bond's path against the general one, and the test of a quadratic
// within the cohesion against sampling it.
#include "driver.h"
#include "plane_contact.h"
#include "pointwise_reference.h"
#include "tangential_cap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace planedem;
using test_support::Driver;
using test_support::params;
using test_support::rel;

namespace {

using Undamped = Features<false, true, true, true>;

using Full = Features<true, true, true, true>;

using FullElastic = Features<true, true, true, false>;

// The point-wise law on the region the core returned, for the step just taken.
template <class F> pointwise::Output pointwise_of(const Driver<F> &d, const ContactResult &r)
{
  return pointwise::integrate(test_support::pointwise_input<F>(d.p, d.g, d.before, d.s, r), 20000);
}

}    // namespace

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

namespace {

// The stuck bond's path (one segment per piece) against the general one (split at the ends of
// {f_n >= 0}, then at the cap's crossings, none of which exist here), on random bonds: a region
// of one to three pieces, f_n changing sign inside it, springs and dashpots below the cohesion
// about half the time.
template <class F> void stuck_path_agrees(unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int taken = 0;
  const int count = 20000;
  for (int n = 0; n < count; ++n) {
    ContactParams p;
    p.kn = 1e10;
    p.ks = 5e9;
    p.mu = U(rng);
    p.cohesion = 1e5;
    p.tension = 2e6;
    const double w = 1e-3 * (0.1 + U(rng));
    IntervalSet R;
    R.n = 1 + static_cast<int>(3.0 * U(rng)) % 3;
    for (int m = 0; m < R.n; ++m)    // pieces in order, with gaps between them
      R.piece[m] = {w * (-1.0 + 2.0 * m / R.n + 0.1 / R.n), w * (-1.0 + 2.0 * (m + 1) / R.n)};
    const double r0 = w * (2.0 * U(rng) - 1.0), r1 = r0 + w * U(rng);
    const Quadratic fn = -1e12 * Quadratic::of(r0 * r1, -(r0 + r1), 1.0);    // > 0 on (r0, r1)
    const Interval compressed = {r0, r1};
    auto random_poly = [&](double size) {
      return Quadratic::of(size * (2.0 * U(rng) - 1.0), size / w * (2.0 * U(rng) - 1.0),
                           0.3 * size / (w * w) * (2.0 * U(rng) - 1.0));
    };
    const double size = p.cohesion * 1.5 * U(rng);
    // the offset the step starts from: one to three pieces over the region's extent (nothing
    // joins), the springs k_s (u_s - piece) of the size above
    SlipProfile base;
    base.lo = R.lo();
    base.hi = R.hi();
    base.cuts = static_cast<int>(3.0 * U(rng)) % 3;
    for (int m = 0; m < base.cuts; ++m)
      base.cut[m] = R.lo() + (R.hi() - R.lo()) * (m + 0.5 + 0.4 * U(rng)) / (base.cuts + 1);
    const Quadratic us = (1.0 / p.ks) * random_poly(size);
    for (int m = 0; m <= base.cuts; ++m) base.piece[m] = (1.0 / p.ks) * random_poly(0.3 * size);
    const Quadratic dashpot = random_poly(0.3 * size);
    const Quadratic dus = Quadratic::of(1e-7 * U(rng), 1e-5 * U(rng), 0.0);
    SlipProfile after_fast, after_general;
    const detail::TangentialResult fast =
        detail::tangential<F>(p, R, fn, compressed, us, dashpot, dus, base, true, after_fast);
    const detail::TangentialResult general = detail::tangential_general<F>(
        p, R, fn, compressed, us, dashpot, dus, base, true, after_general);
    // the stuck path applies where spring and force stay within c on every segment of the
    // region on which the offset is one piece
    bool within = true;
    for (int m = 0; m < R.n; ++m)
      for (int q = 0; q <= base.cuts; ++q) {
        const double lo = std::max(R.piece[m].lo, q > 0 ? base.cut[q - 1] : R.piece[m].lo),
                     hi = std::min(R.piece[m].hi, q < base.cuts ? base.cut[q] : R.piece[m].hi);
        if (!(hi > lo)) continue;
        const Quadratic spring = p.ks * (us - base.piece[q]);
        within = within && detail::within(spring, p.cohesion, lo, hi) &&
                 detail::within(spring + dashpot, p.cohesion, lo, hi);
      }
    if (within) ++taken;
    // the scales: the force c over the region, the spring energy (c^2 / k_s) over it, and the
    // dashpot's work at the step's displacement (1e-5 w at most)
    const double force = p.cohesion * 2.0 * w, energy = force * p.cohesion / p.ks;
    const double work = force * 1e-5 * w;
    EXPECT_NEAR(fast.Fs, general.Fs, 1e-12 * force);
    EXPECT_NEAR(fast.energy / p.ks, general.energy / p.ks, 1e-12 * energy);
    EXPECT_NEAR(fast.dissipated_damping, general.dissipated_damping, 1e-12 * work);
    EXPECT_NEAR(fast.dissipated_slip, general.dissipated_slip, 1e-12 * energy);
    // the offset left: where it sticks, the pieces it had, cut where they were
    ASSERT_EQ(after_fast.cuts, after_general.cuts);
    for (int q = 0; q <= after_fast.cuts; ++q) {
      if (q < after_fast.cuts) {
        EXPECT_NEAR(after_fast.cut[q], after_general.cut[q], 1e-15 * w);
      }
      for (int e = 0; e < 3; ++e)
        EXPECT_EQ(after_fast.piece[q].c[e], after_general.piece[q].c[e]) << q << " " << e;
    }
    if (within) {
      EXPECT_EQ(after_fast.cuts, base.cuts);
    }
    EXPECT_EQ(fast.gross_sliding, general.gross_sliding);
  }
  EXPECT_GT(taken, count / 5);    // the path was exercised
  EXPECT_LT(taken, count);        // and so was the general one
}

}    // namespace

// within(q, c, a, b) against a fine sampling of |q| on [a, b].
TEST(StuckBond, WithinAgreesWithSamplingTheQuadratic)
{
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int inside = 0, outside = 0;
  for (int n = 0; n < 20000; ++n) {
    const double a = 1e-3 * U(rng), b = a + 1e-3 * (1.0 + U(rng)), c = 1.0;
    // a vertex somewhere near the interval, a random curvature and level
    const double v = a + (b - a) * 1.5 * U(rng), k = std::pow(10.0, 6.0 + 2.0 * U(rng)) * U(rng);
    const double level = 1.2 * U(rng);
    const Quadratic q = Quadratic::of(level + k * v * v, -2.0 * k * v, k);
    double worst = 0.0;
    for (int m = 0; m <= 2000; ++m) worst = std::max(worst, std::fabs(q(a + (b - a) * m / 2000)));
    if (std::fabs(worst - c) < 1e-6) continue;    // too close to tell by sampling
    const bool expect = worst <= c;
    EXPECT_EQ(detail::within(q, c, a, b), expect) << "a " << a << " b " << b << " vertex " << v;
    (expect ? inside : outside) += 1;
  }
  EXPECT_GT(inside, 2000);
  EXPECT_GT(outside, 2000);
}

TEST(StuckBond, OneSegmentPerPieceAgreesWithTheGeneralPath)
{
  stuck_path_agrees<Features<true, true, true, true>>(32);
  stuck_path_agrees<Features<true, true, true, false>>(33);
  stuck_path_agrees<Features<false, true, true, true>>(34);
}
