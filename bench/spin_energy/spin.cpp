// A disc j bonded to a fixed disc i, pressed toward it by a constant radial force P and spun at
// omega0, undamped: velocity Verlet (as fix nve/sphere disc: the rotation over the step is the
// half-step omega times dt), the core's step<F> each step. Prints the mechanical energy
// E = kinetic + rotational + stored + P (d - d0) (d the centre distance) relative to its start.
// Build: g++ -std=c++17 -O2 -Isrc/core bench/spin_energy/spin.cpp (bench/spin_energy.md).
// usage: spin ri rj dt t_end [omega0 P kn ks T c mu P0]
#include "contact_step.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace planedem;
using F = Features<false, true, true, true>;

int main(int argc, char **argv)
{
  const double ri = argc > 1 ? atof(argv[1]) : 0.01, rj = argc > 2 ? atof(argv[2]) : 0.01;
  const double dt = argc > 3 ? atof(argv[3]) : 1e-6, tend = argc > 4 ? atof(argv[4]) : 0.1;
  const double w0 = argc > 5 ? atof(argv[5]) : 100.0, P = argc > 6 ? atof(argv[6]) : 100.0;
  ContactParams p;
  p.kn = argc > 7 ? atof(argv[7]) : 1e10;
  p.ks = argc > 8 ? atof(argv[8]) : 4e9;
  p.tension = argc > 9 ? atof(argv[9]) : 1e8;
  p.cohesion = argc > 10 ? atof(argv[10]) : 1e8;
  p.mu = argc > 11 ? atof(argv[11]) : 0.5;
  const bool verbose = getenv("VERBOSE") != nullptr;
  const double rho = 2600.0;
  const double mj = rho * M_PI * rj * rj, Ij = 0.5 * mj * rj * rj;
  // rest overlap where the 3/2-power law carries P
  const double kappa = (ri + rj) / (ri * rj);
  // the pair starts at rest at the overlap whose 3/2-power force is P0 (default P)
  const double P0 = argc > 12 ? atof(argv[12]) : P;
  const double d0 = std::pow(P0 / (4.0 / 3.0 * p.kn * std::sqrt(2.0 / kappa)), 2.0 / 3.0);
  double x = ri + rj - d0, y = 0.0, vx = 0.0, vy = 0.0, w = w0;
  std::vector<double> hist(full_state_size, 0.0);
  bool touching = false;
  ContactState s;
  double fx = 0, fy = 0, tq = 0, stored = 0, slipw = 0, released = 0, work = 0;
  double maxbeta = 0, maxwidth_ratio = 0, width0 = 0;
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
    in.rot_i = 0.0;
    in.rot_j = rot_j;
    in.vn = vx * in.nx + vy * in.ny;
    in.touching = touching;
    in.check_history = false;
    const StepOutcome o = step<F>(p, in, s, hist.data());
    touching = o.touching;
    const ContactResult &r = o.result;
    if (o.problem != StepProblem::none) {
      std::fprintf(stderr, "problem %d\n", int(o.problem));
      std::exit(1);
    }
    const double tx = -in.ny, ty = in.nx;
    // force on j: Fn n - Fs t, torque Tj; the pressing force -P n
    fx = r.Fn * in.nx - r.Fs * tx - P * in.nx;
    fy = r.Fn * in.ny - r.Fs * ty - P * in.ny;
    tq = r.Tj;
    stored = r.energy;
    slipw += r.dissipated_slip;
    released += r.released;
    work += r.work;
    maxbeta = std::max(maxbeta, std::fabs(s.theta_i - s.theta_j));
    if (width0 == 0) width0 = r.width;
    maxwidth_ratio = std::max(maxwidth_ratio, r.width / width0);
    return d;
  };
  double d = forces(0.0);
  const double dref = d;
  auto energy = [&]() {
    return 0.5 * mj * (vx * vx + vy * vy) + 0.5 * Ij * w * w + stored + P * (d - dref);
  };
  const double E0 = energy(), Ekin0 = 0.5 * Ij * w0 * w0;
  const long n = std::lround(tend / dt);
  const long every = std::max(1L, n / 20);
  double Emax = E0, Emin = E0, Emean2 = 0.0;
  long nmean2 = 0;
  for (long k = 1; k <= n; ++k) {
    vx += 0.5 * dt * fx / mj;
    vy += 0.5 * dt * fy / mj;
    w += 0.5 * dt * tq / Ij;
    x += dt * vx;
    y += dt * vy;
    d = forces(w * dt);
    vx += 0.5 * dt * fx / mj;
    vy += 0.5 * dt * fy / mj;
    w += 0.5 * dt * tq / Ij;
    const double E = energy();
    Emax = std::max(Emax, E);
    Emin = std::min(Emin, E);
    if (2 * k >= n) {
      Emean2 += E;
      ++nmean2;
    }
    if (verbose && k % every == 0)
      std::printf("t %.4f  (E-E0)/E0 %+.5f  phi %.3f  w %.2f  delta/d0 %.3f  slip %.3g released %.3g\n",
                  k * dt, (E - E0) / E0, std::atan2(y, x), w, (ri + rj - d) / d0, slipw / E0,
                  released / E0);
  }
  std::printf("x %.17g y %.17g w %.17g\n", x, y, w);
  std::printf("final (E-E0)/E0 %+.5f  max %+.5f  min %+.5f  mean over the 2nd half %+.5f  E0 %.6g (rot %.6g)  max|beta| %.3f  width/width0 max %.2f  slip %.2e\n",
              (energy() - E0) / E0, (Emax - E0) / E0, (Emin - E0) / E0, (Emean2 / nmean2 - E0) / E0, E0, Ekin0, maxbeta, maxwidth_ratio, slipw / E0);
}
