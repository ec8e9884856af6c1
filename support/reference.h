// Independent point-wise reference of the plane contact law, written from MODEL.md's equations
// without the core's polynomial machinery: used to check the core's closed forms by brute force.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace reference {

struct Kinematics {
  double ri, rj;
  double delta, ti, tj;       // now
  double delta0, ti0, tj0;    // one step before
  double common = 0.0;        // the common turn the law keeps as an angle (both steps)
};

inline double r_plane_i(const Kinematics &k, double delta)
{
  return k.ri - delta * k.rj / (k.ri + k.rj);
}
inline double r_plane_j(const Kinematics &k, double delta)
{
  return k.rj - delta * k.ri / (k.ri + k.rj);
}

inline double u_n(const Kinematics &k, double x, double delta, double ti, double tj)
{
  const double kappa = (k.ri + k.rj) / (k.ri * k.rj);
  return delta - 0.5 * kappa * x * x - std::sin(ti) * x - r_plane_i(k, delta) * (1 - std::cos(ti)) +
         std::sin(tj) * x - r_plane_j(k, delta) * (1 - std::cos(tj));
}

inline double u_s(const Kinematics &k, double x, double delta, double ti, double tj)
{
  ti += k.common;    // the faces' total turns
  tj += k.common;
  return (1 - std::cos(ti)) * x - r_plane_i(k, delta) * std::sin(ti) - (1 - std::cos(tj)) * x -
         r_plane_j(k, delta) * std::sin(tj);
}

struct Law {
  double kn, ks, eta_n, eta_s, dt, mu, coh;
  // the tangential offset the step starts from at x (none if empty): the slip, and u_s itself
  // where material joins unstrained
  std::function<double(double)> offset = {};
  // plastic slip: the spring is clamped to the cap and the dashpot acts within it
  // (f_s = clamp(clamp(spring) + dashpot)); otherwise the paper's clamp(spring + dashpot)
  bool plastic = false;
};

inline double f_n(const Kinematics &k, const Law &l, double x)
{
  const double now = u_n(k, x, k.delta, k.ti, k.tj);
  const double before = u_n(k, x, k.delta0, k.ti0, k.tj0);
  return l.kn * now + l.eta_n * (now - before) / l.dt;
}

inline double shear_dashpot(const Kinematics &k, const Law &l, double x)
{
  return l.eta_s * (u_s(k, x, k.delta, k.ti, k.tj) - u_s(k, x, k.delta0, k.ti0, k.tj0)) / l.dt;
}

inline double spring_trial(const Kinematics &k, const Law &l, double x)
{
  return l.ks * (u_s(k, x, k.delta, k.ti, k.tj) - (l.offset ? l.offset(x) : 0.0));
}

inline double shear_trial(const Kinematics &k, const Law &l, double x)
{
  return spring_trial(k, l, x) + shear_dashpot(k, l, x);
}

inline double shear_cap(const Kinematics &k, const Law &l, double x)
{
  const double fn = f_n(k, l, x);
  return fn > 0 ? l.coh + l.mu * fn : l.coh;
}

// the spring force after the cap (f_s less its dashpot part)
inline double shear_spring(const Kinematics &k, const Law &l, double x);

inline double f_s(const Kinematics &k, const Law &l, double x)
{
  const double cap = shear_cap(k, l, x);
  if (l.plastic) return std::clamp(shear_spring(k, l, x) + shear_dashpot(k, l, x), -cap, cap);
  return std::clamp(shear_trial(k, l, x), -cap, cap);
}

inline double shear_spring(const Kinematics &k, const Law &l, double x)
{
  const double cap = shear_cap(k, l, x);
  if (l.plastic) return std::clamp(spring_trial(k, l, x), -cap, cap);
  return f_s(k, l, x) - shear_dashpot(k, l, x);
}

// Midpoint rule with n points per interval.
inline double quad(const std::function<double(double)> &f, double a, double b, int n = 100000)
{
  const double h = (b - a) / n;
  double s = 0.0;
  for (int m = 0; m < n; ++m) s += f(a + (m + 0.5) * h);
  return s * h;
}

// The contact-region rule on a grid: member(t) = (I(t) or member(t-1)) and II(t).
struct RegionGrid {
  double lo, hi;
  int n;
  std::vector<char> member;
  RegionGrid(double lo_, double hi_, int n_) : lo(lo_), hi(hi_), n(n_), member(n_, 0) {}
  double x(int m) const { return lo + (m + 0.5) * (hi - lo) / n; }
  double h() const { return (hi - lo) / n; }
  void step(const std::function<double(double)> &fn, double tension)
  {
    for (int m = 0; m < n; ++m) {
      const double f = fn(x(m));
      member[m] = (f >= 0.0 || member[m]) && f >= -tension;
    }
  }
  // the material moved by d along the plane (re-anchoring): members move with it
  void shift(double d)
  {
    const long k = std::lround(d / h());
    std::vector<char> out(n, 0);
    for (long m = 0; m < n; ++m)
      if (m - k >= 0 && m - k < n) out[m] = member[m - k];
    member = out;
  }
  double width() const
  {
    double w = 0.0;
    for (char c : member) w += c ? h() : 0.0;
    return w;
  }
  // [lo, hi] of each run of members
  std::vector<std::pair<double, double>> pieces() const
  {
    std::vector<std::pair<double, double>> out;
    for (int m = 0; m < n; ++m) {
      if (!member[m]) continue;
      int e = m;
      while (e + 1 < n && member[e + 1]) ++e;
      out.emplace_back(x(m) - 0.5 * h(), x(e) + 0.5 * h());
      m = e;
    }
    return out;
  }
};

}    // namespace reference
