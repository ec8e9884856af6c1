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
  // 1 where the last evaluation found the whole region sliding (gross sliding): the common
  // turn then moves into the offset when the next step re-anchors (plane_contact.h)
  double sliding = 0.0;
  // Resultants of the last evaluation (F_n, F_s, M): the start of the trapezoid that gives the
  // work of the next step (ContactResult::work).
  double Fn_last = 0.0, Fs_last = 0.0, M_last = 0.0;
  // Which pair of elements the history belongs to (the adaptor's hash of the two atom IDs,
  // the same from both sides): a renumbering that hands it to another pair is detected.
  double pair_key = 0.0;
  IntervalSet region;    // contact region now (III of the next step), in t
};

// The history layout, declared once: each stored field with its rule under the swap of i and j
// (even: the same from both sides; odd: changes sign under x -> -x or the reversal of n;
// swaps_with: trades places with its partner). pack, unpack, swap_view and the sizes are
// generated from these lists. Every layout stores the core fields; the tangential fields only
// where tangential springs run, the normal offset only where bonds can form; the region holds
// one piece without cohesion (it is then {f_n >= 0}, one interval), IntervalSet::capacity with.
// clang-format off
#define PLANEDEM_CORE_FIELDS(X)                                                                 \
  X(theta_i, swaps_with, theta_j) X(theta_j, swaps_with, theta_i)                              \
  X(theta_i_prev, swaps_with, theta_j_prev) X(theta_j_prev, swaps_with, theta_i_prev)          \
  X(delta, even, _) X(delta_prev, even, _) X(origin, odd, _) X(width_prev, even, _)            \
  X(nx, odd, _) X(ny, odd, _) X(Fn_last, even, _) X(M_last, odd, _) X(pair_key, even, _)
#define PLANEDEM_TANGENTIAL_FIELDS(X)                                                           \
  X(slip[0], even, _) X(slip[1], odd, _) X(slip[2], even, _) X(slip_prev[0], even, _)          \
  X(slip_prev[1], odd, _) X(slip_prev[2], even, _) X(common, even, _) X(Fs_last, even, _)      \
  X(sliding, even, _)
#define PLANEDEM_COHESION_FIELDS(X) X(normal[0], even, _) X(normal[1], odd, _) X(normal[2], even, _)
// clang-format on

namespace layout {
#define PLANEDEM_COUNT(field, rule, other) +1
  constexpr int core = 0 PLANEDEM_CORE_FIELDS(PLANEDEM_COUNT);
  constexpr int tangential = 0 PLANEDEM_TANGENTIAL_FIELDS(PLANEDEM_COUNT);
  constexpr int cohesion = 0 PLANEDEM_COHESION_FIELDS(PLANEDEM_COUNT);
#undef PLANEDEM_COUNT
  static_assert(core == 13 && tangential == 9 && cohesion == 3, "history fields miscounted");
  // the region: lo, hi of one piece; or the number of pieces and capacity pieces
  constexpr int region(bool cohesion)
  {
    return cohesion ? 1 + 2 * IntervalSet::capacity : 2;
  }
}    // namespace layout

// Doubles per contact in the history of a layout.
constexpr int state_size(bool tangential, bool cohesion)
{
  return layout::core + (tangential ? layout::tangential : 0) + (cohesion ? layout::cohesion : 0) +
         layout::region(cohesion);
}
// the layout that stores everything
constexpr int full_state_size = state_size(true, true);

template <bool Tangential, bool Cohesion> inline void pack(const ContactState &s, double *h)
{
  int k = 0;
#define PLANEDEM_PUT(field, rule, other) h[k++] = s.field;
  PLANEDEM_CORE_FIELDS(PLANEDEM_PUT)
  if constexpr (Tangential) {
    PLANEDEM_TANGENTIAL_FIELDS(PLANEDEM_PUT)
  }
  if constexpr (Cohesion) {
    PLANEDEM_COHESION_FIELDS(PLANEDEM_PUT)
  }
#undef PLANEDEM_PUT
  if constexpr (Cohesion) {
    h[k++] = s.region.n;
    for (int m = 0; m < IntervalSet::capacity; ++m) {
      h[k++] = m < s.region.n ? s.region.piece[m].lo : 0.0;
      h[k++] = m < s.region.n ? s.region.piece[m].hi : 0.0;
    }
  } else {    // an empty region is stored as (0, 0)
    h[k++] = s.region.n ? s.region.piece[0].lo : 0.0;
    h[k++] = s.region.n ? s.region.piece[0].hi : 0.0;
  }
}

// Reads a history into s: the fields the layout stores, and zero for those it does not (the
// adaptor keeps one state for all its contacts, so nothing is constructed or copied per contact).
template <bool Tangential, bool Cohesion> inline void unpack_into(const double *h, ContactState &s)
{
  int k = 0;
#define PLANEDEM_GET(field, rule, other) s.field = h[k++];
#define PLANEDEM_ZERO(field, rule, other) s.field = 0.0;
  PLANEDEM_CORE_FIELDS(PLANEDEM_GET)
  if constexpr (Tangential) {
    PLANEDEM_TANGENTIAL_FIELDS(PLANEDEM_GET)
  } else {
    PLANEDEM_TANGENTIAL_FIELDS(PLANEDEM_ZERO)
  }
  if constexpr (Cohesion) {
    PLANEDEM_COHESION_FIELDS(PLANEDEM_GET)
  } else {
    PLANEDEM_COHESION_FIELDS(PLANEDEM_ZERO)
  }
#undef PLANEDEM_ZERO
#undef PLANEDEM_GET
  if constexpr (Cohesion) {
    const int n = static_cast<int>(h[k++]);
    s.region.n = (n >= 0 && n <= IntervalSet::capacity) ? n : 0;
    for (int m = 0; m < s.region.n; ++m) s.region.piece[m] = {h[k + 2 * m], h[k + 2 * m + 1]};
  } else {
    const Interval piece = {h[k], h[k + 1]};
    s.region.n = piece.empty() ? 0 : 1;
    s.region.piece[0] = piece;
  }
}

// Fields a layout does not store come back as zero.
template <bool Tangential, bool Cohesion> inline ContactState unpack(const double *h)
{
  ContactState s;
  unpack_into<Tangential, Cohesion>(h, s);
  return s;
}

// The same, with the layout chosen at run time (history transfer, output: off the hot path).
inline void pack(bool tangential, bool cohesion, const ContactState &s, double *h)
{
  if (tangential)
    cohesion ? pack<true, true>(s, h) : pack<true, false>(s, h);
  else
    cohesion ? pack<false, true>(s, h) : pack<false, false>(s, h);
}

inline ContactState unpack(bool tangential, bool cohesion, const double *h)
{
  if (tangential) return cohesion ? unpack<true, true>(h) : unpack<true, false>(h);
  return cohesion ? unpack<false, true>(h) : unpack<false, false>(h);
}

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
  const ContactState o = s;
#define PLANEDEM_even(field, other)
#define PLANEDEM_odd(field, other) s.field = -o.field;
#define PLANEDEM_swaps_with(field, other) s.field = o.other;
#define PLANEDEM_SWAP(field, rule, other) PLANEDEM_##rule(field, other)
  PLANEDEM_CORE_FIELDS(PLANEDEM_SWAP)
  PLANEDEM_TANGENTIAL_FIELDS(PLANEDEM_SWAP)
  PLANEDEM_COHESION_FIELDS(PLANEDEM_SWAP)
#undef PLANEDEM_SWAP
#undef PLANEDEM_swaps_with
#undef PLANEDEM_odd
#undef PLANEDEM_even
  s.region.mirror();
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

// The new reference a contact's plane restarts from at the start of a step (re-anchoring,
// plane_contact.h: reanchor_of): rotations and offsets (in t), and the move of the material
// along the plane, that keep the displacements of the contact's material points.
struct Reanchor {
  bool active = false;
  double theta_i = 0.0, theta_j = 0.0, common = 0.0, shift = 0.0;
  double slip[3] = {0.0, 0.0, 0.0}, normal[3] = {0.0, 0.0, 0.0};
};

// Moves "now" to "before" and adds one step's increments: the re-anchoring r, rot_i, rot_j
// the rotations of the elements over the step, (nx, ny) the new n direction.
inline void advance(ContactState &s, const Reanchor &r, double rot_i, double rot_j, double nx,
                    double ny)
{
  if (r.active) {
    // the material (region and offsets, kept in t) moves along the plane with the origin
    s.theta_i = r.theta_i;
    s.theta_j = r.theta_j;
    for (int k = 0; k < 3; ++k) {
      s.slip[k] = r.slip[k];
      s.normal[k] = r.normal[k];
    }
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

#undef PLANEDEM_CORE_FIELDS
#undef PLANEDEM_TANGENTIAL_FIELDS
#undef PLANEDEM_COHESION_FIELDS
