// Per-contact memory of the plane contact law, and the kinematic increments that advance it.
// Everything is expressed in the frame of element i of the pair: n from i to j, t = n turned
// +90 degrees, x along t. The other element sees the same contact through swap_view().
//
// The state keeps both the current step ("now") and the step before, so that evaluating the
// law again without advancing (LAMMPS setup, `run 0`) reproduces the last forces exactly,
// dashpots included.
#pragma once

#include "interval_set.h"
#include "trig.h"

#include <cmath>

namespace planedem {

struct ContactState {
  double theta_i = 0.0, theta_j = 0.0;              // rotations relative to the n axis, now
  double theta_i_prev = 0.0, theta_j_prev = 0.0;    // the same, one step before
  double delta = 0.0, delta_prev = 0.0;             // approach, now and one step before
  // The point of the plane (x) that the region and the offsets are expanded about: they are
  // stored in t = x - origin, which stays within the region's extent (advance() moves it with
  // the region), so that a narrow region far from the line of centres keeps well-scaled
  // coefficients.
  double origin = 0.0;
  // Tangential offset s = sum slip[k] t^k: the plastic slip, plus the tangential displacement
  // that re-anchoring took over from the rotations (so u_s - s is elastic).
  double slip[3] = {0.0, 0.0, 0.0};         // now
  double slip_prev[3] = {0.0, 0.0, 0.0};    // the offset the current step started from
  // Normal offset N = sum normal[k] t^k added to u_n: the normal displacement a bond carried
  // when it was re-anchored after rolling (zero for other contacts).
  double normal[3] = {0.0, 0.0, 0.0};
  // The turn of both faces that re-anchoring took out of the rotations (the common turn),
  // kept as an angle: u_s is the paper's at the total turns theta + common (u_n at theta
  // alone), so a path below the cap that returns to where it started leaves no force. Moved
  // into the offset when the whole face slides (plane_contact.h).
  double common = 0.0;
  double width_prev = 0.0;      // b*: region width one step before; -1 at first touch
  double nx = 0.0, ny = 0.0;    // n direction now
  // Set by evaluate() when the next advance() re-anchors the contact plane (plane_contact.h):
  // the new reference, i.e. the rotations, offsets (in t) and the move of the material along
  // the plane that keep the displacements of the contact's material points.
  double reanchor = 0.0, reanchor_ti = 0.0, reanchor_tj = 0.0, reanchor_shift = 0.0;
  double reanchor_slip[3] = {0.0, 0.0, 0.0}, reanchor_normal[3] = {0.0, 0.0, 0.0};
  double reanchor_common = 0.0;
  // Resultants of the last evaluation (F_n, F_s, M): the start of the trapezoid that gives the
  // work of the next step (ContactResult::work).
  double Fn_last = 0.0, Fs_last = 0.0, M_last = 0.0;
  IntervalSet region;    // contact region now (III of the next step), in t
};

// Number of doubles one ContactState occupies in a flat history array.
constexpr int state_size = 34 + 1 + 2 * IntervalSet::capacity;

// History layout: the 34 scalars in the order of PLANEDEM_CONTACT_FIELDS, then the region
// (number of pieces, pieces). One list serves both directions: they cannot disagree.
// clang-format off
#define PLANEDEM_CONTACT_FIELDS(F)                                                              \
  F(0, theta_i) F(1, theta_j) F(2, theta_i_prev) F(3, theta_j_prev) F(4, delta)                 \
  F(5, delta_prev) F(6, slip[0]) F(7, slip[1]) F(8, slip[2]) F(9, slip_prev[0])                 \
  F(10, slip_prev[1]) F(11, slip_prev[2]) F(12, normal[0]) F(13, normal[1]) F(14, normal[2])    \
  F(15, width_prev) F(16, nx) F(17, ny) F(18, reanchor) F(19, reanchor_ti) F(20, reanchor_tj)  \
  F(21, reanchor_shift) F(22, reanchor_slip[0]) F(23, reanchor_slip[1])                         \
  F(24, reanchor_slip[2]) F(25, reanchor_normal[0]) F(26, reanchor_normal[1])                   \
  F(27, reanchor_normal[2]) F(28, origin) F(29, common) F(30, reanchor_common)               \
  F(31, Fn_last) F(32, Fs_last) F(33, M_last)
// clang-format on

inline void pack(const ContactState &s, double *h)
{
#define PLANEDEM_PACK(k, field) h[k] = s.field;
  PLANEDEM_CONTACT_FIELDS(PLANEDEM_PACK)
#undef PLANEDEM_PACK
  h[34] = s.region.n;
  for (int k = 0; k < IntervalSet::capacity; ++k) {
    h[35 + 2 * k] = k < s.region.n ? s.region.piece[k].lo : 0.0;
    h[36 + 2 * k] = k < s.region.n ? s.region.piece[k].hi : 0.0;
  }
}

inline ContactState unpack(const double *h)
{
  ContactState s;
#define PLANEDEM_UNPACK(k, field) s.field = h[k];
  PLANEDEM_CONTACT_FIELDS(PLANEDEM_UNPACK)
#undef PLANEDEM_UNPACK
  const int n = static_cast<int>(h[34]);
  s.region.n = (n >= 0 && n <= IntervalSet::capacity) ? n : 0;
  for (int k = 0; k < s.region.n; ++k) s.region.piece[k] = {h[35 + 2 * k], h[36 + 2 * k]};
  return s;
}
#undef PLANEDEM_CONTACT_FIELDS

// q(t) := q(t + d) for quadratic coefficients q: the same profile expanded about a point d
// further along the plane.
inline void recentre(double q[3], double d)
{
  q[0] += (q[1] + q[2] * d) * d;
  q[1] += 2.0 * q[2] * d;
}

// The contact region in plane coordinates x (the state keeps it in t = x - origin).
inline IntervalSet region_in_plane(const ContactState &s)
{
  IntervalSet r = s.region;
  r.shift(s.origin);
  return r;
}

// Coefficients of an offset (slip or normal) in powers of x rather than t: for tests and
// output only (that form is what the local frame exists to avoid).
inline void offset_in_plane(const ContactState &s, const double q[3], double out[3])
{
  for (int k = 0; k < 3; ++k) out[k] = q[k];
  recentre(out, -s.origin);
}

// The same contact seen from element j: theta_i and theta_j trade places (both are measured
// against the n axis, and reversing n does not change them), n reverses, and x -> -x mirrors
// the origin, the region and the odd parts of the offsets and of the moment.
inline void swap_view(ContactState &s)
{
  double t = s.theta_i;
  s.theta_i = s.theta_j;
  s.theta_j = t;
  t = s.theta_i_prev;
  s.theta_i_prev = s.theta_j_prev;
  s.theta_j_prev = t;
  s.slip[1] = -s.slip[1];
  s.slip_prev[1] = -s.slip_prev[1];
  s.normal[1] = -s.normal[1];
  t = s.reanchor_ti;
  s.reanchor_ti = s.reanchor_tj;
  s.reanchor_tj = t;
  s.reanchor_shift = -s.reanchor_shift;
  s.reanchor_slip[1] = -s.reanchor_slip[1];
  s.reanchor_normal[1] = -s.reanchor_normal[1];
  s.origin = -s.origin;
  s.M_last = -s.M_last;
  s.nx = -s.nx;
  s.ny = -s.ny;
  s.region.mirror();
}

// Angle by which the n axis turned from (nx0, ny0) to (nx1, ny1), counter-clockwise positive,
// taken geometrically (exact for any turn below half a revolution).
inline double n_axis_increment(double nx0, double ny0, double nx1, double ny1)
{
  return turn_angle(nx0 * ny1 - ny0 * nx1, nx0 * nx1 + ny0 * ny1);
}

// A contact that starts now: no rotation accumulated, the n axis is the current one, and the
// approach one step before is delta_prev (the adaptor passes delta - dt * approach speed, so
// the dashpot sees the true approach rate even for pairs created overlapping; docs/model.md).
inline ContactState first_touch(double nx, double ny, double delta_prev)
{
  ContactState s;
  s.nx = nx;
  s.ny = ny;
  s.width_prev = -1.0;
  s.delta = delta_prev;
  s.delta_prev = delta_prev;
  return s;
}

// Moves "now" to "before" and adds one step's increments: rot_i, rot_j are the rotations of
// the elements over the step, (nx, ny) the new n direction.
inline void advance(ContactState &s, double rot_i, double rot_j, double nx, double ny)
{
  if (s.reanchor != 0.0) {
    // the plane restarts from the reference evaluate() prepared (plane_contact.h): rotations
    // and offsets, and the material (region and offsets, kept in t) moved along the plane
    s.theta_i = s.reanchor_ti;
    s.theta_j = s.reanchor_tj;
    for (int k = 0; k < 3; ++k) {
      s.slip[k] = s.reanchor_slip[k];
      s.normal[k] = s.reanchor_normal[k];
      s.reanchor_slip[k] = s.reanchor_normal[k] = 0.0;
    }
    s.origin += s.reanchor_shift;
    s.common = s.reanchor_common;
    s.reanchor = s.reanchor_ti = s.reanchor_tj = s.reanchor_shift = s.reanchor_common = 0.0;
  }
  // keep the frame on the region: once its centre drifted past its own half-width, re-expand
  // region and offsets about the centre (exact for quadratics)
  if (!s.region.empty()) {
    const double c = 0.5 * (s.region.lo() + s.region.hi());
    if (std::fabs(c) > 0.5 * (s.region.hi() - s.region.lo())) {
      s.origin += c;
      s.region.shift(-c);
      recentre(s.slip, c);
      recentre(s.normal, c);
    }
  }
  const double dphi = n_axis_increment(s.nx, s.ny, nx, ny);
  s.theta_i_prev = s.theta_i;
  s.theta_j_prev = s.theta_j;
  s.theta_i += rot_i - dphi;
  s.theta_j += rot_j - dphi;
  s.delta_prev = s.delta;
  for (int k = 0; k < 3; ++k) s.slip_prev[k] = s.slip[k];
  s.width_prev = s.region.width();
  s.nx = nx;
  s.ny = ny;
}

}    // namespace planedem
