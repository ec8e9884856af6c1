// Sines and cosines of the contact's turns, and the turn of the n axis. The turns of a contact
// are small (the relative turn stays within the roll window, the common turn is taken out
// every step), so a polynomial is as exact as libm there and several times cheaper; larger
// angles go to libm.
#pragma once

#include <cmath>

namespace planedem {

// Below this |t| the Taylor polynomials of sin and 1 - cos are exact to round-off: the first
// term left out is below 1e-24 of the result.
constexpr double small_angle = 0.25;

// sin t and 1 - cos t (the latter without the cancellation of 1 - cos t near zero)
struct TurnTrig {
  double sin = 0.0, one_minus_cos = 0.0;
};

// Below this |t| three terms of each series are exact to round-off (the first term left out is
// below 1e-20 of the result); a contact's turns are nearly always this small.
constexpr double tiny_angle = 2e-3;

inline TurnTrig turn_trig(double t)
{
  const double at = std::fabs(t);
  if (at < tiny_angle) {
    const double z = t * t;
    return {t * (1.0 + z * (-1.0 / 6 + z * (1.0 / 120))),
            z * (0.5 + z * (-1.0 / 24 + z * (1.0 / 720)))};
  }
  if (at < small_angle) {
    const double z = t * t;
    // sin: t (1 - z/3! + z^2/5! - ... - z^7/15!), 1 - cos: z (1/2! - z/4! + ... - z^7/16!)
    const double s =
        1.0 +
        z * (-1.0 / 6 +
             z * (1.0 / 120 +
                  z * (-1.0 / 5040 + z * (1.0 / 362880 + z * (-1.0 / 39916800 +
                                                              z * (1.0 / 6227020800 +
                                                                   z * (-1.0 / 1307674368000)))))));
    const double c =
        0.5 +
        z * (-1.0 / 24 +
             z * (1.0 / 720 + z * (-1.0 / 40320 +
                                   z * (1.0 / 3628800 + z * (-1.0 / 479001600 +
                                                             z * (1.0 / 87178291200 +
                                                                  z * (-1.0 / 20922789888000)))))));
    return {t * s, z * c};
  }
  const double h = std::sin(0.5 * t);
  return {std::sin(t), 2.0 * h * h};
}

// atan2(cross, dot) for the turn between two unit vectors, by its series where the turn is
// small (the n axis turns by about v dt / r a step).
inline double turn_angle(double cross, double dot)
{
  if (dot > 0.0 && std::fabs(cross) < 1e-2 * dot) {
    // atan z = z - z^3/3 + ... - z^11/11; the first term left out is below 1e-24 of the result
    const double zt = cross / dot, z = zt * zt;
    return zt * (1.0 +
                 z * (-1.0 / 3 + z * (1.0 / 5 + z * (-1.0 / 7 + z * (1.0 / 9 + z * (-1.0 / 11))))));
  }
  return std::atan2(cross, dot);
}

}    // namespace planedem
