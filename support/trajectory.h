// Random trajectories of one contact (approach and the turns of both discs, the n axis fixed)
// and the largest difference of two kernels stepped along them: shared by the core tests of the
// feature sets (test_contact_params), of the history layouts (test_history_layout) and of
// objectivity (test_plane_contact).
#pragma once

#include "driver.h"
#include "plane_contact.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace test_support {

// A random trajectory of one contact: approach, turns of both discs, with the n axis fixed.
struct Trajectory {
  double ri, rj, dt, mass;
  planedem::ContactParams p;
  std::vector<double> delta, dti, dtj;
};

inline Trajectory random_trajectory(std::mt19937_64 &rng, bool bonded)
{
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto logu = [&](double lo, double hi) { return lo * std::pow(hi / lo, U(rng)); };
  Trajectory t;
  t.ri = logu(1e-3, 1e-1);
  t.rj = t.ri * logu(0.3, 3.0);
  t.dt = 1e-5;
  t.mass = 2600 * M_PI * t.ri * t.rj;
  const double kn = logu(1e8, 1e11);
  t.p = params(kn, kn * logu(0.2, 1.0), logu(0.1, 1.0), bonded ? kn * 1e-6 * t.ri : 0.0,
               bonded ? kn * 1e-6 * t.ri * logu(0.5, 5.0) : 0.0, logu(0.01, 0.5), logu(0.01, 0.5));
  t.p.rolling = U(rng) < 0.8;
  const double rmin = std::min(t.ri, t.rj), d0 = rmin * logu(1e-6, 1e-3);
  const double amp = d0 * logu(0.1, 3.0), w = logu(0.02, 0.5), turn = logu(1e-7, 1e-3);
  const double common = turn * (U(rng) - 0.5), rel = turn * (U(rng) - 0.5);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    t.delta.push_back(d0 + amp * std::sin(w * k));
    t.dti.push_back(common + 0.5 * rel + 0.3 * turn * N(rng));
    t.dtj.push_back(common - 0.5 * rel + 0.3 * turn * N(rng));
  }
  return t;
}

inline planedem::PairGeometry geometry_of(const Trajectory &t)
{
  planedem::PairGeometry g;
  g.ri = t.ri;
  g.rj = t.rj;
  g.dt = t.dt;
  g.mean_mass = t.mass;
  return g;
}

// Steps the trajectory with the general kernel G (coefficients `pg`, state kept whole) and the
// fast kernel Fa (coefficients `pf`, state packed and unpacked in its own layout every step,
// as the adaptor stores it); returns the largest difference of the resultants and torques
// relative to the largest normal force.
template <class G, class Fa>
double largest_difference(const Trajectory &t, const planedem::ContactParams &pg,
                          const planedem::ContactParams &pf)
{
  planedem::PairGeometry g = geometry_of(t);
  planedem::ContactState a = planedem::first_touch(1.0, 0.0, t.delta[0] * 0.9), b = a;
  double worst = 0.0, scale = 0.0;
  for (size_t k = 0; k < t.delta.size(); ++k) {
    if (k > 0) {
      planedem::advance<G>(pg, t.ri, t.rj, a, t.dti[k], t.dtj[k], 1.0, 0.0);
      planedem::advance<Fa>(pf, t.ri, t.rj, b, t.dti[k], t.dtj[k], 1.0, 0.0);
    }
    g.delta = t.delta[k];
    const planedem::ContactResult ra = planedem::evaluate<G>(pg, g, a),
                                  rb = planedem::evaluate<Fa>(pf, g, b);
    double h[planedem::full_state_size];
    planedem::pack<Fa::tangential, Fa::cohesion>(b, h);
    b = planedem::unpack<Fa::tangential, Fa::cohesion>(h);
    scale = std::max(scale, std::fabs(ra.Fn));
    const double r = std::min(t.ri, t.rj);
    for (double d : {ra.Fn - rb.Fn, ra.Fs - rb.Fs, (ra.M - rb.M) / r, (ra.Ti - rb.Ti) / r,
                     (ra.Tj - rb.Tj) / r})
      worst = std::max(worst, std::fabs(d));
  }
  return scale > 0.0 ? worst / scale : 0.0;
}

// The largest difference over `count` random trajectories (every `bonded_every`-th bonded; 0:
// none), with the coefficients make(t) for both kernels.
template <class G, class Fa, class MakeParams>
double worst_over(unsigned seed, int count, int bonded_every, MakeParams &&make)
{
  std::mt19937_64 rng(seed);
  double worst = 0.0;
  for (int n = 0; n < count; ++n) {
    const Trajectory t = random_trajectory(rng, bonded_every > 0 && n % bonded_every == 0);
    const planedem::ContactParams z = make(t);
    worst = std::max(worst, largest_difference<G, Fa>(t, z, z));
  }
  return worst;
}

// the smallest approach of a trajectory relative to its first
inline double logu_spread(const Trajectory &t)
{
  double lo = t.delta[0];
  for (double d : t.delta)
    if (d > 0.0) lo = std::min(lo, d);
  return t.delta[0] / lo;
}

}    // namespace test_support
