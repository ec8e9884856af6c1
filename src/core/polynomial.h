// Quadratics in the local plane coordinate t: every profile of the contact law (u_n, f_n, u_s,
// the caps, the offsets) is one. Products of them are integrated point-wise (quadrature.h),
// never expanded. Their roots and superlevel sets give the break points of the law.
#pragma once

#include "interval_set.h"

#include <cmath>

namespace planedem {

struct Quadratic {
  double c[3] = {0.0, 0.0, 0.0};    // c[k] multiplies t^k

  static Quadratic of(double c0, double c1, double c2)
  {
    Quadratic p;
    p.c[0] = c0;
    p.c[1] = c1;
    p.c[2] = c2;
    return p;
  }

  double operator()(double t) const { return (c[2] * t + c[1]) * t + c[0]; }
};

inline Quadratic operator+(const Quadratic &p, const Quadratic &q)
{
  return Quadratic::of(p.c[0] + q.c[0], p.c[1] + q.c[1], p.c[2] + q.c[2]);
}

inline Quadratic operator-(const Quadratic &p, const Quadratic &q)
{
  return Quadratic::of(p.c[0] - q.c[0], p.c[1] - q.c[1], p.c[2] - q.c[2]);
}

inline Quadratic operator*(double a, const Quadratic &p)
{
  return Quadratic::of(a * p.c[0], a * p.c[1], a * p.c[2]);
}

// Real roots of c2 x^2 + c1 x + c0 = 0 (numerically stable form); returns how many (0..2),
// sorted. A (near) vanishing c2 falls back to the linear equation.
inline int real_roots(double c2, double c1, double c0, double roots[2])
{
  const double scale = std::fabs(c2) + std::fabs(c1) + std::fabs(c0);
  if (scale == 0.0) return 0;
  if (std::fabs(c2) <= 1e-300 * scale || c2 == 0.0) {
    if (c1 == 0.0) return 0;
    roots[0] = -c0 / c1;
    return 1;
  }
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0.0) return 0;
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  double r1 = q / c2;
  double r2 = (q != 0.0) ? c0 / q : r1;
  if (r1 > r2) {
    const double t = r1;
    r1 = r2;
    r2 = t;
  }
  roots[0] = r1;
  roots[1] = r2;
  return 2;
}

namespace detail {

  // {t : p(t) >= level} for a concave quadratic p (c[2] < 0): one interval or empty.
  inline Interval superlevel(const Quadratic &p, double level)
  {
    double r[2];
    if (real_roots(p.c[2], p.c[1], p.c[0] - level, r) != 2) return {};
    return {r[0], r[1]};
  }

  inline Quadratic linear(double c0, double c1)
  {
    return Quadratic::of(c0, c1, 0.0);
  }

  // Adds the roots of the quadratic p lying strictly inside (a, b) to pts. Where p has the same
  // sign at both ends and is monotone between them, or its extremum inside has that sign too,
  // there is none, and no square root is taken (most segments of a contact have no crossing).
  inline void add_roots(const Quadratic &p, double a, double b, double *pts, int &n)
  {
    const double pa = p(a), pb = p(b);
    if ((pa > 0.0 && pb > 0.0) || (pa < 0.0 && pb < 0.0)) {
      const double da = 2.0 * p.c[2] * a + p.c[1], db = 2.0 * p.c[2] * b + p.c[1];
      if (!((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))) return;    // monotone
      // 4 c2 p(vertex) = 4 c2 c0 - c1^2: the extremum has the ends' sign where it has c2's
      // sign for positive ends (a minimum above zero) or the opposite one for negative ends
      const double v4 = 4.0 * p.c[2] * p.c[0] - p.c[1] * p.c[1];
      if ((pa > 0.0) == (v4 * p.c[2] > 0.0)) return;
    }
    double r[2];
    const int k = real_roots(p.c[2], p.c[1], p.c[0], r);
    for (int m = 0; m < k; ++m)
      if (r[m] > a && r[m] < b) pts[n++] = r[m];
  }

}    // namespace detail

}    // namespace planedem
