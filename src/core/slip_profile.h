// The tangential offset s(t) of a contact: the plastic slip of its material points, plus the
// tangential displacement that re-anchoring took over from the rotations (so u_s - s is the
// elastic part). Point-wise plastic slip is piecewise quadratic: where a point slides, its spring
// sits at the cap and s = u_s -+ cap / k_s (a quadratic, the cap being one); where it sticks, s
// keeps the piece it had. So s is stored exactly as up to `capacity` quadratic pieces, and only
// when a step leaves more are the two neighbours that a single quadratic fits best merged
// (their least-squares quadratic over both). Storing one quadratic for the whole region (the
// least-squares projection of each step's slip, as an earlier version did) spread the slip of the
// edges into the part that sticks: under cyclic loads below the cap the force ratcheted up to
// ten times the point-wise law's.
#pragma once

#include "polynomial.h"
#include "quadrature.h"

#include <algorithm>
#include <cmath>

namespace planedem {

struct SlipProfile {
  // five pieces keep one reversal of a symmetric contact exactly (slip, reversed slip, stick
  // and the two mirrored); four left 2.3% of the cap after in-phase cycles (docs/model.md)
  static constexpr int capacity = 5;
  // piece k holds on [cut[k - 1], cut[k]) (the first from -infinity, the last to +infinity); a
  // history of zeros is one zero piece
  int cuts = 0;
  double cut[capacity - 1] = {};
  // The extent of the region the offset was left on (its hull). Material outside it was not in
  // contact: it joins the region unstrained, with the offset u_s that it has when it joins
  // (tangential_cap.h), as Mindlin's growing contact does. Empty (lo = hi) before the first
  // evaluation.
  double lo = 0.0, hi = 0.0;
  Quadratic piece[capacity];

  bool covers(double t) const { return t >= lo && t <= hi && hi > lo; }

  int piece_at(double t) const
  {
    int k = 0;
    while (k < cuts && t >= cut[k]) ++k;
    return k;
  }
  double operator()(double t) const { return piece[piece_at(t)](t); }
  bool zero() const
  {
    return cuts == 0 && piece[0].c[0] == 0.0 && piece[0].c[1] == 0.0 && piece[0].c[2] == 0.0;
  }
  void clear() { *this = SlipProfile(); }
  // s := s + q everywhere (a displacement that re-anchoring moved into the offset)
  void add(const Quadratic &q)
  {
    for (int k = 0; k <= cuts; ++k) piece[k] = piece[k] + q;
  }
  // s(t) := s(t + d): the same profile in a coordinate whose origin moved by d along the plane
  void recentre(double d)
  {
    for (int k = 0; k <= cuts; ++k) {
      double *q = piece[k].c;
      q[0] += (q[1] + q[2] * d) * d;
      q[1] += 2.0 * q[2] * d;
    }
    for (int k = 0; k < cuts; ++k) cut[k] -= d;
    lo -= d;
    hi -= d;
  }
  // t -> -t (the view from the other element of the pair)
  void mirror()
  {
    const SlipProfile o = *this;
    for (int k = 0; k <= cuts; ++k) {
      const Quadratic &q = o.piece[cuts - k];
      piece[k] = Quadratic::of(q.c[0], -q.c[1], q.c[2]);
    }
    for (int k = 0; k < cuts; ++k) cut[k] = -o.cut[cuts - 1 - k];
    lo = -o.hi;
    hi = -o.lo;
  }
};

namespace detail {

  // The offset a step leaves, built segment by segment in increasing t over the region: each
  // segment with the quadratic the offset takes there. Neighbours with the same quadratic (a
  // zone that sticks across several segments, or slides under one cap) are one piece; beyond
  // the capacity, the neighbours a single quadratic fits best are merged (the moments of their
  // offsets, in xi = (t - centre) / half of the region, are taken only then).
  class SlipBuilder {
   public:
    static constexpr int max_pieces = 24;

    // centre and half the extent of the region the segments cover
    SlipBuilder(double centre_, double half) : centre(centre_), inv(half > 0.0 ? 1.0 / half : 0.0)
    {
    }

    void add(double t0, double t1, const Quadratic &q)
    {
      if (n > 0) {
        Piece &last = p[n - 1];
        if (last.q[0] == q.c[0] && last.q[1] == q.c[1] && last.q[2] == q.c[2]) {
          extend(last, t0, t1);
          last.moments = last.fitted = false;
          if (n > 1) p[n - 2].fitted = false;
          return;
        }
        if (n == max_pieces) merge_best();
      }
      Piece &np = p[n++];
      for (int e = 0; e < 3; ++e) np.q[e] = q.c[e];
      np.nspans = 1;
      np.spans[0] = {t0, t1};
      np.moments = np.fitted = false;
      if (n > 1) p[n - 2].fitted = false;
    }

    // the profile: at most `limit` pieces (the capacity, or 1 for slip quadratic), cut between
    // neighbours (in the gap of the region where they do not touch)
    SlipProfile profile(int limit = SlipProfile::capacity)
    {
      if (limit == 1 && n > 1) merge_all();
      while (n > limit) merge_best();
      SlipProfile s;
      if (n == 0) return s;
      s.cuts = n - 1;
      s.lo = p[0].spans[0].lo;
      s.hi = p[n - 1].spans[p[n - 1].nspans - 1].hi;
      for (int k = 0; k < n; ++k) s.piece[k] = Quadratic::of(p[k].q[0], p[k].q[1], p[k].q[2]);
      for (int k = 0; k + 1 < n; ++k)
        s.cut[k] = 0.5 * (p[k].spans[p[k].nspans - 1].hi + p[k + 1].spans[0].lo);
      return s;
    }

   private:
    struct Span {
      double lo, hi;
    };
    static constexpr int max_spans = 4;    // a piece spans at most the region's pieces
    // plain data without initialisers: the array is not cleared for every evaluation, each
    // piece is set when it starts
    struct Piece {
      double q[3];    // the offset's coefficients of 1, t, t^2
      int nspans;
      Span spans[max_spans];
      // once `moments`: int xi^k (k <= 4), int xi^k s (k <= 2) and int s^2 over the spans, s
      // the offset there (for a merged piece, the offsets it was built from)
      bool moments, fitted;    // fitted: fit_c and fit_residual hold its fit with the next one
      double G[5], S[3], F2;
      double fit_c[3], fit_residual;
      double at(double t) const { return (q[2] * t + q[1]) * t + q[0]; }
    };
    double centre, inv;
    Piece p[max_pieces];
    int n = 0;

    // (t0, t1) joins the piece: it continues its last span, or starts one across a gap
    static void extend(Piece &pc, double t0, double t1)
    {
      if (pc.spans[pc.nspans - 1].hi == t0 || pc.nspans == max_spans)
        pc.spans[pc.nspans - 1].hi = t1;
      else
        pc.spans[pc.nspans++] = {t0, t1};
    }

    // the moments of the piece's offset over its spans: degree <= 4, exact by 3-point Gauss
    void take_moments(Piece &pc) const
    {
      if (pc.moments) return;
      for (double &g : pc.G) g = 0.0;
      for (double &v : pc.S) v = 0.0;
      pc.F2 = 0.0;
      for (int k = 0; k < pc.nspans; ++k) {
        const GaussNodes g = gauss_nodes(pc.spans[k].lo, pc.spans[k].hi);
        for (int r = 0; r < 3; ++r) {
          const double xi = (g.t[r] - centre) * inv, v = pc.at(g.t[r]), w = g.w[r] * inv;
          double pw = w;
          for (int e = 0; e < 5; ++e, pw *= xi) {
            pc.G[e] += pw;
            if (e < 3) pc.S[e] += pw * v;
          }
          pc.F2 += w * v * v;
        }
      }
      pc.moments = true;
    }

    // The least-squares quadratic in xi of the offsets of pieces a and a + 1, c, and its
    // residual int (q - s)^2 = int s^2 - S . c (in xi; only compared between pairs).
    double fit(int a, double c[3])
    {
      take_moments(p[a]);
      take_moments(p[a + 1]);
      double G[5], S[3];
      for (int e = 0; e < 5; ++e) G[e] = p[a].G[e] + p[a + 1].G[e];
      for (int e = 0; e < 3; ++e) S[e] = p[a].S[e] + p[a + 1].S[e];
      solve(G, S, c);
      return p[a].F2 + p[a + 1].F2 - (S[0] * c[0] + S[1] * c[1] + S[2] * c[2]);
    }

    // Solves the normal equations [G0 G1 G2; G1 G2 G3; G2 G3 G4] c = S, falling back to lower
    // degrees where they are singular.
    static void solve(const double G[5], const double S[3], double c[3])
    {
      c[0] = c[1] = c[2] = 0.0;
      const double a00 = G[0], a01 = G[1], a02 = G[2], a11 = G[2], a12 = G[3], a22 = G[4];
      const double det3 = a00 * (a11 * a22 - a12 * a12) - a01 * (a01 * a22 - a12 * a02) +
                          a02 * (a01 * a12 - a11 * a02);
      const double det2 = a00 * a11 - a01 * a01;
      if (std::fabs(det3) > 1e-10 * G[0] * G[0] * G[0]) {
        c[0] = (S[0] * (a11 * a22 - a12 * a12) - a01 * (S[1] * a22 - a12 * S[2]) +
                a02 * (S[1] * a12 - a11 * S[2])) /
               det3;
        c[1] = (a00 * (S[1] * a22 - a12 * S[2]) - S[0] * (a01 * a22 - a12 * a02) +
                a02 * (a01 * S[2] - S[1] * a02)) /
               det3;
        c[2] = (a00 * (a11 * S[2] - S[1] * a12) - a01 * (a01 * S[2] - S[1] * a02) +
                S[0] * (a01 * a12 - a11 * a02)) /
               det3;
      } else if (std::fabs(det2) > 1e-10 * G[0] * G[0]) {
        c[0] = (S[0] * a11 - a01 * S[1]) / det2;
        c[1] = (a00 * S[1] - a01 * S[0]) / det2;
      } else if (G[0] > 0.0) {
        c[0] = S[0] / G[0];
      }
    }

    // all pieces become one, their least-squares quadratic (one solve)
    void merge_all()
    {
      double G[5] = {0, 0, 0, 0, 0}, S[3] = {0, 0, 0}, c[3];
      for (int k = 0; k < n; ++k) {
        take_moments(p[k]);
        for (int e = 0; e < 5; ++e) G[e] += p[k].G[e];
        for (int e = 0; e < 3; ++e) S[e] += p[k].S[e];
      }
      solve(G, S, c);
      Piece &m = p[0];
      const double v = -centre * inv;    // back to powers of t: xi = (t - centre) inv
      m.q[0] = c[0] + c[1] * v + c[2] * v * v;
      m.q[1] = c[1] * inv + 2.0 * c[2] * inv * v;
      m.q[2] = c[2] * inv * inv;
      for (int k = 1; k < n; ++k)
        for (int q = 0; q < p[k].nspans; ++q) extend(m, p[k].spans[q].lo, p[k].spans[q].hi);
      n = 1;
    }

    // merges the two neighbours that one quadratic fits best (the fits of the pairs a merge
    // did not touch are kept from the merge before)
    void merge_best()
    {
      int best = 0;
      for (int a = 0; a + 1 < n; ++a) {
        if (!p[a].fitted) {
          p[a].fit_residual = fit(a, p[a].fit_c);
          p[a].fitted = true;
        }
        if (a == 0 || p[a].fit_residual < p[best].fit_residual) best = a;
      }
      double best_c[3];
      for (int e = 0; e < 3; ++e) best_c[e] = p[best].fit_c[e];
      Piece &m = p[best];
      const Piece &next = p[best + 1];
      const double v = -centre * inv;    // back to powers of t: xi = (t - centre) inv
      m.q[0] = best_c[0] + best_c[1] * v + best_c[2] * v * v;
      m.q[1] = best_c[1] * inv + 2.0 * best_c[2] * inv * v;
      m.q[2] = best_c[2] * inv * inv;
      for (int e = 0; e < 5; ++e) m.G[e] += next.G[e];
      for (int e = 0; e < 3; ++e) m.S[e] += next.S[e];
      m.F2 += next.F2;
      for (int k = 0; k < next.nspans; ++k) extend(m, next.spans[k].lo, next.spans[k].hi);
      for (int k = best + 1; k + 1 < n; ++k) p[k] = p[k + 1];
      --n;
      m.fitted = false;    // its fits with both neighbours change
      if (best > 0) p[best - 1].fitted = false;
    }
  };

}    // namespace detail

}    // namespace planedem
