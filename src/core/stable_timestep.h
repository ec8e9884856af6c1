// The stable timestep of discs in contact, and the geometry it needs: the pull-off stretch that
// sizes the neighbour skin and the lever arms of the contact point.
//
// Each contact is three springs and three dashpots between the discs' (x, y, theta); the
// assembly's stable timestep follows from Gershgorin's bound on the rows of its mass-scaled
// stiffness and dashpot matrices, with every contact stiffened to the overlap its present
// relative speed can carry it to (docs/model.md; docs/stability.md for how close it is).
#pragma once

#include "contact_params.h"
#include "contact_result.h"
#include "damping_width.h"

#include <algorithm>
#include <cmath>

namespace planedem {

// The distances from the two centres to the contact point, on the line of centres: the plane
// sits where the two overlapping circles' chord is, shared in proportion to the radii.
struct LeverArms {
  double i = 0.0, j = 0.0;
};
inline LeverArms lever_arms(double ri, double rj, double delta)
{
  const double radsum = ri + rj;
  return {ri - delta * rj / radsum, rj - delta * ri / radsum};
}

// How far beyond touching a bond of these coefficients holds when it is pulled straight (no
// turn): T / kn, kn from the radii in the modulus form. The neighbour list must reach that far.
inline double pull_off_stretch(const ContactParams &p, double ri, double rj)
{
  const ContactParams q = at_radii(p, ri, rj);
  return q.kn > 0.0 ? q.tension / q.kn : 0.0;
}

// One contact as the timestep bound sees it: three springs and three dashpots between the
// discs' (x, y, theta). Normal: on n . (x_j - x_i); tangential: on the slip at the contact point,
// t . (x_j - x_i) - (arm_i theta_i + arm_j theta_j), t = (-n_y, n_x); rolling: on theta_j -
// theta_i.
struct ContactModes {
  double nx = 1.0, ny = 0.0;    // unit normal from i to j
  double mi = 1.0, mj = 1.0;    // masses
  double Ii = 1.0, Ij = 1.0;    // moments of inertia
  LeverArms arm;
  double Kn = 0.0, Ks = 0.0, Kr = 0.0;    // stiffnesses: normal, tangential, rolling
  double Cn = 0.0, Cs = 0.0, Cr = 0.0;    // dashpots of the same three channels
};

// The peak excursion of a damped oscillator (damping ratio zeta) set off from rest at its
// equilibrium, over that of the undamped one: exp(-zeta arccos(zeta) / sqrt(1 - zeta^2)), e^-1 at
// critical damping, with arccosh beyond it.
inline double damped_overshoot(double zeta)
{
  if (!(zeta > 0.0)) return 1.0;
  const double s = 1.0 - zeta * zeta;
  if (std::fabs(s) < 1e-8) return std::exp(-zeta * (1.0 + s / 6.0));
  const double angle = s > 0.0 ? std::acos(zeta) / std::sqrt(s) : std::acosh(zeta) / std::sqrt(-s);
  return std::exp(-zeta * angle);
}

// What the contacts stiffen to. A contact pressed further widens its region to at least the
// chord where the parabolic gap closes, 2 sqrt(2 delta / kappa). Its relative normal speed vn
// carries it, if it ran into this contact alone, to at most delta + |vn| / omega (omega^2 = K_n
// over the reduced mass: the force grows at least as fast as now), and to at most delta + u_c,
// u_c the reach of a bare chord from touching at that speed ((8/15) kn sqrt(2 / kappa) u_c^(5/2)
// = m_red vn^2 / 2), whichever is less, both shortened by the contact's own dashpot as a damped
// oscillator's peak is. The stiffnesses are those of the region widened to that chord (no wider
// than the smaller diameter, where the region is clipped), the dashpots follow as 2 zeta
// sqrt(m kn b) does: the bound then holds for the vibration the discs carry now, not only for the
// contacts at rest (docs/stability.md).
inline void stiffen_to_reach(ContactModes &c, double kn, double kappa, double delta, double vn,
                             double rmin)
{
  if (!(kn > 0.0) || !(c.Kn > 0.0) || !(kappa > 0.0)) return;
  const double width = c.Kn / kn, mred = c.mi * c.mj / (c.mi + c.mj);
  const double speed = std::fabs(vn);
  const double linear = speed * std::sqrt(mred / c.Kn);
  const double chord =
      std::pow(15.0 / 16.0 * mred * speed * speed / (kn * std::sqrt(2.0 / kappa)), 0.4);
  const double zeta = c.Cn / (2.0 * std::sqrt(c.Kn * mred));
  const double reach = std::max(delta, 0.0) + damped_overshoot(zeta) * std::min(linear, chord);
  const double reach_width = std::min(2.0 * std::sqrt(2.0 * reach / kappa), 2.0 * rmin);
  if (!(reach_width > width)) return;
  const double f = reach_width / width, soften = 1.0 / std::sqrt(f);
  const double eta_n = c.Cn / width * soften, eta_s = c.Cs / width * soften;
  const double second_moment = std::max(c.Kr / kn, reach_width * reach_width * reach_width / 12.0);
  c.Kn *= f;
  c.Ks *= f;
  c.Kr = kn * second_moment;
  c.Cn = eta_n * reach_width;
  c.Cs = eta_s * reach_width;
  c.Cr = eta_n * second_moment;
}

// A disc's moment of inertia about its centre, per unit thickness.
inline double disc_inertia(double m, double r)
{
  return 0.5 * m * r * r;
}

// The modes of a contact of discs i and j (masses m, radii r, approach delta, unit normal n from
// i to j) from the law's last evaluation `res` with the coefficients `p` it ran with: the
// region's springs, and the law's dashpots over it: eta b for the normal and tangential channels,
// eta_n int x^2 for the rolling one (b* the width they are taken from).
inline ContactModes contact_modes(const ContactParams &p, const ContactResult &res, double mi,
                                  double mj, double ri, double rj, double delta, double nx,
                                  double ny)
{
  ContactModes modes;
  modes.nx = nx;
  modes.ny = ny;
  modes.mi = mi;
  modes.mj = mj;
  modes.Ii = disc_inertia(mi, ri);
  modes.Ij = disc_inertia(mj, rj);
  modes.arm = lever_arms(ri, rj, delta);
  modes.Kn = res.stiff_n;
  modes.Ks = res.stiff_s;
  modes.Kr = res.stiff_r;
  if (res.damping_width > 0.0) {
    const double b = res.damping_width, mean_mass = 0.5 * (mi + mj);
    const double eta_n = dashpot_per_length(p.zeta_n, p.kn, b, mean_mass);
    modes.Cn = eta_n * res.width;
    modes.Cr = p.kn > 0.0 ? eta_n * res.stiff_r / p.kn : 0.0;
    if (res.stiff_s > 0.0) modes.Cs = dashpot_per_length(p.zeta_s, p.ks, b, mean_mass) * res.width;
  }
  return modes;
}

// Per disc, what Gershgorin's bound on the rows of the mass-scaled stiffness and dashpot
// matrices needs, for each of the two: the disc's diagonal block (xx, xy, xt, yy, yt, tt),
// summed over its contacts with their signs (opposite contacts cancel there as they do in the
// matrix), and the absolute row sums of its off-diagonal blocks (x, y, t).
constexpr int rows_size = 9;
constexpr int disc_rows_size = 2 * rows_size;

namespace detail {
  // the mass-scaled gradients of the three channels with respect to one disc's (x, y, theta)
  struct Gradients {
    double n[3], t[3], r[3];
  };
  inline Gradients gradients(const ContactModes &c, bool side_j)
  {
    const double s = side_j ? 1.0 : -1.0;
    const double rm = 1.0 / std::sqrt(side_j ? c.mj : c.mi);
    const double ri = 1.0 / std::sqrt(side_j ? c.Ij : c.Ii);
    const double arm = side_j ? c.arm.j : c.arm.i;
    const double tx = -c.ny, ty = c.nx;
    return {{s * c.nx * rm, s * c.ny * rm, 0.0},
            {s * tx * rm, s * ty * rm, -arm * ri},
            {0.0, 0.0, s * ri}};
  }
  // one matrix's rows (channel coefficients kn, ks, kr), for disc i and, where given, disc j
  inline void add_rows(double kn, double ks, double kr, const Gradients &gi, const Gradients &gj,
                       double *rows_i, double *rows_j)
  {
    static constexpr int row[6] = {0, 0, 0, 1, 1, 2}, col[6] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k) {
      const int a = row[k], b = col[k];
      rows_i[k] += kn * gi.n[a] * gi.n[b] + ks * gi.t[a] * gi.t[b] + kr * gi.r[a] * gi.r[b];
      if (rows_j)
        rows_j[k] += kn * gj.n[a] * gj.n[b] + ks * gj.t[a] * gj.t[b] + kr * gj.r[a] * gj.r[b];
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double off =
            std::fabs(kn * gi.n[a] * gj.n[b] + ks * gi.t[a] * gj.t[b] + kr * gi.r[a] * gj.r[b]);
        rows_i[6 + a] += off;
        if (rows_j) rows_j[6 + b] += off;
      }
  }
  inline double row_bound(const double *rows)
  {
    const double xx = rows[0], xy = rows[1], xt = rows[2], yy = rows[3], yt = rows[4], tt = rows[5];
    const double rx = std::fabs(xx) + std::fabs(xy) + std::fabs(xt) + rows[6];
    const double ry = std::fabs(xy) + std::fabs(yy) + std::fabs(yt) + rows[7];
    const double rt = std::fabs(xt) + std::fabs(yt) + std::fabs(tt) + rows[8];
    return std::max(rx, std::max(ry, rt));
  }
}    // namespace detail

// Adds contact c to the rows of disc i and, where given (a disc this process owns, or newton
// on), of disc j. Each array holds disc_rows_size values: the stiffness's, then the dashpots'.
inline void add_contact(const ContactModes &c, double *rows_i, double *rows_j)
{
  const detail::Gradients gi = detail::gradients(c, false), gj = detail::gradients(c, true);
  detail::add_rows(c.Kn, c.Ks, c.Kr, gi, gj, rows_i, rows_j);
  if (c.Cn > 0.0 || c.Cs > 0.0 || c.Cr > 0.0)
    detail::add_rows(c.Cn, c.Cs, c.Cr, gi, gj, rows_i + rows_size,
                     rows_j ? rows_j + rows_size : nullptr);
}

// Gershgorin's bounds that a disc's rows give on the largest eigenvalues of the mass-scaled
// stiffness (omega^2) and dashpot (gamma) matrices.
inline double stiffness_bound(const double *rows)
{
  return detail::row_bound(rows);
}
inline double damping_bound(const double *rows)
{
  return detail::row_bound(rows + rows_size);
}

// Velocity Verlet with the dashpots read from the half-step velocity is stable while dt^2 K +
// 2 dt C <= 4 (mass-scaled, as matrices; for one mode of frequency omega and damping gamma =
// 2 zeta omega: dt <= 2 / omega (sqrt(1 + zeta^2) - zeta)). With Gershgorin's bound on the rows
// of dt^2 K + 2 dt C, every disc's rows must satisfy it: the stable timestep of a disc whose rows
// bound K by lambda and C by gamma, and the shortest undamped period there.
inline double stable_timestep(double lambda, double gamma)
{
  if (!(lambda > 0.0)) return gamma > 0.0 ? 2.0 / gamma : HUGE_VAL;
  return 2.0 / (0.5 * gamma + std::sqrt(0.25 * gamma * gamma + lambda));
}
inline double shortest_period(double lambda)
{
  return lambda > 0.0 ? 2.0 * M_PI / std::sqrt(lambda) : HUGE_VAL;
}

}    // namespace planedem
