// The per-contact history (history_layout.h): the size of every layout, the fields each stores
// (once each, read back, the others zero), empty and corrupt regions, swap_view as the view from
// j (the turns trade places, the plane is mirrored) and an involution, and the full layout packed
// and unpacked every step leaving a random trajectory's forces unchanged.
#include "history_layout.h"
#include "plane_contact.h"
#include "trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using namespace planedem;
using test_support::Trajectory;
using test_support::worst_over;

namespace {

using AllOn = Features<true, true, true, true>;

// a slip offset with all its pieces, each of its numbers from next()
template <class Next> SlipProfile full_profile(Next &&next)
{
  SlipProfile p;
  p.cuts = SlipProfile::capacity - 1;
  p.lo = next();
  for (int m = 0; m < p.cuts; ++m) p.cut[m] = next();
  p.hi = next();
  for (int m = 0; m <= p.cuts; ++m)
    for (double &c : p.piece[m].c) c = next();
  return p;
}

// the numbers a slip offset holds, in the order full_profile() drew them
std::vector<double> numbers_of(const SlipProfile &p)
{
  std::vector<double> v = {p.lo};
  for (int m = 0; m < p.cuts; ++m) v.push_back(p.cut[m]);
  v.push_back(p.hi);
  for (int m = 0; m <= p.cuts; ++m)
    for (double c : p.piece[m].c) v.push_back(c);
  return v;
}

// A state whose every field holds its own value (none zero, no two alike; the sliding flag, a bool,
// is true and stored as 1), with a region of `pieces` pieces.
ContactState distinct_state(int pieces)
{
  ContactState s;
  double v = 10.0;
  auto next = [&]() { return v += 0.125; };
  s.theta_i = next(), s.theta_j = next(), s.theta_i_prev = next(), s.theta_j_prev = next();
  s.delta = next(), s.delta_prev = next(), s.origin = next();
  for (int k = 0; k < 3; ++k) s.normal[k] = next();
  s.slip = full_profile(next);
  s.slip_prev = full_profile(next);
  s.common = next(), s.width_prev = next(), s.nx = next(), s.ny = next(), s.gross_sliding = true;
  s.Fn_last = next(), s.Fs_last = next(), s.M_last = next(), s.pair_key = next();
  s.region.n = pieces;
  for (int m = 0; m < pieces; ++m) s.region.piece[m] = {-100.0 + 10.0 * m, -95.0 + 10.0 * m};
  return s;
}

// a stored profile in plane coordinates: sum q[k] (x - origin)^k
double in_plane(const double q[3], double origin, double x)
{
  const double t = x - origin;
  return q[0] + q[1] * t + q[2] * t * t;
}
double in_plane(const SlipProfile &s, double origin, double x)
{
  return s(x - origin);
}

// unpack_into with the layout chosen at run time
void unpack_into_layout(bool tangential, bool cohesion, const double *h, ContactState &s)
{
  if (tangential)
    cohesion ? unpack_into<true, true>(h, s) : unpack_into<true, false>(h, s);
  else
    cohesion ? unpack_into<false, true>(h, s) : unpack_into<false, false>(h, s);
}

bool covers(const IntervalSet &s, double x)
{
  for (int m = 0; m < s.n; ++m)
    if (s.piece[m].lo <= x && x <= s.piece[m].hi) return true;
  return false;
}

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
        // sorted cuts in an extent, as the kernel leaves them, and fewer pieces than capacity
        double v = -1.0;
        s.slip = full_profile([&]() { return v += 0.1 * (U(rng) + 1.5); });
        s.slip.cuts = static_cast<int>(2.0 * (U(rng) + 1.0));
        s.slip_prev = full_profile([&]() { return U(rng); });
        s.common = U(rng);
        s.Fs_last = U(rng);
        s.gross_sliding = true;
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

// The sizes, counted from ContactState: 13 fields in every layout (the four turns, the two
// approaches, origin, b*, n, F_n and M of the last evaluation, the pair's key), for the
// tangential part the common turn, F_s, the sliding flag and two slip offsets (now and before:
// each its number of cuts, 4 cuts, the extent and 5 quadratics, 22 numbers), 3 for the normal
// offset, and the region: one piece (lo, hi), or the count and four pieces.
TEST(Layout, TheSizesOfEveryLayout)
{
  const int slip = 1 + 4 + 2 + 5 * 3;
  EXPECT_EQ(state_size(false, false), 13 + 2);
  EXPECT_EQ(state_size(true, false), 13 + 3 + 2 * slip + 2);
  EXPECT_EQ(state_size(false, true), 13 + 3 + 1 + 2 * 4);
  EXPECT_EQ(state_size(true, true), 13 + 3 + 2 * slip + 3 + 1 + 2 * 4);
  EXPECT_EQ(full_state_size, 72);
}

// Each layout writes exactly its size, holds each stored field once (every value of the state
// is found among the doubles written), and reads back those fields, with zero for the others.
TEST(Layout, EveryLayoutStoresItsFieldsOnceAndZeroesTheRest)
{
  for (int t = 0; t < 2; ++t)
    for (int c = 0; c < 2; ++c) {
      const ContactState s = distinct_state(c ? 3 : 1);
      const double unwritten = -12345.0;
      double h[full_state_size + 4];
      for (double &e : h) e = unwritten;
      pack(t, c, s, h);
      const int size = state_size(t, c);
      for (int k = 0; k < full_state_size + 4; ++k)
        EXPECT_EQ(h[k] != unwritten, k < size) << t << c << " slot " << k;
      // the values each layout must hold, by the rules above
      std::vector<double> want = {s.theta_i,    s.theta_j, s.theta_i_prev, s.theta_j_prev, s.delta,
                                  s.delta_prev, s.origin,  s.width_prev,   s.nx,           s.ny,
                                  s.Fn_last,    s.M_last,  s.pair_key};
      if (t) {
        for (const SlipProfile *q : {&s.slip, &s.slip_prev})
          for (double v : numbers_of(*q)) want.push_back(v);
        want.insert(want.end(), {s.common, s.Fs_last, double(s.gross_sliding)});
      }
      if (c)
        for (int k = 0; k < 3; ++k) want.push_back(s.normal[k]);
      for (double v : want) EXPECT_EQ(std::count(h, h + size, v), 1) << t << c << " " << v;
      for (int m = 0; m < s.region.n; ++m) {
        EXPECT_EQ(std::count(h, h + size, s.region.piece[m].lo), 1);
        EXPECT_EQ(std::count(h, h + size, s.region.piece[m].hi), 1);
      }
      const ContactState r = unpack(t, c, h);
      EXPECT_EQ(r.theta_i, s.theta_i);
      EXPECT_EQ(r.theta_j_prev, s.theta_j_prev);
      EXPECT_EQ(r.origin, s.origin);
      EXPECT_EQ(r.pair_key, s.pair_key);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(r.normal[k], c ? s.normal[k] : 0.0);
      EXPECT_EQ(numbers_of(r.slip), t ? numbers_of(s.slip) : numbers_of(SlipProfile()));
      EXPECT_EQ(numbers_of(r.slip_prev), t ? numbers_of(s.slip_prev) : numbers_of(SlipProfile()));
      EXPECT_EQ(r.common, t ? s.common : 0.0);
      EXPECT_EQ(r.Fs_last, t ? s.Fs_last : 0.0);
      EXPECT_EQ(r.gross_sliding, t && s.gross_sliding);
      ASSERT_EQ(r.region.n, s.region.n);
      for (int m = 0; m < r.region.n; ++m) {
        EXPECT_EQ(r.region.piece[m].lo, s.region.piece[m].lo);
        EXPECT_EQ(r.region.piece[m].hi, s.region.piece[m].hi);
      }
      // read into a state left from another contact (the adaptor keeps one for all): the same
      ContactState reused = distinct_state(4);
      for (double &v : reused.slip.piece[0].c) v = -v;
      unpack_into_layout(t, c, h, reused);
      double a[full_state_size], b[full_state_size];
      pack<true, true>(reused, a);
      pack<true, true>(r, b);
      for (int k = 0; k < full_state_size; ++k) EXPECT_EQ(a[k], b[k]) << t << c << " slot " << k;
    }
}

// An empty region comes back empty from every layout, and a stored piece count outside
// 0 .. capacity (a corrupted history) reads as an empty region, not as pieces past the end.
TEST(Layout, AnEmptyOrCorruptRegionReadsAsEmpty)
{
  for (int t = 0; t < 2; ++t)
    for (int c = 0; c < 2; ++c) {
      double h[full_state_size];
      pack(t, c, distinct_state(0), h);
      EXPECT_TRUE(unpack(t, c, h).region.empty()) << t << c;
    }
  double h[full_state_size];
  pack(true, true, distinct_state(2), h);
  const int count_slot = state_size(true, true) - 1 - 2 * IntervalSet::capacity;
  ASSERT_EQ(h[count_slot], 2.0);
  for (double bad : {-1.0, 5.0, 1e9}) {
    h[count_slot] = bad;
    EXPECT_TRUE(unpack(true, true, h).region.empty()) << bad;
  }
}

// Seen from j: the turns of i and j trade places, n reverses, and every profile on the plane is
// mirrored, x -> -x: the region, the offsets (evaluated in plane coordinates) and the moment;
// what does not depend on the side stays.
TEST(Layout, SwapViewSwapsTheTurnsAndMirrorsThePlane)
{
  std::mt19937_64 rng(46);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    ContactState s;
    s.theta_i = U(rng), s.theta_j = U(rng), s.theta_i_prev = U(rng), s.theta_j_prev = U(rng);
    s.delta = U(rng), s.delta_prev = U(rng), s.width_prev = U(rng), s.origin = 1e-3 * U(rng);
    s.nx = U(rng), s.ny = U(rng), s.common = U(rng), s.gross_sliding = true, s.pair_key = U(rng);
    s.Fn_last = U(rng), s.Fs_last = U(rng), s.M_last = U(rng);
    for (int k = 0; k < 3; ++k) s.normal[k] = U(rng);
    double v = -1.6e-3;    // sorted extents and cuts, anywhere on the plane
    auto sorted = [&]() { return v += 3e-4 * (U(rng) + 1.0); };
    auto coefficient = [&]() { return U(rng); };
    for (SlipProfile *q : {&s.slip, &s.slip_prev}) {
      v = -1.6e-3;
      *q = full_profile(coefficient);
      q->lo = sorted();
      for (int m = 0; m < q->cuts; ++m) q->cut[m] = sorted();
      q->hi = sorted();
    }
    s.region.n = 2;
    s.region.piece[0] = {-4e-4 + 1e-4 * U(rng), -2e-4};
    s.region.piece[1] = {1e-4, 3e-4 + 1e-4 * U(rng)};
    ContactState w = s;
    swap_view(w);
    EXPECT_EQ(w.theta_i, s.theta_j);
    EXPECT_EQ(w.theta_j, s.theta_i);
    EXPECT_EQ(w.theta_i_prev, s.theta_j_prev);
    EXPECT_EQ(w.theta_j_prev, s.theta_i_prev);
    EXPECT_EQ(w.nx, -s.nx);
    EXPECT_EQ(w.ny, -s.ny);
    EXPECT_EQ(w.M_last, -s.M_last);
    for (double same : {w.delta - s.delta, w.delta_prev - s.delta_prev, w.width_prev - s.width_prev,
                        w.common - s.common, double(w.gross_sliding) - double(s.gross_sliding),
                        w.pair_key - s.pair_key, w.Fn_last - s.Fn_last, w.Fs_last - s.Fs_last})
      EXPECT_EQ(same, 0.0);
    IntervalSet rs = s.region, rw = w.region;
    rs.shift(s.origin);
    rw.shift(w.origin);
    for (int k = 0; k <= 1000; ++k) {
      const double x = -1.5e-3 + 3e-3 * k / 1000;
      const double edge = 1e-15;                             // round-off of the shifted ends
      if (covers(rs, x + edge) == covers(rs, x - edge)) {    // not at an end
        EXPECT_EQ(covers(rw, -x), covers(rs, x)) << x;
      }
      EXPECT_NEAR(in_plane(w.normal, w.origin, -x), in_plane(s.normal, s.origin, x), 1e-14) << x;
      for (auto q : {&ContactState::slip, &ContactState::slip_prev}) {
        const SlipProfile &a = s.*q, &b = w.*q;
        // away from the cuts (at one, the mirrored profile takes the other side's piece)
        if (a.piece_at(x - s.origin - 1e-12) == a.piece_at(x - s.origin + 1e-12)) {
          EXPECT_NEAR(in_plane(b, w.origin, -x), in_plane(a, s.origin, x), 1e-14) << x;
        }
        EXPECT_EQ(b.covers(-x - w.origin), a.covers(x - s.origin)) << x;
      }
    }
  }
}
