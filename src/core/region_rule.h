// Stage 4 of the law, the contact region (I u III) n II with the tensile limit, and the normal
// spring energy that a change of region releases.
#pragma once

#include "contact_params.h"
#include "contact_result.h"
#include "interval_set.h"
#include "kinematics.h"
#include "normal_profile.h"
#include "polynomial.h"
#include "quadrature.h"

namespace planedem {

namespace detail {

  // Normal spring energy that the parts of the region dropped in this step take away, minus
  // what the parts added bring without work: k_n u0 u / 2 for both, u0 and u the strains one
  // step before and now. (A dropped part held k_n u0^2 / 2 and took the trapezoid's
  // k_n u0 (u - u0) / 2 of work during the step; an added part holds k_n u^2 / 2 and took
  // k_n u (u - u0) / 2.) The strain of either end alone would make the balance of a tearing
  // bond converge only as dt.
  inline double released_energy(double kn, const Kinematics &k, const IntervalSet &before,
                                const IntervalSet &now)
  {
    const Quadratic overlap_before = k.overlap - k.overlap_change;
    double released = 0.0;
    auto spring = [&](double t) { return overlap_before(t) * k.overlap(t); };
    if (before.n == 1 && now.n == 1) {
      // dropped minus added = int over before - int over now = int_a0^a + int_b^b0, oriented:
      // two slivers at the ends, without asking which end grew (a single-piece region: every
      // contact without cohesion)
      const Interval &b0 = before.piece[0], &b1 = now.piece[0];
      return 0.5 * kn * (gauss3(b0.lo, b1.lo, spring) + gauss3(b1.hi, b0.hi, spring));
    }
    for (int m = 0; m < before.n; ++m)
      now.for_each_outside(before.piece[m],
                           [&](double a, double b) { released += gauss3(a, b, spring); });
    for (int m = 0; m < now.n; ++m)
      before.for_each_outside(now.piece[m],
                              [&](double a, double b) { released -= gauss3(a, b, spring); });
    return 0.5 * kn * released;
  }

  // Stage 4, the contact region (I u III) n II = I u (III n II), since I lies inside II: I the
  // compressed part {f_n >= 0}, II the part within the tensile limit {f_n >= -T}, III the region
  // one step before. Clipped to the plane |x| <= r_min; with the normal spring energy that the
  // change of region releases.
  struct Region {
    IntervalSet R;
    Interval compressed;    // I
    int flags = 0;          // too_wide, region_overflow
    double released = 0.0;
  };

  template <class F>
  inline Region region_rule(const ContactParams &p, const Kinematics &k, const NormalLaw &n,
                            const IntervalSet &before)
  {
    Region out;
    out.compressed =
        !n.regrow ? Interval{} : (n.have_compressed ? n.compressed : superlevel(n.fn, 0.0));
    IntervalSet &R = out.R;
    bool overflowed = false;
    if constexpr (F::cohesion) {
      R = before;
      R.intersect_with(superlevel(n.fn, -p.tension));
      overflowed = R.unite_with(out.compressed);
    } else if (!out.compressed.empty()) {    // R = I
      R.n = 1;
      R.piece[0] = out.compressed;
    }
    if (R.lo() < k.plane.lo || R.hi() > k.plane.hi) {
      out.flags |= too_wide;
      R.intersect_with(k.plane);
    }
    if (overflowed) out.flags |= region_overflow;
    out.released = released_energy(p.kn, k, before, R);
    return out;
  }

}    // namespace detail

}    // namespace planedem
