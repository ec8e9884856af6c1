// The least-squares quadratic of a point-wise profile over the contact region: how the plastic
// slip of the material points becomes the offset the history stores.
#pragma once

#include "interval_set.h"

#include <cmath>

namespace planedem {

namespace detail {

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

}    // namespace detail

}    // namespace planedem
