// The contact region's interval set (interval_set.h) against brute-force point sets: unions and
// intersections, the complement within an interval, the mirror and the shift, and the piece an
// overflow drops.
#include "interval_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace planedem;

namespace {

// membership of x in the set, by its pieces
bool contains(const IntervalSet &s, double x)
{
  for (int k = 0; k < s.n; ++k)
    if (s.piece[k].lo <= x && x <= s.piece[k].hi) return true;
  return false;
}

// The union of a set and one interval as a plain list (no capacity), and which piece holds b.
std::vector<Interval> reference_union(const IntervalSet &s, Interval b, int &held)
{
  std::vector<Interval> out;
  for (int k = 0; k < s.n; ++k) {
    const Interval &c = s.piece[k];
    if (c.hi < b.lo || b.hi < c.lo)
      out.push_back(c);
    else
      b = {std::min(b.lo, c.lo), std::max(b.hi, c.hi)};
  }
  out.push_back(b);
  std::sort(out.begin(), out.end(),
            [](const Interval &x, const Interval &y) { return x.lo < y.lo; });
  for (size_t k = 0; k < out.size(); ++k)
    if (out[k].lo == b.lo && out[k].hi == b.hi) held = static_cast<int>(k);
  return out;
}

bool well_formed(const IntervalSet &s)
{
  for (int k = 0; k < s.n; ++k) {
    if (s.piece[k].empty()) return false;
    if (k > 0 && !(s.piece[k - 1].hi < s.piece[k].lo)) return false;
  }
  return true;
}

}    // namespace

// Random unions and intersections, checked point by point on a fine grid: the set stays sorted
// and disjoint, holds exactly the union's points while it has room, and on overflow drops a
// piece other than the one just added, the narrowest.
TEST(IntervalSet, UnionsAndIntersectionsMatchTheirPoints)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), len(0.0, 0.3);
  for (int trial = 0; trial < 2000; ++trial) {
    IntervalSet s;
    std::vector<Interval> added;
    for (int step = 0; step < 6; ++step) {
      const double lo = pos(rng);
      const Interval b{lo, lo + len(rng)};
      const IntervalSet before = s;
      const bool overflowed = s.unite_with(b);
      ASSERT_TRUE(well_formed(s));
      for (double x = -1.0; x <= 1.3; x += 1e-3) {
        const bool want = contains(before, x) || (b.lo <= x && x <= b.hi);
        if (!overflowed) {
          ASSERT_EQ(contains(s, x), want) << "x " << x;
        }
        if (contains(s, x)) {
          ASSERT_TRUE(want);    // never a point that was not there
        }
        if (!b.empty() && b.lo <= x && x <= b.hi) {
          ASSERT_TRUE(contains(s, x));    // b is kept
        }
      }
      if (overflowed) {
        // the union less its narrowest piece other than the one that holds b
        int held = -1;
        std::vector<Interval> want = reference_union(before, b, held);
        ASSERT_EQ(static_cast<int>(want.size()), IntervalSet::capacity + 1);
        int drop = held == 0 ? 1 : 0;
        for (int k = 0; k < static_cast<int>(want.size()); ++k)
          if (k != held && want[k].width() < want[drop].width()) drop = k;
        want.erase(want.begin() + drop);
        ASSERT_EQ(s.n, IntervalSet::capacity);
        for (int k = 0; k < s.n; ++k) {
          EXPECT_EQ(s.piece[k].lo, want[k].lo);
          EXPECT_EQ(s.piece[k].hi, want[k].hi);
        }
      }
      if (step % 2 == 1) {
        const double a = pos(rng);
        const Interval cut{a, a + 0.8};
        const IntervalSet whole = s;
        s.intersect_with(cut);
        ASSERT_TRUE(well_formed(s));
        for (double x = -1.0; x <= 1.3; x += 1e-3)
          ASSERT_EQ(contains(s, x), contains(whole, x) && cut.lo <= x && x <= cut.hi);
      }
    }
  }
}

// The complement within an interval, the mirror and the shift, against the same point sets.
TEST(IntervalSet, ComplementMirrorAndShift)
{
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), len(0.0, 0.2);
  for (int trial = 0; trial < 500; ++trial) {
    IntervalSet s;
    for (int k = 0; k < 3; ++k) {
      const double lo = pos(rng);
      s.unite_with({lo, lo + len(rng)});
    }
    const Interval a{pos(rng), 1.2};
    std::vector<Interval> outside;
    s.for_each_outside(a, [&](double lo, double hi) { outside.push_back({lo, hi}); });
    double width = 0.0;
    for (const Interval &o : outside) width += o.width();
    IntervalSet inside = s;
    inside.intersect_with(a);
    EXPECT_NEAR(width + inside.width(), a.width(), 1e-12);
    for (double x = a.lo + 5e-4; x < a.hi; x += 1e-3) {
      bool in_outside = false;
      for (const Interval &o : outside) in_outside = in_outside || (o.lo < x && x < o.hi);
      if (!contains(s, x)) {
        EXPECT_TRUE(in_outside) << x;
      }
    }
    IntervalSet m = s;
    m.mirror();
    ASSERT_TRUE(well_formed(m));
    for (double x = -1.2; x <= 1.2; x += 1e-3) ASSERT_EQ(contains(m, -x), contains(s, x));
    m.mirror();
    for (int k = 0; k < s.n; ++k) {
      EXPECT_EQ(m.piece[k].lo, s.piece[k].lo);
      EXPECT_EQ(m.piece[k].hi, s.piece[k].hi);
    }
    IntervalSet t = s;
    t.shift(0.25);
    EXPECT_NEAR(t.width(), s.width(), 1e-12);
    for (int k = 0; k < s.n; ++k) EXPECT_DOUBLE_EQ(t.piece[k].lo, s.piece[k].lo + 0.25);
  }
}

TEST(Overflow, TheCompressedIntervalIsNeverDropped)
{
  // four narrow pieces fill the region; the compressed interval I, narrower still, arrives as
  // a fifth: one of the others goes, I stays (dropping the narrowest dropped I itself)
  IntervalSet R;
  for (int k = 0; k < IntervalSet::capacity; ++k) R.unite_with({k * 1.0, k * 1.0 + 0.1});
  const Interval I = {2.5, 2.52};
  R.unite_with(I);
  ASSERT_EQ(R.n, IntervalSet::capacity);
  bool held = false;
  for (int k = 0; k < R.n; ++k) held = held || (R.piece[k].lo <= I.lo && R.piece[k].hi >= I.hi);
  EXPECT_TRUE(held);
}
