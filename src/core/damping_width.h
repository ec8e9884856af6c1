// Stage 2 of the law, the damping width b*: the width of the region the dashpots of this step are
// taken from (docs/model.md, open point 1), and the dashpot per unit length it gives.
#pragma once

#include "contact_params.h"
#include "contact_result.h"
#include "interval_set.h"
#include "kinematics.h"
#include "polynomial.h"

#include <algorithm>
#include <cmath>

namespace planedem {

// The law's dashpot per unit length, eta = zeta 2 sqrt(m k / b), for the damping ratio zeta, the
// stiffness k per unit length, the width b it is taken from and the mean mass m of the pair.
inline double dashpot_per_length(double zeta, double kk, double b, double mean_mass)
{
  return zeta * 2.0 * std::sqrt(mean_mass * kk / b);
}

namespace detail {

  // The width b* the damping of this step is taken from. The paper's rule is the region's
  // width one step before (lagged). Without one (first touch, an emptied region), or where the
  // lagged width is far below the region it would produce, b* is the width consistent with its
  // own damping: a root of excess(b) = width{f_n(b) >= 0} - b (docs/model.md, open point 1).
  // excess is positive for small b (a stiff dashpot) and <= 0 at the largest width the plane
  // allows (2 r_min), but not always monotone (a turning sliver can give three roots): the
  // root taken is the first one above the lagged width, the width the region grows into from
  // the step before. Found by a scan over a geometric grid that also visits the `critical`
  // widths (ascending: where the width can have a local minimum, so that no dip of the excess
  // below zero lies between two samples), then bisection in log b. Returns 0 where even the
  // stiffest dashpot compresses nothing (no consistent width).
  template <class WidthFor>
  inline double consistent_width(WidthFor &&width_for, double lagged, double rmin,
                                 const double *critical = nullptr, int ncritical = 0)
  {
    double lo = std::max(lagged, 1e-12 * rmin);
    const double top = 2.0 * rmin;
    if (!(width_for(lo) - lo > 0.0)) return 0.0;
    double hi = lo;
    int c = 0;
    do {    // width_for <= top, so the scan ends at top at the latest
      lo = hi;
      hi = std::min(top, hi * 3.1622776601683795);
      while (c < ncritical && !(critical[c] > lo)) ++c;
      if (c < ncritical && critical[c] < hi) hi = critical[c];
    } while (hi < top && width_for(hi) - hi > 0.0);
    for (int it = 0; it < 50 && hi > lo * (1.0 + 1e-12); ++it) {
      const double mid = std::sqrt(lo * hi);
      (width_for(mid) - mid > 0.0 ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
  }

  // The widths b where width{kn u + e(b) v >= 0} on the plane can have a local minimum, with
  // e(b) = e1 / sqrt(b) the dashpot over dt (u the overlap, v its change over the step, linear):
  // in e, the roots of the quadratic are A(e) + B(e) t + C t^2 = 0 with A, B linear in e, and
  // the width on the plane is monotone in e between the vertex of the discriminant
  // B^2 - 4 A C (the unclipped width's minimum) and the e where a root crosses an end of the
  // plane (A + B P + C P^2 = 0, linear in e). Returns how many (at most 3), ascending.
  inline int critical_widths(const Quadratic &u, const Quadratic &v, double kn, double e1,
                             const Interval &plane, double out[3])
  {
    const double A0 = kn * u.c[0], A1 = v.c[0], B0 = kn * u.c[1], B1 = v.c[1], C = kn * u.c[2];
    double e[3];
    int n = 0;
    if (B1 != 0.0) e[n++] = (2.0 * C * A1 - B1 * B0) / (B1 * B1);
    for (double P : {plane.lo, plane.hi}) {
      const double slope = A1 + B1 * P;
      if (slope != 0.0) e[n++] = -(A0 + (B0 + C * P) * P) / slope;
    }
    int m = 0;
    for (int k = 0; k < n; ++k)
      if (e[k] > 0.0 && std::isfinite(e[k])) out[m++] = (e1 / e[k]) * (e1 / e[k]);
    for (int q = 1; q < m; ++q)    // ascending
      for (int r = q; r > 0 && out[r] < out[r - 1]; --r) std::swap(out[r], out[r - 1]);
    return m;
  }

  // Stage 2, the damping width b* (see consistent_width; docs/model.md, open point 1). Where
  // the lagged width stands, the region {f_n >= 0} its damping produces is found on the way
  // and handed on (`compressed`), so that the region rule need not find it again.
  struct DampingWidth {
    double bstar = 0.0;
    bool have_compressed = false;
    Interval compressed;    // {f_n >= 0} with the dashpot of bstar, where have_compressed
  };

  // eta / dt of a damping ratio zeta and stiffness kk for the width b
  inline double eta_over_dt(double zeta, double kk, double b, const PairGeometry &g)
  {
    return dashpot_per_length(zeta, kk, b, g.mean_mass) / g.dt;
  }

  template <class F>
  inline DampingWidth damping_width(const ContactParams &p, const PairGeometry &g,
                                    const Kinematics &k, double lagged, bool regrow)
  {
    DampingWidth out;
    double elastic = -1.0;    // width of {u_n >= 0}, found once when first needed
    auto elastic_width = [&]() {
      if (elastic < 0.0) elastic = intersect(superlevel(k.overlap, 0.0), k.plane).width();
      return elastic;
    };
    double bstar = lagged;
    if constexpr (F::damping) {
      if (p.zeta_n > 0.0 && g.dt > 0.0 && regrow) {
        auto compressed_for = [&](double b) {    // {f_n >= 0}, eta from b
          return superlevel(p.kn * k.overlap + eta_over_dt(p.zeta_n, p.kn, b, g) * k.overlap_change,
                            0.0);
        };
        auto width_for = [&](double b) {    // its width on the plane
          return intersect(compressed_for(b), k.plane).width();
        };
        // The lagged width stands unless it is far below the region it produces: more than ten
        // times (a torn sliver pushed back into compression, whose dashpot eta ~ b*^-1/2 would
        // be far stiffer than a fresh contact's), or more than twice where no point of the face
        // is elastically compressed (a sliver turning across an open gap).
        bool lagged_ok = bstar > 0.0;
        if (lagged_ok) {
          const Interval I = compressed_for(bstar);
          const double produced = intersect(I, k.plane).width();
          lagged_ok =
              !(produced > 10.0 * bstar || (produced > 2.0 * bstar && !(elastic_width() > 0.0)));
          out.have_compressed = lagged_ok;
          out.compressed = I;
        }
        if (!lagged_ok) {
          double critical[3];
          const int nc = critical_widths(k.overlap, k.overlap_change, p.kn,
                                         eta_over_dt(p.zeta_n, p.kn, 1.0, g), k.plane, critical);
          const double b = consistent_width(width_for, std::max(bstar, 0.0), k.rmin, critical, nc);
          bstar = b > 0.0 ? std::max(b, bstar) : elastic_width();
        }
      }
    }
    if (!(bstar > 0.0)) bstar = elastic_width();
    out.bstar = bstar;
    return out;
  }

}    // namespace detail

}    // namespace planedem
