// Stage 6 of the law, the tangential part: the point-wise cap |f_s| <= c + mu f_n (c where
// f_n <= 0) on the spring-dashpot, integrated piece by piece between the break points of its
// branches and of the offset, and the slip offset it leaves (stage 7).
//
// slip plastic: the spring is clamp at the cap point by point and the dashpot acts only within
// it, f_s = clamp(clamp(spring) + dashpot), so a point that slid keeps its spring at the cap when
// the motion stops. Material that joins the region (outside the extent of the offset the step
// started from) joins unstrained: its offset is its u_s. slip elastic (the paper's literal
// rule): f_s = clamp(spring + dashpot), nothing remembered.
#pragma once

#include "contact_params.h"
#include "interval_set.h"
#include "polynomial.h"
#include "quadrature.h"
#include "slip_profile.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace planedem {

namespace detail {

  struct TangentialResult {
    double Fs = 0.0, energy = 0.0, dissipated_damping = 0.0, dissipated_slip = 0.0;
    double Mt = 0.0;               // int f_s t dt: the virtual-work resultants take its moment
    bool gross_sliding = false;    // every point of the region at the cap
  };

  // sorts the interior points v[1 .. n-2] of a short list whose ends are v[0] and v[n-1]
  inline void sort_interior(double *v, int n)
  {
    for (int q = 2; q < n - 1; ++q)
      for (int r = q; r > 1 && v[r] < v[r - 1]; --r) std::swap(v[r], v[r - 1]);
  }

  // (t0, t1) is wider than round-off: segments of a few ulp (two break points that coincide
  // but for rounding) carry nothing and have no well-defined branch at their midpoint
  inline bool wide(double t0, double t1)
  {
    return t1 - t0 > 1e-15 * std::max(std::fabs(t0), std::fabs(t1));
  }

  // the branch of clamp(v, -cap, cap) at tm
  inline Quadratic clamp_branch(const Quadratic &v, const Quadratic &cap, double tm)
  {
    const double vm = v(tm), capm = cap(tm);
    return vm > capm ? cap : (vm < -capm ? -1.0 * cap : v);
  }

  // |q| <= c on [a, b]: at both ends, and at the extremum where it lies inside (found without a
  // division: q' changes sign there, and q(v) = c0 - c1^2 / (4 c2))
  inline bool within(const Quadratic &q, double c, double a, double b)
  {
    if (!(std::fabs(q(a)) <= c && std::fabs(q(b)) <= c)) return false;
    const double da = 2.0 * q.c[2] * a + q.c[1], db = 2.0 * q.c[2] * b + q.c[1];
    if (!((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))) return true;    // monotone
    return std::fabs(4.0 * q.c[2] * q.c[0] - q.c[1] * q.c[1]) <= 4.0 * std::fabs(q.c[2]) * c;
  }

  // The integrals of one evaluation's tangential part, gathered segment by segment, and (slip
  // plastic) the offset the step leaves.
  template <class F> struct ShearIntegrals {
    const ContactParams &p;
    const Quadratic &us, &dashpot_s, &dus;
    const SlipProfile &base;    // the offset the step started from
    bool energy;
    Quadratic offset;          // the offset on the current segment
    Quadratic spring_trial;    // k_s (u_s - offset) there
    Quadratic total;           // spring trial + dashpot: the force before the cap
    // the current segment's material joins the region now; whether any segment held material
    // that was there before (only that can make the region slide as a whole: joining material
    // has no spring yet, and counting it as stuck kept a sliding contact's common turn as an
    // angle, whose r'(delta) terms made a disc spinning against another gain energy)
    bool joined = false, saw_kept = false;
    TangentialResult out;
    SlipBuilder slip;

    ShearIntegrals(const ContactParams &p_, const IntervalSet &R, const Quadratic &us_,
                   const Quadratic &dashpot_s_, const Quadratic &dus_, const SlipProfile &base_,
                   bool energy_)
        : p(p_), us(us_), dashpot_s(dashpot_s_), dus(dus_), base(base_), energy(energy_),
          slip(0.5 * (R.lo() + R.hi()), 0.5 * (R.hi() - R.lo()))
    {
      out.gross_sliding = R.n > 0;
    }

    // the offset at the point tm of a segment: the piece of the step's start, or (slip plastic)
    // u_s itself where the material joins the region now (no spring)
    void use_offset_at(double tm)
    {
      joined = F::plastic && !p.slip_quadratic && !base.covers(tm);
      saw_kept = saw_kept || !joined;
      offset = joined ? us : base.piece[base.piece_at(tm)];
      spring_trial = p.ks * (us - offset);
      total = spring_trial + dashpot_s;
    }

    // one segment on which every branch is fixed: `spring` the spring's branch, `f` the force's,
    // `stuck` whether the spring is the trial (no slip)
    void segment(double t0, double t1, const Quadratic &spring, const Quadratic &f, bool stuck)
    {
      // the dashpot's work: all of it in the literal mode, the part within the cap here
      const Quadratic damper = F::plastic ? f - spring : dashpot_s;
      const bool slips = F::plastic && !stuck;
      const Quadratic dslip = (1.0 / p.ks) * (spring_trial - spring);    // point-wise slip
      const GaussNodes g = gauss_nodes(t0, t1);
      for (int k = 0; k < 3; ++k) {
        const double t = g.t[k], w = g.w[k], sp = spring(t);
        const double ft = f(t);
        out.Fs += w * ft;
        if constexpr (F::moments) out.Mt += w * ft * t;
        if (energy) out.energy += w * sp * sp;
        if constexpr (F::damping) out.dissipated_damping += w * damper(t) * dus(t);
        if (slips) out.dissipated_slip += w * dslip(t) * sp;
      }
      // where it slides, the spring sits at the cap: s = u_s - spring / k_s
      if constexpr (F::plastic) slip.add(t0, t1, stuck ? offset : us - (1.0 / p.ks) * spring);
    }
  };

  // Calls fn(s0, s1) for each pair of consecutive break points pts[0 .. np-1] (the ends first
  // and last, the interior unsorted) that is wider than round-off.
  template <class Fn> inline void for_each_segment(double *pts, int np, Fn &&fn)
  {
    sort_interior(pts, np);
    for (int r = 0; r + 1 < np; ++r)
      if (wide(pts[r], pts[r + 1])) fn(pts[r], pts[r + 1]);
  }

  // Adds to pts the points of (t0, t1) where q crosses +cap or -cap.
  inline void add_cap_crossings(const Quadratic &q, const Quadratic &cap, double t0, double t1,
                                double *pts, int &np)
  {
    add_roots(q - cap, t0, t1, pts, np);
    add_roots(q + cap, t0, t1, pts, np);
  }

  // slip plastic, (t0, t1) under one cap: first the zones of the spring (stuck: |spring trial|
  // <= cap, or clamp at +cap or -cap), then within each zone the crossings of the force's clamp
  // that can occur there: spring + dashpot = +-cap where stuck; dashpot = 0 and dashpot = -+2 cap
  // where clamp at +-cap.
  template <class F>
  inline void plastic_crossings(ShearIntegrals<F> &in, double t0, double t1, const Quadratic &cap)
  {
    double z[6];
    int nz = 0;
    z[nz++] = t0;
    add_cap_crossings(in.spring_trial, cap, t0, t1, z, nz);
    z[nz++] = t1;
    for_each_segment(z, nz, [&](double z0, double z1) {
      const double zm = 0.5 * (z0 + z1), spring_mid = in.spring_trial(zm), cap_mid = cap(zm);
      const int clamp = spring_mid > cap_mid ? 1 : (spring_mid < -cap_mid ? -1 : 0);
      const Quadratic spring = clamp == 0 ? in.spring_trial : (clamp > 0 ? cap : -1.0 * cap);
      double pts[6];
      int np = 0;
      pts[np++] = z0;
      if (clamp == 0) {
        // without dashpots the force is the stuck spring
        if constexpr (F::damping) add_cap_crossings(in.total, cap, z0, z1, pts, np);
        if (!in.joined) in.out.gross_sliding = false;
      } else if constexpr (F::damping) {
        // clamp at +cap, the force leaves the cap only where the (linear) dashpot pulls back,
        // d < 0: where d >= 0 at both ends of the zone, f = cap throughout
        const double d0 = in.dashpot_s(z0), d1 = in.dashpot_s(z1);
        if (clamp > 0 ? (d0 < 0.0 || d1 < 0.0) : (d0 > 0.0 || d1 > 0.0)) {
          add_roots(in.dashpot_s, z0, z1, pts, np);
          add_roots(clamp > 0 ? in.dashpot_s + 2.0 * cap : in.dashpot_s - 2.0 * cap, z0, z1, pts,
                    np);
        }
      }
      pts[np++] = z1;
      for_each_segment(pts, np, [&](double s0, double s1) {
        in.segment(s0, s1, spring, clamp_branch(spring + in.dashpot_s, cap, 0.5 * (s0 + s1)),
                   clamp == 0);
      });
    });
  }

  // slip elastic, (t0, t1) under one cap: split where spring + dashpot crosses +-cap.
  template <class F>
  inline void elastic_crossings(ShearIntegrals<F> &in, double t0, double t1, const Quadratic &cap)
  {
    double pts[6];
    int np = 0;
    pts[np++] = t0;
    add_cap_crossings(in.total, cap, t0, t1, pts, np);
    pts[np++] = t1;
    for_each_segment(pts, np, [&](double s0, double s1) {
      const double sm = 0.5 * (s0 + s1);
      const Quadratic f = clamp_branch(in.total, cap, sm);
      if (std::fabs(in.total(sm)) <= cap(sm)) in.out.gross_sliding = false;
      in.segment(s0, s1, f - in.dashpot_s, f, true);
    });
  }

  // the break points for_each_offset_segment adds: the offset's cuts, its extent's ends, b
  constexpr int offset_points = SlipProfile::capacity - 1 + 2 + 1;

  // Calls fn(t0, t1) for each segment of the region's piece (a, b) on which the offset is one
  // quadratic (split at its cuts and, slip plastic, at the ends of its extent, outside which
  // material joins), with the offset set for it. pts[0 .. np-1] holds a and any other break
  // points of the caller.
  template <class F, class Fn>
  inline void for_each_offset_segment(ShearIntegrals<F> &in, double a, double b, double *pts,
                                      int np, Fn &&fn)
  {
    const SlipProfile &s = in.base;
    for (int k = 0; k < s.cuts; ++k)
      if (s.cut[k] > a && s.cut[k] < b) pts[np++] = s.cut[k];
    if (F::plastic && !in.p.slip_quadratic) {
      if (s.lo > a && s.lo < b) pts[np++] = s.lo;
      if (s.hi > a && s.hi < b) pts[np++] = s.hi;
    }
    pts[np++] = b;
    for_each_segment(pts, np, [&](double t0, double t1) {
      in.use_offset_at(0.5 * (t0 + t1));
      fn(t0, t1);
    });
  }

  // A bond whose spring and force stay within the cohesion c over the whole region is stuck
  // throughout (the cap, c + mu f_n where f_n > 0, is never below c): nothing splits its
  // pieces but the offset's. The general path gives the same integrals, split at the ends of
  // {f_n >= 0}. Returns whether it applied.
  template <class F> inline bool stuck_bond(ShearIntegrals<F> &in, const IntervalSet &R)
  {
    const double c = in.p.cohesion;
    if (!(c > 0.0 && R.n > 0)) return false;
    bool within_cap = true;
    for (int m = 0; m < R.n && within_cap; ++m) {
      double pts[offset_points + 1] = {R.piece[m].lo};
      for_each_offset_segment(in, R.piece[m].lo, R.piece[m].hi, pts, 1, [&](double t0, double t1) {
        within_cap =
            within_cap && within(in.spring_trial, c, t0, t1) && within(in.total, c, t0, t1);
      });
    }
    if (!within_cap) return false;
    in.out.gross_sliding = false;
    for (int m = 0; m < R.n; ++m) {
      double pts[offset_points + 1] = {R.piece[m].lo};
      for_each_offset_segment(in, R.piece[m].lo, R.piece[m].hi, pts, 1, [&](double t0, double t1) {
        in.segment(t0, t1, in.spring_trial, in.total, true);
      });
    }
    return true;
  }

  // Every path: each piece of the region split where the cap changes, at the ends of
  // `compressed` = {f_n >= 0} (the region rule's part I: f_n changes sign there; without
  // cohesion the region is that set, with no end inside), then at the crossings of the clamps.
  template <class F>
  inline void general_path(ShearIntegrals<F> &in, const IntervalSet &R, const Quadratic &fn,
                           const Interval &compressed)
  {
    const double coh = F::cohesion ? in.p.cohesion : 0.0;
    const Quadratic cohesion_cap = linear(coh, 0.0);                 // where f_n <= 0
    const Quadratic compressed_cap = cohesion_cap + in.p.mu * fn;    // where f_n > 0
    for (int m = 0; m < R.n; ++m) {
      const double a = R.piece[m].lo, b = R.piece[m].hi;
      double pts[offset_points + 3];    // and the two ends of {f_n >= 0}
      int np = 0;
      pts[np++] = a;
      if constexpr (F::cohesion) {
        if (!compressed.empty()) {
          if (compressed.lo > a && compressed.lo < b) pts[np++] = compressed.lo;
          if (compressed.hi > a && compressed.hi < b) pts[np++] = compressed.hi;
        }
      }
      for_each_offset_segment(in, a, b, pts, np, [&](double t0, double t1) {
        const Quadratic &cap = fn(0.5 * (t0 + t1)) > 0.0 ? compressed_cap : cohesion_cap;
        if constexpr (F::plastic)
          plastic_crossings(in, t0, t1, cap);
        else
          elastic_crossings(in, t0, t1, cap);
      });
    }
  }

  // The tangential resultants over the region R: the stuck bond's path where it applies, the
  // general one elsewhere.
  template <class F>
  inline TangentialResult
  tangential(const ContactParams &p, const IntervalSet &R, const Quadratic &fn,
             const Interval &compressed, const Quadratic &us, const Quadratic &dashpot_s,
             const Quadratic &dus, const SlipProfile &base, bool energy, SlipProfile &after)
  {
    ShearIntegrals<F> in(p, R, us, dashpot_s, dus, base, energy);
    bool stuck = false;
    if constexpr (F::cohesion) stuck = stuck_bond(in, R);
    if (!stuck) general_path(in, R, fn, compressed);
    if (!in.saw_kept) in.out.gross_sliding = false;
    after = F::plastic ? in.slip.profile(p.slip_quadratic ? 1 : SlipProfile::capacity) : base;
    return in.out;
  }

  // The same by the general path alone, where the stuck bond's would apply too: what that path
  // is checked against.
  template <class F>
  inline TangentialResult
  tangential_general(const ContactParams &p, const IntervalSet &R, const Quadratic &fn,
                     const Interval &compressed, const Quadratic &us, const Quadratic &dashpot_s,
                     const Quadratic &dus, const SlipProfile &base, bool energy, SlipProfile &after)
  {
    ShearIntegrals<F> in(p, R, us, dashpot_s, dus, base, energy);
    general_path(in, R, fn, compressed);
    if (!in.saw_kept) in.out.gross_sliding = false;
    after = F::plastic ? in.slip.profile(p.slip_quadratic ? 1 : SlipProfile::capacity) : base;
    return in.out;
  }

}    // namespace detail

}    // namespace planedem
