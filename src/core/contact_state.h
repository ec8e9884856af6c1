// Per-contact memory of the plane contact law (its layout in the history: history_layout.h).
// Everything is expressed in the frame of element i of the pair: n from i to j, t = n turned
// +90 degrees, x along t. The other element sees the same contact through swap_view().
//
// The state keeps both the current step ("now") and the step before, so that evaluating the
// law again without advancing (LAMMPS setup, `run 0`) reproduces the last forces exactly,
// dashpots included.
#pragma once

#include "interval_set.h"
#include "slip_profile.h"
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
  // Tangential offset s(t), piecewise quadratic: the plastic slip, plus the tangential
  // displacement that re-anchoring took over from the rotations (so u_s - s is elastic).
  SlipProfile slip;         // now
  SlipProfile slip_prev;    // the offset the current step started from
  // Normal offset N = sum normal[k] t^k added to u_n: the normal displacement a bond carried
  // when it was re-anchored after rolling (zero for other contacts).
  double normal[3] = {0.0, 0.0, 0.0};
  // The turn of both faces that re-anchoring took out of the rotations (the common turn),
  // kept as an angle: u_s is the paper's at the total turns theta + common (u_n at theta
  // alone), so a path below the cap that returns to where it started leaves no force. Moved
  // into the offset when the whole face slides (reanchor.h).
  double common = 0.0;
  double width_prev = 0.0;      // b*: region width one step before; -1 at first touch
  double nx = 0.0, ny = 0.0;    // n direction now
  // true where the last evaluation found the whole region sliding (gross sliding): the common
  // turn then moves into the offset when the next step re-anchors (reanchor.h)
  bool gross_sliding = false;
  // Resultants of the last evaluation (F_n, F_s, M): the start of the trapezoid that gives the
  // work of the next step (ContactResult::work).
  double Fn_last = 0.0, Fs_last = 0.0, M_last = 0.0;
  // Which pair of elements the history belongs to (the adaptor's hash of the two atom IDs,
  // the same from both sides): a renumbering that hands it to another pair is detected.
  double pair_key = 0.0;
  IntervalSet region;    // contact region now (III of the next step), in t
};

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

// Coefficients of the normal offset in powers of x rather than t: for tests and
// output only (that form is what the local frame exists to avoid).
inline void offset_in_plane(const ContactState &s, const double q[3], double out[3])
{
  for (int k = 0; k < 3; ++k) out[k] = q[k];
  recentre(out, -s.origin);
}

// Angle by which the n axis turned from (nx0, ny0) to (nx1, ny1), counter-clockwise positive,
// taken geometrically (exact for any turn below half a revolution).
inline double n_axis_increment(double nx0, double ny0, double nx1, double ny1)
{
  return turn_angle(nx0 * ny1 - ny0 * nx1, nx0 * nx1 + ny0 * ny1);
}

// A contact that starts now: no rotation accumulated, the n axis is the current one, and the
// approach one step before is delta_prev.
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

// The same for a pair at approach delta whose normal relative speed is vn (> 0 apart): one step
// before, it approached at that speed, so that the dashpot sees the true approach rate even
// for pairs created overlapping (docs/model.md, first touch).
inline ContactState first_touch(double nx, double ny, double delta, double vn, double dt)
{
  return first_touch(nx, ny, delta + vn * dt);
}

}    // namespace planedem
