// pair_style ... moment work: a bond's resultants as the virtual work of its distributed forces
// on the paper's displacements, Q_q = int f_n du_n/dq dx + int f_s du_s/dq dx for q = delta,
// theta_i, theta_j. With the region fixed and no slip they are the derivatives of the stored
// energy, so a spinning or rocking bond keeps its energy to the integrator's order; the paper's
// moment differs from them at first order in the kept turns (bench/spin_energy.md). The shear
// force follows from the torques, T_i + T_j = (r'_i + r'_j) F_s, so angular momentum stays exact.
// At zero turns the resultants are the paper's.
#pragma once

#include "contact_result.h"
#include "contact_state.h"
#include "kinematics.h"
#include "trig.h"

namespace planedem {
namespace detail {

  // out holds the paper's F_n, F_s, M; Ms = int f_s x dx. Replaces F_n, F_s, M, T_i, T_j.
  inline void virtual_work_resultants(ContactResult &out, const Kinematics &k,
                                      const ContactState &s, const PairGeometry &g, double Ms)
  {
    const double sum = g.ri + g.rj, Fn = out.Fn, Fs = out.Fs, M = out.M;
    // u_s is the paper's at the total turns (kept + common); u_n at the kept turns
    const TurnTrig A = turn_trig(s.theta_i + s.common), B = turn_trig(s.theta_j + s.common);
    // d/d delta: r'_i and r'_j shrink as rj / sum and ri / sum of the approach
    const double Qd = Fn + Fn * (g.rj * k.ti.one_minus_cos + g.ri * k.tj.one_minus_cos) / sum +
                      Fs * (g.rj * A.sin + g.ri * B.sin) / sum;
    // d/d theta: u_n's tilt (cos theta x) and parting (r' sin theta), u_s's (1 - cos) x and
    // r' sin terms
    const double Qi = -M - k.arm_i * Fs + k.ti.one_minus_cos * M - k.arm_i * k.ti.sin * Fn +
                      A.sin * Ms + k.arm_i * A.one_minus_cos * Fs;
    const double Qj = M - k.arm_j * Fs - k.tj.one_minus_cos * M - k.arm_j * k.tj.sin * Fn -
                      B.sin * Ms + k.arm_j * B.one_minus_cos * Fs;
    out.Fn = Qd;
    out.Ti = -Qi;
    out.Tj = -Qj;
    out.Fs = (out.Ti + out.Tj) / (k.arm_i + k.arm_j);
    out.M = out.Ti - k.arm_i * out.Fs;
  }

}    // namespace detail
}    // namespace planedem
