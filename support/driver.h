// Helpers of the core tests: material parameters in one call, and a driver that steps the law
// with the n axis fixed along +X (so rotation increments are theta increments).
#pragma once

#include "plane_contact.h"
#include "pointwise_reference.h"

#include <algorithm>
#include <cmath>

namespace test_support {

// |a - b| relative to |b| (b = 0 is taken as the smallest positive double's scale)
inline double rel(double a, double b)
{
  return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
}

inline planedem::ContactParams params(double kn, double ks = 0.0, double mu = 0.0, double c = 0.0,
                                      double T = 0.0, double zn = 0.0, double zs = 0.0)
{
  planedem::ContactParams p;
  p.kn = kn;
  p.ks = ks;
  p.mu = mu;
  p.cohesion = c;
  p.tension = T;
  p.zeta_n = zn;
  p.zeta_s = zs;
  return p;
}

template <class F> struct Driver {
  planedem::ContactParams p;
  planedem::PairGeometry g;
  planedem::ContactState s, before;    // the state now, and the one the last step started from
  bool started = false;

  Driver(const planedem::ContactParams &params, double ri, double rj, double mass = 1.0,
         double dt = 1e-3)
      : p(params)
  {
    g.ri = ri;
    g.rj = rj;
    g.mean_mass = mass;
    g.dt = dt;
  }
  // the first call starts the contact (approach delta_before one step before)
  planedem::ContactResult step(double delta, double dti = 0.0, double dtj = 0.0,
                               double delta_before = 0.0)
  {
    if (!started) {
      s = planedem::first_touch(1.0, 0.0, delta_before);
      started = true;
    } else {
      planedem::advance<F>(p, g.ri, g.rj, s, dti, dtj, 1.0, 0.0);
    }
    before = s;
    g.delta = delta;
    return planedem::evaluate<F>(p, g, s);
  }
};

// The point-wise reference's input for one evaluation: the law's parameters and geometry, the
// state the step started from (after advance), and the region and damping width it returned.
template <class F>
pointwise::Input pointwise_input(const planedem::ContactParams &p, const planedem::PairGeometry &g,
                                 const planedem::ContactState &before,
                                 const planedem::ContactState &after,
                                 const planedem::ContactResult &r)
{
  pointwise::Input in;
  in.ri = g.ri;
  in.rj = g.rj;
  in.kn = p.kn;
  in.ks = p.ks;
  in.zeta_n = p.zeta_n;
  in.zeta_s = p.zeta_s;
  in.mu = p.mu;
  in.cohesion = p.cohesion;
  in.tension = p.tension;
  in.mass = g.mean_mass;
  in.dt = g.dt;
  in.damping = F::damping;
  in.cohesive = F::cohesion;
  in.tangential = F::tangential;
  in.plastic = F::plastic;
  in.delta = g.delta;
  in.ti = before.theta_i;
  in.tj = before.theta_j;
  in.delta0 = before.delta_prev;
  in.ti0 = before.theta_i_prev;
  in.tj0 = before.theta_j_prev;
  in.origin = before.origin;
  in.common = before.common;
  for (int k = 0; k < 3; ++k) in.normal[k] = before.normal[k];
  const planedem::SlipProfile &sp = before.slip_prev;
  for (int m = 0; m <= sp.cuts; ++m)
    in.slip.push_back({m == 0 ? -1e300L : static_cast<pointwise::real>(sp.cut[m - 1]),
                       {sp.piece[m].c[0], sp.piece[m].c[1], sp.piece[m].c[2]}});
  in.joined_lo = sp.lo;
  in.joined_hi = sp.hi;
  in.bstar = r.damping_width;
  const planedem::IntervalSet region = planedem::region_in_plane(after);
  for (int k = 0; k < region.n; ++k) in.pieces.push_back({region.piece[k].lo, region.piece[k].hi});
  return in;
}

}    // namespace test_support
