// Per-contact memory of the plane contact law, and the kinematic increments that advance it.
// Everything is expressed in the frame of element i of the pair: n from i to j, t = n turned
// +90 degrees, x along t. The other element sees the same contact through swap_view().
//
// The state keeps both the current step ("now") and the step before, so that evaluating the
// law again without advancing (LAMMPS setup, `run 0`) reproduces the last forces exactly,
// dashpots included.
#pragma once

#include "interval_set.h"

#include <cmath>

namespace planedem {

struct ContactState {
  double theta_i = 0.0, theta_j = 0.0;              // rotations relative to the n axis, now
  double theta_i_prev = 0.0, theta_j_prev = 0.0;    // the same, one step before
  double delta = 0.0, delta_prev = 0.0;             // approach, now and one step before
  double slip[3] = {0.0, 0.0, 0.0};         // plastic tangential slip s(x) = sum slip[k] x^k, now
  double slip_prev[3] = {0.0, 0.0, 0.0};    // the slip the current step started from
  double width_prev = 0.0;                  // b*: region width one step before; -1 at first touch
  double nx = 0.0, ny = 0.0;                // n direction now
  // Set by evaluate() when the next advance() re-anchors the contact plane (a contact with
  // no part in tension, see plane_contact.h); the slip shift keeps its tangential state.
  double reanchor = 0.0, reanchor_slip0 = 0.0, reanchor_slip1 = 0.0;
  IntervalSet region;    // contact region now (III of the next step)
};

// Number of doubles one ContactState occupies in a flat history array.
constexpr int state_size = 19 + 1 + 2 * IntervalSet::capacity;

inline void pack(const ContactState &s, double *h)
{
  const double v[16] = {
      s.theta_i,    s.theta_j,      s.theta_i_prev, s.theta_j_prev,
      s.delta,      s.delta_prev,   s.slip[0],      s.slip[1],
      s.slip[2],    s.slip_prev[0], s.slip_prev[1], s.slip_prev[2],
      s.width_prev, s.nx,           s.ny,           static_cast<double>(s.region.overflow)};
  for (int k = 0; k < 16; ++k) h[k] = v[k];
  h[16] = s.reanchor;
  h[17] = s.reanchor_slip0;
  h[18] = s.reanchor_slip1;
  h[19] = s.region.n;
  for (int k = 0; k < IntervalSet::capacity; ++k) {
    h[20 + 2 * k] = k < s.region.n ? s.region.piece[k].lo : 0.0;
    h[21 + 2 * k] = k < s.region.n ? s.region.piece[k].hi : 0.0;
  }
}

inline ContactState unpack(const double *h)
{
  ContactState s;
  s.theta_i = h[0];
  s.theta_j = h[1];
  s.theta_i_prev = h[2];
  s.theta_j_prev = h[3];
  s.delta = h[4];
  s.delta_prev = h[5];
  for (int k = 0; k < 3; ++k) {
    s.slip[k] = h[6 + k];
    s.slip_prev[k] = h[9 + k];
  }
  s.width_prev = h[12];
  s.nx = h[13];
  s.ny = h[14];
  s.region.overflow = static_cast<int>(h[15]);
  s.reanchor = h[16];
  s.reanchor_slip0 = h[17];
  s.reanchor_slip1 = h[18];
  const int n = static_cast<int>(h[19]);
  s.region.n = (n >= 0 && n <= IntervalSet::capacity) ? n : 0;
  for (int k = 0; k < s.region.n; ++k) s.region.piece[k] = {h[20 + 2 * k], h[21 + 2 * k]};
  return s;
}

// The same contact seen from element j: theta_i and theta_j trade places (both are measured
// against the n axis, and reversing n does not change them), n reverses, and x -> -x mirrors
// the region and the x-odd part of the slip.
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
  s.reanchor_slip1 = -s.reanchor_slip1;
  s.nx = -s.nx;
  s.ny = -s.ny;
  s.region.mirror();
}

// Angle by which the n axis turned from (nx0, ny0) to (nx1, ny1), counter-clockwise positive,
// taken geometrically (exact for any turn below half a revolution).
inline double n_axis_increment(double nx0, double ny0, double nx1, double ny1)
{
  return std::atan2(nx0 * ny1 - ny0 * nx1, nx0 * nx1 + ny0 * ny1);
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
    // the plane restarts at the current n axis: no accumulated rotation, and the tangential
    // displacement that the rotations carried moves into the slip (same elastic state)
    s.theta_i = s.theta_j = 0.0;
    s.slip[0] -= s.reanchor_slip0;
    s.slip[1] -= s.reanchor_slip1;
    s.reanchor = s.reanchor_slip0 = s.reanchor_slip1 = 0.0;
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
