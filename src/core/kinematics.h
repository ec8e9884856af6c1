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
inline double s0_of(double rpi, double rpj, double sin_i, double sin_j)
{
  return -(rpi * sin_i + rpj * sin_j);
}

namespace detail {

  // Stage 1, kinematics: where the plane lies and the normal displacement on it, now and one
  // step before, from the approach and the kept turns (docs/model.md).
  struct Kinematics {
    double kappa = 0.0, rmin = 0.0;
    double rpi = 0.0, rpj = 0.0, rpi0 = 0.0, rpj0 = 0.0;    // r' now and one step before
    SinOmc ti, tj, ti0, tj0;                                // the kept turns, now and before
    Poly un, dun;      // u_n now (with the normal offset N) and its change over the step, in t
    Interval plane;    // |x| <= r_min, in t
  };

  inline Kinematics kinematics(const PairGeometry &g, const ContactState &s)
  {
    Kinematics k;
    const double ri = g.ri, rj = g.rj, sum = ri + rj, xo = s.origin;
    k.kappa = sum / (ri * rj);
    k.rmin = std::min(ri, rj);
    const double inv = 1.0 / sum;
    k.rpi = ri - g.delta * rj * inv;
    k.rpj = rj - g.delta * ri * inv;
    k.rpi0 = ri - s.delta_prev * rj * inv;
    k.rpj0 = rj - s.delta_prev * ri * inv;
    k.ti = sin_omc(s.theta_i);
    k.tj = sin_omc(s.theta_j);
    k.ti0 = sin_omc(s.theta_i_prev);
    k.tj0 = sin_omc(s.theta_j_prev);
    // u_n(x) = delta - kappa x^2 / 2 - sin(ti) x - r'_i (1 - cos ti) + sin(tj) x
    //          - r'_j (1 - cos tj) + N, in t = x - xo; its change over the step, where the x^2
    // terms cancel
    const double n0 = g.delta - k.rpi * k.ti.omc - k.rpj * k.tj.omc, n1 = k.tj.sin - k.ti.sin;
    const double d0 = n0 - (s.delta_prev - k.rpi0 * k.ti0.omc - k.rpj0 * k.tj0.omc);
    const double d1 = n1 - (k.tj0.sin - k.ti0.sin);
    k.un = Poly::quadratic(n0 + (n1 - 0.5 * k.kappa * xo) * xo + s.normal[0],
                           n1 - k.kappa * xo + s.normal[1], -0.5 * k.kappa + s.normal[2]);
    k.dun = linear(d0 + d1 * xo, d1);
    k.plane = {-k.rmin - xo, k.rmin - xo};
    return k;
  }

  // The tangential displacement on the plane and the spring it loads (used by stage 6):
  // u_s(x) = (1 - cos ti) x - r'_i sin ti - (1 - cos tj) x - r'_j sin tj, at the faces' total
  // turns: the kept ones plus the common turn that re-anchoring keeps as an angle
  // (contact_state.h), so that u_s is the paper's function of (delta, theta). The spring trial
  // is k_s (u_s - s), the offset s holding what re-anchoring moved out of the rotations plus the
  // plastic slip.
  struct ShearDisplacement {
    Poly spring_trial, dus;    // k_s (u_s - s) and the change of u_s over the step, in t
  };

  inline ShearDisplacement shear_displacement(const ContactParams &p, const Kinematics &k,
                                              const ContactState &s)
  {
    SinOmc ui = k.ti, uj = k.tj, ui0 = k.ti0, uj0 = k.tj0;
    if (s.common != 0.0) {
      // sin and 1 - cos of theta + common by the addition theorems (one sine pair for all)
      const SinOmc c = sin_omc(s.common);
      auto turned = [&](SinOmc &a) {
        const SinOmc a0 = a;
        a.sin = a0.sin * (1.0 - c.omc) + (1.0 - a0.omc) * c.sin;
        a.omc = a0.omc + c.omc - a0.omc * c.omc + a0.sin * c.sin;
      };
      turned(ui);
      turned(uj);
      turned(ui0);
      turned(uj0);
    }
    const double xo = s.origin;
    const double s0 = s0_of(k.rpi, k.rpj, ui.sin, uj.sin), s1 = ui.omc - uj.omc;
    const double s00 = s0_of(k.rpi0, k.rpj0, ui0.sin, uj0.sin), s10 = ui0.omc - uj0.omc;
    ShearDisplacement out;
    out.dus = linear((s0 - s00) + (s1 - s10) * xo, s1 - s10);
    out.spring_trial = p.ks * (linear(s0 + s1 * xo, s1) -
                               Poly::quadratic(s.slip_prev[0], s.slip_prev[1], s.slip_prev[2]));
    return out;
  }

}    // namespace detail

}    // namespace planedem
