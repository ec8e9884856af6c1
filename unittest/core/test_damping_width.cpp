// The width b* the dashpots are taken from (damping_width.h): the dashpot per unit length, the
// consistent width on a width function with three known roots, the rules of stage 2 on a central
// contact whose widths are a closed form; through the law, the width consistent with its own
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
using test_support::rel;

namespace {

using Full = Features<true, true, true, true>;    // everything on, plastic slip

// A width function with the roots of excess(b) = width(b) - b at r1 < r2 < r3: excess > 0 below
// r1 and between r2 and r3, < 0 between r1 and r2 and above r3.
struct ThreeRoots {
  double r1, r2, r3;
  double operator()(double b) const
  {
    const double L = std::log(b);
    const double s = -(L - std::log(r1)) * (L - std::log(r2)) * (L - std::log(r3));
    return b * (1.0 + 0.5 * std::tanh(s));
  }
};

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
  const double kappa = (ri + rj) / (ri * rj), arm_i = ri + 3.3e-6 * rj / (ri + rj);
  const double arm_j = rj + 3.3e-6 * ri / (ri + rj);
  const double eta = zn * 2 * std::sqrt(m * kn / 1e-8);
  double lagged_width = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double x = -ri + (k + 0.5) * 2 * ri / n;
    const double overlap = g.delta - 0.5 * kappa * x * x + 2 * std::sin(4e-4) * x -
                           (arm_i + arm_j) * (1 - std::cos(4e-4));
    const double overlap_change = 2 * std::sin(4e-4) * x - (arm_i + arm_j) * (1 - std::cos(4e-4));
    if (kn * overlap + eta * overlap_change / dt >= 0) lagged_width += 2 * ri / n;
  }
  EXPECT_GT(lagged_width, 0.5 * ri);    // the case the rule is for
  EXPECT_LT(a.width, 0.1 * lagged_width);
  EXPECT_NEAR(a.width, b.width, 1.01e-8);    // behaves as a fresh region, plus the sliver
  // the compressed part is the same; the sliver (still within the tensile limit) adds at
  // most T times its width
  EXPECT_NEAR(sliver.region.hi(), fresh.region.hi(), 1e-12);
  EXPECT_NEAR(a.Fn, b.Fn, T * 1e-8);
}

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

namespace {

// Equal discs turned oppositely by th (th0 one step before) at the approach delta (delta0),
// with a region of the lagged width: the core's damping width for it, and the width {f_n >= 0}
// for a damping width b computed independently (f_n = A + B x + C x^2, the plane |x| <= r).
struct TurningSliver {
  double r, kn, m, dt, zn, lagged, th, th0, delta, delta0;

  ContactResult core() const
  {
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
    return evaluate<Features<true, true, false, true>>(p, g, s);
  }

  double width(double b) const
  {
    const double kappa = 2 / r, rp = r - delta / 2, rp0 = r - delta0 / 2;
    const double un0 = delta - 2 * rp * (1 - std::cos(th)), un1 = -2 * std::sin(th);
    const double dn0 = un0 - (delta0 - 2 * rp0 * (1 - std::cos(th0))),
                 dn1 = un1 + 2 * std::sin(th0);
    const double e = zn * 2 * std::sqrt(m * kn / b) / dt;
    const double A = kn * un0 + e * dn0, B = kn * un1 + e * dn1, C = -0.5 * kn * kappa;
    const double disc = B * B - 4 * A * C;
    if (disc <= 0) return 0.0;
    const double x1 = (-B + std::sqrt(disc)) / (2 * C), x2 = (-B - std::sqrt(disc)) / (2 * C);
    return std::max(0.0, std::min(std::max(x1, x2), r) - std::max(std::min(x1, x2), -r));
  }
};

}    // namespace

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
    const TurningSliver sl{r, kn, m, dt, zn, lagged, th, th0, delta, delta0};
    const ContactResult res = sl.core();
    auto width = [&](double b) { return sl.width(b); };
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

// Adversarial slivers (issue 19): a contact turning back while it separates, built so that at
// one damping width b* the dashpot cancels the compression at the vertex of f_n and the region
// shrinks to 0.3 b*: a narrow dip of width(b) - b below zero, placed between two points of the
// scan's geometric grid. The first root above the lagged width is where the dip starts; a scan
// that steps over the dip takes a root beyond it, tens of times wider. Roots found here by a
// fine scan of the closed-form width; consistent_width without the critical widths is checked
// to miss most of them (the states do what they are built for).
TEST(DampingWidth, ANarrowDipOfTheExcessIsNotSteppedOver)
{
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int missed_by_the_plain_scan = 0, states = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double r = 0.004 + 0.004 * U(rng), kn = std::pow(10.0, 9.5 + U(rng)), m = 0.05;
    const double dt = 1e-6 * (0.5 + U(rng)), zn = 0.2 + 0.3 * U(rng), kappa = 2 / r;
    const double e1 = zn * 2 * std::sqrt(m * kn) / dt;    // the dashpot over dt is e1 / sqrt(b)
    const double lagged = r * 1e-7;
    // b* halfway (in log) between two widths of the scan's grid, lagged 10^(k/2)
    const int k = 7 + static_cast<int>(3 * U(rng));
    const double bstar = lagged * std::pow(10.0, (k + 0.5) / 2), es = e1 / std::sqrt(bstar);
    // f_n = A + B x + C x^2 with A = kn a + e (a - a0), B = kn b1 + e db1, C = -kn kappa / 2.
    // B(es) = 0 (the vertex at x = 0) and A(es) = eps, so that the width there is 0.3 b*
    const double th = 0.08 + 0.1 * U(rng), sth = std::sin(th), sth0 = sth * (1 + kn / es);
    const double th0 = std::asin(sth0);
    const double eps = 0.09 * kn * kappa * bstar * bstar / 8;
    const double a = r * 1e-4 * (0.5 + U(rng));    // u_n at x = 0 now
    const double a0 = a - (eps - kn * a) / es;     // and one step before (more compressed)
    // delta from a = delta - 2 r' (1 - cos th), r' = r - delta / 2 (fixed point)
    auto approach = [&](double u, double t) {
      double d = u;
      for (int it = 0; it < 50; ++it) d = u + 2 * (r - d / 2) * (1 - std::cos(t));
      return d;
    };
    const double delta = approach(a, th), delta0 = approach(a0, th0);
    const TurningSliver sl{r, kn, m, dt, zn, lagged, th, th0, delta, delta0};
    const ContactResult res = sl.core();
    auto width = [&](double b) { return sl.width(b); };
    if (!(width(lagged) > 10 * lagged)) continue;    // the lagged width stands: no search
    ASSERT_LT(width(bstar), 0.5 * bstar);            // the dip is there
    ++states;
    double first = 0.0, prev_b = lagged, prev_e = width(lagged) - lagged;
    for (int q = 1; q <= 200000 && first == 0.0; ++q) {
      const double b = lagged * std::pow(2 * r / lagged, q / 200000.0);
      const double e = width(b) - b;
      if ((prev_e > 0) != (e > 0)) first = std::sqrt(b * prev_b);
      prev_b = b;
      prev_e = e;
    }
    ASSERT_GT(first, 0.0);
    EXPECT_LT(std::fabs(std::log(res.damping_width / first)), 2e-4)
        << "trial " << trial << " core " << res.damping_width << " first root " << first;
    const double plain = detail::consistent_width(width, lagged, r);
    if (std::fabs(std::log(plain / first)) > 0.1) ++missed_by_the_plain_scan;
  }
  EXPECT_GT(states, 100);
  EXPECT_GT(missed_by_the_plain_scan, states / 2) << states;
}

// eta = 2 zeta sqrt(m k / b): over the width b it is the dashpot 2 zeta sqrt(m K) of the
// spring K = k b, the damping ratio zeta of a mass m on that spring.
TEST(DampingWidth, TheDashpotPerLengthGivesTheDampingRatioOverTheWidth)
{
  for (double zeta : {0.05, 0.3, 1.0})
    for (double b : {1e-6, 1e-3})
      for (double m : {1e-3, 0.5}) {
        const double k = 2e9, K = k * b;
        const double critical = 2.0 * std::sqrt(m * K);    // zeta = 1
        EXPECT_NEAR(dashpot_per_length(zeta, k, b, m) * b, zeta * critical, 1e-14 * critical);
      }
  EXPECT_EQ(dashpot_per_length(0.0, 1e9, 1e-3, 1.0), 0.0);
}

// consistent_width takes the first root of width(b) = b above the lagged width, by the scan and
// the bisection in log b (r1 and r2 a factor 8 apart: more than the scan's step, sqrt(10)); no
// root above it where the excess is not positive there (0), and the plane's full width 2 r_min
// where the excess stays positive up to it.
TEST(DampingWidth, TheConsistentWidthIsTheFirstRootAboveTheLaggedWidth)
{
  const double rmin = 1e-3;
  ThreeRoots f{2e-9, 1.6e-8, 2e-5};
  auto root_of = [&](double lagged) {
    return detail::consistent_width([&](double b) { return f(b); }, lagged, rmin);
  };
  EXPECT_NEAR(std::log(root_of(0.0) / f.r1), 0.0, 1e-9);    // from 1e-12 r_min
  EXPECT_NEAR(std::log(root_of(1e-11) / f.r1), 0.0, 1e-9);
  EXPECT_NEAR(std::log(root_of(3e-8) / f.r3), 0.0, 1e-9);    // past the second root
  EXPECT_EQ(root_of(5e-9), 0.0);                             // between r1 and r2: excess < 0
  EXPECT_EQ(root_of(1e-4), 0.0);                             // above the last root
  // the excess positive up to the plane's width: the root is 2 r_min
  const double whole = detail::consistent_width([&](double) { return 2.0 * rmin; }, 1e-9, rmin);
  EXPECT_NEAR(whole, 2.0 * rmin, 1e-10 * rmin);
}

// The width of the dashpots in the law (stage 2) on a central contact, where the width of
// {f_n >= 0} for a damping width b is a closed form: f_n = kn (delta - kappa x^2 / 2) + eta(b)
// d_delta / dt, width 2 sqrt(2 h / (kn kappa)) with h = f_n(0). Without a dashpot b* is the
// lagged width, or the elastic width 2 sqrt(2 delta / kappa) without one; a lagged width that
// its dashpot widens less than tenfold stands; one it widens more gives way to the consistent
// width, width(b*) = b*.
TEST(DampingWidth, OnACentralContactTheWidthFollowsTheRules)
{
  using F = Features<true, false, false, true>;
  const double r = 0.01, kn = 1e9, m = 0.1, dt = 1e-6, kappa = 2.0 / r;
  const double delta = 2e-6, rate = 0.2;    // approaching at 0.2 m/s
  PairGeometry g;
  g.ri = g.rj = r;
  g.mean_mass = m;
  g.dt = dt;
  g.delta = delta;
  ContactState s = first_touch(1.0, 0.0, delta - rate * dt);
  s.delta = delta;
  const detail::Kinematics k = detail::kinematics(g, s);
  const double elastic = 2.0 * std::sqrt(2.0 * delta / kappa);
  auto width_for = [&](double zeta, double b) {
    const double h = kn * delta + zeta * 2.0 * std::sqrt(m * kn / b) * rate;
    return 2.0 * std::sqrt(2.0 * h / (kn * kappa));
  };
  ContactParams p;
  p.kn = kn;
  // no dashpot
  EXPECT_NEAR(detail::damping_width<F>(p, g, k, -1.0, true).bstar, elastic, 1e-12 * elastic);
  EXPECT_EQ(detail::damping_width<F>(p, g, k, 3e-5, true).bstar, 3e-5);
  // a lagged width its dashpot widens about fourfold: it stands
  p.zeta_n = 0.3;
  const double lagged = 4e-4;
  ASSERT_GT(width_for(0.3, lagged), 2.0 * lagged);
  ASSERT_LT(width_for(0.3, lagged), 10.0 * lagged);
  const detail::DampingWidth kept = detail::damping_width<F>(p, g, k, lagged, true);
  EXPECT_EQ(kept.bstar, lagged);
  ASSERT_TRUE(kept.have_compressed);
  EXPECT_NEAR(kept.compressed.width(), width_for(0.3, lagged), 1e-9 * lagged);
  // a sliver it widens more than tenfold, and a first touch: the consistent width
  for (double from : {1e-8, -1.0}) {
    const double b = detail::damping_width<F>(p, g, k, from, true).bstar;
    EXPECT_NEAR(width_for(0.3, b), b, 1e-9 * b) << from;
    EXPECT_GT(b, elastic);
  }
}
