// Stage 3 of the law, the normal force profile f_n = k_n u_n + eta_n du_n / dt: whether a
// dormant region may re-form, and the dashpots of the damping width.
#pragma once

#include "contact_params.h"
#include "contact_result.h"
#include "contact_state.h"
#include "damping_width.h"
#include "kinematics.h"
#include "polynomial.h"

namespace planedem {

namespace detail {

  // Stage 3, the normal force profile: whether the region may re-form, the damping width b*
  // and the dashpots it gives, f_n = k_n u_n + eta_n du_n / dt.
  struct NormalLaw {
    bool regrow = true;
    double bstar = 0.0, eta_n_dt = 0.0, eta_s_dt = 0.0;    // eta / dt, and the b* it comes from
    bool have_compressed = false;
    Interval compressed;    // {f_n >= 0}, where the damping width found it on the way
    Quadratic dashpot_n, fn;
  };

  template <class F>
  inline NormalLaw normal_law(const ContactParams &p, const PairGeometry &g, const Kinematics &k,
                              const ContactState &s)
  {
    NormalLaw n;
    // An overlapping pair whose region emptied (width_prev == 0, not first touch) re-forms its
    // region only while the elements approach: while they separate, the dashpot tension that
    // emptied it would empty it again, and the lagged damping law would make the region flicker
    // on and off from step to step (docs/model.md, open point 8).
    const bool dormant = s.width_prev == 0.0 && s.region.empty();
    n.regrow = !dormant || k.overlap_change(-s.origin) > 0.0;
    if constexpr (F::damping) {
      const DampingWidth dw = damping_width<F>(p, g, k, s.width_prev, n.regrow);
      n.bstar = dw.bstar;
      n.have_compressed = dw.have_compressed;
      n.compressed = dw.compressed;
      if (n.bstar > 0.0 && g.dt > 0.0) {
        n.eta_n_dt = eta_over_dt(p.zeta_n, p.kn, n.bstar, g);
        n.eta_s_dt = eta_over_dt(p.zeta_s, p.ks, n.bstar, g);
      }
    }
    n.dashpot_n = n.eta_n_dt * k.overlap_change;
    n.fn = p.kn * k.overlap + n.dashpot_n;
    return n;
  }

}    // namespace detail

}    // namespace planedem
