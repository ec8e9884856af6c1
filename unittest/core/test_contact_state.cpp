// The per-contact state (contact_state.h): recentring a quadratic, the region and the offsets in
// plane coordinates, a first touch, the turn of the n axis and the frame it turns, and the local
// frame t = x - origin that keeps a narrow region far from the line of centres exact to
// round-off.
#include "driver.h"
#include "plane_contact.h"
#include "pointwise_reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace planedem;
using test_support::Driver;
using test_support::params;

namespace {

// The point-wise law on the region the core returned, for the step just taken.
template <class F> pointwise::Output pointwise_of(const Driver<F> &d, const ContactResult &r)
{
  return pointwise::integrate(test_support::pointwise_input<F>(d.p, d.g, d.before, d.s, r), 20000);
}

// a quadratic in powers of its own variable, written out
double quadratic_at(const double q[3], double t)
{
  return q[0] + q[1] * t + q[2] * t * t;
}

}    // namespace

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

// recentre(q, d) gives q(t + d): checked at points of t against the quadratic written out.
TEST(ContactState, RecentreExpandsTheSameQuadraticAboutAnotherPoint)
{
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    const double q[3] = {U(rng), 1e3 * U(rng), 1e6 * U(rng)};
    const double d = 1e-3 * U(rng);
    double r[3] = {q[0], q[1], q[2]};
    recentre(r, d);
    EXPECT_EQ(r[2], q[2]);    // the curvature does not depend on the point
    for (double t : {-2e-3, -1e-4, 0.0, 3e-4, 1.5e-3}) {
      const double scale = std::fabs(q[0]) + std::fabs(q[1]) * 3e-3 + std::fabs(q[2]) * 9e-6;
      EXPECT_NEAR(quadratic_at(r, t), quadratic_at(q, t + d), 1e-14 * scale) << n << " " << t;
    }
  }
}

// The region in plane coordinates is the stored one moved by the origin; the offsets in
// powers of x are the stored ones (in t = x - origin) evaluated at the same point.
TEST(ContactState, RegionAndOffsetsInPlaneCoordinates)
{
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    ContactState s;
    s.origin = 2e-3 * U(rng);
    s.region.n = 3;
    for (int m = 0; m < 3; ++m) s.region.piece[m] = {1e-4 * (2 * m - 3), 1e-4 * (2 * m - 2.5)};
    const IntervalSet r = region_in_plane(s);
    ASSERT_EQ(r.n, 3);
    for (int m = 0; m < 3; ++m) {
      EXPECT_DOUBLE_EQ(r.piece[m].lo, s.region.piece[m].lo + s.origin);
      EXPECT_DOUBLE_EQ(r.piece[m].hi, s.region.piece[m].hi + s.origin);
    }
    const double q[3] = {1e-6 * U(rng), 1e-3 * U(rng), U(rng)};
    double x_form[3];
    offset_in_plane(s, q, x_form);
    for (double x : {-3e-3, -1e-3, 0.0, 2e-4, 2.5e-3}) {
      const double t = x - s.origin;
      const double scale = std::fabs(q[0]) + std::fabs(q[1]) * 5e-3 + std::fabs(q[2]) * 25e-6;
      EXPECT_NEAR(quadratic_at(x_form, x), quadratic_at(q, t), 1e-14 * scale) << n << " " << x;
    }
  }
}

// A contact that starts now: the n axis given, the approach one step before given (or from the
// normal speed, delta + vn dt), b* = -1 (no width before), and nothing else.
TEST(ContactState, FirstTouchStartsFromRest)
{
  const ContactState s = first_touch(0.6, -0.8, 3e-7);
  EXPECT_EQ(s.nx, 0.6);
  EXPECT_EQ(s.ny, -0.8);
  EXPECT_EQ(s.width_prev, -1.0);
  EXPECT_EQ(s.delta, 3e-7);
  EXPECT_EQ(s.delta_prev, 3e-7);
  const double zero[] = {
      s.theta_i,   s.theta_j,   s.theta_i_prev, s.theta_j_prev, s.origin,
      s.normal[0], s.normal[1], s.normal[2],    s.common,       double(s.gross_sliding),
      s.Fn_last,   s.Fs_last,   s.M_last,       s.pair_key};
  for (double z : zero) EXPECT_EQ(z, 0.0);
  EXPECT_TRUE(s.region.empty());
  // no offset, and no extent: all material that touches joins unstrained
  EXPECT_TRUE(s.slip.zero() && s.slip_prev.zero());
  EXPECT_FALSE(s.slip_prev.covers(0.0));
  // approaching at 2 m/s (vn < 0) over dt = 1e-6: one step before, the approach was 2e-6 less
  const ContactState a = first_touch(1.0, 0.0, 5e-6, -2.0, 1e-6);
  EXPECT_DOUBLE_EQ(a.delta_prev, 3e-6);
  EXPECT_DOUBLE_EQ(a.delta, 3e-6);    // the state holds the step before until evaluated
  EXPECT_EQ(a.width_prev, -1.0);
}

// The turn of the n axis between two unit vectors built at angles a and a + d, for turns of
// every size up to nearly half a revolution and both senses, is d.
TEST(ContactState, NAxisIncrementIsTheAngleTheAxisTurnedBy)
{
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int n = 0; n < 100000; ++n) {
    const double a = 2.0 * M_PI * U(rng);
    const double d = (U(rng) < 0.5 ? -1.0 : 1.0) *
                     (n % 2 ? 3.14 * U(rng) : std::pow(10.0, -12.0 + 11.0 * U(rng)));
    const double got = n_axis_increment(std::cos(a), std::sin(a), std::cos(a + d), std::sin(a + d));
    // the unit vectors carry the round-off of cos and sin (a few 1e-16 of a turn)
    EXPECT_NEAR(got, d, 1e-15 + 1e-14 * std::fabs(d)) << "a " << a << " d " << d;
  }
}
