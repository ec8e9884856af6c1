// The work of the elements on the contact over a step (work.h): over a central load cycle it
// is the stored energy on the way in and nothing after.
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace planedem;
using test_support::Driver;
using test_support::params;

namespace {

using Undamped = Features<false, true, true, true>;

double rel(double a, double b)
{
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

}    // namespace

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
