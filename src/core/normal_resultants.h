// Stage 5 of the law, the normal resultants over the region: F_n, the moment, int x^2, the
// stored energy and the dashpots' work.
#pragma once

#include "interval_set.h"
#include "polynomial.h"
#include "quadrature.h"

namespace planedem {

namespace detail {

  // Stage 5, normal resultants over the region: F_n, the moment about t = 0, int x^2, energy
  // and dashpot work.
  struct NormalResultants {
    double Fn = 0.0, Mt = 0.0, width = 0.0, second_moment = 0.0, compressed = 0.0;
    double energy = 0.0, dissipated = 0.0;
  };

  template <class F>
  inline NormalResultants normal_resultants(const IntervalSet &R, const Interval &region_I,
                                            const Quadratic &fn, const Quadratic &overlap,
                                            const Quadratic &dashpot_n,
                                            const Quadratic &overlap_change, double xo, bool energy)
  {
    NormalResultants r;
    for (int m = 0; m < R.n; ++m) {
      const double a = R.piece[m].lo, b = R.piece[m].hi;
      const GaussNodes q = gauss_nodes(a, b);
      for (int k = 0; k < 3; ++k) {
        const double t = q.t[k], w = q.w[k], f = fn(t);
        r.Fn += w * f;
        r.Mt += w * f * t;
        if (energy) {
          const double u = overlap(t);
          r.energy += w * u * u;
        }
        if constexpr (F::damping) r.dissipated += w * dashpot_n(t) * overlap_change(t);
      }
      r.width += b - a;
      const double xa = a + xo, xb = b + xo;
      r.second_moment += (xb * xb * xb - xa * xa * xa) / 3.0;
      r.compressed += intersect(R.piece[m], region_I).width();
    }
    return r;
  }

}    // namespace detail

}    // namespace planedem
