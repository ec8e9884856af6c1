// The plane contact law of planedem (docs/model.md): distributed normal and tangential
// spring-dashpots on a contact segment between two discs, the contact-region rule
// (I u III) n II with a tensile limit, the point-wise friction/cohesion cap, and closed-form
// resultants. LAMMPS-free: plain structs in, plain structs out, no allocation.
//
// Frame: element i's. n from i to j, t = n turned +90 degrees, x along t.
// Force on i: -Fn n + Fs t (on j the opposite). Torques (counter-clockwise positive):
// Ti = M + r'_i Fs, Tj = -M + r'_j Fs.
#pragma once

#include "contact_state.h"
#include "interval_set.h"
#include "polynomial.h"
#include "trig.h"

#include <algorithm>
#include <cmath>

namespace planedem {

// Material parameters of one pair of element types (2D: per unit thickness).
struct ContactParams {
  double kn = 0.0;          // normal stiffness per unit area (pressure / length)
  double ks = 0.0;          // tangential stiffness per unit area
  double zeta_n = 0.0;      // normal damping ratio (paper's zeta_n)
  double zeta_s = 0.0;      // tangential damping ratio
  double mu = 0.0;          // friction coefficient
  double cohesion = 0.0;    // shear cohesion |c| >= 0
  double tension = 0.0;     // tensile strength >= 0: region II is f_n >= -tension
  // contacts that cannot hold tension keep their relative turn within the roll window (the
  // paper's rolling moment); false: they restart their plane every step (no rolling moment)
  bool rolling = true;
  // The modulus form (size-independent material): where modulus > 0, each contact takes
  // kn = modulus / (r_i + r_j) from its own radii and ks = kn / kratio (at_radii()); kn and ks
  // above are then unused.
  double modulus = 0.0;    // E* (pressure)
  double kratio = 0.0;     // kn / ks (> 0)
};

// The coefficients of one contact: those of its type pair, with the modulus form resolved for
// its radii (docs/model.md: kn = E* / (r_i + r_j), so that the bond stiffness kn b and the
// strength do not depend on the size of the elements).
inline ContactParams at_radii(const ContactParams &p, double ri, double rj)
{
  ContactParams q = p;
  if (p.modulus > 0.0) {
    q.kn = p.modulus / (ri + rj);
    q.ks = p.kratio > 0.0 ? q.kn / p.kratio : 0.0;
  }
  return q;
}

// What changes from step to step for one pair.
struct PairGeometry {
  double ri = 0.0, rj = 0.0;    // radii
  double delta = 0.0;           // approach: ri + rj - centre distance
  double mean_mass = 0.0;       // m of the damping law: mean of the two masses
  double dt = 0.0;              // timestep
  bool energy = true;           // compute the stored energy (LAMMPS: only when eflag asks)
};

enum ContactFlag : int {
  too_deep = 1,           // r'_i or r'_j <= 0: outside the model, nothing computed
  too_wide = 2,           // region reached |x| = min(ri, rj) and was clipped there
  region_overflow = 4,    // the region needed more pieces than it can store
  // overlap beyond the smaller radius: far outside the model (a parabolic gap of small
  // overlaps), where a fast impact would pass the discs through each other
  beyond_validity = 8
};

struct ContactResult {
  double Fn = 0.0, Fs = 0.0, M = 0.0;    // resultants, force of j on i
  double Ti = 0.0, Tj = 0.0;             // torques on i and j about their centres
  double width = 0.0;                    // total width of the contact region
  double damping_width = 0.0;            // b* the dashpots of this step were taken from
  double tension_width = 0.0;            // the part of it where f_n < 0
  double energy = 0.0;                   // elastic energy stored in the contact now
  double dissipated_damping = 0.0;       // dashpot work in this step (>= 0)
  double dissipated_slip = 0.0;          // frictional slip work in this step (>= 0)
  // Normal spring energy that left the contact with the parts of the region dropped in this
  // step (bond breakage, shrinking), minus that of the parts added (which appear with their
  // springs already strained): closes the energy balance of central contacts (docs).
  double released = 0.0;
  // Work the two elements did on the contact over this step, from the resultants at both ends
  // of the step (trapezoid) and the step's increments of delta and of the turns: F_n d(delta)
  // - M (d theta_i - d theta_j) - F_s (r'_i d theta_i + r'_j d theta_j). Kinetic energy plus
  // its sum is conserved; stored energy plus the dissipation counters falls short of it by the
  // work of the model's non-conservative kinematics (the moment of turning contacts). Valid on
  // the first evaluation of a step (re-evaluating starts the trapezoid from itself).
  double work = 0.0;
  double stiff_n = 0.0, stiff_s = 0.0, stiff_r = 0.0;    // kn*b, ks*b, kn*int x^2: timestep
  bool alive = false;     // the contact goes on (region not empty, or overlapping)
  bool broken = false;    // its region emptied now: the last piece torn off by the tensile limit
  int flags = 0;          // ContactFlag bits
};

// The law's dashpot per unit length, eta = zeta 2 sqrt(m k / b), for the damping ratio zeta, the
// stiffness k per unit length, the width b it is taken from and the mean mass m of the pair.
inline double dashpot_per_length(double zeta, double kk, double b, double mean_mass)
{
  return zeta * 2.0 * std::sqrt(mean_mass * kk / b);
}

// Compile-time feature set: a switched-off feature costs nothing.
template <bool Damping, bool Cohesion, bool Tangential, bool Plastic> struct Features {
  static constexpr bool damping = Damping;
  static constexpr bool cohesion = Cohesion;
  static constexpr bool tangential = Tangential;
  static constexpr bool plastic = Plastic;
};

// the x-independent part of u_s for the given turns
inline double s0_of(double rpi, double rpj, double sin_i, double sin_j)
{
  return -(rpi * sin_i + rpj * sin_j);
}

namespace detail {

  // {t : p(t) >= level} for a concave quadratic p (c[2] < 0): one interval or empty.
  inline Interval superlevel(const Poly &p, double level)
  {
    double r[2];
    if (real_roots(p.c[2], p.c[1], p.c[0] - level, r) != 2) return {};
    return {r[0], r[1]};
  }

  inline Poly linear(double c0, double c1)
  {
    return Poly::quadratic(c0, c1, 0.0);
  }

  // Adds the roots of the quadratic p lying strictly inside (a, b) to pts.
  inline void add_roots(const Poly &p, double a, double b, double *pts, int &n)
  {
    double r[2];
    const int k = real_roots(p.c[2], p.c[1], p.c[0], r);
    for (int m = 0; m < k; ++m)
      if (r[m] > a && r[m] < b) pts[n++] = r[m];
  }

  // Gauss-Legendre with 3 points: exact for integrands of degree <= 5. Every integrand of the
  // law is a product of two quadratics (or t times one), evaluated point-wise in the local
  // coordinate: no expanded products, no antiderivatives taken far from the region. The nodes
  // of a segment serve all the integrals taken over it.
  struct GaussNodes {
    double t[3], w[3];
  };

  inline GaussNodes gauss_nodes(double a, double b)
  {
    const double c = 0.5 * (a + b), h = 0.5 * (b - a), z = 0.7745966692414834 * h;
    return {{c - z, c, c + z}, {h * (5.0 / 9.0), h * (8.0 / 9.0), h * (5.0 / 9.0)}};
  }

  template <class Fn> inline double gauss3(double a, double b, Fn &&f)
  {
    const GaussNodes g = gauss_nodes(a, b);
    return g.w[0] * f(g.t[0]) + g.w[1] * f(g.t[1]) + g.w[2] * f(g.t[2]);
  }

  // Least-squares quadratic (coefficients of 1, t, t^2) over the region R from the moments
  // S[k] = integral of xi^k ds over R of the point-wise slip increment ds (docs/model.md, open
  // point 3), xi = (t - centre) / half the extent of R: the scaled coordinate keeps the normal
  // equations well conditioned whatever the region's size and position.
  inline void project_quadratic(const IntervalSet &R, const double S[3], double out[3])
  {
    out[0] = out[1] = out[2] = 0.0;
    if (R.empty()) return;
    const double centre = 0.5 * (R.lo() + R.hi()), half = 0.5 * (R.hi() - R.lo());
    if (!(half > 0.0)) return;
    double G[5] = {0, 0, 0, 0, 0};    // G[k] = integral of xi^k over R, in closed form
    for (int m = 0; m < R.n; ++m) {
      const double a = (R.piece[m].lo - centre) / half, b = (R.piece[m].hi - centre) / half;
      double pa = a, pb = b;
      for (int k = 0; k < 5; ++k) {
        G[k] += (pb - pa) * half / (k + 1);
        pa *= a;
        pb *= b;
      }
    }
    // solve [G0 G1 G2; G1 G2 G3; G2 G3 G4] c = S, falling back to lower degrees when singular
    double c[3] = {0, 0, 0};
    const double a00 = G[0], a01 = G[1], a02 = G[2], a11 = G[2], a12 = G[3], a22 = G[4];
    const double det3 = a00 * (a11 * a22 - a12 * a12) - a01 * (a01 * a22 - a12 * a02) +
                        a02 * (a01 * a12 - a11 * a02);
    const double det2 = a00 * a11 - a01 * a01;
    if (std::fabs(det3) > 1e-10 * G[0] * G[0] * G[0]) {
      c[0] = (S[0] * (a11 * a22 - a12 * a12) - a01 * (S[1] * a22 - a12 * S[2]) +
              a02 * (S[1] * a12 - a11 * S[2])) /
             det3;
      c[1] = (a00 * (S[1] * a22 - a12 * S[2]) - S[0] * (a01 * a22 - a12 * a02) +
              a02 * (a01 * S[2] - S[1] * a02)) /
             det3;
      c[2] = (a00 * (a11 * S[2] - S[1] * a12) - a01 * (a01 * S[2] - S[1] * a02) +
              S[0] * (a01 * a12 - a11 * a02)) /
             det3;
    } else if (std::fabs(det2) > 1e-10 * G[0] * G[0]) {
      c[0] = (S[0] * a11 - a01 * S[1]) / det2;
      c[1] = (a00 * S[1] - a01 * S[0]) / det2;
    } else if (G[0] > 0.0) {
      c[0] = S[0] / G[0];
    }
    // back to powers of t: xi = (t - centre) / half (centre is within the region's extent of
    // t = 0, so this stays well conditioned)
    const double u = 1.0 / half, v = -centre / half;
    out[0] = c[0] + c[1] * v + c[2] * v * v;
    out[1] = c[1] * u + 2.0 * c[2] * u * v;
    out[2] = c[2] * u * u;
  }

  // The width b* the damping of this step is taken from. The paper's rule is the region's
  // width one step before (lagged). Without one (first touch, an emptied region), or where the
  // lagged width is far below the region it would produce, b* is the width consistent with its
  // own damping: a root of excess(b) = width{f_n(b) >= 0} - b (docs/model.md, open point 1).
  // excess is positive for small b (a stiff dashpot) and <= 0 at the largest width the plane
  // allows (2 r_min), but not always monotone (a turning sliver can give three roots): the
  // root taken is the first one above the lagged width, the width the region grows into from
  // the step before. Found by a scan over a geometric grid, then bisection in log b. Returns 0
  // where even the stiffest dashpot compresses nothing (no consistent width).
  template <class WidthFor>
  inline double consistent_width(WidthFor &&width_for, double lagged, double rmin)
  {
    double lo = std::max(lagged, 1e-12 * rmin);
    const double top = 2.0 * rmin;
    if (!(width_for(lo) - lo > 0.0)) return 0.0;
    double hi = lo;
    do {    // width_for <= top, so the scan ends at top at the latest
      lo = hi;
      hi = std::min(top, hi * 3.1622776601683795);
    } while (hi < top && width_for(hi) - hi > 0.0);
    for (int it = 0; it < 50 && hi > lo * (1.0 + 1e-12); ++it) {
      const double mid = std::sqrt(lo * hi);
      (width_for(mid) - mid > 0.0 ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
  }

  // Stage 1, kinematics: where the plane lies and the normal displacement on it, now and one
  // step before, from the approach and the kept turns (docs/model.md).
  struct Kinematics {
    double kappa = 0.0, rmin = 0.0;
    double rpi = 0.0, rpj = 0.0, rpi0 = 0.0, rpj0 = 0.0;    // r' now and one step before
    SinOmc ti, tj, ti0, tj0;                                // the kept turns, now and before
    Poly un, dun;      // u_n now (with the normal offset N) and its change over the step, in t
    Interval plane;    // |x| <= r_min, in t
  };

  inline Kinematics kinematics(const PairGeometry &g, const ContactState &s)
  {
    Kinematics k;
    const double ri = g.ri, rj = g.rj, sum = ri + rj, xo = s.origin;
    k.kappa = sum / (ri * rj);
    k.rmin = std::min(ri, rj);
    const double inv = 1.0 / sum;
    k.rpi = ri - g.delta * rj * inv;
    k.rpj = rj - g.delta * ri * inv;
    k.rpi0 = ri - s.delta_prev * rj * inv;
    k.rpj0 = rj - s.delta_prev * ri * inv;
    k.ti = sin_omc(s.theta_i);
    k.tj = sin_omc(s.theta_j);
    k.ti0 = sin_omc(s.theta_i_prev);
    k.tj0 = sin_omc(s.theta_j_prev);
    // u_n(x) = delta - kappa x^2 / 2 - sin(ti) x - r'_i (1 - cos ti) + sin(tj) x
    //          - r'_j (1 - cos tj) + N, in t = x - xo; its change over the step, where the x^2
    // terms cancel
    const double n0 = g.delta - k.rpi * k.ti.omc - k.rpj * k.tj.omc, n1 = k.tj.sin - k.ti.sin;
    const double d0 = n0 - (s.delta_prev - k.rpi0 * k.ti0.omc - k.rpj0 * k.tj0.omc);
    const double d1 = n1 - (k.tj0.sin - k.ti0.sin);
    k.un = Poly::quadratic(n0 + (n1 - 0.5 * k.kappa * xo) * xo + s.normal[0],
                           n1 - k.kappa * xo + s.normal[1], -0.5 * k.kappa + s.normal[2]);
    k.dun = linear(d0 + d1 * xo, d1);
    k.plane = {-k.rmin - xo, k.rmin - xo};
    return k;
  }

  // Stage 2, the damping width b* (see consistent_width; docs/model.md, open point 1). Where
  // the lagged width stands, the region {f_n >= 0} its damping produces is found on the way
  // and handed on (`compressed`), so that the region rule need not find it again.
  struct DampingWidth {
    double bstar = 0.0;
    bool have_compressed = false;
    Interval compressed;    // {f_n >= 0} with the dashpot of bstar, where have_compressed
  };

  // eta / dt of a damping ratio zeta and stiffness kk for the width b
  inline double eta_over_dt(double zeta, double kk, double b, const PairGeometry &g)
  {
    return dashpot_per_length(zeta, kk, b, g.mean_mass) / g.dt;
  }

  template <class F>
  inline DampingWidth damping_width(const ContactParams &p, const PairGeometry &g,
                                    const Kinematics &k, double lagged, bool regrow)
  {
    DampingWidth out;
    double elastic = -1.0;    // width of {u_n >= 0}, found once when first needed
    auto elastic_width = [&]() {
      if (elastic < 0.0) elastic = intersect(superlevel(k.un, 0.0), k.plane).width();
      return elastic;
    };
    double bstar = lagged;
    if constexpr (F::damping) {
      if (p.zeta_n > 0.0 && g.dt > 0.0 && regrow) {
        auto compressed_for = [&](double b) {    // {f_n >= 0}, eta from b
          return superlevel(p.kn * k.un + eta_over_dt(p.zeta_n, p.kn, b, g) * k.dun, 0.0);
        };
        auto width_for = [&](double b) {    // its width on the plane
          return intersect(compressed_for(b), k.plane).width();
        };
        // The lagged width stands unless it is far below the region it produces: more than ten
        // times (a torn sliver pushed back into compression: eta ~ b*^-1/2 from b* = 1e-8 m
        // gave 2600 times the force of a fresh contact), or more than twice where no point of
        // the face is elastically compressed (a sliver turning across an open gap).
        bool lagged_ok = bstar > 0.0;
        if (lagged_ok) {
          const Interval I = compressed_for(bstar);
          const double produced = intersect(I, k.plane).width();
          lagged_ok =
              !(produced > 10.0 * bstar || (produced > 2.0 * bstar && !(elastic_width() > 0.0)));
          out.have_compressed = lagged_ok;
          out.compressed = I;
        }
        if (!lagged_ok) {
          const double b = consistent_width(width_for, std::max(bstar, 0.0), k.rmin);
          bstar = b > 0.0 ? std::max(b, bstar) : elastic_width();
        }
      }
    }
    if (!(bstar > 0.0)) bstar = elastic_width();
    out.bstar = bstar;
    return out;
  }

  // Normal spring energy that the parts of the region dropped in this step take away, minus
  // what the parts added bring without work: k_n u0 u / 2 for both, u0 and u the strains one
  // step before and now. (A dropped part held k_n u0^2 / 2 and took the trapezoid's
  // k_n u0 (u - u0) / 2 of work during the step; an added part holds k_n u^2 / 2 and took
  // k_n u (u - u0) / 2.) With the strain of either end instead the balance of a tearing bond
  // converged only as dt.
  inline double released_energy(double kn, const Kinematics &k, const IntervalSet &before,
                                const IntervalSet &now)
  {
    const Poly un0 = k.un - k.dun;
    double released = 0.0;
    auto spring = [&](double t) { return un0(t) * k.un(t); };
    if (before.n == 1 && now.n == 1) {
      // dropped minus added = int over before - int over now = int_a0^a + int_b^b0, oriented:
      // two slivers at the ends, without asking which end grew (a single-piece region: every
      // contact without cohesion)
      const Interval &b0 = before.piece[0], &b1 = now.piece[0];
      return 0.5 * kn * (gauss3(b0.lo, b1.lo, spring) + gauss3(b1.hi, b0.hi, spring));
    }
    for (int m = 0; m < before.n; ++m)
      now.for_each_outside(before.piece[m],
                           [&](double a, double b) { released += gauss3(a, b, spring); });
    for (int m = 0; m < now.n; ++m)
      before.for_each_outside(now.piece[m],
                              [&](double a, double b) { released -= gauss3(a, b, spring); });
    return 0.5 * kn * released;
  }

  // Stage 4, normal resultants over the region: F_n, the moment about t = 0, int x^2, energy
  // and dashpot work.
  struct NormalResultants {
    double Fn = 0.0, Mt = 0.0, width = 0.0, X2 = 0.0, compressed = 0.0;
    double energy = 0.0, dissipated = 0.0;
  };

  template <class F>
  inline NormalResultants normal_resultants(const IntervalSet &R, const Interval &region_I,
                                            const Poly &fn, const Poly &un, const Poly &dashpot_n,
                                            const Poly &dun, double xo, bool energy)
  {
    NormalResultants r;
    for (int m = 0; m < R.n; ++m) {
      const double a = R.piece[m].lo, b = R.piece[m].hi;
      const GaussNodes q = gauss_nodes(a, b);
      for (int k = 0; k < 3; ++k) {
        const double t = q.t[k], w = q.w[k], f = fn(t);
        r.Fn += w * f;
        r.Mt += w * f * t;
        if (energy) {
          const double u = un(t);
          r.energy += w * u * u;
        }
        if constexpr (F::damping) r.dissipated += w * dashpot_n(t) * dun(t);
      }
      r.width += b - a;
      const double xa = a + xo, xb = b + xo;
      r.X2 += (xb * xb * xb - xa * xa * xa) / 3.0;
      r.compressed += intersect(R.piece[m], region_I).width();
    }
    return r;
  }

  // Stage 5, tangential: the point-wise cap |f_s| <= c + mu f_n (c where f_n <= 0) on the
  // spring-dashpot, integrated piece by piece between the break points of its branches.
  struct TangentialResult {
    double Fs = 0.0, energy = 0.0, dissipated_damping = 0.0, dissipated_slip = 0.0;
    double slip_moments[3] = {0.0, 0.0, 0.0};    // S[k] of project_quadratic
    bool gross_sliding = false;                  // every point of the region at the cap
  };

  // sorts the interior points v[1 .. n-2] of a short list whose ends are v[0] and v[n-1]
  inline void sort_interior(double *v, int n)
  {
    for (int q = 2; q < n - 1; ++q)
      for (int r = q; r > 1 && v[r] < v[r - 1]; --r) std::swap(v[r], v[r - 1]);
  }

  // (t0, t1) is wider than round-off: segments of a few ulp (two break points that coincide
  // but for rounding) carry nothing and have no well-defined branch at their midpoint
  inline bool wide(double t0, double t1)
  {
    return t1 - t0 > 1e-15 * std::max(std::fabs(t0), std::fabs(t1));
  }

  // the branch of clamp(v, -cap, cap) at tm
  inline Poly clamp_branch(const Poly &v, const Poly &cap, double tm)
  {
    const double vm = v(tm), capm = cap(tm);
    return vm > capm ? cap : (vm < -capm ? -1.0 * cap : v);
  }

  // |q| <= c on [a, b]: at both ends, and at the extremum where it lies inside (found without a
  // division: q' changes sign there, and q(v) = c0 - c1^2 / (4 c2))
  inline bool within(const Poly &q, double c, double a, double b)
  {
    if (!(std::fabs(q(a)) <= c && std::fabs(q(b)) <= c)) return false;
    const double da = 2.0 * q.c[2] * a + q.c[1], db = 2.0 * q.c[2] * b + q.c[1];
    if (!((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))) return true;    // monotone
    return std::fabs(4.0 * q.c[2] * q.c[0] - q.c[1] * q.c[1]) <= 4.0 * std::fabs(q.c[2]) * c;
  }

  // `compressed` is {f_n >= 0}, the region rule's part I: f_n changes sign at its ends.
  // `stuck_path` false takes the general path where the stuck bond's would do (for its test).
  template <class F>
  inline TangentialResult tangential(const ContactParams &p, const IntervalSet &R, const Poly &fn,
                                     const Interval &compressed, const Poly &spring_trial,
                                     const Poly &dashpot_s, const Poly &dus, bool energy,
                                     bool stuck_path = true)
  {
    TangentialResult out;
    const double coh = F::cohesion ? p.cohesion : 0.0;
    const Poly coh_p = linear(coh, 0.0);
    const Poly cap_c = coh_p + p.mu * fn;    // cap where f_n > 0
    // slip plastic: the spring is held at the cap point by point and the dashpot acts only
    // within it, f_s = clamp(clamp(spring) + dashpot), so a point that slid keeps its spring at
    // the cap when the motion stops. slip elastic (the paper's literal rule): f_s =
    // clamp(spring + dashpot), nothing remembered.
    const Poly total = spring_trial + dashpot_s;
    const double centre = 0.5 * (R.lo() + R.hi()), half = 0.5 * (R.hi() - R.lo());
    const double inv = half > 0.0 ? 1.0 / half : 0.0;
    out.gross_sliding = R.n > 0;

    // one segment on which every branch is fixed: its integrals
    auto segment = [&](double t0, double t1, const Poly &spring, const Poly &f) {
      // the dashpot's work: all of it in the literal mode, the part within the cap here
      const Poly damper = F::plastic ? f - spring : dashpot_s;
      const Poly dslip = (1.0 / p.ks) * (spring_trial - spring);    // point-wise slip
      const bool slips =
          F::plastic && (dslip.c[0] != 0.0 || dslip.c[1] != 0.0 || dslip.c[2] != 0.0);
      const GaussNodes g = gauss_nodes(t0, t1);
      for (int k = 0; k < 3; ++k) {
        const double t = g.t[k], w = g.w[k], sp = spring(t);
        out.Fs += w * f(t);
        if (energy) out.energy += w * sp * sp;
        if constexpr (F::damping) out.dissipated_damping += w * damper(t) * dus(t);
        if (slips) {
          const double ds = dslip(t), xi = (t - centre) * inv, wds = w * ds;
          out.dissipated_slip += wds * sp;
          out.slip_moments[0] += wds;
          out.slip_moments[1] += wds * xi;
          out.slip_moments[2] += wds * xi * xi;
        }
      }
    };

    // (t0, t1) under one cap: split where a branch of the clamps changes. Plastic: first the
    // zones of the spring (stuck: |spring trial| <= cap, or held at +cap or -cap), then within
    // each zone the crossings of the force's clamp that can occur there: spring + dashpot = +-cap
    // where stuck; dashpot = 0 and dashpot = -+2 cap where held at +-cap.
    auto capped = [&](double t0, double t1, const Poly &cap) {
      if constexpr (F::plastic) {
        double z[6];
        int nz = 0;
        z[nz++] = t0;
        add_roots(spring_trial - cap, t0, t1, z, nz);
        add_roots(spring_trial + cap, t0, t1, z, nz);
        z[nz++] = t1;
        sort_interior(z, nz);
        for (int q = 0; q + 1 < nz; ++q) {
          const double z0 = z[q], z1 = z[q + 1];
          if (!wide(z0, z1)) continue;
          const double zm = 0.5 * (z0 + z1), stm = spring_trial(zm), capm = cap(zm);
          const int held = stm > capm ? 1 : (stm < -capm ? -1 : 0);
          const Poly spring = held == 0 ? spring_trial : (held > 0 ? cap : -1.0 * cap);
          double pts[6];
          int np = 0;
          pts[np++] = z0;
          if (held == 0) {
            if constexpr (F::damping) {    // without dashpots the force is the stuck spring
              add_roots(total - cap, z0, z1, pts, np);
              add_roots(total + cap, z0, z1, pts, np);
            }
            out.gross_sliding = false;
          } else if constexpr (F::damping) {
            // held at +cap, the force leaves the cap only where the (linear) dashpot pulls
            // back, d < 0: where d >= 0 at both ends of the zone, f = cap throughout
            const double d0 = dashpot_s(z0), d1 = dashpot_s(z1);
            if (held > 0 ? (d0 < 0.0 || d1 < 0.0) : (d0 > 0.0 || d1 > 0.0)) {
              add_roots(dashpot_s, z0, z1, pts, np);
              add_roots(held > 0 ? dashpot_s + 2.0 * cap : dashpot_s - 2.0 * cap, z0, z1, pts, np);
            }
          }
          pts[np++] = z1;
          sort_interior(pts, np);
          for (int r = 0; r + 1 < np; ++r) {
            const double s0 = pts[r], s1 = pts[r + 1];
            if (!wide(s0, s1)) continue;
            segment(s0, s1, spring, clamp_branch(spring + dashpot_s, cap, 0.5 * (s0 + s1)));
          }
        }
      } else {
        double pts[6];
        int np = 0;
        pts[np++] = t0;
        add_roots(total - cap, t0, t1, pts, np);
        add_roots(total + cap, t0, t1, pts, np);
        pts[np++] = t1;
        sort_interior(pts, np);
        for (int r = 0; r + 1 < np; ++r) {
          const double s0 = pts[r], s1 = pts[r + 1];
          if (!wide(s0, s1)) continue;
          const double sm = 0.5 * (s0 + s1);
          const Poly f = clamp_branch(total, cap, sm);
          if (std::fabs(total(sm)) <= cap(sm)) out.gross_sliding = false;
          segment(s0, s1, f - dashpot_s, f);
        }
      }
    };

    // A bond whose spring and force stay within the cohesion c over the whole region is stuck
    // throughout (the cap, c + mu f_n where f_n > 0, is never below c): nothing splits its
    // pieces. The general path gives the same integrals, split at the ends of {f_n >= 0}.
    if constexpr (F::cohesion) {
      if (stuck_path && coh > 0.0 && R.n > 0 && within(spring_trial, coh, R.lo(), R.hi()) &&
          within(total, coh, R.lo(), R.hi())) {
        out.gross_sliding = false;
        for (int m = 0; m < R.n; ++m)
          if (wide(R.piece[m].lo, R.piece[m].hi))
            segment(R.piece[m].lo, R.piece[m].hi, spring_trial, total);
        return out;
      }
    }

    for (int m = 0; m < R.n; ++m) {
      const double a = R.piece[m].lo, b = R.piece[m].hi;
      // the cap is c + mu f_n where f_n > 0 and c elsewhere: split the piece where f_n changes
      // sign, at the ends of {f_n >= 0} (without cohesion the region is that set: no end inside)
      double pts[4];
      int np = 0;
      pts[np++] = a;
      if constexpr (F::cohesion) {
        if (!compressed.empty()) {
          if (compressed.lo > a && compressed.lo < b) pts[np++] = compressed.lo;
          if (compressed.hi > a && compressed.hi < b) pts[np++] = compressed.hi;
        }
      }
      pts[np++] = b;
      for (int q = 0; q + 1 < np; ++q) {
        const double t0 = pts[q], t1 = pts[q + 1];
        if (!wide(t0, t1)) continue;
        capped(t0, t1, fn(0.5 * (t0 + t1)) > 0.0 ? cap_c : coh_p);
      }
    }
    return out;
  }

  // Stage 2 and its consequence, the normal force profile: whether the region may re-form, the
  // damping width b* and the dashpots it gives, f_n = k_n u_n + eta_n du_n / dt.
  struct NormalLaw {
    bool regrow = true;
    double bstar = 0.0, eta_n_dt = 0.0, eta_s_dt = 0.0;    // eta / dt, and the b* it comes from
    bool have_compressed = false;
    Interval compressed;    // {f_n >= 0}, where the damping width found it on the way
    Poly dashpot_n, fn;
  };

  template <class F>
  inline NormalLaw normal_law(const ContactParams &p, const PairGeometry &g, const Kinematics &k,
                              const ContactState &s)
  {
    NormalLaw n;
    // An overlapping pair whose region emptied (width_prev == 0, not first touch) re-forms its
    // region only while the elements approach: while they separate, the dashpot tension that
    // emptied it would empty it again, and the lagged damping law would make the region flicker
    // on and off from step to step (docs/model.md, open point 8).
    const bool dormant = s.width_prev == 0.0 && s.region.empty();
    n.regrow = !dormant || k.dun(-s.origin) > 0.0;
    if constexpr (F::damping) {
      const DampingWidth dw = damping_width<F>(p, g, k, s.width_prev, n.regrow);
      n.bstar = dw.bstar;
      n.have_compressed = dw.have_compressed;
      n.compressed = dw.compressed;
      if (n.bstar > 0.0 && g.dt > 0.0) {
        n.eta_n_dt = eta_over_dt(p.zeta_n, p.kn, n.bstar, g);
        n.eta_s_dt = eta_over_dt(p.zeta_s, p.ks, n.bstar, g);
      }
    }
    n.dashpot_n = n.eta_n_dt * k.dun;
    n.fn = p.kn * k.un + n.dashpot_n;
    return n;
  }

  // Stage 3, the contact region (I u III) n II = I u (III n II), since I lies inside II: I the
  // compressed part {f_n >= 0}, II the part within the tensile limit {f_n >= -T}, III the region
  // one step before. Clipped to the plane |x| <= r_min; with the normal spring energy that the
  // change of region releases.
  struct Region {
    IntervalSet R;
    Interval compressed;    // I
    int flags = 0;          // too_wide, region_overflow
    double released = 0.0;
  };

  template <class F>
  inline Region region_rule(const ContactParams &p, const Kinematics &k, const NormalLaw &n,
                            const IntervalSet &before)
  {
    Region out;
    out.compressed =
        !n.regrow ? Interval{} : (n.have_compressed ? n.compressed : superlevel(n.fn, 0.0));
    IntervalSet &R = out.R;
    bool overflowed = false;
    if constexpr (F::cohesion) {
      R = before;
      R.intersect_with(superlevel(n.fn, -p.tension));
      overflowed = R.unite_with(out.compressed);
    } else if (!out.compressed.empty()) {    // R = I
      R.n = 1;
      R.piece[0] = out.compressed;
    }
    if (R.lo() < k.plane.lo || R.hi() > k.plane.hi) {
      out.flags |= too_wide;
      R.intersect_with(k.plane);
    }
    if (overflowed) out.flags |= region_overflow;
    out.released = released_energy(p.kn, k, before, R);
    return out;
  }

  // Stage 5a, the tangential displacement on the plane and the spring it loads:
  // u_s(x) = (1 - cos ti) x - r'_i sin ti - (1 - cos tj) x - r'_j sin tj, at the faces' total
  // turns: the kept ones plus the common turn that re-anchoring keeps as an angle
  // (contact_state.h), so that u_s is the paper's function of (delta, theta). The spring trial
  // is k_s (u_s - s), the offset s holding what re-anchoring moved out of the rotations plus the
  // plastic slip.
  struct ShearDisplacement {
    Poly spring_trial, dus;    // k_s (u_s - s) and the change of u_s over the step, in t
  };

  inline ShearDisplacement shear_displacement(const ContactParams &p, const Kinematics &k,
                                              const ContactState &s)
  {
    SinOmc ui = k.ti, uj = k.tj, ui0 = k.ti0, uj0 = k.tj0;
    if (s.common != 0.0) {
      // sin and 1 - cos of theta + common by the addition theorems (one sine pair for all)
      const SinOmc c = sin_omc(s.common);
      auto turned = [&](SinOmc &a) {
        const SinOmc a0 = a;
        a.sin = a0.sin * (1.0 - c.omc) + (1.0 - a0.omc) * c.sin;
        a.omc = a0.omc + c.omc - a0.omc * c.omc + a0.sin * c.sin;
      };
      turned(ui);
      turned(uj);
      turned(ui0);
      turned(uj0);
    }
    const double xo = s.origin;
    const double s0 = s0_of(k.rpi, k.rpj, ui.sin, uj.sin), s1 = ui.omc - uj.omc;
    const double s00 = s0_of(k.rpi0, k.rpj0, ui0.sin, uj0.sin), s10 = ui0.omc - uj0.omc;
    ShearDisplacement out;
    out.dus = linear((s0 - s00) + (s1 - s10) * xo, s1 - s10);
    out.spring_trial = p.ks * (linear(s0 + s1 * xo, s1) -
                               Poly::quadratic(s.slip_prev[0], s.slip_prev[1], s.slip_prev[2]));
    return out;
  }

  // Stage 5c, the offset after this step: the one the step started from plus the least-squares
  // quadratic of the point-wise plastic slip (docs/model.md, open point 3).
  template <class F>
  inline void slip_after(const IntervalSet &R, const double before[3], const TangentialResult &tr,
                         double after[3])
  {
    for (int m = 0; m < 3; ++m) after[m] = before[m];
    if constexpr (F::plastic) {
      const double *S = tr.slip_moments;
      if (S[0] != 0.0 || S[1] != 0.0 || S[2] != 0.0) {
        double ds[3];
        project_quadratic(R, S, ds);
        for (int m = 0; m < 3; ++m) after[m] = before[m] + ds[m];
      }
    }
  }

  // The work the two elements did on the contact over the step (ContactResult::work): the
  // trapezoid of the resultants at both ends of the step (the state holds those of the last
  // evaluation) over the step's increments of delta and of the turns.
  inline double work_of(const ContactResult &now, const Kinematics &k, const ContactState &s)
  {
    const double dd = s.delta - s.delta_prev, dti = s.theta_i - s.theta_i_prev,
                 dtj = s.theta_j - s.theta_j_prev;
    return 0.5 * ((now.Fn + s.Fn_last) * dd - (now.M + s.M_last) * (dti - dtj) -
                  (now.Fs * k.rpi + s.Fs_last * k.rpi0) * dti -
                  (now.Fs * k.rpj + s.Fs_last * k.rpj0) * dtj);
  }

}    // namespace detail

// Stage 6, re-anchoring (docs/model.md): the next step starts from a new reference that keeps
// the displacements of the contact's material points, computed from the state
// the last evaluation left (the region, the turns, whether it slid) and applied by advance().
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
template <class F>
inline Reanchor reanchor_of(const ContactParams &p, double ri, double rj, const ContactState &s)
{
  using detail::linear;
  Reanchor r;
  const double ti = s.theta_i, tj = s.theta_j, xo = s.origin, sum = ri + rj, inv = 1.0 / sum;
  const double rpi = ri - s.delta * rj * inv, rpj = rj - s.delta * ri * inv;
  const bool has_normal = s.normal[0] != 0.0 || s.normal[1] != 0.0 || s.normal[2] != 0.0;
  if (!(ti != 0.0 || tj != 0.0 || has_normal || s.common != 0.0)) return r;
  if (!(rpi > 0.0 && rpj > 0.0)) return r;    // too deep: nothing was evaluated
  const bool has_region = !s.region.empty();
  const double width = s.region.width();
  const bool gross_sliding = s.sliding != 0.0;
  // a bond: a pair that can hold tension and has a region, compressed or not (a bond that is
  // fully compressed for a moment keeps its bending)
  const bool bond = F::cohesion && p.tension > 0.0 && has_region;
  // every contact with a region keeps its relative turn within the roll window: the paper's
  // moment of the distributed normal force, which bends bonds and resists rolling (unless the
  // rolling moment is switched off for contacts that cannot hold tension)
  const bool turns = has_region && (bond || p.rolling);
  // the turns without the common one: the relative turn that bends (and rolls) the contact
  const double common = (rpi * ti + rpj * tj) / (rpi + rpj);
  const double bent_i = ti - common, bent_j = tj - common;
  // how far the faces rolled: r'_i bent_i = -r'_j bent_j. Past the region's width, a bond
  // moves its reference with its material; a contact that cannot hold tension restarts its
  // plane (the material rolling in arrives undeformed: carrying the offset to it made the
  // normal force of a disc rolling for 20 rad grow 200 times)
  const bool rolled_off = turns && std::fabs(rpi * bent_i) > width;
  const double keep_i = turns && !rolled_off ? bent_i : 0.0;
  const double keep_j = turns && !rolled_off ? bent_j : 0.0;
  // the common turn goes on as an angle while some point sticks; under gross sliding (and
  // without a tangential spring or a region) it moves into the offset
  const double keep_common =
      F::tangential && has_region && !gross_sliding ? s.common + common : 0.0;
  if (!(keep_i != ti || keep_j != tj || keep_common != s.common || (!bond && has_normal))) return r;
  r.active = true;
  r.theta_i = keep_i;
  r.theta_j = keep_j;
  r.common = keep_common;
  // slip offset less the tangential displacement that the new reference no longer carries:
  // u_s at the total turns (ti + common, tj + common) less u_s at the new ones, with
  // u_s = a + b x = (a + b xo) + b t. Zero while the relative and the common turn are both
  // kept (the totals are the same); nothing to keep without tangential springs.
  double ca = 0.0, cb = 0.0;
  if (F::tangential && !(turns && !rolled_off && keep_common != 0.0)) {
    const SinOmc ai = sin_omc(ti + s.common), aj = sin_omc(tj + s.common);
    const SinOmc ni = sin_omc(keep_i + keep_common), nj = sin_omc(keep_j + keep_common);
    ca = s0_of(rpi, rpj, ai.sin, aj.sin) - s0_of(rpi, rpj, ni.sin, nj.sin);
    cb = (ai.omc - aj.omc) - (ni.omc - nj.omc);
  }
  Poly slip = Poly::quadratic(s.slip[0], s.slip[1], s.slip[2]) - linear(ca + cb * xo, cb);
  // without a region there is no tangential spring: nothing to keep
  if (!has_region) slip = Poly();
  // a bond keeps its normal offset, other contacts drop it
  Poly normal = bond ? Poly::quadratic(s.normal[0], s.normal[1], s.normal[2]) : Poly();
  double shift = 0.0;
  if (rolled_off && bond) {
    // the turns being dropped are the bent ones (the common turn is gone already)
    const SinOmc bi = sin_omc(bent_i), bj = sin_omc(bent_j);
    // material at old x is now at x + shift: the mean tangential move of the two faces
    shift = 0.5 * (rpi * bi.sin - rpj * bj.sin);
    // N_new(x) = q(x - shift) + kappa x^2 / 2, q = u_n - delta in the old labels (kept turns
    // only: the common turn's parting of the faces is not carried), written in the new local
    // coordinate t' = x - (xo + shift): the kappa terms leave a linear part
    const double A = -rpi * bi.omc - rpj * bj.omc;
    const double B = bj.sin - bi.sin;
    const double kappa = sum / (ri * rj);
    normal = Poly::quadratic(A + B * xo + kappa * (xo + 0.5 * shift) * shift + s.normal[0],
                             B + kappa * shift + s.normal[1], s.normal[2]);
  }
  for (int m = 0; m < 3; ++m) {
    r.slip[m] = slip.c[m];
    r.normal[m] = normal.c[m];
  }
  r.shift = shift;
  return r;
}

// advance() with the re-anchoring of the contact's last evaluation.
template <class F>
inline void advance(const ContactParams &p, double ri, double rj, ContactState &s, double rot_i,
                    double rot_j, double nx, double ny)
{
  advance(s, reanchor_of<F>(p, ri, rj, s), rot_i, rot_j, nx, ny);
}

// One evaluation of the law. `s` holds the step before (see advance()) on entry and the
// current step on return: region, slip and delta. Calling it again with the same inputs and
// the returned state gives the same result (the region rule is idempotent).
//
// Everything on the plane is computed in the local coordinate t = x - s.origin (the region and
// the offsets are stored in it). The stages run in the model's order: kinematics, damping
// width, region rule, normal resultants, tangential cap and slip, work, re-anchoring.
template <class F>
ContactResult evaluate(const ContactParams &p, const PairGeometry &g, ContactState &s)
{
  ContactResult out;
  s.delta = g.delta;
  const detail::Kinematics k = detail::kinematics(g, s);
  if (g.delta > k.rmin) out.flags |= beyond_validity;
  if (!(k.rpi > 0.0 && k.rpj > 0.0)) {
    out.flags |= too_deep;
    out.alive = true;
    return out;
  }
  const detail::NormalLaw n = detail::normal_law<F>(p, g, k, s);
  out.damping_width = n.eta_n_dt > 0.0 || n.eta_s_dt > 0.0 ? n.bstar : 0.0;

  const detail::Region region = detail::region_rule<F>(p, k, n, s.region);
  const IntervalSet &R = region.R;
  const bool had_region = !s.region.empty();
  s.region = R;
  out.flags |= region.flags;
  out.released = region.released;

  const detail::NormalResultants nr = detail::normal_resultants<F>(
      R, region.compressed, n.fn, k.un, n.dashpot_n, k.dun, s.origin, g.energy);
  out.Fn = nr.Fn;
  out.width = nr.width;
  out.M = nr.Mt + s.origin * nr.Fn;    // M = int f_n x dx = int f_n t dt + xo F_n
  out.tension_width = std::max(0.0, nr.width - nr.compressed);
  out.energy = 0.5 * p.kn * nr.energy;
  out.dissipated_damping = nr.dissipated;
  out.stiff_n = p.kn * nr.width;
  out.stiff_r = p.kn * nr.X2;

  bool gross_sliding = false;
  if constexpr (F::tangential) {
    if (p.ks > 0.0) {
      const detail::ShearDisplacement us = detail::shear_displacement(p, k, s);
      const detail::TangentialResult tr = detail::tangential<F>(
          p, R, n.fn, region.compressed, us.spring_trial, n.eta_s_dt * us.dus, us.dus, g.energy);
      out.Fs = tr.Fs;
      out.energy += tr.energy / (2.0 * p.ks);
      out.dissipated_damping += tr.dissipated_damping;
      out.dissipated_slip = tr.dissipated_slip;
      out.stiff_s = p.ks * nr.width;
      gross_sliding = tr.gross_sliding;
      detail::slip_after<F>(R, s.slip_prev, tr, s.slip);
    }
  }

  out.Ti = out.M + k.rpi * out.Fs;
  out.Tj = -out.M + k.rpj * out.Fs;
  out.work = detail::work_of(out, k, s);
  s.Fn_last = out.Fn;
  s.Fs_last = out.Fs;
  s.M_last = out.M;
  out.alive = !R.empty() || g.delta > 0.0;
  out.broken = had_region && R.empty() && F::cohesion && p.tension > 0.0;
  if constexpr (F::tangential) s.sliding = gross_sliding ? 1.0 : 0.0;
  return out;
}

}    // namespace planedem
