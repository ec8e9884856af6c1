// The per-contact history (history_layout.h): every layout round-trips the fields it stores,
// swap_view is an involution, and the full layout packed and unpacked every step leaves a
// random trajectory's forces unchanged.
#include "history_layout.h"
#include "plane_contact.h"
#include "trajectory.h"

#include <gtest/gtest.h>

#include <random>

using namespace planedem;
using test_support::Trajectory;
using test_support::worst_over;

namespace {

using AllOn = Features<true, true, true, true>;

}    // namespace

TEST(FastPath, TheFullLayoutRoundTripsAStateUnchanged)
{
  EXPECT_EQ((worst_over<AllOn, AllOn>(25, 100, 1, [](const Trajectory &t) { return t.p; })), 0.0);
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
