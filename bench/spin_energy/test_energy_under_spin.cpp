// Energy of spinning and rocking contacts (issue 19, item 3 of "What to build"): a disc bonded to
// a fixed disc, pressed toward it by a constant force and spun, undamped and without slip, must
// gain no energy with pair_style ... moment work; an unbonded contact spun the same way must
// never gain. Self-contained: a two-disc velocity Verlet (as fix nve/sphere disc: the rotation
// over a step is the half-step spin times dt) calls the core's step<F> every step.
//
// The diagnosis behind it is bench/spin_energy.md. The set-up: discs of 2600 kg/m^3 per unit
// thickness, kn = 1e10 Pa/m, ks = 4e9 Pa/m, T = c = 1e8 Pa (nothing slides or tears), mu = 0.5,
// pressed with P = 100 N/m from rest at the overlap that carries P (the 3/2-power law), spun at
// 100 rad/s. E = kinetic + rotational + stored (the core's energy) + P (d - d0).
//
// Velocity Verlet's own share of the energy error is second order: 1e-5, 2.6e-6 and 6.5e-7 of E0
// at dt = 1e-6, 5e-7, 2.5e-7 s for the equal pair (bench/spin_energy/ledger.cpp, kinetic energy
// against the work on the contact).
#include "contact_step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace planedem;

namespace {

using Undamped = Features<false, true, true, true>;

struct SpinCase {
  double ri, rj;    // i fixed, j pressed and spun
  double tension = 1e8, cohesion = 1e8;
  double omega = 100.0;
  bool moment_work = false;    // pair_style ... moment work
};

struct EnergyTrace {
  double E0 = 0.0;
  double most = 0.0, least = 0.0;    // the largest and smallest (E - E0) / E0 over the run
  bool finished = true;              // no step problem (a runaway ends too deep)
  double slip = 0.0;                 // slip work, / E0
};

EnergyTrace spin(const SpinCase &c, double dt, double t_end)
{
  const double P = 100.0, rho = 2600.0;
  ContactParams p;
  p.kn = 1e10;
  p.ks = 4e9;
  p.tension = c.tension;
  p.cohesion = c.cohesion;
  p.mu = 0.5;
  p.moment_work = c.moment_work;
  const double ri = c.ri, rj = c.rj, mj = rho * M_PI * rj * rj, Ij = 0.5 * mj * rj * rj;
  const double kappa = (ri + rj) / (ri * rj);
  const double delta0 = std::pow(P / (4.0 / 3.0 * p.kn * std::sqrt(2.0 / kappa)), 2.0 / 3.0);
  double x = ri + rj - delta0, y = 0.0, vx = 0.0, vy = 0.0, w = c.omega;
  std::vector<double> history(full_state_size, 0.0);
  ContactState scratch;
  bool touching = false;
  double fx = 0.0, fy = 0.0, torque = 0.0, stored = 0.0, slip = 0.0;
  EnergyTrace out;
  auto forces = [&](double rot_j) {
    const double d = std::hypot(x, y);
    StepInput in;
    in.geometry.ri = ri;
    in.geometry.rj = rj;
    in.geometry.delta = ri + rj - d;
    in.geometry.mean_mass = mj;
    in.geometry.dt = dt;
    in.nx = x / d;
    in.ny = y / d;
    in.rot_j = rot_j;
    in.vn = vx * in.nx + vy * in.ny;
    in.touching = touching;
    in.check_history = false;
    const StepOutcome o = step<Undamped>(p, in, scratch, history.data());
    if (o.problem != StepProblem::none) out.finished = false;
    touching = o.touching;
    const ContactResult &r = o.result;
    // on j: F_n n - F_s t, the torque T_j, and the pressing force -P n
    fx = (r.Fn - P) * in.nx + r.Fs * in.ny;
    fy = (r.Fn - P) * in.ny - r.Fs * in.nx;
    torque = r.Tj;
    stored = r.energy;
    slip += r.dissipated_slip;
    return d;
  };
  double d = forces(0.0);
  const double d0 = d;
  auto energy = [&] {
    return 0.5 * mj * (vx * vx + vy * vy) + 0.5 * Ij * w * w + stored + P * (d - d0);
  };
  out.E0 = energy();
  const long n = std::lround(t_end / dt);
  for (long k = 0; k < n && out.finished; ++k) {
    vx += 0.5 * dt * fx / mj;
    vy += 0.5 * dt * fy / mj;
    w += 0.5 * dt * torque / Ij;
    x += dt * vx;
    y += dt * vy;
    d = forces(w * dt);
    vx += 0.5 * dt * fx / mj;
    vy += 0.5 * dt * fy / mj;
    w += 0.5 * dt * torque / Ij;
    const double e = (energy() - out.E0) / out.E0;
    out.most = std::max(out.most, e);
    out.least = std::min(out.least, e);
  }
  out.slip = slip / out.E0;
  return out;
}

std::string name(const SpinCase &c)
{
  return "ri " + std::to_string(c.ri) + " rj " + std::to_string(c.rj) + " omega " +
         std::to_string(c.omega);
}

}    // namespace

// Equal discs, a small disc on a ten times larger fixed one and a large disc on a ten times
// smaller fixed one, at 100 rad/s, and the equal pair rocking at 10 rad/s, 0.02 s, with
// pair_style ... moment work (virtual_work.h). No energy comes from rotation: the largest gain is
// below 1e-5 of E0 at dt and at dt/2 (measured: at most +3.9e-6, and it halves with dt). What is
// left is a loss, 1% to 4% of E0 (-2.9e-2, -1.5e-2, -1.1e-2, -4.0e-2 at dt; about the same at
// dt/2): the merges of the slip offset's pieces (slip_profile.h, 5 of them), where material that
// joins the region with its own offset has to share a quadratic with its neighbours; with 16
// pieces the loss at 100 rad/s is 3e-4. So the energy is not kept to the integrator's order, but
// it never grows.
// The paper's moment (the default) in the same runs: up to +0.18, +0.12, +2.19 and -0.21 of E0
// (bench/spin_energy.md): its moment and normal force are not the derivatives of the stored
// energy at the turns a rocking bond reaches, an exchange that pumps under a varying F_n.
TEST(EnergyUnderSpin, AnUndampedSpinningBondWithMomentWorkNeverGainsEnergy)
{
  const double dt = 2e-7, t_end = 0.02;
  for (const SpinCase c :
       {SpinCase{0.01, 0.01, 1e8, 1e8, 100.0, true}, SpinCase{0.1, 0.01, 1e8, 1e8, 100.0, true},
        SpinCase{0.001, 0.01, 1e8, 1e8, 100.0, true}, SpinCase{0.01, 0.01, 1e8, 1e8, 10.0, true}}) {
    const EnergyTrace coarse = spin(c, dt, t_end), fine = spin(c, dt / 2, t_end);
    ASSERT_TRUE(coarse.finished && fine.finished) << name(c) << ": the pair ran away (too deep)";
    EXPECT_EQ(coarse.slip, 0.0) << name(c) << ": the set-up must not slide";
    std::printf(
        "[ spin     ] %s: E - E0 within [%+.3e, %+.3e] of E0 at dt, [%+.3e, %+.3e] at dt/2\n",
        name(c).c_str(), coarse.least, coarse.most, fine.least, fine.most);
    EXPECT_LT(coarse.most, 1e-5) << name(c);
    EXPECT_LT(fine.most, 1e-5) << name(c);
    EXPECT_GT(coarse.least, -0.06) << name(c);
    EXPECT_GT(fine.least, -0.06) << name(c);
  }
}

// The paper's moment gains energy in the same set-up (its swing, above): the reason moment work
// exists. Guards the claim of docs/model.md.
TEST(EnergyUnderSpin, ThePapersMomentExchangesEnergyWithASpinningBond)
{
  const EnergyTrace t = spin(SpinCase{0.01, 0.01}, 2e-7, 0.02);
  ASSERT_TRUE(t.finished);
  EXPECT_GT(t.most, 0.05);
}

// Without cohesion the same spun disc slides and rolls round its neighbour: it may lose energy
// (slip, the rolling moment), never gain more than the integrator's fluctuation. Today's core
// passes this; it guards the fix of the bonds.
TEST(EnergyUnderSpin, AnUnbondedSpinningContactNeverGains)
{
  const double dt = 2e-7, t_end = 0.02;
  for (const SpinCase c :
       {SpinCase{0.01, 0.01, 0.0, 0.0}, SpinCase{0.1, 0.01, 0.0, 0.0},
        SpinCase{0.001, 0.01, 0.0, 0.0}, SpinCase{0.01, 0.01, 0.0, 0.0, 1000.0}}) {
    const EnergyTrace t = spin(c, dt, t_end);
    ASSERT_TRUE(t.finished) << name(c);
    std::printf("[ spin     ] unbonded %s: E - E0 within [%+.3e, %+.3e] of E0\n", name(c).c_str(),
                t.least, t.most);
    EXPECT_LT(t.most, 1e-6) << name(c);
  }
}
