// The stable timestep and the geometry it needs (stable_timestep.h): the timestep bound against
// brute-force eigenvalues and simulated oscillators, the stiffening of approaching contacts, the
// lever arms against the chord of two circles, the pull-off stretch of both coefficient forms.
#include "stable_timestep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace planedem;

namespace {

// Largest eigenvalue of a symmetric matrix (cyclic Jacobi), for small brute-force checks.
double largest_eigenvalue(std::vector<std::vector<double>> a)
{
  const int n = static_cast<int>(a.size());
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0.0;
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) off += a[p][q] * a[p][q];
    if (off < 1e-30) break;
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) {
        if (std::fabs(a[p][q]) < 1e-300) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            std::copysign(1.0, theta) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1.0 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < n; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < n; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
      }
  }
  double top = a[0][0];
  for (int k = 1; k < n; ++k) top = std::max(top, a[k][k]);
  return top;
}

// Adds one contact's springs to the mass-scaled stiffness of discs (x, y, theta each).
struct Disc {
  double x, y, r, m;
};
void add_contact_matrix(std::vector<std::vector<double>> &K, const std::vector<Disc> &d, int i,
                        int j, double Kn, double Ks, double Kr)
{
  const double dx = d[j].x - d[i].x, dy = d[j].y - d[i].y, dist = std::hypot(dx, dy);
  const double nx = dx / dist, ny = dy / dist, tx = -ny, ty = nx;
  const LeverArms arm = lever_arms(d[i].r, d[j].r, d[i].r + d[j].r - dist);
  const double si = 1 / std::sqrt(d[i].m), sj = 1 / std::sqrt(d[j].m);
  const double ti = 1 / std::sqrt(0.5 * d[i].m * d[i].r * d[i].r),
               tj = 1 / std::sqrt(0.5 * d[j].m * d[j].r * d[j].r);
  const int n = static_cast<int>(K.size());
  auto add = [&](double k, const std::vector<double> &g) {
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) K[a][b] += k * g[a] * g[b];
  };
  std::vector<double> gn(n, 0.0), gt(n, 0.0), gr(n, 0.0);
  gn[3 * i] = -nx * si, gn[3 * i + 1] = -ny * si, gn[3 * j] = nx * sj, gn[3 * j + 1] = ny * sj;
  gt[3 * i] = -tx * si, gt[3 * i + 1] = -ty * si, gt[3 * i + 2] = -arm.i * ti;
  gt[3 * j] = tx * sj, gt[3 * j + 1] = ty * sj, gt[3 * j + 2] = -arm.j * tj;
  gr[3 * i + 2] = -ti, gr[3 * j + 2] = tj;
  add(Kn, gn);
  add(Ks, gt);
  add(Kr, gr);
}

ContactModes modes_of(const std::vector<Disc> &d, int i, int j, double Kn, double Ks, double Kr,
                      double Cn = 0.0, double Cs = 0.0, double Cr = 0.0)
{
  ContactModes c;
  const double dx = d[j].x - d[i].x, dy = d[j].y - d[i].y;
  c.nx = dx / std::hypot(dx, dy);
  c.ny = dy / std::hypot(dx, dy);
  c.mi = d[i].m;
  c.mj = d[j].m;
  c.Ii = 0.5 * d[i].m * d[i].r * d[i].r;
  c.Ij = 0.5 * d[j].m * d[j].r * d[j].r;
  const double dist = std::hypot(d[j].x - d[i].x, d[j].y - d[i].y);
  c.arm = lever_arms(d[i].r, d[j].r, d[i].r + d[j].r - dist);
  c.Kn = Kn;
  c.Ks = Ks;
  c.Kr = Kr;
  c.Cn = Cn;
  c.Cs = Cs;
  c.Cr = Cr;
  return c;
}

// The largest timestep at which dt^2 K + 2 dt C has no eigenvalue above 4 (brute force).
double matrix_timestep(const std::vector<std::vector<double>> &K,
                       const std::vector<std::vector<double>> &C)
{
  double lo = 0.0, hi = 1.0;
  auto ok = [&](double dt) {
    std::vector<std::vector<double>> A = K;
    for (size_t a = 0; a < A.size(); ++a)
      for (size_t b = 0; b < A.size(); ++b) A[a][b] = dt * dt * K[a][b] + 2 * dt * C[a][b];
    return largest_eigenvalue(A) <= 4.0;
  };
  while (ok(hi)) hi *= 2;
  for (int k = 0; k < 60; ++k) (ok(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  return lo;
}

}    // namespace

// The lever arms approximate the chord of the two circles to second order in the overlap.
TEST(StableTimestep, LeverArmsAreTheChordToSecondOrder)
{
  const double ri = 0.01, rj = 0.025;
  double last = 0.0;
  for (double delta = 1e-3; delta > 1e-5; delta /= 2) {
    const double d = ri + rj - delta;
    const double chord_i = (d * d + ri * ri - rj * rj) / (2 * d);    // from i's centre
    const LeverArms arm = lever_arms(ri, rj, delta);
    EXPECT_NEAR(arm.i + arm.j, d, 1e-15);
    const double err = std::fabs(arm.i - chord_i);
    if (last > 0.0) {
      EXPECT_NEAR(last / err, 4.0, 0.1) << delta;
    }
    last = err;
  }
}

// A pull-off stretch is T / kn, with kn from the radii in the modulus form.
TEST(StableTimestep, PullOffStretchOfBothForms)
{
  ContactParams p;
  p.kn = 2e10;
  p.tension = 3e5;
  EXPECT_DOUBLE_EQ(pull_off_stretch(p, 0.01, 0.02), 1.5e-5);
  p.modulus = 6e8;
  p.kratio = 2.5;
  EXPECT_DOUBLE_EQ(pull_off_stretch(p, 0.01, 0.02), 3e5 * 0.03 / 6e8);
  p.tension = 0.0;
  EXPECT_EQ(pull_off_stretch(p, 0.01, 0.02), 0.0);
}

// Random clusters of discs, springs and dashpots: Gershgorin's rows bound the largest
// eigenvalues of the assembly's mass-scaled stiffness and dashpot matrices (brute force), and the
// timestep taken from them never exceeds the one at which dt^2 K + 2 dt C reaches 4.
TEST(StableTimestep, TheRowBoundsBoundTheAssembly)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double loosest = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 5;
    std::vector<Disc> d;
    for (int k = 0; k < n; ++k)
      d.push_back(
          {0.03 * k + 0.004 * u(rng), 0.01 * u(rng), 0.01 + 0.01 * u(rng), 0.5 + 2.0 * u(rng)});
    using Matrix = std::vector<std::vector<double>>;
    Matrix K(3 * n, std::vector<double>(3 * n, 0.0)), C = K;
    std::vector<double> rows(n * disc_rows_size, 0.0);
    const double damped = trial % 3 ? 1.0 : 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        if (j > i + 1 && u(rng) < 0.3) continue;
        const double Kn = 1e7 * u(rng), Ks = 1e7 * u(rng), Kr = 10.0 * u(rng);
        const double Cn = damped * 1e3 * u(rng), Cs = damped * 1e3 * u(rng),
                     Cr = damped * 1e-3 * u(rng);
        add_contact_matrix(K, d, i, j, Kn, Ks, Kr);
        add_contact_matrix(C, d, i, j, Cn, Cs, Cr);
        add_contact(modes_of(d, i, j, Kn, Ks, Kr, Cn, Cs, Cr), &rows[i * disc_rows_size],
                    &rows[j * disc_rows_size]);
      }
    double lambda = 0.0, gamma = 0.0, dt = HUGE_VAL;
    for (int i = 0; i < n; ++i) {
      const double *r = &rows[i * disc_rows_size];
      lambda = std::max(lambda, stiffness_bound(r));
      gamma = std::max(gamma, damping_bound(r));
      dt = std::min(dt, stable_timestep(stiffness_bound(r), damping_bound(r)));
    }
    EXPECT_LE(largest_eigenvalue(K), lambda * (1 + 1e-12)) << trial;
    EXPECT_LE(largest_eigenvalue(C), gamma * (1 + 1e-12) + 1e-300) << trial;
    const double limit = matrix_timestep(K, C);
    EXPECT_LE(dt, limit * (1 + 1e-9)) << trial;
    loosest = std::max(loosest, limit / dt);
  }
  EXPECT_LT(loosest, 3.0);    // a bound, not a guess far below
}

// A periodic hexagonal patch of bonded discs, as the stability suite's (ks = kn / 2.5, the
// bonded width of a formation overlap of 1e-4 d, dashpots 2 zeta sqrt(m k b)): velocity Verlet
// with the dashpots read from the half-step velocity, run on the linearised patch, stays
// bounded at the estimate and diverges at 1.5 times it, for every damping ratio: the estimate is
// safe and within 1.5 of the true limit.
TEST(StableTimestep, OnAHexagonalPatchTheEstimateIsSafeAndWithinOneAndAHalf)
{
  const int n = 6, N = n * n;
  const double r = 0.01, m = 2600 * M_PI * r * r, kn = 1e10, ks = kn / 2.5;
  const double kappa = 2 / r, b = 2 * std::sqrt(2 * 2e-4 * r / kappa);
  std::vector<Disc> d;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col)
      d.push_back({2 * r * (col + 0.5 * row), 2 * r * std::sqrt(3.0) / 2 * row, r, m});
  // the neighbours across the periodic boundaries: an image at the lattice offset
  struct Link {
    int i, j;
    double nx, ny;
  };
  std::vector<Link> links;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col)
      for (const auto &o : {std::pair<int, int>{1, 0}, {0, 1}, {-1, 1}}) {
        const int j = ((row + o.second) % n) * n + (col + o.first + n) % n;
        const double ex = o.first + 0.5 * o.second, ey = std::sqrt(3.0) / 2 * o.second;
        links.push_back({row * n + col, j, ex / std::hypot(ex, ey), ey / std::hypot(ex, ey)});
      }
  for (double zeta : {0.0, 0.1, 1.0, 5.0}) {
    const double Kn = kn * b, Ks = ks * b, Kr = kn * b * b * b / 12;
    const double Cn = 2 * zeta * std::sqrt(m * kn * b), Cs = 2 * zeta * std::sqrt(m * ks * b),
                 Cr = 2 * zeta * std::sqrt(m * kn / b) * b * b * b / 12;
    using Matrix = std::vector<std::vector<double>>;
    Matrix K(3 * N, std::vector<double>(3 * N, 0.0)), C = K;
    std::vector<double> rows(N * disc_rows_size, 0.0);
    for (const Link &l : links) {
      // the matrices of the link, built with j moved next to i along the link's normal
      std::vector<Disc> pair = {d[l.i], d[l.i]};
      pair[1].x += 2 * r * l.nx;
      pair[1].y += 2 * r * l.ny;
      Matrix k2(6, std::vector<double>(6, 0.0)), c2 = k2;
      add_contact_matrix(k2, pair, 0, 1, Kn, Ks, Kr);
      add_contact_matrix(c2, pair, 0, 1, Cn, Cs, Cr);
      const int at[2] = {l.i, l.j};
      for (int a = 0; a < 6; ++a)
        for (int c = 0; c < 6; ++c) {
          K[3 * at[a / 3] + a % 3][3 * at[c / 3] + c % 3] += k2[a][c];
          C[3 * at[a / 3] + a % 3][3 * at[c / 3] + c % 3] += c2[a][c];
        }
      add_contact(modes_of(pair, 0, 1, Kn, Ks, Kr, Cn, Cs, Cr), &rows[l.i * disc_rows_size],
                  &rows[l.j * disc_rows_size]);
    }
    double estimate = HUGE_VAL;
    for (int i = 0; i < N; ++i)
      estimate = std::min(estimate, stable_timestep(stiffness_bound(&rows[i * disc_rows_size]),
                                                    damping_bound(&rows[i * disc_rows_size])));
    // x_{n+1} = x_n + dt u, u <- u - dt (K x_n + C u) (mass-scaled), from a random state
    auto growth = [&](double dt) {
      std::mt19937 rng(3);
      std::normal_distribution<double> g(0.0, 1.0);
      std::vector<double> x(3 * N), u(3 * N), f(3 * N);
      for (auto &e : x) e = g(rng);
      for (auto &e : u) e = 0.0;
      double start = 0.0, peak = 0.0;
      for (double e : x) start += e * e;
      for (int step = 0; step < 4000; ++step) {
        for (int a = 0; a < 3 * N; ++a) {
          double acc = 0.0;
          for (int c = 0; c < 3 * N; ++c) acc += K[a][c] * x[c] + C[a][c] * u[c];
          f[a] = acc;
        }
        double norm = 0.0;
        for (int a = 0; a < 3 * N; ++a) {
          u[a] -= dt * f[a];
          x[a] += dt * u[a];
          norm += x[a] * x[a];
        }
        peak = std::max(peak, norm);
      }
      return std::sqrt(peak / start);
    };
    EXPECT_LT(growth(estimate), 10.0) << "zeta " << zeta;
    EXPECT_GT(growth(1.5 * estimate), 1e3) << "zeta " << zeta;
  }
}

// A contact at rest keeps its stiffness; one approaching stiffens to the chord of the overlap
// it reaches. From nearly touching, that is the peak overlap of the bare chord's impact
// (integrated here step by step), shortened by the dashpot as a damped oscillator's peak is.
TEST(StableTimestep, ApproachingContactsStiffenToTheirPeakOverlap)
{
  const double kn = 1e10, r = 0.01, kappa = 2 / r, m = 2600 * M_PI * r * r;
  auto chord_force = [&](double s) {
    return s > 0 ? 4.0 / 3.0 * kn * std::sqrt(2 / kappa) * std::pow(s, 1.5) : 0.0;
  };
  ContactModes c;
  c.mi = c.mj = m;
  const double delta0 = 1e-12;
  c.Kn = kn * 2 * std::sqrt(2 * delta0 / kappa);
  c.Ks = c.Kn / 2.5;
  ContactModes rest = c;
  stiffen_to_reach(rest, kn, kappa, delta0, 0.0, r);
  EXPECT_EQ(rest.Kn, c.Kn);
  for (double v : {0.01, 1.0, 30.0}) {
    // the impact of the reduced mass on the bare chord, from touching at speed v
    const double mred = 0.5 * m;
    double s = 0.0, w = v, peak = 0.0;
    const double dt = 1e-4 * std::pow(mred * mred / (kn * kn * v * kappa), 0.2);
    for (int step = 0; step < 100000000 && w > 0; ++step) {
      w -= dt * chord_force(s) / mred;
      s += dt * w;
      peak = std::max(peak, s);
    }
    ContactModes fast = c;
    stiffen_to_reach(fast, kn, kappa, delta0, -v, r);
    EXPECT_NEAR(fast.Kn, kn * 2 * std::sqrt(2 * (delta0 + peak) / kappa), 1e-3 * fast.Kn) << v;
    EXPECT_NEAR(fast.Ks / fast.Kn, 1 / 2.5, 1e-12);
  }
  // the damped oscillator's peak, brute force, against damped_overshoot
  for (double zeta : {0.1, 0.5, 1.0, 2.0}) {
    const double omega = 1.0, dt = 1e-5;
    double x = 0.0, u = 1.0, peak = 0.0;
    for (int step = 0; step < 2000000 && u > 0; ++step) {
      u -= dt * (omega * omega * x + 2 * zeta * omega * u);
      x += dt * u;
      peak = std::max(peak, x);
    }
    EXPECT_NEAR(damped_overshoot(zeta), peak, 1e-4) << zeta;
  }
  EXPECT_EQ(damped_overshoot(0.0), 1.0);
}

// Velocity Verlet on a damped oscillator (damping force from the half-step velocity, as the
// pair style sees it) stays bounded just below the stable timestep and grows just above it.
TEST(StableTimestep, ADampedOscillatorDivergesAtTheStableTimestep)
{
  for (double zeta : {0.0, 0.1, 0.5, 2.0}) {
    const double omega = 3.0, dt_crit = stable_timestep(omega * omega, 2 * zeta * omega);
    EXPECT_NEAR(dt_crit * omega, 2 * (std::sqrt(1 + zeta * zeta) - zeta), 1e-14);
    for (double f : {0.99, 1.01}) {
      const double dt = f * dt_crit;
      double x = 1.0, v = 0.0, a = -omega * omega * x, peak = 0.0;
      for (int step = 0; step < 20000; ++step) {
        v += 0.5 * dt * a;
        x += dt * v;
        a = -omega * omega * x - 2 * zeta * omega * v;
        v += 0.5 * dt * a;
        peak = std::max(peak, std::fabs(x));
      }
      if (f < 1) {
        EXPECT_LT(peak, 10.0) << "zeta " << zeta;
      } else {
        EXPECT_GT(peak, 10.0) << "zeta " << zeta;
      }
    }
  }
  EXPECT_NEAR(shortest_period(4.0), M_PI, 1e-15);
}
