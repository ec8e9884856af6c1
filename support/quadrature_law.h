// The plane contact law of docs/model.md integrated by N-point quadrature, as PFC's flat joint
// does with its elements: a fixed interface [-L, L] on the contact plane is split into N equal
// elements, each evaluated at its midpoint and carrying its own state (in the region or not, its
// plastic slip offset). It shares with src/core only the sines of trig.h (the same cost for
// both): bench/quadrature_bench.cpp and the test unittest/support/test_quadrature_law.cpp measure
// the core's exact integration against it.
//
// Covered: normal and tangential springs, the region rule (I u III) n II point by point (an
// element in the region stays in it while f_n >= -T), the point-wise cap c + mu f_n (c where
// f_n <= 0) with plastic slip per element, material joining unstrained outside the extent of the
// region of the step before (its offset is its u_s then), and the turn re-anchoring of
// docs/model.md (the common turn is dropped from the kept turns every step and kept as an angle for
// u_s, and moved into the offsets under gross sliding). Not covered (the scenarios avoid them):
// dashpots, re-anchoring after a contact rolled past its width, the dormant-contact rule, the
// plane's clip at r_min. Frame: n fixed along +X, x along t, as the core's tests drive it.
#pragma once

#include "plane_contact.h"
#include "trig.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace quadrature {

struct Params {
  double kn = 0, ks = 0, mu = 0, cohesion = 0, tension = 0;
  bool rolling = true;
};

// the element law's coefficients of the kernel's (without dashpots)
inline Params params_of(const planedem::ContactParams &p)
{
  Params q;
  q.kn = p.kn;
  q.ks = p.ks;
  q.mu = p.mu;
  q.cohesion = p.cohesion;
  q.tension = p.tension;
  q.rolling = p.rolling;
  return q;
}

struct Result {
  double Fn = 0, Fs = 0, M = 0, width = 0;
  bool gross_sliding = false;
};

struct Law {
  Params p;
  double ri, rj, L;
  int n;
  std::vector<unsigned char> in;    // element in the contact region
  std::vector<double> slip;         // its plastic slip offset (tangential)
  double delta = 0, theta_i = 0, theta_j = 0, common = 0;
  bool has_region = false, sliding = false;
  // false (a flat joint): each element keeps its own slip. true: the slip increments of a step
  // are stored as their least-squares quadratic over the region, sampled at every element, and
  // material joins with that quadratic extended to it: the slip of the kernel before its
  // offset became piecewise (docs/quadrature.md), which ratchets under cyclic loads.
  bool project_slip = false;
  std::vector<double> dslip;    // the step's point-wise slip increments (project_slip)

  Law(const Params &params, double ri_, double rj_, double half_length, int elements)
      : p(params), ri(ri_), rj(rj_), L(half_length), n(elements), in(elements, 0),
        slip(elements, 0.0), dslip(elements, 0.0)
  {
  }

  void reset()
  {
    std::fill(in.begin(), in.end(), 0);
    std::fill(slip.begin(), slip.end(), 0.0);
    delta = theta_i = theta_j = common = 0.0;
    has_region = sliding = false;
  }

  double x(int k) const { return -L + (k + 0.5) * (2.0 * L / n); }
  double rp_i(double d) const { return ri - d * rj / (ri + rj); }
  double rp_j(double d) const { return rj - d * ri / (ri + rj); }

  // Start of a step: the re-anchoring of the last evaluation (docs/model.md), then the
  // rotations of the elements over the step. Returns false where the contact rolled past its
  // region's width, which this law does not cover.
  bool advance(double rot_i, double rot_j)
  {
    bool covered = true;
    if (!has_region) {    // without a region nothing is kept
      theta_i = theta_j = common = 0;
      std::fill(slip.begin(), slip.end(), 0.0);
    } else {
      const double a = rp_i(delta), b = rp_j(delta);
      const bool bond = p.tension > 0;
      const bool turns = bond || p.rolling;
      const double c = (a * theta_i + b * theta_j) / (a + b);
      const double keep_i = turns ? theta_i - c : 0, keep_j = turns ? theta_j - c : 0;
      double width = 0;
      for (int k = 0; k < n; ++k) width += in[k] ? 2.0 * L / n : 0.0;
      if (turns && std::fabs(a * keep_i) > width) covered = false;
      // the common turn goes on as an angle while some element sticks; under gross sliding it
      // moves into the offsets, as does every turn dropped (rolling off, which the kernel and
      // the elements then treat differently: covered = false)
      const double keep_common = !sliding ? common + c : 0.0;
      if (!(turns && keep_common != 0.0)) {
        const double TI = theta_i + common, TJ = theta_j + common;
        for (int k = 0; k < n; ++k)
          slip[k] -= u_s(x(k), delta, TI, TJ) -
                     u_s(x(k), delta, keep_i + keep_common, keep_j + keep_common);
      }
      common = keep_common;
      theta_i = keep_i;
      theta_j = keep_j;
    }
    theta_i += rot_i;
    theta_j += rot_j;
    return covered;
  }

  double u_n(double xx, double d) const
  {
    const double kappa = (ri + rj) / (ri * rj);
    return d - 0.5 * kappa * xx * xx - std::sin(theta_i) * xx - rp_i(d) * (1 - std::cos(theta_i)) +
           std::sin(theta_j) * xx - rp_j(d) * (1 - std::cos(theta_j));
  }
  double u_s(double xx, double d, double TI, double TJ) const
  {
    return (1 - std::cos(TI)) * xx - rp_i(d) * std::sin(TI) - (1 - std::cos(TJ)) * xx -
           rp_j(d) * std::sin(TJ);
  }

  // One evaluation at the approach d: region, slip and resultants. (The first call starts the
  // contact: no element is in the region yet.)
  Result evaluate(double d)
  {
    delta = d;
    Result r;
    const double h = 2.0 * L / n, TI = theta_i + common, TJ = theta_j + common;
    // the x-dependent parts, once per step (sin, cos are not per element)
    // (sin and 1 - cos by the core's small-angle series, src/core/trig.h, so that both laws pay
    // the same for them: what the comparison times is the integration)
    const planedem::TurnTrig ai = planedem::turn_trig(theta_i), aj = planedem::turn_trig(theta_j);
    const planedem::TurnTrig bi = planedem::turn_trig(TI), bj = planedem::turn_trig(TJ);
    const double kappa = (ri + rj) / (ri * rj), si = ai.sin, sj = aj.sin;
    const double n0 = d - rp_i(d) * ai.one_minus_cos - rp_j(d) * aj.one_minus_cos;
    const double s0 = -rp_i(d) * bi.sin - rp_j(d) * bj.sin;
    const double s1 = bi.one_minus_cos - bj.one_minus_cos;
    const bool tangential = p.ks > 0;
    bool all_at_cap = true;
    // the extent of the region one step before: material outside it joins unstrained
    int first = n, last = -1;
    for (int k = 0; k < n; ++k)
      if (in[k]) first = std::min(first, k), last = std::max(last, k);
    has_region = false;
    for (int k = 0; k < n; ++k) {
      const double xx = -L + (k + 0.5) * h;
      const double fn = p.kn * (n0 + (sj - si) * xx - 0.5 * kappa * xx * xx);
      const bool keep = fn >= 0.0 || (p.tension > 0 && in[k] && fn >= -p.tension);
      if (keep && (k < first || k > last) && !project_slip) slip[k] = s0 + s1 * xx;
      in[k] = keep;
      if (!keep) continue;
      has_region = true;
      r.Fn += h * fn;
      r.M += h * fn * xx;
      r.width += h;
      if (tangential) {
        const double e = p.ks * (s0 + s1 * xx - slip[k]);
        const double cap = fn > 0 ? p.cohesion + p.mu * fn : p.cohesion;
        const double spring = std::clamp(e, -cap, cap);
        if (std::fabs(e) <= cap) all_at_cap = false;
        if (project_slip)
          dslip[k] = (e - spring) / p.ks;
        else
          slip[k] += (e - spring) / p.ks;
        r.Fs += h * spring;
      }
    }
    sliding = has_region && tangential && all_at_cap;
    r.gross_sliding = sliding;
    if (project_slip && tangential && has_region) project();
    return r;
  }

  // slip += the least-squares quadratic of dslip over the region, in xi = (x - centre) / half
  // of the region's extent, falling back to lower degrees where the region is a few elements
  void project()
  {
    const double h = 2.0 * L / n;
    int lo = n, hi = -1;
    for (int k = 0; k < n; ++k)
      if (in[k]) lo = std::min(lo, k), hi = std::max(hi, k);
    const double centre = 0.5 * (x(lo) + x(hi)), half = 0.5 * (x(hi) - x(lo)) + 0.5 * h;
    double G[5] = {0, 0, 0, 0, 0}, S[3] = {0, 0, 0};
    for (int k = lo; k <= hi; ++k) {
      if (!in[k]) continue;
      const double xi = (x(k) - centre) / half;
      double pw = h;
      for (int m = 0; m < 5; ++m, pw *= xi) {
        G[m] += pw;
        if (m < 3) S[m] += pw * dslip[k];
      }
    }
    double c[3] = {0, 0, 0};
    for (int deg = 2; deg >= 0; --deg) {    // Gaussian elimination on the (deg+1) system
      const int m = deg + 1;
      double A[3][4];
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j < m; ++j) A[i][j] = G[i + j];
        A[i][m] = S[i];
      }
      bool ok = true;
      for (int i = 0; i < m && ok; ++i) {
        int piv = i;
        for (int r = i + 1; r < m; ++r)
          if (std::fabs(A[r][i]) > std::fabs(A[piv][i])) piv = r;
        for (int j = 0; j <= m; ++j) std::swap(A[i][j], A[piv][j]);
        if (!(std::fabs(A[i][i]) > 1e-10 * G[0])) ok = false;
        for (int r = i + 1; r < m && ok; ++r) {
          const double f = A[r][i] / A[i][i];
          for (int j = i; j <= m; ++j) A[r][j] -= f * A[i][j];
        }
      }
      if (!ok) continue;
      for (int i = m - 1; i >= 0; --i) {
        double v = A[i][m];
        for (int j = i + 1; j < m; ++j) v -= A[i][j] * c[j];
        c[i] = v / A[i][i];
      }
      break;
    }
    for (int k = 0; k < n; ++k) {
      const double xi = (x(k) - centre) / half;
      slip[k] += c[0] + (c[1] + c[2] * xi) * xi;
    }
  }
};

}    // namespace quadrature
