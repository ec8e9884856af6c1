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
  // the step before. Found by a scan over a geometric grid, then bisection in log b. Returns 0
  // where even the stiffest dashpot compresses nothing (no consistent width).
  template <class WidthFor>
  inline double consistent_width(WidthFor &&width_for, double lagged, double rmin)
  {
    double lo = std::max(lagged, 1e-12 * rmin);
    const double top = 2.0 * rmin;
    if (!(width_for(lo) - lo > 0.0)) return 0.0;
    double hi = lo;
    do {    // width_for <= top, so the scan ends at top at the latest
      lo = hi;
      hi = std::min(top, hi * 3.1622776601683795);
    } while (hi < top && width_for(hi) - hi > 0.0);
    for (int it = 0; it < 50 && hi > lo * (1.0 + 1e-12); ++it) {
      const double mid = std::sqrt(lo * hi);
      (width_for(mid) - mid > 0.0 ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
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
          const double b = consistent_width(width_for, std::max(bstar, 0.0), k.rmin);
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
