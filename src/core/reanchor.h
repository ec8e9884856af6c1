// Stage 9 of the law, re-anchoring (docs/model.md): the next step starts from a new reference that
// keeps the displacements of the contact's material points. What is kept is decided from the
// state the last evaluation left (the region, the turns, whether it slid); the offsets that keep
// the displacements follow from that by algebra; advance() applies them with the step's
// increments.
//
// The rotation terms describe the faces turning with the elements; kept over large turns they
// part the faces by r'(1 - cos theta) while the circles still overlap, and measure the moment
// with the material's old position on the plane.
// - Every contact with a region drops each step the common turn that only slides its faces
//   past each other: theta - c with c such that the kept turns carry no tangential
//   displacement (r'_i theta_i + r'_j theta_j = 0). c is added to `common`, the angle at
//   which u_s is still taken, until the whole face slides (then it moves into the offset).
// - It keeps its relative turn, which bends bonds and resists rolling (the paper's moment),
//   unless it cannot hold tension and rolling is off: then its plane restarts every step.
// - Once its faces have rolled (kept turn times r') past the width of its region, a contact
//   that cannot hold tension restarts its plane (fresh material rolls in); a bond moves its
//   reference to where its material is now: rotations restart at zero, the normal
//   displacement they carried goes into N, and region, N and slip move along the plane with
//   the material (in t they stay put and the origin moves).
// - Without a region nothing is kept: no rotation, no offsets.
// The tangential displacement of every dropped turn moves into the slip offset.
#pragma once

#include "contact_params.h"
#include "contact_state.h"
#include "kinematics.h"
#include "polynomial.h"
#include "trig.h"

#include <cmath>

namespace planedem {

// The new reference a contact's plane restarts from at the start of a step: rotations and
// offsets (in t), and the move of the material along the plane, that keep the displacements of
// the contact's material points.
struct Reanchor {
  bool active = false;
  double theta_i = 0.0, theta_j = 0.0, common = 0.0, shift = 0.0;
  // the tangential displacement the new reference no longer carries, added to every piece of
  // the offset; or, without a region, no offset at all
  Quadratic slip_change;
  bool clear_slip = false;
  double normal[3] = {0.0, 0.0, 0.0};
};

namespace detail {

  // What the new reference keeps of a contact with arms r'_i, r'_j.
  struct ReanchorChoice {
    bool bond = false;          // can hold tension and has a region: keeps its normal offset
    bool turns = false;         // keeps its relative turn (within the roll window)
    bool rolled_off = false;    // its faces rolled past the width of its region
    double bent_i = 0.0, bent_j = 0.0;                       // the turns without the common one
    double keep_i = 0.0, keep_j = 0.0, keep_common = 0.0;    // the turns kept
  };

  template <class F>
  inline ReanchorChoice reanchor_choice(const ContactParams &p, double arm_i, double arm_j,
                                        const ContactState &s)
  {
    ReanchorChoice c;
    const double ti = s.theta_i, tj = s.theta_j;
    const bool has_region = !s.region.empty();
    const double width = s.region.width();
    const bool gross_sliding = s.gross_sliding;
    // a bond: a pair that can hold tension and has a region, compressed or not (a bond that is
    // fully compressed for a moment keeps its bending)
    c.bond = F::cohesion && can_bond(p) && has_region;
    // every contact with a region keeps its relative turn within the roll window: the paper's
    // moment of the distributed normal force, which bends bonds and resists rolling (unless the
    // rolling moment is switched off for contacts that cannot hold tension)
    c.turns = has_region && (c.bond || p.rolling);
    // the turns without the common one: the relative turn that bends (and rolls) the contact
    const double common = (arm_i * ti + arm_j * tj) / (arm_i + arm_j);
    c.bent_i = ti - common;
    c.bent_j = tj - common;
    // how far the faces rolled: r'_i bent_i = -r'_j bent_j. Past the region's width, a bond
    // moves its reference with its material; a contact that cannot hold tension restarts its
    // plane (the material rolling in arrives undeformed, not carrying the offset, whose normal
    // force would otherwise grow without bound as the disc rolls on)
    c.rolled_off = c.turns && std::fabs(arm_i * c.bent_i) > width;
    c.keep_i = c.turns && !c.rolled_off ? c.bent_i : 0.0;
    c.keep_j = c.turns && !c.rolled_off ? c.bent_j : 0.0;
    // the common turn goes on as an angle while some point sticks; under gross sliding (and
    // without a tangential spring or a region) it moves into the offset
    c.keep_common = F::tangential && has_region && !gross_sliding ? s.common + common : 0.0;
    return c;
  }

  // What the slip offset loses: the tangential displacement that the new reference no longer
  // carries, u_s at the total turns (ti + common, tj + common) less u_s at the new ones, with
  // u_s = a + b x = (a + b xo) + b t. Zero while the relative and the common turn are both kept
  // (the totals are the same), and without tangential springs.
  template <class F>
  inline Quadratic reanchored_slip_change(const ReanchorChoice &c, double arm_i, double arm_j,
                                          const ContactState &s)
  {
    double ca = 0.0, cb = 0.0;
    if (F::tangential && !(c.turns && !c.rolled_off && c.keep_common != 0.0)) {
      const TurnTrig ai = turn_trig(s.theta_i + s.common), aj = turn_trig(s.theta_j + s.common);
      const TurnTrig ni = turn_trig(c.keep_i + c.keep_common),
                     nj = turn_trig(c.keep_j + c.keep_common);
      ca = turn_offset(arm_i, arm_j, ai.sin, aj.sin) - turn_offset(arm_i, arm_j, ni.sin, nj.sin);
      cb = (ai.one_minus_cos - aj.one_minus_cos) - (ni.one_minus_cos - nj.one_minus_cos);
    }
    return linear(-(ca + cb * s.origin), -cb);
  }

  // A bond that rolled off moves its reference to where its material is now: material at old x
  // is at x + shift, the mean tangential move of the two faces, and the normal displacement the
  // dropped (bent) turns carried goes into the normal offset.
  inline Quadratic rolled_off_normal(const ReanchorChoice &c, double ri, double rj, double arm_i,
                                     double arm_j, const ContactState &s, double &shift)
  {
    const TurnTrig bi = turn_trig(c.bent_i), bj = turn_trig(c.bent_j);
    const double xo = s.origin;
    shift = 0.5 * (arm_i * bi.sin - arm_j * bj.sin);
    // N_new(x) = q(x - shift) + kappa x^2 / 2, q = u_n - delta in the old labels (kept turns
    // only: the common turn's parting of the faces is not carried), written in the new local
    // coordinate t' = x - (xo + shift): the kappa terms leave a linear part
    const double A = -arm_i * bi.one_minus_cos - arm_j * bj.one_minus_cos;
    const double B = bj.sin - bi.sin;
    const double kappa = (ri + rj) / (ri * rj);
    return Quadratic::of(A + B * xo + kappa * (xo + 0.5 * shift) * shift + s.normal[0],
                         B + kappa * shift + s.normal[1], s.normal[2]);
  }

  // moment work: what dropping the common turn changes of u_n (the kept turns' tilt and parting,
  // before and after), kept in a bond's normal offset so that every material point keeps its
  // normal displacement (for unequal kept turns the change is first order in the step's turn)
  inline Quadratic common_turn_normal(const ReanchorChoice &c, double arm_i, double arm_j,
                                      const ContactState &s)
  {
    const TurnTrig a0 = turn_trig(s.theta_i), b0 = turn_trig(s.theta_j);
    const TurnTrig a1 = turn_trig(c.keep_i), b1 = turn_trig(c.keep_j);
    const double A = -arm_i * (a0.one_minus_cos - a1.one_minus_cos) -
                     arm_j * (b0.one_minus_cos - b1.one_minus_cos);
    const double B = (b0.sin - a0.sin) - (b1.sin - a1.sin);
    return linear(A + B * s.origin, B);
  }

}    // namespace detail

// The re-anchoring of the state the contact's last evaluation left.
template <class F>
inline Reanchor reanchor_of(const ContactParams &p, double ri, double rj, const ContactState &s)
{
  Reanchor r;
  const double ti = s.theta_i, tj = s.theta_j, sum = ri + rj, inv = 1.0 / sum;
  const double arm_i = ri - s.delta * rj * inv, arm_j = rj - s.delta * ri * inv;
  const bool has_normal = s.normal[0] != 0.0 || s.normal[1] != 0.0 || s.normal[2] != 0.0;
  if (!(ti != 0.0 || tj != 0.0 || has_normal || s.common != 0.0)) return r;
  if (!(arm_i > 0.0 && arm_j > 0.0)) return r;    // too deep: nothing was evaluated
  const detail::ReanchorChoice c = detail::reanchor_choice<F>(p, arm_i, arm_j, s);
  if (!(c.keep_i != ti || c.keep_j != tj || c.keep_common != s.common || (!c.bond && has_normal)))
    return r;
  r.active = true;
  r.theta_i = c.keep_i;
  r.theta_j = c.keep_j;
  r.common = c.keep_common;
  // without a region nothing is kept
  r.clear_slip = s.region.empty();
  if (!r.clear_slip) r.slip_change = detail::reanchored_slip_change<F>(c, arm_i, arm_j, s);
  // a bond keeps its normal offset, other contacts drop it
  Quadratic normal = c.bond ? Quadratic::of(s.normal[0], s.normal[1], s.normal[2]) : Quadratic();
  if (c.rolled_off && c.bond)
    normal = detail::rolled_off_normal(c, ri, rj, arm_i, arm_j, s, r.shift);
  else if (c.bond && c.turns && p.moment_work)
    normal = normal + detail::common_turn_normal(c, arm_i, arm_j, s);
  for (int m = 0; m < 3; ++m) r.normal[m] = normal.c[m];
  return r;
}

// Moves "now" to "before" and adds one step's increments: the re-anchoring r, rot_i, rot_j
// the rotations of the elements over the step, (nx, ny) the new n direction.
// (always inlined into the step: see step() in contact_step.h)
[[gnu::always_inline]] inline void advance(ContactState &s, const Reanchor &r, double rot_i,
                                           double rot_j, double nx, double ny)
{
  if (r.active) {
    // the material (region and offsets, kept in t) moves along the plane with the origin
    s.theta_i = r.theta_i;
    s.theta_j = r.theta_j;
    if (r.clear_slip)
      s.slip.clear();
    else
      s.slip.add(r.slip_change);
    for (int k = 0; k < 3; ++k) s.normal[k] = r.normal[k];
    s.origin += r.shift;
    s.common = r.common;
  }
  // keep the frame on the region: once its centre drifted past its own half-width, re-expand
  // region and offsets about the centre (exact for quadratics)
  if (!s.region.empty()) {
    const double c = 0.5 * (s.region.lo() + s.region.hi());
    if (std::fabs(c) > 0.5 * (s.region.hi() - s.region.lo())) {
      s.origin += c;
      s.region.shift(-c);
      s.slip.recentre(c);
      recentre(s.normal, c);
    }
  }
  const double dphi = n_axis_increment(s.nx, s.ny, nx, ny);
  s.theta_i_prev = s.theta_i;
  s.theta_j_prev = s.theta_j;
  s.theta_i += rot_i - dphi;
  s.theta_j += rot_j - dphi;
  s.delta_prev = s.delta;
  s.slip_prev = s.slip;
  s.width_prev = s.region.width();
  s.nx = nx;
  s.ny = ny;
}

// advance() with the re-anchoring of the contact's last evaluation.
template <class F>
[[gnu::always_inline]] inline void advance(const ContactParams &p, double ri, double rj,
                                           ContactState &s, double rot_i, double rot_j, double nx,
                                           double ny)
{
  advance(s, reanchor_of<F>(p, ri, rj, s), rot_i, rot_j, nx, ny);
}

}    // namespace planedem
