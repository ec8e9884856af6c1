// The per-contact state (contact_state.h): the turn of the n axis and the frame it turns, and
// the local frame t = x - origin that keeps a narrow region far from the line of centres exact
// to round-off.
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
