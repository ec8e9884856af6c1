// A small, fixed-capacity union of disjoint closed intervals on the contact plane: the contact
// region. Stored inside the per-contact history, so it must stay plain data.
#pragma once

#include <algorithm>

namespace planedem {

struct Interval {
  double lo = 0.0, hi = 0.0;
  bool empty() const { return !(hi > lo); }
  double width() const { return empty() ? 0.0 : hi - lo; }
};

inline Interval intersect(const Interval &a, const Interval &b)
{
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

struct IntervalSet {
  static constexpr int capacity = 4;
  int n = 0;    // number of pieces, sorted by lo, pairwise disjoint, none empty
  Interval piece[capacity];

  bool empty() const { return n == 0; }
  double width() const
  {
    double w = 0.0;
    for (int k = 0; k < n; ++k) w += piece[k].width();
    return w;
  }
  double lo() const { return n ? piece[0].lo : 0.0; }
  double hi() const { return n ? piece[n - 1].hi : 0.0; }

  // this := this intersected with one interval
  void intersect_with(const Interval &b)
  {
    int m = 0;
    for (int k = 0; k < n; ++k) {
      const Interval c = intersect(piece[k], b);
      if (!c.empty()) piece[m++] = c;
    }
    n = m;
  }

  // this := this united with one interval (merging pieces that touch it). Returns true when
  // the union needed more than `capacity` pieces: the narrowest piece other than the one that
  // holds b is then dropped (b is the compressed part I, which the region must keep).
  bool unite_with(Interval b)
  {
    if (b.empty()) return false;
    Interval out[capacity + 1];
    int m = 0, kept = -1;
    for (int k = 0; k < n; ++k) {
      const Interval &c = piece[k];
      if (c.hi < b.lo) {
        out[m++] = c;
      } else if (b.hi < c.lo) {
        if (kept < 0) {
          kept = m;
          out[m++] = b;
        }
        out[m++] = c;
      } else {
        b.lo = std::min(b.lo, c.lo);
        b.hi = std::max(b.hi, c.hi);
      }
    }
    if (kept < 0) {
      kept = m;
      out[m++] = b;
    }
    bool overflowed = false;
    if (m > capacity) {
      int drop = kept == 0 ? 1 : 0;
      for (int k = 0; k < m; ++k)
        if (k != kept && out[k].width() < out[drop].width()) drop = k;
      for (int k = drop; k + 1 < m; ++k) out[k] = out[k + 1];
      --m;
      overflowed = true;
    }
    n = m;
    for (int k = 0; k < m; ++k) piece[k] = out[k];
    return overflowed;
  }

  // Calls f(lo, hi) for each piece of `a` minus this set.
  template <class Fn> void for_each_outside(const Interval &a, Fn &&f) const
  {
    double lo = a.lo;
    for (int k = 0; k < n && lo < a.hi; ++k) {
      if (piece[k].hi <= lo) continue;
      if (piece[k].lo >= a.hi) break;
      if (piece[k].lo > lo) f(lo, piece[k].lo);
      lo = std::max(lo, piece[k].hi);
    }
    if (lo < a.hi) f(lo, a.hi);
  }

  // moves every piece by d (the material on the plane moved along it, re-anchoring)
  void shift(double d)
  {
    for (int k = 0; k < n; ++k) piece[k] = {piece[k].lo + d, piece[k].hi + d};
  }

  // mirror x -> -x (the view from the other element of the pair)
  void mirror()
  {
    Interval out[capacity];
    for (int k = 0; k < n; ++k) out[k] = {-piece[n - 1 - k].hi, -piece[n - 1 - k].lo};
    for (int k = 0; k < n; ++k) piece[k] = out[k];
  }
};

}    // namespace planedem
