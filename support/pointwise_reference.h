// A second, independent reference of the plane contact law for the fuzz driver: the
// distributed forces written point by point from MODEL.md in long double, integrated by a
// fine midpoint rule over the region the core returned. It shares no code with src/core.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace pointwise {

using real = long double;

struct Input {
  // geometry and material
  real ri, rj, kn, ks, zeta_n, zeta_s, mu, cohesion, tension, mass, dt;
  bool damping, cohesive, tangential, plastic;
  // kinematics: now and one step before
  real delta, ti, tj, delta0, ti0, tj0;
  // offsets (normal offset; the slip at the start of the step), in powers of t = x - origin
  real origin, normal[3];
  // The slip: piecewise, each piece holding from its `from` (ascending) to the next one's;
  // material outside [joined_lo, joined_hi] (the extent it was left on) joins unstrained (slip
  // plastic): its offset is its u_s.
  struct SlipPiece {
    real from, c[3];
  };
  std::vector<SlipPiece> slip;
  real joined_lo = 0, joined_hi = 0;
  real common = 0;    // the common turn kept as an angle: u_s is taken at theta + common
  real bstar;         // the damping width the core used (0: no damping)
  std::vector<std::pair<real, real>> pieces;    // the region, in plane coordinates x
};

struct Output {
  real Fn = 0, Fs = 0, M = 0;
  real scale = 0, scale_m = 0;    // integral of |f_n| + |f_s|, and of (|f_n| + |f_s|) |x|
  real cap_bound = 0;             // integral of the cap over the region
};

inline real offset(const real c[3], real t)
{
  return c[0] + (c[1] + c[2] * t) * t;
}

inline Output integrate(const Input &in, int per_piece = 4096)
{
  const real sum = in.ri + in.rj, kappa = sum / (in.ri * in.rj);
  auto rp = [&](real delta, bool i) {
    return i ? in.ri - delta * in.rj / sum : in.rj - delta * in.ri / sum;
  };
  auto u_n = [&](real x, real delta, real ti, real tj) {
    return delta - kappa * x * x / 2 - std::sin(ti) * x - rp(delta, true) * (1 - std::cos(ti)) +
           std::sin(tj) * x - rp(delta, false) * (1 - std::cos(tj)) +
           offset(in.normal, x - in.origin);
  };
  auto u_s = [&](real x, real delta, real ti, real tj) {
    ti += in.common;    // the faces' total turns
    tj += in.common;
    return (1 - std::cos(ti)) * x - rp(delta, true) * std::sin(ti) - (1 - std::cos(tj)) * x -
           rp(delta, false) * std::sin(tj);
  };
  real eta_n = 0, eta_s = 0;
  if (in.damping && in.bstar > 0) {
    eta_n = in.zeta_n * 2 * std::sqrt(in.mass * in.kn / in.bstar);
    eta_s = in.zeta_s * 2 * std::sqrt(in.mass * in.ks / in.bstar);
  }
  const real coh = in.cohesive ? in.cohesion : 0;
  Output out;
  // each piece of the region split where the offset jumps (its cuts, and the ends of where
  // material joins), so that the midpoint rule sees no jump inside a part
  std::vector<std::pair<real, real>> parts;
  for (const auto &pc : in.pieces) {
    std::vector<real> ends = {pc.first};
    std::vector<real> jumps = {in.joined_lo + in.origin, in.joined_hi + in.origin};
    for (size_t m = 1; m < in.slip.size(); ++m) jumps.push_back(in.slip[m].from + in.origin);
    std::sort(jumps.begin(), jumps.end());
    for (real j : jumps)
      if (j > pc.first && j < pc.second) ends.push_back(j);
    ends.push_back(pc.second);
    for (size_t m = 0; m + 1 < ends.size(); ++m) parts.emplace_back(ends[m], ends[m + 1]);
  }
  for (const auto &pc : parts) {
    const real a = pc.first, b = pc.second, h = (b - a) / per_piece;
    for (int m = 0; m < per_piece; ++m) {
      const real x = a + (m + 0.5L) * h;
      const real overlap = u_n(x, in.delta, in.ti, in.tj),
                 overlap_before = u_n(x, in.delta0, in.ti0, in.tj0);
      const real fn = in.kn * overlap + eta_n * (overlap - overlap_before) / in.dt;
      real fs = 0;
      const real cap = fn > 0 ? coh + in.mu * fn : coh;
      if (in.tangential && in.ks > 0) {
        const real us = u_s(x, in.delta, in.ti, in.tj), us0 = u_s(x, in.delta0, in.ti0, in.tj0);
        const real t = x - in.origin;
        real s = us;
        if (!in.plastic ||
            (t >= in.joined_lo && t <= in.joined_hi && in.joined_hi > in.joined_lo)) {
          size_t m = 0;
          while (m + 1 < in.slip.size() && t >= in.slip[m + 1].from) ++m;
          s = in.slip.empty() ? 0 : offset(in.slip[m].c, t);
        }
        const real spring = in.ks * (us - s);
        const real dashpot = eta_s * (us - us0) / in.dt;
        if (in.plastic)
          fs = std::clamp(std::clamp(spring, -cap, cap) + dashpot, -cap, cap);
        else
          fs = std::clamp(spring + dashpot, -cap, cap);
      }
      out.Fn += fn * h;
      out.Fs += fs * h;
      out.M += fn * x * h;
      out.scale += (std::fabs(fn) + std::fabs(fs)) * h;
      out.scale_m += (std::fabs(fn) + std::fabs(fs)) * std::fabs(x) * h;
      out.cap_bound += cap * h;
    }
  }
  return out;
}

}    // namespace pointwise
