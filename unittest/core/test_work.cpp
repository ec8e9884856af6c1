// The work of the elements on the contact over a step (work.h): minus the work the contact's
// forces and torques do on the elements, at the trapezoid of the step's two ends; over a central
// load cycle, the stored energy on the way in and nothing after.
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace planedem;
using test_support::Driver;
using test_support::params;
using test_support::rel;

namespace {

using Undamped = Features<false, true, true, true>;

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

// The work the two elements did on the contact, from the forces and torques the contact puts on
// them (on i: -F_n n + F_s t and T_i = M + r'_i F_s; on j the opposite force and T_j = -M +
// r'_j F_s) and the elements' moves over the step (the centres' move along n that changes the
// approach, and the turns), each at the trapezoid of its two ends: minus the work the contact did
// on the elements.
TEST(Work, IsMinusTheWorkOfTheContactOnTheElements)
{
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    ContactResult now;
    now.Fn = U(rng), now.Fs = U(rng), now.M = 1e-2 * U(rng);
    ContactState s;
    s.Fn_last = U(rng), s.Fs_last = U(rng), s.M_last = 1e-2 * U(rng);
    s.delta = 1e-5 * U(rng), s.delta_prev = 1e-5 * U(rng);
    s.theta_i = 1e-3 * U(rng), s.theta_i_prev = 1e-3 * U(rng);
    s.theta_j = 1e-3 * U(rng), s.theta_j_prev = 1e-3 * U(rng);
    detail::Kinematics k;
    k.arm_i = 0.01 + 1e-3 * U(rng), k.arm_j = 0.02 + 1e-3 * U(rng);
    k.arm_i0 = k.arm_i + 1e-6 * U(rng), k.arm_j0 = k.arm_j + 1e-6 * U(rng);
    // the frame: n at any angle; j moves towards i along n by the change of approach
    const double phi = M_PI * U(rng), nx = std::cos(phi), ny = std::sin(phi), tx = -ny, ty = nx;
    const double dd = s.delta - s.delta_prev;
    const double move_i[2] = {0.3 * dd * nx, 0.3 * dd * ny};    // any split of the move
    const double move_j[2] = {move_i[0] - dd * nx, move_i[1] - dd * ny};
    double on_elements = 0.0;
    for (int end = 0; end < 2; ++end) {    // the trapezoid: half of each end's forces
      const double Fn = end ? now.Fn : s.Fn_last, Fs = end ? now.Fs : s.Fs_last,
                   M = end ? now.M : s.M_last;
      const double ai = end ? k.arm_i : k.arm_i0, aj = end ? k.arm_j : k.arm_j0;
      const double fi[2] = {-Fn * nx + Fs * tx, -Fn * ny + Fs * ty};
      const double Ti = M + ai * Fs, Tj = -M + aj * Fs;
      on_elements +=
          0.5 * (fi[0] * move_i[0] + fi[1] * move_i[1] - fi[0] * move_j[0] - fi[1] * move_j[1] +
                 Ti * (s.theta_i - s.theta_i_prev) + Tj * (s.theta_j - s.theta_j_prev));
    }
    EXPECT_NEAR(detail::work_of(now, k, s), -on_elements, 1e-19) << n;
  }
}
