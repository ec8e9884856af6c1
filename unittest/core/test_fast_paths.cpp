// The fast paths of the kernel against the general ones, on random states: the small-angle
// polynomials against libm, each compiled-out feature against the same feature compiled in
// with its coefficients at zero (what the adaptor runs when no coefficient uses a feature),
// the reduced history layouts against the full state, and objectivity (a contact turned
// rigidly gives the same forces in its frame).
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace planedem;
using test_support::params;

namespace {

double ulp_error(double a, double b)
{
  if (a == b) return 0.0;
  return std::fabs(a - b) / (std::fabs(b) * 2.220446049250313e-16);
}

TEST(SmallAngle, SinAndOneMinusCosAgreeWithLibmToTwoUlp)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst_sin = 0.0, worst_omc = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double t = (U(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -12.0 + 11.6 * U(rng));
    const SinOmc f = sin_omc(t);
    const double h = std::sin(0.5 * t);
    worst_sin = std::max(worst_sin, ulp_error(f.sin, std::sin(t)));
    worst_omc = std::max(worst_omc, ulp_error(f.omc, 2.0 * h * h));
  }
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_omc, 4.0);    // the reference itself carries 2 roundings of sin and squaring
  // at and beyond the polynomials' range: libm
  for (double t : {small_angle, -small_angle, 1.0, -3.0, 100.0}) {
    EXPECT_EQ(sin_omc(t).sin, std::sin(t));
    EXPECT_EQ(sin_omc(t).omc, 2.0 * std::sin(0.5 * t) * std::sin(0.5 * t));
  }
}

TEST(SmallAngle, TurnOfTheNAxisAgreesWithAtan2)
{
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double a = 2.0 * M_PI * U(rng);
    const double d = (U(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, -12.0 + 10.5 * U(rng));
    const double x0 = std::cos(a), y0 = std::sin(a), x1 = std::cos(a + d), y1 = std::sin(a + d);
    const double cross = x0 * y1 - y0 * x1, dot = x0 * x1 + y0 * y1;
    worst = std::max(worst, ulp_error(turn_angle(cross, dot), std::atan2(cross, dot)));
  }
  EXPECT_LE(worst, 2.0);
  EXPECT_EQ(turn_angle(0.5, 0.5), std::atan2(0.5, 0.5));    // large turns: atan2 itself
  EXPECT_EQ(turn_angle(1e-3, -1.0), std::atan2(1e-3, -1.0));
}

// A random trajectory of one contact: approach, turns of both discs, with the n axis fixed.
struct Trajectory {
  double ri, rj, dt, mass;
  ContactParams p;
  std::vector<double> delta, dti, dtj;
};

Trajectory random_trajectory(std::mt19937_64 &rng, bool bonded)
{
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto logu = [&](double lo, double hi) { return lo * std::pow(hi / lo, U(rng)); };
  Trajectory t;
  t.ri = logu(1e-3, 1e-1);
  t.rj = t.ri * logu(0.3, 3.0);
  t.dt = 1e-5;
  t.mass = 2600 * M_PI * t.ri * t.rj;
  const double kn = logu(1e8, 1e11);
  t.p = params(kn, kn * logu(0.2, 1.0), logu(0.1, 1.0), bonded ? kn * 1e-6 * t.ri : 0.0,
               bonded ? kn * 1e-6 * t.ri * logu(0.5, 5.0) : 0.0, logu(0.01, 0.5), logu(0.01, 0.5));
  t.p.rolling = U(rng) < 0.8;
  const double rmin = std::min(t.ri, t.rj), d0 = rmin * logu(1e-6, 1e-3);
  const double amp = d0 * logu(0.1, 3.0), w = logu(0.02, 0.5), turn = logu(1e-7, 1e-3);
  const double common = turn * (U(rng) - 0.5), rel = turn * (U(rng) - 0.5);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    t.delta.push_back(d0 + amp * std::sin(w * k));
    t.dti.push_back(common + 0.5 * rel + 0.3 * turn * N(rng));
    t.dtj.push_back(common - 0.5 * rel + 0.3 * turn * N(rng));
  }
  return t;
}

PairGeometry geometry_of(const Trajectory &t)
{
  PairGeometry g;
  g.ri = t.ri;
  g.rj = t.rj;
  g.dt = t.dt;
  g.mean_mass = t.mass;
  return g;
}

// Steps the trajectory with the general kernel G (coefficients `pg`, state kept whole) and the
// fast kernel Fa (coefficients `pf`, state packed and unpacked in its own layout every step,
// as the adaptor stores it); returns the largest difference of the resultants and torques
// relative to the largest normal force.
template <class G, class Fa>
double largest_difference(const Trajectory &t, const ContactParams &pg, const ContactParams &pf)
{
  PairGeometry g = geometry_of(t);
  ContactState a = first_touch(1.0, 0.0, t.delta[0] * 0.9), b = a;
  double worst = 0.0, scale = 0.0;
  for (size_t k = 0; k < t.delta.size(); ++k) {
    if (k > 0) {
      advance<G>(pg, t.ri, t.rj, a, t.dti[k], t.dtj[k], 1.0, 0.0);
      advance<Fa>(pf, t.ri, t.rj, b, t.dti[k], t.dtj[k], 1.0, 0.0);
    }
    g.delta = t.delta[k];
    const ContactResult ra = evaluate<G>(pg, g, a), rb = evaluate<Fa>(pf, g, b);
    double h[full_state_size];
    pack<Fa::tangential, Fa::cohesion>(b, h);
    b = unpack<Fa::tangential, Fa::cohesion>(h);
    scale = std::max(scale, std::fabs(ra.Fn));
    const double r = std::min(t.ri, t.rj);
    for (double d : {ra.Fn - rb.Fn, ra.Fs - rb.Fs, (ra.M - rb.M) / r, (ra.Ti - rb.Ti) / r,
                     (ra.Tj - rb.Tj) / r})
      worst = std::max(worst, std::fabs(d));
  }
  return scale > 0.0 ? worst / scale : 0.0;
}

// The largest difference over `count` random trajectories (every `bonded_every`-th bonded; 0:
// none), with the coefficients make(t) for both kernels.
template <class G, class Fa, class MakeParams>
double worst_over(unsigned seed, int count, int bonded_every, MakeParams &&make)
{
  std::mt19937_64 rng(seed);
  double worst = 0.0;
  for (int n = 0; n < count; ++n) {
    const Trajectory t = random_trajectory(rng, bonded_every > 0 && n % bonded_every == 0);
    const ContactParams z = make(t);
    worst = std::max(worst, largest_difference<G, Fa>(t, z, z));
  }
  return worst;
}

using AllOn = Features<true, true, true, true>;

TEST(FastPath, NoDampingKernelEqualsDampingWithZeroZeta)
{
  EXPECT_LT((worst_over<AllOn, Features<false, true, true, true>>(21, 200, 2,
                                                                  [](const Trajectory &t) {
                                                                    ContactParams z = t.p;
                                                                    z.zeta_n = z.zeta_s = 0.0;
                                                                    return z;
                                                                  })),
            1e-12);
}

TEST(FastPath, NoCohesionKernelEqualsCohesionWithZeroStrength)
{
  auto same = [](const Trajectory &t) { return t.p; };
  EXPECT_LT((worst_over<AllOn, Features<true, false, true, true>>(22, 200, 0, same)), 1e-12);
  EXPECT_LT((worst_over<Features<true, true, true, false>, Features<true, false, true, false>>(
                22, 200, 0, same)),
            1e-12);
}

TEST(FastPath, NoTangentialKernelEqualsTangentialWithZeroStiffness)
{
  EXPECT_LT((worst_over<AllOn, Features<true, true, false, true>>(23, 200, 2,
                                                                  [](const Trajectory &t) {
                                                                    ContactParams z = t.p;
                                                                    z.ks = 0.0;
                                                                    return z;
                                                                  })),
            1e-12);
}

TEST(FastPath, NormalSpringsOnlyEqualsTheFullKernelWithOnlyKn)
{
  EXPECT_LT((worst_over<AllOn, Features<false, false, false, true>>(
                24, 200, 0, [](const Trajectory &t) { return params(t.p.kn); })),
            1e-12);
}

TEST(FastPath, TheFullLayoutRoundTripsAStateUnchanged)
{
  EXPECT_EQ((worst_over<AllOn, AllOn>(25, 100, 1, [](const Trajectory &t) { return t.p; })), 0.0);
}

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
    const Poly q = Poly::quadratic(level + k * v * v, -2.0 * k * v, k);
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
    const Poly fn = -1e12 * Poly::quadratic(r0 * r1, -(r0 + r1), 1.0);    // > 0 on (r0, r1)
    const Interval compressed = {r0, r1};
    auto random_poly = [&](double size) {
      return Poly::quadratic(size * (2.0 * U(rng) - 1.0), size / w * (2.0 * U(rng) - 1.0),
                             0.3 * size / (w * w) * (2.0 * U(rng) - 1.0));
    };
    const double size = p.cohesion * 1.5 * U(rng);
    const Poly spring = random_poly(size), dashpot = random_poly(0.3 * size);
    const Poly dus = Poly::quadratic(1e-7 * U(rng), 1e-5 * U(rng), 0.0);
    const detail::TangentialResult fast =
        detail::tangential<F>(p, R, fn, compressed, spring, dashpot, dus, true);
    const detail::TangentialResult general =
        detail::tangential_general<F>(p, R, fn, compressed, spring, dashpot, dus, true);
    if (detail::within(spring, p.cohesion, R.lo(), R.hi()) &&
        detail::within(spring + dashpot, p.cohesion, R.lo(), R.hi()))
      ++taken;
    // the scales: the force c over the region, the spring energy (c^2 / k_s) over it, the slip
    // c / k_s over it, and the dashpot's work at the step's displacement (1e-5 w at most)
    const double force = p.cohesion * 2.0 * w, energy = force * p.cohesion / p.ks;
    const double slip = 2.0 * w * p.cohesion / p.ks, work = force * 1e-5 * w;
    EXPECT_NEAR(fast.Fs, general.Fs, 1e-12 * force);
    EXPECT_NEAR(fast.energy / p.ks, general.energy / p.ks, 1e-12 * energy);
    EXPECT_NEAR(fast.dissipated_damping, general.dissipated_damping, 1e-12 * work);
    EXPECT_NEAR(fast.dissipated_slip, general.dissipated_slip, 1e-12 * energy);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(fast.slip_moments[k], general.slip_moments[k], 1e-12 * slip);
    EXPECT_EQ(fast.gross_sliding, general.gross_sliding);
  }
  EXPECT_GT(taken, count / 5);    // the path was exercised
  EXPECT_LT(taken, count);        // and so was the general one
}

TEST(StuckBond, OneSegmentPerPieceAgreesWithTheGeneralPath)
{
  stuck_path_agrees<Features<true, true, true, true>>(32);
  stuck_path_agrees<Features<true, true, true, false>>(33);
  stuck_path_agrees<Features<false, true, true, true>>(34);
}

// Every field a layout stores comes back; swap_view is an involution in each layout.
TEST(Layout, RoundTripAndSwapInvolution)
{
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int t = 0; t < 2; ++t)
    for (int c = 0; c < 2; ++c) {
      ContactState s;
      double *fields[] = {&s.theta_i,    &s.theta_j, &s.theta_i_prev, &s.theta_j_prev, &s.delta,
                          &s.delta_prev, &s.origin,  &s.width_prev,   &s.nx,           &s.ny,
                          &s.Fn_last,    &s.M_last,  &s.pair_key};
      for (double *f : fields) *f = U(rng);
      if (t) {
        for (int k = 0; k < 3; ++k) s.slip[k] = U(rng), s.slip_prev[k] = U(rng);
        s.common = U(rng);
        s.Fs_last = U(rng);
        s.sliding = 1.0;
      }
      if (c)
        for (int k = 0; k < 3; ++k) s.normal[k] = U(rng);
      s.region.n = c ? 3 : 1;
      for (int m = 0; m < s.region.n; ++m) s.region.piece[m] = {0.1 * m, 0.1 * m + 0.05};
      double h[full_state_size];
      pack(t, c, s, h);
      const ContactState r = unpack(t, c, h);
      ContactState w = r;
      swap_view(w);
      swap_view(w);
      for (const ContactState *x : {&r, static_cast<const ContactState *>(&w)}) {
        double a[full_state_size], b[full_state_size];
        pack<true, true>(s, a);
        pack<true, true>(*x, b);
        for (int k = 0; k < full_state_size; ++k) EXPECT_EQ(a[k], b[k]) << t << c << " " << k;
      }
      EXPECT_EQ(state_size(t, c), layout::core + (t ? layout::tangential : 0) +
                                      (c ? layout::cohesion : 0) + (c ? 9 : 2));
    }
}

// the smallest approach of a trajectory relative to its first
double logu_spread(const Trajectory &t)
{
  double lo = t.delta[0];
  for (double d : t.delta)
    if (d > 0.0) lo = std::min(lo, d);
  return t.delta[0] / lo;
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

}    // namespace
