// The normal resultants over the region (normal_resultants.h) against the profiles' integrals in
// closed form.
#include "normal_resultants.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace planedem;

namespace {

using real = long double;

// the integral of the product of two quadratics over [a, b], expanded and integrated in closed
// form (long double)
real product_integral(const Quadratic &p, const Quadratic &q, real a, real b)
{
  real c[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c[i + j] += static_cast<real>(p.c[i]) * q.c[j];
  real sum = 0;
  for (int k = 0; k < 5; ++k) sum += c[k] * (std::pow(b, k + 1) - std::pow(a, k + 1)) / (k + 1);
  return sum;
}

Quadratic random_poly(std::mt19937_64 &rng, double size, double w)
{
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  return Quadratic::of(size * U(rng), size / w * U(rng), size / (w * w) * U(rng));
}

}    // namespace

// Stage 5 against closed-form integrals over a region of one to three pieces: F_n = int f_n,
// the moment about t = 0, int x^2 (x = t + origin), the width, the part in {f_n >= 0}, the
// integral of u_n^2 and the dashpot's work int dashpot_n du_n (only where the dashpots are
// compiled in; the energy only where asked for).
TEST(NormalResultants, AreTheIntegralsOfTheProfilesOverTheRegion)
{
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int n = 0; n < 2000; ++n) {
    const double w = 1e-3, xo = 2e-3 * (U(rng) - 0.5);
    IntervalSet R;
    R.n = 1 + n % 3;
    for (int m = 0; m < R.n; ++m)
      R.piece[m] = {w * (-1.0 + 2.0 * m / R.n + 0.3 * U(rng) / R.n),
                    w * (-1.0 + 2.0 * (m + 1) / R.n - 0.3 * U(rng) / R.n)};
    const Interval I = {w * (U(rng) - 0.5), w * (U(rng) + 0.5)};
    const Quadratic fn = random_poly(rng, 1e6, w), overlap = random_poly(rng, 1e-5, w);
    const Quadratic dashpot = random_poly(rng, 1e5, w), overlap_change = random_poly(rng, 1e-7, w);
    const Quadratic one = Quadratic::of(1.0, 0.0, 0.0), t = Quadratic::of(0.0, 1.0, 0.0);
    const Quadratic x = Quadratic::of(xo, 1.0, 0.0);
    real Fn = 0, Mt = 0, second_moment = 0, width = 0, compressed = 0, energy = 0, work = 0;
    for (int m = 0; m < R.n; ++m) {
      const real a = R.piece[m].lo, b = R.piece[m].hi;
      Fn += product_integral(fn, one, a, b);
      Mt += product_integral(fn, t, a, b);
      second_moment += product_integral(x, x, a, b);
      width += b - a;
      compressed += std::max(real(0), std::min(b, real(I.hi)) - std::max(a, real(I.lo)));
      energy += product_integral(overlap, overlap, a, b);
      work += product_integral(dashpot, overlap_change, a, b);
    }
    const double sizeF = 1e6 * 2 * w;    // |f_n| <~ 3e6 over the region
    using Damped = Features<true, true, true, true>;
    const detail::NormalResultants r =
        detail::normal_resultants<Damped>(R, I, fn, overlap, dashpot, overlap_change, xo, true);
    EXPECT_NEAR(r.Fn, static_cast<double>(Fn), 1e-14 * sizeF);
    EXPECT_NEAR(r.Mt, static_cast<double>(Mt), 1e-14 * sizeF * w);
    EXPECT_NEAR(r.second_moment, static_cast<double>(second_moment),
                1e-14 * (w + std::fabs(xo)) * (w + std::fabs(xo)) * w);
    EXPECT_NEAR(r.width, static_cast<double>(width), 1e-15 * w);
    EXPECT_NEAR(r.compressed, static_cast<double>(compressed), 1e-15 * w);
    EXPECT_NEAR(r.energy, static_cast<double>(energy), 1e-14 * 1e-10 * 2 * w * 9);
    EXPECT_NEAR(r.dissipated, static_cast<double>(work), 1e-14 * 1e-2 * 2 * w * 9);
    // no dashpots compiled in: no dashpot work; no energy asked for: none computed
    using Undamped = Features<false, true, true, true>;
    const detail::NormalResultants u =
        detail::normal_resultants<Undamped>(R, I, fn, overlap, dashpot, overlap_change, xo, false);
    EXPECT_EQ(u.dissipated, 0.0);
    EXPECT_EQ(u.energy, 0.0);
    EXPECT_NEAR(u.Fn, static_cast<double>(Fn), 1e-14 * sizeF);
  }
}
