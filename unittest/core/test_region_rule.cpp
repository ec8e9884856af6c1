// The contact region (region_rule.h): (I u III) n II with the tensile limit, step by step
// against the same rule on a fine grid (reference.h), through compression, tension, partial
// breakage, reloading and disjoint pieces; the overflow of the region's pieces.
#include "driver.h"
#include "plane_contact.h"
#include "reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

using namespace planedem;
using test_support::Driver;
using test_support::params;

namespace {

using Undamped = Features<false, true, true, true>;

}    // namespace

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
