// The kernel against a point-wise history reference through whole trajectories: the N elements
// of support/quadrature_law.h, each a material point of the plane carrying its own region flag
// and plastic slip from step to step under the documented law (docs/model.md), material joining
// unstrained. Cyclic loads below the cap, with the approach varied out of phase, reversed shear
// loops, and contacts that roll or turn. The distances measured here are in docs/quadrature.md.
#include "driver.h"
#include "plane_contact.h"
#include "quadrature_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace planedem;

const double r = 0.01, kn = 1e10, ks = 5e9, mu = 0.5, kappa = 2.0 / r;

struct Step {
  double delta, rot_i, rot_j;
};

struct Trace {
  std::vector<double> Fn, Fs, M;
};

// The kernel and N elements along the same path; the elements' interface is the widest extent
// the kernel's region reaches (an oracle that wastes no element outside the region).
template <class F>
void run_both(const ContactParams &p, const std::vector<Step> &path, int N, Trace &kernel,
              Trace &elements)
{
  PairGeometry g;
  g.ri = g.rj = r;
  g.mean_mass = 1.0;
  g.dt = 1e-6;
  g.energy = false;
  ContactState s;
  double L = 0.0;
  for (size_t k = 0; k < path.size(); ++k) {
    if (k == 0)
      s = first_touch(1.0, 0.0, path[k].delta);
    else
      advance<F>(p, r, r, s, path[k].rot_i, path[k].rot_j, 1.0, 0.0);
    g.delta = path[k].delta;
    const ContactResult res = evaluate<F>(p, g, s);
    kernel.Fn.push_back(res.Fn);
    kernel.Fs.push_back(res.Fs);
    kernel.M.push_back(res.M);
    const IntervalSet R = region_in_plane(s);
    L = std::max({L, std::fabs(R.lo()), std::fabs(R.hi())});
  }
  quadrature::Law law(quadrature::params_of(p), r, r, L * (1.0 + 1e-9), N);
  for (size_t k = 0; k < path.size(); ++k) {
    if (k > 0) {
      EXPECT_TRUE(law.advance(path[k].rot_i, path[k].rot_j)) << "rolled off at " << k;
    }
    const quadrature::Result q = law.evaluate(path[k].delta);
    elements.Fn.push_back(q.Fn);
    elements.Fs.push_back(q.Fs);
    elements.M.push_back(q.M);
  }
}

// A closed loop repeated `cycles` times, `per` steps each: the approach d0 (1 + amp sin(phase +
// phi)) and a shear of 0.2 of the cap at the centre, mu kn d0 / ks, times sin(phi), imposed by
// turning both discs together (the faces slide; nothing tilts u_n).
std::vector<Step> cyclic(double amp, double phase, int cycles, int per, double d0)
{
  std::vector<Step> path;
  const double shear = 0.2 * mu * kn * d0 / ks;
  double turned = 0.0;
  for (int c = 0; c < cycles; ++c)
    for (int k = (c == 0 ? 0 : 1); k <= per; ++k) {
      const double phi = 2.0 * M_PI * k / per, delta = d0 * (1.0 + amp * std::sin(phi + phase));
      const double turn = -shear * std::sin(phi) / (2.0 * r - delta);
      const double d = path.empty() ? 0.0 : turn - turned;
      turned = turn;
      path.push_back({delta, d, d});
    }
  return path;
}

// The largest differences of F_n, F_s (over the largest F_n of the kernel) and M (over that
// times r) between two traces.
struct Distances {
  double Fn = 0.0, Fs = 0.0, M = 0.0;
};
Distances distances(const Trace &a, const Trace &b)
{
  double scale = 0.0;
  for (double f : a.Fn) scale = std::max(scale, std::fabs(f));
  Distances d;
  for (size_t k = 0; k < a.Fn.size(); ++k) {
    d.Fn = std::max(d.Fn, std::fabs(a.Fn[k] - b.Fn[k]) / scale);
    d.Fs = std::max(d.Fs, std::fabs(a.Fs[k] - b.Fs[k]) / scale);
    d.M = std::max(d.M, std::fabs(a.M[k] - b.M[k]) / (scale * r));
  }
  return d;
}

// The cap of the whole contact at the mean approach: mu F_n with F_n the 3/2-power force.
double cap_at(double d0)
{
  return mu * 4.0 / 3.0 * kn * std::sqrt(2.0 / kappa) * std::pow(d0, 1.5);
}

}    // namespace

// The loops (approach varied by +-30% at 90 degrees of phase, +-5%, and +-30% in
// phase), 40 cycles of 100 steps: at the end of every cycle (the same state each time) the
// kernel's F_s stays within 1% of the cap of the point-wise law's (2048 elements), and it does
// not drift from cycle 10 to cycle 40. Storing the slip as one quadratic over the region, the
// kernel climbed from 0.002 to 0.43 of the same scale over the first 20 cycles where the
// point-wise law settles at 0.044 at once.
TEST(PointwiseHistory, CyclesBelowTheCapDoNotRatchet)
{
  using Unbonded = Features<false, false, true, true>;
  ContactParams p = test_support::params(kn, ks, mu);
  const double d0 = 1e-5, cap = cap_at(d0);
  const int cycles = 40, per = 100;
  for (auto loop : {std::pair<double, double>{0.3, M_PI / 2}, {0.05, M_PI / 2}, {0.3, 0.0}}) {
    Trace a, b;
    run_both<Unbonded>(p, cyclic(loop.first, loop.second, cycles, per, d0), 2048, a, b);
    double worst = 0.0;
    for (int c = 1; c <= cycles; ++c) {
      const int end = c * per;
      worst = std::max(worst, std::fabs(a.Fs[end] - b.Fs[end]) / cap);
    }
    std::printf("loop %.2f at %.2f rad: worst %.3g of the cap, kernel end %.4g, elements %.4g\n",
                loop.first, loop.second, worst, a.Fs[cycles * per] / cap, b.Fs[cycles * per] / cap);
    EXPECT_LT(worst, 1e-2) << loop.first << " " << loop.second;
    EXPECT_LT(std::fabs(a.Fs[cycles * per] - a.Fs[10 * per]) / cap, 1e-3)
        << loop.first << " " << loop.second;
  }
}

// slip quadratic keeps the offset as one quadratic over the region, as the kernel did before
// its offset became piecewise: on the 90-degree loop it ratchets as documented (docs/model.md),
// to 0.64 of the cap where the point-wise law stays at 0.069.
TEST(PointwiseHistory, TheQuadraticSlipRatchetsAsDocumented)
{
  using Unbonded = Features<false, false, true, true>;
  ContactParams p = test_support::params(kn, ks, mu);
  p.slip_quadratic = true;
  const double d0 = 1e-5, cap = cap_at(d0);
  const int cycles = 40, per = 100;
  Trace a, b;
  run_both<Unbonded>(p, cyclic(0.3, M_PI / 2, cycles, per, d0), 2048, a, b);
  std::printf("slip quadratic, loop 0.30 at 1.57 rad: kernel end %.4g, elements %.4g of the cap\n",
              a.Fs[cycles * per] / cap, b.Fs[cycles * per] / cap);
  EXPECT_GT(a.Fs[cycles * per] / cap, 5.0 * b.Fs[cycles * per] / cap);
  EXPECT_GT(a.Fs[cycles * per] - a.Fs[10 * per], 0.1 * cap);    // still climbing
}

// At a fixed approach, a shear reversed 20 times between +-0.6 of the cap at the centre and then
// taken back to zero: the edges slip each way in turn and the centre sticks (Masing loops). Over
// the whole path the kernel's F_s stays within 1% of the cap of the point-wise law's.
TEST(PointwiseHistory, ReversedShearLoopsFollowThePointwiseLaw)
{
  using Unbonded = Features<false, false, true, true>;
  ContactParams p = test_support::params(kn, ks, mu);
  const double d0 = 1e-5, cap = cap_at(d0), shear = 0.6 * mu * kn * d0 / ks;
  std::vector<Step> path;
  double turned = 0.0;
  const int per = 40, loops = 20;
  for (int k = 0; k <= loops * per + per / 4; ++k) {
    // up to +shear, then between -shear and +shear, ending at zero
    const double u = k <= loops * per ? shear * std::sin(2.0 * M_PI * k / per) : 0.0;
    const double turn = -u / (2.0 * r - d0), d = k ? turn - turned : 0.0;
    turned = turn;
    path.push_back({d0, d, d});
  }
  Trace a, b;
  run_both<Unbonded>(p, path, 2048, a, b);
  double worst = 0.0, peak = 0.0;
  for (size_t k = 0; k < path.size(); ++k) {
    worst = std::max(worst, std::fabs(a.Fs[k] - b.Fs[k]) / cap);
    peak = std::max(peak, std::fabs(b.Fs[k]));
  }
  std::printf("reversed loops: worst %.3g of the cap, end %.4g against %.4g, peak %.3g\n", worst,
              a.Fs.back() / cap, b.Fs.back() / cap, peak / cap);
  EXPECT_GT(peak, 0.3 * cap);    // the loops slipped
  EXPECT_LT(worst, 1e-2);
  EXPECT_LT(std::fabs(a.Fs.back() - b.Fs.back()) / cap, 1e-2);
}

// A contact whose region gains material while it is sheared: disc i turned on its own (half a
// common turn, half a relative one that tilts u_n and moves the region) at a fixed approach, then
// the approach eased, the turn taken back and the approach restored (the loop of
// Path.AClosedLoopBelowTheCapLeavesNoTangentialForce with a relative turn). The material that
// joined while sheared joins unstrained, so the loop leaves a force; the kernel's F_n, F_s and M
// follow the point-wise law to 1e-3 of the force scale all along, unbonded and bonded.
TEST(PointwiseHistory, MaterialJoiningWhileShearedFollowsThePointwiseLaw)
{
  const double d0 = 2e-5, turn = 2e-3;
  for (double T : {0.0, 1e9}) {
    ContactParams p = test_support::params(kn, ks, mu, 1e9, T);
    std::vector<Step> path;
    const int n = 20;
    for (int k = 0; k <= n; ++k) path.push_back({d0 * std::max(k, 1) / n, 0.0, 0.0});
    for (int k = 0; k < n; ++k) path.push_back({d0, turn / n, 0.0});
    for (int k = 1; k <= n; ++k) path.push_back({d0 * (1 - 0.5 * k / n), 0.0, 0.0});
    for (int k = 0; k < n; ++k) path.push_back({0.5 * d0, -turn / n, 0.0});
    for (int k = 1; k <= n; ++k) path.push_back({d0 * (0.5 + 0.5 * k / n), 0.0, 0.0});
    Trace a, b;
    using Bonded = Features<false, true, true, true>;
    run_both<Bonded>(p, path, 4096, a, b);
    double scale = 0.0;
    for (double f : a.Fn) scale = std::max(scale, std::fabs(f));
    const Distances d = distances(a, b);
    const double dFn = d.Fn, dFs = d.Fs, dM = d.M;
    std::printf("joining while sheared, T %g: Fn %.3g Fs %.3g M %.3g; end F_s %.4g\n", T, dFn, dFs,
                dM, b.Fs.back() / scale);
    EXPECT_LT(dFn, 1e-3) << T;
    EXPECT_LT(dFs, 1e-3) << T;
    EXPECT_LT(dM, 1e-3) << T;
    // the loop leaves a force (what the offset a single function of the state would not)
    EXPECT_GT(std::fabs(b.Fs.back()), 1e-3 * scale) << T;
  }
}

// A bond at a fixed approach rolled within its roll window (its discs turned oppositely,
// r'_i dti = -r'_j dtj, so that its faces roll over each other by a third of its width) and
// back, sheared by a common turn on the way: the region tilts and moves, material joins at the
// front. The kernel follows the point-wise law to 1e-3 of the force scale.
TEST(PointwiseHistory, ARollingShearedBondFollowsThePointwiseLaw)
{
  const double d0 = 2e-5, a = std::sqrt(2.0 * d0 / kappa);
  ContactParams p = test_support::params(kn, ks, mu, 1e8, 1e8);
  const double rp = r - 0.5 * d0, roll = (2.0 * a / 3.0) / rp, n = 40;
  std::vector<Step> path;
  path.push_back({d0, 0.0, 0.0});
  for (int k = 0; k < 2 * n; ++k) {
    const double sense = k < n ? 1.0 : -1.0, common = 2e-5 / n;
    path.push_back({d0, sense * 0.5 * roll / n + common, -sense * 0.5 * roll / n + common});
  }
  Trace x, y;
  using Bonded = Features<false, true, true, true>;
  run_both<Bonded>(p, path, 4096, x, y);
  const Distances d = distances(x, y);
  const double dFn = d.Fn, dFs = d.Fs, dM = d.M;
  std::printf("rolling sheared bond: Fn %.3g Fs %.3g M %.3g\n", dFn, dFs, dM);
  EXPECT_LT(dFn, 1e-3);
  EXPECT_LT(dFs, 1e-3);
  EXPECT_LT(dM, 1e-3);
}

// A disc bonded to a fixed disc (T = c = 1e8 Pa), pressed toward it with 100 N/m and spun at
// 100 rad/s, undamped (bench/spin_energy.md): velocity Verlet on the kernel's forces for 0.01 s,
// the disc rocking with relative turns up to about 0.15 rad and its region growing to three
// times its width. The same kinematics (the turns of both discs less the turn of the n axis)
// replayed on 16384 elements: the kernel's forces follow the point-wise law to 1e-3 of the force
// scale all along (the elements' own error at the region's kept edges is first order: with 4096
// of them F_n was 1e-3 off, with 16384 3e-4).
TEST(PointwiseHistory, ASpinningBondFollowsThePointwiseLaw)
{
  using Bonded = Features<false, true, true, true>;
  const double rj = 0.01, P = 100.0, dt = 5e-7, w0 = 100.0, rho = 2600.0;
  ContactParams p = test_support::params(1e10, 4e9, 0.5, 1e8, 1e8);
  const double mj = rho * M_PI * rj * rj, Ij = 0.5 * mj * rj * rj, kap = 2.0 / rj;
  const double d0 = std::pow(P / (4.0 / 3.0 * p.kn * std::sqrt(2.0 / kap)), 2.0 / 3.0);
  double x = 2 * rj - d0, y = 0.0, vx = 0.0, vy = 0.0, w = w0;
  PairGeometry g;
  g.ri = g.rj = rj;
  g.mean_mass = mj;
  g.dt = dt;
  g.energy = false;
  ContactState s;
  std::vector<Step> path;    // delta, and the turns of i and j relative to the n axis
  Trace kernel;
  double fx = 0.0, fy = 0.0, tq = 0.0, nx = 1.0, ny = 0.0, widest = 0.0, first_width = 0.0;
  double L = 0.0;    // the widest extent the kernel's region reaches: the elements' interface
  auto forces = [&](double rot_j, bool first) {
    const double d = std::hypot(x, y), mx = x / d, my = y / d;
    if (first) {
      s = first_touch(mx, my, 2 * rj - d);
      path.push_back({2 * rj - d, 0.0, 0.0});
    } else {
      const double dphi = n_axis_increment(nx, ny, mx, my);
      advance<Bonded>(p, rj, rj, s, 0.0, rot_j, mx, my);
      path.push_back({2 * rj - d, -dphi, rot_j - dphi});
    }
    nx = mx;
    ny = my;
    g.delta = 2 * rj - d;
    const ContactResult r = evaluate<Bonded>(p, g, s);
    kernel.Fn.push_back(r.Fn);
    kernel.Fs.push_back(r.Fs);
    kernel.M.push_back(r.M);
    if (first) first_width = r.width;
    widest = std::max(widest, r.width);
    const IntervalSet R = region_in_plane(s);
    L = std::max({L, std::fabs(R.lo()), std::fabs(R.hi())});
    const double tx = -my, ty = mx;
    fx = r.Fn * mx - r.Fs * tx - P * mx;
    fy = r.Fn * my - r.Fs * ty - P * my;
    tq = r.Tj;
  };
  forces(0.0, true);
  const int steps = 20000;
  for (int k = 1; k <= steps; ++k) {
    vx += 0.5 * dt * fx / mj;
    vy += 0.5 * dt * fy / mj;
    w += 0.5 * dt * tq / Ij;
    x += dt * vx;
    y += dt * vy;
    forces(w * dt, false);
    vx += 0.5 * dt * fx / mj;
    vy += 0.5 * dt * fy / mj;
    w += 0.5 * dt * tq / Ij;
  }
  ASSERT_GT(widest, 2.0 * first_width);    // the region grew: material joined
  quadrature::Law law(quadrature::params_of(p), rj, rj, L * (1.0 + 1e-9), 16384);
  double scale = 0.0, dFn = 0.0, dFs = 0.0, dM = 0.0;
  for (double f : kernel.Fn) scale = std::max(scale, std::fabs(f));
  for (size_t k = 0; k < path.size(); ++k) {
    if (k > 0) {
      ASSERT_TRUE(law.advance(path[k].rot_i, path[k].rot_j)) << "rolled off at " << k;
    }
    const quadrature::Result q = law.evaluate(path[k].delta);
    dFn = std::max(dFn, std::fabs(q.Fn - kernel.Fn[k]) / scale);
    dFs = std::max(dFs, std::fabs(q.Fs - kernel.Fs[k]) / scale);
    dM = std::max(dM, std::fabs(q.M - kernel.M[k]) / (scale * rj));
  }
  std::printf("spinning bond: Fn %.3g Fs %.3g M %.3g of the force scale %.4g; widest %.3g of the "
              "first width\n",
              dFn, dFs, dM, scale, widest / first_width);
  EXPECT_LT(dFn, 1e-3);
  EXPECT_LT(dFs, 1e-3);
  EXPECT_LT(dM, 1e-3);
}
