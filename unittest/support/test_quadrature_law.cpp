// The N-element (flat-joint) version of the law in support/quadrature_law.h, which
// bench/quadrature_bench.cpp compares with the core's exact integration: its midpoint error on a
// central contact is the closed form of the midpoint rule, it converges at second order to the
// closed-form force and moment of a tilted contact, and along a breaking bond and a sliding
// contact it converges to the core's kernel.
#include "plane_contact.h"
#include "quadrature_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

const double r = 0.01, kn = 1e10, kappa = 2.0 / r;

quadrature::Params normal_only()
{
  quadrature::Params p;
  p.kn = kn;
  return p;
}

// A central contact at delta with the interface exactly its region [-a, a], a = sqrt(2 delta /
// kappa): u_n = delta - kappa x^2 / 2, F_n = 4/3 kn a delta. The midpoint rule misses
// int (x - x_k)^2 dx = h^3 / 12 of each element: F_n(N) = F_n + kn kappa a h^2 / 12, h = 2a/N.
TEST(QuadratureLaw, MidpointErrorOfACentralContactIsTheClosedForm)
{
  const double delta = 1e-5, a = std::sqrt(2.0 * delta / kappa), Fn = 4.0 / 3.0 * kn * a * delta;
  std::vector<double> err;
  for (int N : {4, 16, 32, 64, 256}) {
    quadrature::Law law(normal_only(), r, r, a, N);
    const quadrature::Result q = law.evaluate(delta);
    const double h = 2.0 * a / N;
    EXPECT_NEAR(q.Fn - Fn, kn * kappa * a * h * h / 12.0, 1e-12 * Fn) << N;
    EXPECT_NEAR(q.M, 0.0, 1e-14 * Fn * a) << N;
    EXPECT_NEAR(q.width, 2.0 * a, 1e-12 * a) << N;
    err.push_back(q.Fn - Fn);
  }
  // observed order between N = 16, 32 and 64
  EXPECT_NEAR(std::log2(err[1] / err[2]), 2.0, 1e-6);
  EXPECT_NEAR(std::log2(err[2] / err[3]), 2.0, 1e-6);
}

// Turned by ti and tj (no common turn), u_n = delta' - kappa (x - x*)^2 / 2 with x* = (sin tj -
// sin ti) / kappa and delta' = delta - r' (1 - cos ti) - r' (1 - cos tj) + kappa x*^2 / 2: the
// region is [x* - a', x* + a'], F_n = 4/3 kn a' delta', M = F_n x*. On a fixed interface the
// region's edges fall inside elements; f_n vanishes there, so the error stays second order.
TEST(QuadratureLaw, ATiltedContactConvergesAtSecondOrderToTheClosedForm)
{
  const double delta = 1e-5, ti = 0.012, tj = -0.008;
  const double rp = r - 0.5 * delta, xs = (std::sin(tj) - std::sin(ti)) / kappa;
  const double dd =
      delta - rp * (1 - std::cos(ti)) - rp * (1 - std::cos(tj)) + 0.5 * kappa * xs * xs;
  const double ap = std::sqrt(2.0 * dd / kappa), Fn = 4.0 / 3.0 * kn * ap * dd, M = Fn * xs;
  const double L = 1.37 * ap;    // edges anywhere in the elements
  std::vector<double> efn, em, logn;
  for (int N = 16; N <= 4096; N *= 2) {
    quadrature::Law law(normal_only(), r, r, L, N);
    law.theta_i = ti;
    law.theta_j = tj;
    const quadrature::Result q = law.evaluate(delta);
    efn.push_back(std::log(std::fabs(q.Fn - Fn) / Fn));
    em.push_back(std::log(std::fabs(q.M - M) / (Fn * L)));
    logn.push_back(std::log(N));
    // the bound of the midpoint rule over the whole interface, and the two elements cut by the
    // region's edges: |f_n| <= kn kappa (a' + h) h there, so each misses at most that times h
    const double h = 2.0 * L / N;
    EXPECT_LT(std::exp(efn.back()),
              (kn * kappa * L * h * h / 12.0 + 2.0 * kn * kappa * (ap + h) * h * h) / Fn)
        << N;
  }
  // second order: the least-squares slope of log(error) against log(N) over N = 16 ... 4096
  // (where the edges fall in their elements makes single ratios erratic)
  auto slope = [&](const std::vector<double> &y) {
    double mx = 0, my = 0;
    for (size_t k = 0; k < y.size(); ++k) mx += logn[k] / y.size(), my += y[k] / y.size();
    double sxy = 0, sxx = 0;
    for (size_t k = 0; k < y.size(); ++k) {
      sxy += (logn[k] - mx) * (y[k] - my);
      sxx += (logn[k] - mx) * (logn[k] - mx);
    }
    return -sxy / sxx;
  };
  EXPECT_GT(slope(efn), 1.7);
  EXPECT_LT(slope(efn), 2.3);
  EXPECT_GT(slope(em), 1.7);
  EXPECT_LT(slope(em), 2.3);
  EXPECT_LT(std::exp(efn.back()), 1e-6);
  EXPECT_LT(std::exp(em.back()), 1e-6);
}

// The kernel and the elements along the same path; returns the largest difference over the
// path of F_n, F_s and M, relative to the largest |F_n| + |F_s| (times L for M).
struct Step {
  double delta, rot_i, rot_j;
};

template <class F>
std::vector<double> largest_differences(const planedem::ContactParams &p,
                                        const std::vector<Step> &path, int N, bool project)
{
  using namespace planedem;
  PairGeometry g;
  g.ri = g.rj = r;
  g.mean_mass = 1.0;
  g.dt = 1e-6;
  g.energy = false;
  std::vector<double> Fn, Fs, M;
  ContactState s;
  double L = 0.0;
  for (size_t k = 0; k < path.size(); ++k) {
    if (k == 0) {
      s = first_touch(1.0, 0.0, path[k].delta);
    } else {
      advance<F>(p, r, r, s, path[k].rot_i, path[k].rot_j, 1.0, 0.0);
    }
    g.delta = path[k].delta;
    const ContactResult res = evaluate<F>(p, g, s);
    Fn.push_back(res.Fn);
    Fs.push_back(res.Fs);
    M.push_back(res.M);
    const IntervalSet R = region_in_plane(s);
    L = std::max({L, std::fabs(R.lo()), std::fabs(R.hi())});
  }
  quadrature::Law law(quadrature::params_of(p), r, r, L, N);
  law.project_slip = project;
  double scale = 0.0;
  for (size_t k = 0; k < path.size(); ++k)
    scale = std::max(scale, std::fabs(Fn[k]) + std::fabs(Fs[k]));
  std::vector<double> d = {0.0, 0.0, 0.0};
  for (size_t k = 0; k < path.size(); ++k) {
    if (k > 0) {
      EXPECT_TRUE(law.advance(path[k].rot_i, path[k].rot_j));
    }
    const quadrature::Result e = law.evaluate(path[k].delta);
    d[0] = std::max(d[0], std::fabs(e.Fn - Fn[k]) / scale);
    d[1] = std::max(d[1], std::fabs(e.Fs - Fs[k]) / scale);
    d[2] = std::max(d[2], std::fabs(e.M - M[k]) / (scale * L));
  }
  return d;
}

// A bond (T = c = 3e4 Pa) formed at 1e-5 m, pulled back to 2e-6 m, bent by 0.01 rad and sheared
// below its cohesion: its edges, in tension, break element by element, so the error falls as 1/N
// (the staircase), and the elements converge to the kernel in all three resultants.
TEST(QuadratureLaw, APartlyBrokenBondConvergesToTheKernelAtFirstOrder)
{
  planedem::ContactParams p;
  p.kn = kn;
  p.ks = kn / 2;
  p.mu = 0.5;
  p.tension = p.cohesion = 3e4;
  std::vector<Step> path;
  const int n = 150;
  for (int k = 0; k < n; ++k) {
    const double rel = k ? 0.01 / (n - 1) : 0.0, com = k ? 1e-4 / (n - 1) : 0.0;
    path.push_back({1e-5 - 8e-6 * k / (n - 1), com + 0.5 * rel, com - 0.5 * rel});
  }
  using Bonded = planedem::Features<false, true, true, true>;
  const std::vector<double> d256 = largest_differences<Bonded>(p, path, 256, false);
  const std::vector<double> d4096 = largest_differences<Bonded>(p, path, 4096, false);
  for (int m = 0; m < 3; ++m) {
    EXPECT_LT(d4096[m], 2e-4) << m;
    // first order: 16 times finer gives 16 times less, within a factor 4 (the staircase)
    EXPECT_LT(d4096[m], d256[m] / 4.0) << m;
    EXPECT_GT(d4096[m], d256[m] / 64.0) << m;
  }
}

// The sliding path: an unbonded contact held at 1e-5 m, its discs turned together by 1e-3 rad and
// relatively by 0.005 rad in 100 steps (stuck, partial slip, gross sliding)
std::vector<Step> sliding_path()
{
  std::vector<Step> path;
  const int n = 100;
  for (int k = 0; k < n; ++k) {
    const double rel = k ? 0.005 / (n - 1) : 0.0, com = k ? 1e-3 / (n - 1) : 0.0;
    path.push_back({1e-5, com + 0.5 * rel, com - 0.5 * rel});
  }
  return path;
}

// An unbonded contact held at 1e-5 m and turned into gross sliding (mu = 0.5): elements that
// each keep their own slip converge to the kernel, whose piecewise offset is the point-wise slip,
// through partial slip and the onset of sliding. (With the slip stored as one quadratic over the
// region, as the kernel stored it before, the elements' F_s levelled off 2.5% of the force
// scale away: docs/quadrature.md.)
TEST(QuadratureLaw, ASlidingContactConvergesToTheKernel)
{
  planedem::ContactParams p;
  p.kn = kn;
  p.ks = kn / 2;
  p.mu = 0.5;
  const std::vector<Step> path = sliding_path();
  using Unbonded = planedem::Features<false, false, true, true>;
  const std::vector<double> d256 = largest_differences<Unbonded>(p, path, 256, false);
  const std::vector<double> d4096 = largest_differences<Unbonded>(p, path, 4096, false);
  for (int m = 0; m < 3; ++m) {
    EXPECT_LT(d4096[m], 2e-5) << m;
    EXPECT_LT(d4096[m], d256[m] / 8.0) << m;
  }
}

}    // namespace

// slip quadratic (pair_style ... slip quadratic) stores the offset as one least-squares
// quadratic over the region, material joining with it extended: the elements with their slip
// stored the same way (project_slip) converge to that kernel on the sliding path, the onset of
// sliding included.
TEST(QuadratureLaw, ASlidingContactConvergesToTheQuadraticSlipKernelWithTheQuadraticSlip)
{
  planedem::ContactParams p;
  p.kn = kn;
  p.ks = kn / 2;
  p.mu = 0.5;
  p.slip_quadratic = true;
  const std::vector<Step> path = sliding_path();
  using Unbonded = planedem::Features<false, false, true, true>;
  const std::vector<double> d256 = largest_differences<Unbonded>(p, path, 256, true);
  const std::vector<double> d4096 = largest_differences<Unbonded>(p, path, 4096, true);
  for (int m = 0; m < 3; ++m) {
    EXPECT_LT(d4096[m], 2e-5) << m;
    EXPECT_LT(d4096[m], d256[m] / 8.0) << m;
  }
  // and it is not the point-wise law: the elements that keep their own slip stay 2.5% away
  const std::vector<double> pointwise = largest_differences<Unbonded>(p, path, 4096, false);
  EXPECT_GT(pointwise[1], 1e-2);
}
