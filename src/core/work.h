// The work the two elements did on the contact over one step: what the energy balance of a run
// is made of (ContactResult::work).
#pragma once

#include "contact_result.h"
#include "contact_state.h"
#include "kinematics.h"

namespace planedem {

namespace detail {

  // The work the two elements did on the contact over the step (ContactResult::work): the
  // trapezoid of the resultants at both ends of the step (the state holds those of the last
  // evaluation) over the step's increments of delta and of the turns.
  inline double work_of(const ContactResult &now, const Kinematics &k, const ContactState &s)
  {
    const double dd = s.delta - s.delta_prev, dti = s.theta_i - s.theta_i_prev,
                 dtj = s.theta_j - s.theta_j_prev;
    return 0.5 * ((now.Fn + s.Fn_last) * dd - (now.M + s.M_last) * (dti - dtj) -
                  (now.Fs * k.arm_i + s.Fs_last * k.arm_i0) * dti -
                  (now.Fs * k.arm_j + s.Fs_last * k.arm_j0) * dtj);
  }

}    // namespace detail

}    // namespace planedem
