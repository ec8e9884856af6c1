// The plane contact law of planedem (docs/model.md): distributed normal and tangential
// spring-dashpots on a contact segment between two discs, the contact-region rule
// (I u III) n II with a tensile limit, the point-wise friction/cohesion cap, and closed-form
// resultants. LAMMPS-free: plain structs in, plain structs out, no allocation.
//
// Frame: element i's. n from i to j, t = n turned +90 degrees, x along t.
// Force on i: -Fn n + Fs t (on j the opposite). Torques (counter-clockwise positive):
// Ti = M + r'_i Fs, Tj = -M + r'_j Fs.
//
// The stages, in the model's order, each in its own header:
//   1 kinematics.h         where the plane lies; u_n, and u_s with the spring it loads
//   2 damping_width.h      the width b* the dashpots are taken from
//   3 normal_profile.h     f_n = k_n u_n + eta_n du_n / dt, and whether a region re-forms
//   4 region_rule.h        the region (I u III) n II, and the energy its change releases
//   5 normal_resultants.h  F_n, M, int x^2, energy, dashpot work
//   6 tangential_cap.h     the point-wise cap on f_s, its integrals, and (7) the slip offset
//                          (slip_profile.h: its pieces, and how a step's are built)
//     virtual_work.h       (moment work) a bond's resultants as the derivatives of its energy
//   8 work.h               the work of the elements on the contact over the step
//   9 reanchor.h           the reference the next step starts from (applied by advance())
// contact_step.h runs one contact's whole step around evaluate() (history in, history out).
#pragma once

#include "contact_params.h"
#include "contact_result.h"
#include "contact_state.h"
#include "damping_width.h"
#include "history_layout.h"
#include "interval_set.h"
#include "kinematics.h"
#include "normal_profile.h"
#include "normal_resultants.h"
#include "polynomial.h"
#include "reanchor.h"
#include "region_rule.h"
#include "tangential_cap.h"
#include "virtual_work.h"
#include "work.h"

#include <algorithm>

namespace planedem {

// One evaluation of the law. `s` holds the step before (see advance()) on entry and the
// current step on return: region, slip and delta. Calling it again with the same inputs and
// the returned state gives the same result (the region rule is idempotent).
//
// Everything on the plane is computed in the local coordinate t = x - s.origin (the region and
// the offsets are stored in it). The stages run in the model's order: kinematics, damping
// width, region rule, normal resultants, tangential cap and slip, work, re-anchoring.
template <class F>
ContactResult evaluate(const ContactParams &p, const PairGeometry &g, ContactState &s)
{
  ContactResult out;
  s.delta = g.delta;
  const detail::Kinematics k = detail::kinematics(g, s);
  if (g.delta > k.rmin) out.flags |= beyond_validity;
  if (!(k.arm_i > 0.0 && k.arm_j > 0.0)) {
    out.flags |= too_deep;
    out.alive = true;
    return out;
  }
  const detail::NormalLaw n = detail::normal_law<F>(p, g, k, s);
  out.damping_width = n.eta_n_dt > 0.0 || n.eta_s_dt > 0.0 ? n.bstar : 0.0;

  const detail::Region region = detail::region_rule<F>(p, k, n, s.region);
  const IntervalSet &R = region.R;
  const bool had_region = !s.region.empty();
  s.region = R;
  out.flags |= region.flags;
  out.released = region.released;

  const detail::NormalResultants nr = detail::normal_resultants<F>(
      R, region.compressed, n.fn, k.overlap, n.dashpot_n, k.overlap_change, s.origin, g.energy);
  out.Fn = nr.Fn;
  out.width = nr.width;
  out.M = nr.Mt + s.origin * nr.Fn;    // M = int f_n x dx = int f_n t dt + xo F_n
  out.tension_width = std::max(0.0, nr.width - nr.compressed);
  out.energy = 0.5 * p.kn * nr.energy;
  out.dissipated_damping = nr.dissipated;
  out.stiff_n = p.kn * nr.width;
  out.stiff_r = p.kn * nr.second_moment;

  bool gross_sliding = false;
  double Ms = 0.0;    // int f_s x dx
  if constexpr (F::tangential) {
    if (p.ks > 0.0) {
      const detail::ShearDisplacement us = detail::shear_displacement(k, s);
      // moment work takes int f_s x dx as well: its own path, only where it applies
      const auto shear = [&](auto features) {
        return detail::tangential<decltype(features)>(p, R, n.fn, region.compressed, us.us,
                                                      n.eta_s_dt * us.dus, us.dus, s.slip_prev,
                                                      g.energy, s.slip);
      };
      const detail::TangentialResult tr =
          F::cohesion && p.moment_work && can_bond(p) ? shear(WithMoments<F>()) : shear(F());
      out.Fs = tr.Fs;
      Ms = tr.Mt + s.origin * tr.Fs;
      out.energy += tr.energy / (2.0 * p.ks);
      out.dissipated_damping += tr.dissipated_damping;
      out.dissipated_slip = tr.dissipated_slip;
      out.stiff_s = p.ks * nr.width;
      gross_sliding = tr.gross_sliding;
    }
  }

  out.Ti = out.M + k.arm_i * out.Fs;
  out.Tj = -out.M + k.arm_j * out.Fs;
  if (F::cohesion && p.moment_work && can_bond(p))
    detail::virtual_work_resultants(out, k, s, g, Ms);
  out.work = detail::work_of(out, k, s);
  s.Fn_last = out.Fn;
  s.Fs_last = out.Fs;
  s.M_last = out.M;
  out.alive = !R.empty() || g.delta > 0.0;
  out.broken = had_region && R.empty() && F::cohesion && p.tension > 0.0;
  if constexpr (F::tangential) s.gross_sliding = gross_sliding;
  return out;
}

}    // namespace planedem
