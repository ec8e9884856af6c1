// The stable timestep of discs in contact, and the geometry it needs: the pull-off stretch that
// sizes the neighbour skin and the lever arms of the contact point.
//
// Each contact is a two-body problem of three springs between the discs' (x, y, theta): normal
// (stiffness K_n), tangential (K_s on the slip at the contact point, through the lever arms)
// and rolling (K_r on the relative turn). Its largest mass-scaled eigenvalue is bounded by the
// sum of the three channels'; the assembly's by the sum of those over each disc's contacts (a
// Gershgorin-type bound: docs/model.md, docs/stability.md for how close it is). Velocity Verlet
// is stable for a mode of frequency omega and damping ratio zeta while
// dt <= 2 / omega (sqrt(1 + zeta^2) - zeta).
#pragma once

#include "plane_contact.h"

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

// One contact as the timestep bound sees it.
struct ContactModes {
  double mi = 1.0, mj = 1.0;    // masses
  double Ii = 1.0, Ij = 1.0;    // moments of inertia
  LeverArms arm;
  double Kn = 0.0, Ks = 0.0, Kr = 0.0;    // stiffnesses: normal, tangential, rolling
  double zeta = 0.0;                      // the larger of the pair's damping ratios
  double mean_mass = 0.0;                 // m of the damping law
};

// The bound on the contact's largest mass-scaled eigenvalue (omega^2).
inline double contact_eigenvalue(const ContactModes &c)
{
  const double inv = 1.0 / c.mi + 1.0 / c.mj;
  return c.Kn * inv + c.Ks * (inv + c.arm.i * c.arm.i / c.Ii + c.arm.j * c.arm.j / c.Ij) +
         c.Kr * (1.0 / c.Ii + 1.0 / c.Ij);
}

// The damping ratio of the contact's two-body problem: the dashpot 2 zeta sqrt(m K) of the law
// (m the mean mass) on the reduced mass.
inline double contact_damping_ratio(const ContactModes &c)
{
  const double mred = c.mi * c.mj / (c.mi + c.mj);
  return c.zeta * std::sqrt(c.mean_mass / mred);
}

// The stable timestep of a disc whose contacts' eigenvalue bounds sum to `lambda`, the most
// damped of them with damping ratio `zeta`; and the shortest undamped period there.
inline double stable_timestep(double lambda, double zeta)
{
  if (!(lambda > 0.0)) return HUGE_VAL;
  return 2.0 / std::sqrt(lambda) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}
inline double shortest_period(double lambda)
{
  return lambda > 0.0 ? 2.0 * M_PI / std::sqrt(lambda) : HUGE_VAL;
}

}    // namespace planedem
