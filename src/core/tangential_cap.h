// Stage 6 of the law, the tangential part: the point-wise cap |f_s| <= c + mu f_n (c where
// f_n <= 0) on the spring-dashpot, integrated piece by piece between the break points of its
// branches, and the slip offset it leaves (stage 7).
//
// slip plastic: the spring is clamp at the cap point by point and the dashpot acts only within
// it, f_s = clamp(clamp(spring) + dashpot), so a point that slid keeps its spring at the cap when
// the motion stops. slip elastic (the paper's literal rule): f_s = clamp(spring + dashpot),
// nothing remembered.
#pragma once

#include "contact_params.h"
#include "interval_set.h"
#include "least_squares.h"
#include "polynomial.h"
#include "quadrature.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace planedem {

namespace detail {

  struct TangentialResult {
    double Fs = 0.0, energy = 0.0, dissipated_damping = 0.0, dissipated_slip = 0.0;
    double slip_moments[3] = {0.0, 0.0, 0.0};    // S[k] of project_quadratic
    bool gross_sliding = false;                  // every point of the region at the cap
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

  // The integrals of one evaluation's tangential part, gathered segment by segment.
  template <class F> struct ShearIntegrals {
    const ContactParams &p;
    const Quadratic &spring_trial, &dashpot_s, &dus;
    bool energy;
    Quadratic total;            // spring trial + dashpot: the force before the cap
    double centre, inv_half;    // xi = (t - centre) / half the region: the slip moments' scale
    TangentialResult out;

    ShearIntegrals(const ContactParams &p_, const IntervalSet &R, const Quadratic &spring_trial_,
                   const Quadratic &dashpot_s_, const Quadratic &dus_, bool energy_)
        : p(p_), spring_trial(spring_trial_), dashpot_s(dashpot_s_), dus(dus_), energy(energy_)
    {
      total = spring_trial + dashpot_s;
      const double half = 0.5 * (R.hi() - R.lo());
      centre = 0.5 * (R.lo() + R.hi());
      inv_half = half > 0.0 ? 1.0 / half : 0.0;
      out.gross_sliding = R.n > 0;
    }

    // one segment on which every branch is fixed: `spring` the spring's branch, `f` the force's
    void segment(double t0, double t1, const Quadratic &spring, const Quadratic &f)
    {
      // the dashpot's work: all of it in the literal mode, the part within the cap here
      const Quadratic damper = F::plastic ? f - spring : dashpot_s;
      const Quadratic dslip = (1.0 / p.ks) * (spring_trial - spring);    // point-wise slip
      const bool slips =
          F::plastic && (dslip.c[0] != 0.0 || dslip.c[1] != 0.0 || dslip.c[2] != 0.0);
      const GaussNodes g = gauss_nodes(t0, t1);
      for (int k = 0; k < 3; ++k) {
        const double t = g.t[k], w = g.w[k], sp = spring(t);
        out.Fs += w * f(t);
        if (energy) out.energy += w * sp * sp;
        if constexpr (F::damping) out.dissipated_damping += w * damper(t) * dus(t);
        if (slips) {
          const double ds = dslip(t), xi = (t - centre) * inv_half, wds = w * ds;
          out.dissipated_slip += wds * sp;
          out.slip_moments[0] += wds;
          out.slip_moments[1] += wds * xi;
          out.slip_moments[2] += wds * xi * xi;
        }
      }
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
        in.out.gross_sliding = false;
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
        in.segment(s0, s1, spring, clamp_branch(spring + in.dashpot_s, cap, 0.5 * (s0 + s1)));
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
      in.segment(s0, s1, f - in.dashpot_s, f);
    });
  }

  // A bond whose spring and force stay within the cohesion c over the whole region is stuck
  // throughout (the cap, c + mu f_n where f_n > 0, is never below c): nothing splits its
  // pieces. The general path gives the same integrals, split at the ends of {f_n >= 0}. Returns
  // whether it applied.
  template <class F> inline bool stuck_bond(ShearIntegrals<F> &in, const IntervalSet &R)
  {
    const double c = in.p.cohesion;
    if (!(c > 0.0 && R.n > 0 && within(in.spring_trial, c, R.lo(), R.hi()) &&
          within(in.total, c, R.lo(), R.hi())))
      return false;
    in.out.gross_sliding = false;
    for (int m = 0; m < R.n; ++m)
      if (wide(R.piece[m].lo, R.piece[m].hi))
        in.segment(R.piece[m].lo, R.piece[m].hi, in.spring_trial, in.total);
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
      double pts[4];
      int np = 0;
      pts[np++] = a;
      if constexpr (F::cohesion) {
        if (!compressed.empty()) {
          if (compressed.lo > a && compressed.lo < b) pts[np++] = compressed.lo;
          if (compressed.hi > a && compressed.hi < b) pts[np++] = compressed.hi;
        }
      }
      pts[np++] = b;
      for_each_segment(pts, np, [&](double t0, double t1) {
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
  inline TangentialResult tangential(const ContactParams &p, const IntervalSet &R,
                                     const Quadratic &fn, const Interval &compressed,
                                     const Quadratic &spring_trial, const Quadratic &dashpot_s,
                                     const Quadratic &dus, bool energy)
  {
    ShearIntegrals<F> in(p, R, spring_trial, dashpot_s, dus, energy);
    if constexpr (F::cohesion)
      if (stuck_bond(in, R)) return in.out;
    general_path(in, R, fn, compressed);
    return in.out;
  }

  // The same by the general path alone, where the stuck bond's would apply too: what that path
  // is checked against.
  template <class F>
  inline TangentialResult
  tangential_general(const ContactParams &p, const IntervalSet &R, const Quadratic &fn,
                     const Interval &compressed, const Quadratic &spring_trial,
                     const Quadratic &dashpot_s, const Quadratic &dus, bool energy)
  {
    ShearIntegrals<F> in(p, R, spring_trial, dashpot_s, dus, energy);
    general_path(in, R, fn, compressed);
    return in.out;
  }

  // Stage 7, the offset after this step: the one the step started from plus the least-squares
  // quadratic of the point-wise plastic slip (docs/model.md, open point 3).
  template <class F>
  inline void slip_after(const IntervalSet &R, const double before[3], const TangentialResult &tr,
                         double after[3])
  {
    for (int m = 0; m < 3; ++m) after[m] = before[m];
    if constexpr (F::plastic) {
      const double *S = tr.slip_moments;
      if (S[0] != 0.0 || S[1] != 0.0 || S[2] != 0.0) {
        double ds[3];
        project_quadratic(R, S, ds);
        for (int m = 0; m < 3; ++m) after[m] = before[m] + ds[m];
      }
    }
  }

}    // namespace detail

}    // namespace planedem
