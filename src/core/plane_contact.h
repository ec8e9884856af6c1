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
};

// What changes from step to step for one pair.
struct PairGeometry {
  double ri = 0.0, rj = 0.0;    // radii
  double delta = 0.0;           // approach: ri + rj - centre distance
  double mean_mass = 0.0;       // m of the damping law: mean of the two masses
  double dt = 0.0;              // timestep
  bool energy = true;           // compute the stored energy (LAMMPS: only when eflag asks)
};

enum ContactFlag : int {
  too_deep = 1,          // r'_i or r'_j <= 0: outside the model, nothing computed
  too_wide = 2,          // region reached |x| = min(ri, rj) and was clipped there
  region_overflow = 4    // the region needed more pieces than it can store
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

// Compile-time feature set: a switched-off feature costs nothing.
template <bool Damping, bool Cohesion, bool Tangential, bool Plastic> struct Features {
  static constexpr bool damping = Damping;
  static constexpr bool cohesion = Cohesion;
  static constexpr bool tangential = Tangential;
  static constexpr bool plastic = Plastic;
};

namespace detail {

  inline double one_minus_cos(double t)
  {
    const double s = std::sin(0.5 * t);
    return 2.0 * s * s;
  }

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
  // law is a product of two quadratics (or x times one), evaluated point-wise in the local
  // coordinate: no expanded products, no antiderivatives taken far from the region.
  template <class Fn> inline double gauss3(double a, double b, Fn &&f)
  {
    const double c = 0.5 * (a + b), h = 0.5 * (b - a), z = 0.7745966692414834 * h;
    return h * ((5.0 / 9.0) * (f(c - z) + f(c + z)) + (8.0 / 9.0) * f(c));
  }

  // The point-wise slip increment is stored as its least-squares projection onto quadratics
  // over the region (docs/model.md, open point 3). Moments are taken in the scaled coordinate
  // xi = (t - centre) / half-extent of the region, which keeps the normal equations well
  // conditioned whatever the region's size and position.
  inline void scaled_frame(const IntervalSet &R, double &centre, double &half)
  {
    centre = 0.5 * (R.lo() + R.hi());
    half = 0.5 * (R.hi() - R.lo());
  }

  // S[k] += integral over [t0, t1] of xi^k p(t) dt
  inline void add_moments(const Poly &p, double t0, double t1, const IntervalSet &R, double S[3])
  {
    double centre, half;
    scaled_frame(R, centre, half);
    const double inv = 1.0 / half;
    S[0] += gauss3(t0, t1, [&](double t) { return p(t); });
    S[1] += gauss3(t0, t1, [&](double t) { return (t - centre) * inv * p(t); });
    S[2] += gauss3(t0, t1, [&](double t) {
      const double xi = (t - centre) * inv;
      return xi * xi * p(t);
    });
  }

  // Least-squares quadratic (coefficients of 1, t, t^2) from the moments S of add_moments.
  inline void project_quadratic(const IntervalSet &R, const double S[3], double out[3])
  {
    out[0] = out[1] = out[2] = 0.0;
    if (R.empty()) return;
    double centre, half;
    scaled_frame(R, centre, half);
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

}    // namespace detail

// the x-independent part of u_s for the given turns
inline double s0_of(double rpi, double rpj, double sin_i, double sin_j)
{
  return -(rpi * sin_i + rpj * sin_j);
}

// One evaluation of the law. `s` holds the step before (see advance()) on entry and the
// current step on return: region, slip and delta. Calling it again with the same inputs and
// the returned state gives the same result (the region rule is idempotent).
//
// Everything on the plane is computed in the local coordinate t = x - s.origin (the region and
// the offsets are stored in it).
template <class F>
ContactResult evaluate(const ContactParams &p, const PairGeometry &g, ContactState &s)
{
  using detail::gauss3;
  using detail::linear;
  using detail::one_minus_cos;
  ContactResult out;

  const double ri = g.ri, rj = g.rj, sum = ri + rj;
  const double kappa = sum / (ri * rj);
  const double rmin = std::min(ri, rj);
  const double delta = g.delta;
  const double xo = s.origin;
  s.delta = delta;

  // plane position, now and one step before
  const double rpi = ri - delta * rj / sum, rpj = rj - delta * ri / sum;
  const double rpi0 = ri - s.delta_prev * rj / sum, rpj0 = rj - s.delta_prev * ri / sum;
  if (!(rpi > 0.0 && rpj > 0.0)) {
    out.flags |= too_deep;
    out.alive = true;
    return out;
  }

  const double ti = s.theta_i, tj = s.theta_j, ti0 = s.theta_i_prev, tj0 = s.theta_j_prev;
  const double sti = std::sin(ti), stj = std::sin(tj), sti0 = std::sin(ti0), stj0 = std::sin(tj0);
  const double cti = one_minus_cos(ti), ctj = one_minus_cos(tj);
  const double cti0 = one_minus_cos(ti0), ctj0 = one_minus_cos(tj0);

  // u_n(x) = delta - kappa x^2 / 2 - sin(ti) x - r'_i (1 - cos ti) + sin(tj) x - r'_j (1 - cos tj)
  //          + N   (the normal offset of a re-anchored bond; constant over the step)
  // in t = x - xo; its change over the step, where the x^2 terms cancel
  const double n0 = delta - rpi * cti - rpj * ctj, n1 = stj - sti;
  const double d0 = n0 - (s.delta_prev - rpi0 * cti0 - rpj0 * ctj0), d1 = n1 - (stj0 - sti0);
  const Poly un = Poly::quadratic(n0 + (n1 - 0.5 * kappa * xo) * xo + s.normal[0],
                                  n1 - kappa * xo + s.normal[1], -0.5 * kappa + s.normal[2]);
  const Poly dun = linear(d0 + d1 * xo, d1);
  const Interval plane = {-rmin - xo, rmin - xo};    // |x| <= r_min, in t

  // An overlapping pair whose region emptied (width_prev == 0, not first touch) re-forms its
  // region only while the elements approach: while they separate, the dashpot tension that
  // emptied it would empty it again, and the lagged damping law would make the region flicker
  // on and off from step to step (docs/model.md, open point 8).
  const bool dormant = s.width_prev == 0.0 && s.region.empty();
  const bool regrow = !dormant || dun(-xo) > 0.0;

  // b* (docs/model.md, open point 1; detail::consistent_width)
  const double m = g.mean_mass;
  double bstar = s.width_prev;
  double elastic = -1.0;    // width of {u_n >= 0}, found once when first needed
  auto elastic_width = [&]() {
    if (elastic < 0.0) elastic = intersect(detail::superlevel(un, 0.0), plane).width();
    return elastic;
  };
  if constexpr (F::damping) {
    if (p.zeta_n > 0.0 && g.dt > 0.0 && regrow) {
      const double c_eta = p.zeta_n * 2.0 * std::sqrt(m * p.kn) / g.dt;
      auto width_for = [&](double b) {    // width of {f_n >= 0} on the plane, eta from b
        return intersect(detail::superlevel(p.kn * un + (c_eta / std::sqrt(b)) * dun, 0.0), plane)
            .width();
      };
      // The lagged width stands unless it is far below the region it produces: more than ten
      // times (a torn sliver pushed back into compression: eta ~ b*^-1/2 from b* = 1e-8 m gave
      // 2600 times the force of a fresh contact), or more than twice where no point of the
      // face is elastically compressed (a sliver turning across an open gap).
      bool lagged_ok = bstar > 0.0;
      if (lagged_ok) {
        const double produced = width_for(bstar);
        lagged_ok =
            !(produced > 10.0 * bstar || (produced > 2.0 * bstar && !(elastic_width() > 0.0)));
      }
      if (!lagged_ok) {
        const double b = detail::consistent_width(width_for, std::max(bstar, 0.0), rmin);
        bstar = b > 0.0 ? std::max(b, bstar) : elastic_width();
      }
    }
  }
  if (!(bstar > 0.0)) bstar = elastic_width();
  double eta_n_dt = 0.0, eta_s_dt = 0.0;    // eta / dt
  if constexpr (F::damping) {
    if (bstar > 0.0 && g.dt > 0.0) {
      eta_n_dt = p.zeta_n * 2.0 * std::sqrt(m * p.kn / bstar) / g.dt;
      eta_s_dt = p.zeta_s * 2.0 * std::sqrt(m * p.ks / bstar) / g.dt;
    }
  }
  out.damping_width = eta_n_dt > 0.0 || eta_s_dt > 0.0 ? bstar : 0.0;
  const Poly dashpot_n = eta_n_dt * dun;
  const Poly fn = p.kn * un + dashpot_n;

  // contact region: (I u III) n II = I u (III n II), since I lies inside II
  const Interval region_I = regrow ? detail::superlevel(fn, 0.0) : Interval{};
  const bool had_region = !s.region.empty();
  IntervalSet R;
  bool overflowed = false;
  if constexpr (F::cohesion) {
    R = s.region;
    R.intersect_with(detail::superlevel(fn, -p.tension));
    overflowed = R.unite_with(region_I);
  } else {
    R.unite_with(region_I);
  }
  if (R.lo() < plane.lo || R.hi() > plane.hi) {
    out.flags |= too_wide;
    R.intersect_with(plane);
  }
  if (overflowed) out.flags |= region_overflow;
  {
    // normal spring energy that the parts dropped take away, minus what the parts added bring
    // without work: k_n u0 u / 2 for both, u0 and u the strains one step before and now. (A
    // dropped part held k_n u0^2 / 2 and took the trapezoid's k_n u0 (u - u0) / 2 of work
    // during the step; an added part holds k_n u^2 / 2 and took k_n u (u - u0) / 2.) With
    // the strain of either end instead the balance of a tearing bond converged only as dt.
    const Poly un0 = un - dun;
    double released = 0.0;
    auto spring = [&](double t) { return un0(t) * un(t); };
    for (int k = 0; k < s.region.n; ++k)
      R.for_each_outside(s.region.piece[k],
                         [&](double a, double b) { released += gauss3(a, b, spring); });
    for (int k = 0; k < R.n; ++k)
      s.region.for_each_outside(R.piece[k],
                                [&](double a, double b) { released -= gauss3(a, b, spring); });
    out.released = 0.5 * p.kn * released;
  }
  s.region = R;

  // normal resultants and energies; M = int f_n x dx = int f_n t dt + xo F_n
  double Mt = 0.0, X2 = 0.0, compressed = 0.0, energy_n = 0.0, diss = 0.0;
  for (int k = 0; k < R.n; ++k) {
    const double a = R.piece[k].lo, b = R.piece[k].hi;
    out.Fn += gauss3(a, b, [&](double t) { return fn(t); });
    Mt += gauss3(a, b, [&](double t) { return fn(t) * t; });
    out.width += b - a;
    const double xa = a + xo, xb = b + xo;
    X2 += (xb * xb * xb - xa * xa * xa) / 3.0;
    compressed += intersect(R.piece[k], region_I).width();
    if (g.energy) energy_n += gauss3(a, b, [&](double t) { return un(t) * un(t); });
    if constexpr (F::damping) diss += gauss3(a, b, [&](double t) { return dashpot_n(t) * dun(t); });
  }
  out.M = Mt + xo * out.Fn;
  out.tension_width = std::max(0.0, out.width - compressed);
  out.energy = 0.5 * p.kn * energy_n;
  out.dissipated_damping = diss;
  out.stiff_n = p.kn * out.width;
  out.stiff_r = p.kn * X2;

  // tangential: u_s(x) = (1 - cos ti) x - r'_i sin ti - (1 - cos tj) x - r'_j sin tj
  bool gross_sliding = false;
  if constexpr (F::tangential) {
    if (p.ks > 0.0) {
      // at the faces' total turns: the kept ones plus the common turn that re-anchoring keeps
      // as an angle (contact_state.h), so that u_s is the paper's function of (delta, theta)
      double ui = sti, uj = stj, ui0 = sti0, uj0 = stj0, vi = cti, vj = ctj, vi0 = cti0, vj0 = ctj0;
      if (s.common != 0.0) {
        // sin and 1 - cos of theta + common by the addition theorems (one sine pair for all)
        const double sc = std::sin(s.common), cc = one_minus_cos(s.common);
        auto turned = [&](double &sn, double &omc) {
          const double sn0 = sn, omc0 = omc;
          sn = sn0 * (1.0 - cc) + (1.0 - omc0) * sc;
          omc = omc0 + cc - omc0 * cc + sn0 * sc;
        };
        turned(ui, vi);
        turned(uj, vj);
        turned(ui0, vi0);
        turned(uj0, vj0);
      }
      const double s0 = s0_of(rpi, rpj, ui, uj), s1 = vi - vj;
      const double s00 = s0_of(rpi0, rpj0, ui0, uj0), s10 = vi0 - vj0;
      const Poly dus = linear((s0 - s00) + (s1 - s10) * xo, s1 - s10);
      const Poly dashpot_s = eta_s_dt * dus;
      // spring trial: the offset holds what re-anchoring moved out of the rotations, plus the
      // plastic slip
      const Poly spring_trial =
          p.ks * (linear(s0 + s1 * xo, s1) -
                  Poly::quadratic(s.slip_prev[0], s.slip_prev[1], s.slip_prev[2]));
      const double coh = F::cohesion ? p.cohesion : 0.0;
      const Poly coh_p = linear(coh, 0.0);
      const Poly cap_c = coh_p + p.mu * fn;    // cap where f_n > 0
      // slip plastic: the spring is held at the cap point by point and the dashpot acts only
      // within it, f_s = clamp(clamp(spring) + dashpot), so a point that slid keeps its spring
      // at the cap when the motion stops. slip elastic (the paper's literal rule): f_s =
      // clamp(spring + dashpot), nothing remembered.
      const Poly total = spring_trial + dashpot_s;
      double S[3] = {0.0, 0.0, 0.0}, energy_s = 0.0;    // moments of the slip increment
      gross_sliding = R.n > 0;                          // every point of the region at the cap
      for (int k = 0; k < R.n; ++k) {
        const double a = R.piece[k].lo, b = R.piece[k].hi;
        // break points: f_n = 0 and every crossing of a branch of the clamps
        double pts[34];
        int np = 0;
        pts[np++] = a;
        detail::add_roots(fn, a, b, pts, np);
        for (const Poly *cap : {&cap_c, &coh_p}) {
          detail::add_roots(total - *cap, a, b, pts, np);
          detail::add_roots(total + *cap, a, b, pts, np);
          if constexpr (F::plastic) {
            detail::add_roots(spring_trial - *cap, a, b, pts, np);
            detail::add_roots(spring_trial + *cap, a, b, pts, np);
            if constexpr (F::damping) {
              detail::add_roots(dashpot_s + 2.0 * *cap, a, b, pts, np);
              detail::add_roots(dashpot_s - 2.0 * *cap, a, b, pts, np);
            }
          }
        }
        if constexpr (F::plastic && F::damping) detail::add_roots(dashpot_s, a, b, pts, np);
        pts[np++] = b;
        std::sort(pts, pts + np);
        for (int q = 0; q + 1 < np; ++q) {
          const double t0 = pts[q], t1 = pts[q + 1];
          if (!(t1 > t0)) continue;
          const double tm = 0.5 * (t0 + t1);
          const Poly &cap = fn(tm) > 0.0 ? cap_c : coh_p;
          const double capm = cap(tm);
          auto clamp = [&](const Poly &v) {    // the branch of clamp(v, -cap, cap) on (t0, t1)
            const double vm = v(tm);
            return vm > capm ? cap : (vm < -capm ? -1.0 * cap : v);
          };
          Poly spring, f;
          if constexpr (F::plastic) {
            spring = clamp(spring_trial);
            f = clamp(spring + dashpot_s);
            if (std::fabs(spring_trial(tm)) <= capm) gross_sliding = false;
          } else {
            f = clamp(total);
            spring = f - dashpot_s;
            if (std::fabs(total(tm)) <= capm) gross_sliding = false;
          }
          out.Fs += gauss3(t0, t1, [&](double t) { return f(t); });
          if (g.energy) energy_s += gauss3(t0, t1, [&](double t) { return spring(t) * spring(t); });
          if constexpr (F::damping) {
            // the dashpot's work: all of it in the literal mode, the part within the cap here
            const Poly &damper = F::plastic ? f - spring : dashpot_s;
            out.dissipated_damping += gauss3(t0, t1, [&](double t) { return damper(t) * dus(t); });
          }
          if constexpr (F::plastic) {
            const Poly dslip = (1.0 / p.ks) * (spring_trial - spring);    // point-wise slip
            if (dslip.c[0] != 0.0 || dslip.c[1] != 0.0 || dslip.c[2] != 0.0) {
              out.dissipated_slip += gauss3(t0, t1, [&](double t) { return spring(t) * dslip(t); });
              detail::add_moments(dslip, t0, t1, R, S);
            }
          }
        }
      }
      out.energy += energy_s / (2.0 * p.ks);
      out.stiff_s = p.ks * out.width;
      for (int k = 0; k < 3; ++k) s.slip[k] = s.slip_prev[k];
      if constexpr (F::plastic) {
        if (S[0] != 0.0 || S[1] != 0.0 || S[2] != 0.0) {
          double ds[3];
          detail::project_quadratic(R, S, ds);
          for (int k = 0; k < 3; ++k) s.slip[k] = s.slip_prev[k] + ds[k];
        }
      }
    }
  }

  out.Ti = out.M + rpi * out.Fs;
  out.Tj = -out.M + rpj * out.Fs;
  {
    const double dd = delta - s.delta_prev, dti = ti - ti0, dtj = tj - tj0;
    out.work =
        0.5 * ((out.Fn + s.Fn_last) * dd - (out.M + s.M_last) * (dti - dtj) -
               (out.Fs * rpi + s.Fs_last * rpi0) * dti - (out.Fs * rpj + s.Fs_last * rpj0) * dtj);
    s.Fn_last = out.Fn;
    s.Fs_last = out.Fs;
    s.M_last = out.M;
  }
  out.alive = !R.empty() || delta > 0.0;
  out.broken = had_region && R.empty() && F::cohesion && p.tension > 0.0;

  // Re-anchoring (docs/model.md): the next step starts from a new reference that keeps the
  // displacements of the contact's material points, prepared here and applied by advance().
  // The rotation terms describe the faces turning with the elements; kept over large turns
  // they part the faces by r'(1 - cos theta) while the circles still overlap, and measure the
  // moment with the material's old position on the plane.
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
  s.reanchor = 0.0;
  const bool has_normal = s.normal[0] != 0.0 || s.normal[1] != 0.0 || s.normal[2] != 0.0;
  if (ti != 0.0 || tj != 0.0 || has_normal || s.common != 0.0) {
    const bool has_region = !R.empty();
    // a bond: a pair that can hold tension and has a region, compressed or not (a bond that
    // is fully compressed for a moment keeps its bending)
    const bool bond = F::cohesion && p.tension > 0.0 && has_region;
    // every contact with a region keeps its relative turn within the roll window: the paper's
    // moment of the distributed normal force, which bends bonds and resists rolling (unless
    // the rolling moment is switched off for contacts that cannot hold tension)
    const bool turns = has_region && (bond || p.rolling);
    // the turns without the common one: the relative turn that bends (and rolls) the contact
    const double common = (rpi * ti + rpj * tj) / (rpi + rpj);
    const double bent_i = ti - common, bent_j = tj - common;
    // how far the faces rolled: r'_i bent_i = -r'_j bent_j. Past the region's width, a bond
    // moves its reference with its material; a contact that cannot hold tension restarts its
    // plane (the material rolling in arrives undeformed: carrying the offset to it made the
    // normal force of a disc rolling for 20 rad grow 200 times)
    const bool rolled_off = turns && std::fabs(rpi * bent_i) > out.width;
    const double keep_i = turns && !rolled_off ? bent_i : 0.0;
    const double keep_j = turns && !rolled_off ? bent_j : 0.0;
    // the common turn goes on as an angle while some point sticks; under gross sliding (and
    // without a tangential spring or a region) it moves into the offset
    const double keep_common =
        F::tangential && has_region && !gross_sliding ? s.common + common : 0.0;
    if (keep_i != ti || keep_j != tj || keep_common != s.common || (!bond && has_normal)) {
      s.reanchor = 1.0;
      s.reanchor_ti = keep_i;
      s.reanchor_tj = keep_j;
      s.reanchor_common = keep_common;
      // slip offset less the tangential displacement that the new reference no longer
      // carries: u_s at the total turns (ti + common, tj + common) less u_s at the new ones,
      // with u_s = a + b x = (a + b xo) + b t. Zero while the relative and the common turn
      // are both kept (the totals are the same); nothing to keep without tangential springs.
      double ca = 0.0, cb = 0.0;
      if (F::tangential && !(turns && !rolled_off && keep_common != 0.0)) {
        const double ti_all = ti + s.common, tj_all = tj + s.common;
        const double ki_all = keep_i + keep_common, kj_all = keep_j + keep_common;
        ca = s0_of(rpi, rpj, std::sin(ti_all), std::sin(tj_all)) -
             s0_of(rpi, rpj, std::sin(ki_all), std::sin(kj_all));
        cb = (one_minus_cos(ti_all) - one_minus_cos(tj_all)) -
             (one_minus_cos(ki_all) - one_minus_cos(kj_all));
      }
      Poly slip = Poly::quadratic(s.slip[0], s.slip[1], s.slip[2]) - linear(ca + cb * xo, cb);
      // without a region there is no tangential spring: nothing to keep
      if (!has_region) slip = Poly();
      // a bond keeps its normal offset, other contacts drop it
      Poly normal = bond ? Poly::quadratic(s.normal[0], s.normal[1], s.normal[2]) : Poly();
      double shift = 0.0;
      if (rolled_off && bond) {
        // the turns being dropped are the bent ones (the common turn is gone already)
        const double bi = bent_i, bj = bent_j;
        // material at old x is now at x + shift: the mean tangential move of the two faces
        shift = 0.5 * (rpi * std::sin(bi) - rpj * std::sin(bj));
        // N_new(x) = q(x - shift) + kappa x^2 / 2, q = u_n - delta in the old labels (kept
        // turns only: the common turn's parting of the faces is not carried), written in the
        // new local coordinate t' = x - (xo + shift): the kappa terms leave a linear part
        const double A = -rpi * one_minus_cos(bi) - rpj * one_minus_cos(bj);
        const double B = std::sin(bj) - std::sin(bi);
        normal = Poly::quadratic(A + B * xo + kappa * (xo + 0.5 * shift) * shift + s.normal[0],
                                 B + kappa * shift + s.normal[1], s.normal[2]);
      }
      for (int k = 0; k < 3; ++k) {
        s.reanchor_slip[k] = slip.c[k];
        s.reanchor_normal[k] = normal.c[k];
      }
      s.reanchor_shift = shift;
    }
  }
  return out;
}

}    // namespace planedem
