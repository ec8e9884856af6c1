// Stage 1 of the law, kinematics: where the plane lies, the normal displacement on it and the
// tangential displacement that loads its springs, now and one step before (docs/model.md).
#pragma once

#include "contact_params.h"
#include "contact_result.h"
#include "contact_state.h"
#include "polynomial.h"
#include "trig.h"

#include <algorithm>

namespace planedem {

// the x-independent part of u_s for the given turns
inline double turn_offset(double arm_i, double arm_j, double sin_i, double sin_j)
{
  return -(arm_i * sin_i + arm_j * sin_j);
}

namespace detail {

  // Stage 1, kinematics: where the plane lies and the normal displacement on it, now and one
  // step before, from the approach and the kept turns (docs/model.md).
  struct Kinematics {
    double kappa = 0.0, rmin = 0.0;
    double arm_i = 0.0, arm_j = 0.0, arm_i0 = 0.0, arm_j0 = 0.0;    // r' now and one step before
    TurnTrig ti, tj, ti0, tj0;    // the kept turns, now and before
    Quadratic overlap,
        overlap_change;    // u_n now (with the normal offset N) and its change over the step, in t
    Interval plane;        // |x| <= r_min, in t
  };

  inline Kinematics kinematics(const PairGeometry &g, const ContactState &s)
  {
    Kinematics k;
    const double ri = g.ri, rj = g.rj, sum = ri + rj, xo = s.origin;
    k.kappa = sum / (ri * rj);
    k.rmin = std::min(ri, rj);
    const double inv = 1.0 / sum;
    k.arm_i = ri - g.delta * rj * inv;
    k.arm_j = rj - g.delta * ri * inv;
    k.arm_i0 = ri - s.delta_prev * rj * inv;
    k.arm_j0 = rj - s.delta_prev * ri * inv;
    k.ti = turn_trig(s.theta_i);
    k.tj = turn_trig(s.theta_j);
    k.ti0 = turn_trig(s.theta_i_prev);
    k.tj0 = turn_trig(s.theta_j_prev);
    // u_n(x) = delta - kappa x^2 / 2 - sin(ti) x - r'_i (1 - cos ti) + sin(tj) x
    //          - r'_j (1 - cos tj) + N, in t = x - xo; its change over the step, where the x^2
    // terms cancel
    const double n0 = g.delta - k.arm_i * k.ti.one_minus_cos - k.arm_j * k.tj.one_minus_cos,
                 n1 = k.tj.sin - k.ti.sin;
    const double d0 =
        n0 - (s.delta_prev - k.arm_i0 * k.ti0.one_minus_cos - k.arm_j0 * k.tj0.one_minus_cos);
    const double d1 = n1 - (k.tj0.sin - k.ti0.sin);
    k.overlap = Quadratic::of(n0 + (n1 - 0.5 * k.kappa * xo) * xo + s.normal[0],
                              n1 - k.kappa * xo + s.normal[1], -0.5 * k.kappa + s.normal[2]);
    k.overlap_change = linear(d0 + d1 * xo, d1);
    k.plane = {-k.rmin - xo, k.rmin - xo};
    return k;
  }

  // The tangential displacement on the plane (used by stage 6):
  // u_s(x) = (1 - cos ti) x - r'_i sin ti - (1 - cos tj) x - r'_j sin tj, at the faces' total
  // turns: the kept ones plus the common turn that re-anchoring keeps as an angle
  // (contact_state.h), so that u_s is the paper's function of (delta, theta). It loads the
  // springs as k_s (u_s - s), the offset s (slip_profile.h) holding what re-anchoring moved out
  // of the rotations plus the plastic slip.
  struct ShearDisplacement {
    Quadratic us, dus;    // u_s and its change over the step, in t
  };

  inline ShearDisplacement shear_displacement(const Kinematics &k, const ContactState &s)
  {
    TurnTrig ui = k.ti, uj = k.tj, ui0 = k.ti0, uj0 = k.tj0;
    if (s.common != 0.0) {
      // sin and 1 - cos of theta + common by the addition theorems (one sine pair for all)
      const TurnTrig c = turn_trig(s.common);
      auto turned = [&](TurnTrig &a) {
        const TurnTrig a0 = a;
        a.sin = a0.sin * (1.0 - c.one_minus_cos) + (1.0 - a0.one_minus_cos) * c.sin;
        a.one_minus_cos = a0.one_minus_cos + c.one_minus_cos - a0.one_minus_cos * c.one_minus_cos +
                          a0.sin * c.sin;
      };
      turned(ui);
      turned(uj);
      turned(ui0);
      turned(uj0);
    }
    const double xo = s.origin;
    const double s0 = turn_offset(k.arm_i, k.arm_j, ui.sin, uj.sin),
                 s1 = ui.one_minus_cos - uj.one_minus_cos;
    const double s00 = turn_offset(k.arm_i0, k.arm_j0, ui0.sin, uj0.sin),
                 s10 = ui0.one_minus_cos - uj0.one_minus_cos;
    ShearDisplacement out;
    out.dus = linear((s0 - s00) + (s1 - s10) * xo, s1 - s10);
    out.us = linear(s0 + s1 * xo, s1);
    return out;
  }

}    // namespace detail

}    // namespace planedem
