// The per-contact history: which fields of ContactState a layout stores, in which order, and
// how each one reads from the other element's side. pack, unpack, swap_view and the sizes are
// generated from one list of fields.
#pragma once

#include "contact_state.h"
#include "interval_set.h"

namespace planedem {

// The history layout, declared once: each stored field with its rule under the swap of i and j
// (even: the same from both sides; odd: changes sign under x -> -x or the reversal of n;
// swaps_with: trades places with its partner). pack, unpack, swap_view and the sizes are
// generated from these lists. Every layout stores the core fields; the tangential fields only
// where tangential springs run, the normal offset only where bonds can form; the region holds
// one piece without cohesion (it is then {f_n >= 0}, one interval), IntervalSet::capacity with;
// the tangential fields are followed by the slip offset now and before (slip_profile.h: the
// number of cuts, the cuts, the extent, the pieces), which mirror under the swap.
// clang-format off
#define PLANEDEM_CORE_FIELDS(X)                                                                 \
  X(theta_i, swaps_with, theta_j) X(theta_j, swaps_with, theta_i)                              \
  X(theta_i_prev, swaps_with, theta_j_prev) X(theta_j_prev, swaps_with, theta_i_prev)          \
  X(delta, even, _) X(delta_prev, even, _) X(origin, odd, _) X(width_prev, even, _)            \
  X(nx, odd, _) X(ny, odd, _) X(Fn_last, even, _) X(M_last, odd, _) X(pair_key, even, _)
#define PLANEDEM_TANGENTIAL_FIELDS(X) X(common, even, _) X(Fs_last, even, _) X(gross_sliding, even, _)
#define PLANEDEM_COHESION_FIELDS(X) X(normal[0], even, _) X(normal[1], odd, _) X(normal[2], even, _)
// clang-format on

namespace layout {
#define PLANEDEM_COUNT(field, rule, other) +1
  constexpr int core = 0 PLANEDEM_CORE_FIELDS(PLANEDEM_COUNT);
  constexpr int tangential_scalars = 0 PLANEDEM_TANGENTIAL_FIELDS(PLANEDEM_COUNT);
  constexpr int cohesion = 0 PLANEDEM_COHESION_FIELDS(PLANEDEM_COUNT);
#undef PLANEDEM_COUNT
  // a slip offset: its number of cuts, the cuts, the extent, 3 coefficients per piece
  constexpr int slip_profile = 1 + (SlipProfile::capacity - 1) + 2 + 3 * SlipProfile::capacity;
  constexpr int tangential = tangential_scalars + 2 * slip_profile;
  static_assert(core == 13 && tangential_scalars == 3 && cohesion == 3,
                "history fields miscounted");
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

namespace detail {

  inline void pack_profile(const SlipProfile &p, double *h, int &k)
  {
    h[k++] = p.cuts;
    for (int m = 0; m < SlipProfile::capacity - 1; ++m) h[k++] = m < p.cuts ? p.cut[m] : 0.0;
    h[k++] = p.lo;
    h[k++] = p.hi;
    for (int m = 0; m < SlipProfile::capacity; ++m)
      for (int e = 0; e < 3; ++e) h[k++] = m <= p.cuts ? p.piece[m].c[e] : 0.0;
  }

  inline void unpack_profile(const double *h, int &k, SlipProfile &p)
  {
    const int cuts = static_cast<int>(h[k++]);
    p.cuts = (cuts >= 0 && cuts < SlipProfile::capacity) ? cuts : 0;
    for (int m = 0; m < SlipProfile::capacity - 1; ++m) p.cut[m] = h[k++];
    p.lo = h[k++];
    p.hi = h[k++];
    for (int m = 0; m < SlipProfile::capacity; ++m)
      for (int e = 0; e < 3; ++e) p.piece[m].c[e] = h[k++];
  }

}    // namespace detail

template <bool Tangential, bool Cohesion> inline void pack(const ContactState &s, double *h)
{
  int k = 0;
#define PLANEDEM_PUT(field, rule, other) h[k++] = s.field;
  PLANEDEM_CORE_FIELDS(PLANEDEM_PUT)
  if constexpr (Tangential) {
    PLANEDEM_TANGENTIAL_FIELDS(PLANEDEM_PUT)
    detail::pack_profile(s.slip, h, k);
    detail::pack_profile(s.slip_prev, h, k);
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
    detail::unpack_profile(h, k, s.slip);
    detail::unpack_profile(h, k, s.slip_prev);
  } else {
    PLANEDEM_TANGENTIAL_FIELDS(PLANEDEM_ZERO)
    s.slip.clear();
    s.slip_prev.clear();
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
  s.slip.mirror();
  s.slip_prev.mirror();
}

}    // namespace planedem

#undef PLANEDEM_CORE_FIELDS
#undef PLANEDEM_TANGENTIAL_FIELDS
#undef PLANEDEM_COHESION_FIELDS
