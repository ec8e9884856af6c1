// The energy ledger of a disc j bonded to a fixed disc i, pressed by a constant radial force P and
// spun at omega0, undamped, step by step: where the gain of mechanical energy comes from.
// Per step, gain = dE_stored - W (W the work of the discs on the contact, the core's trapezoid),
// split into
//   J_common   the jump of stored energy when advance() drops the common turn (no work behind it)
//   J_rolloff  the jump when a bond that rolled its width re-anchors
//   growth     the stored energy of the parts that join the region (normal / tangential)
//   mismatch   sum over q of (G_q - dE/dq) dq, G the core's generalised forces
//              (G_delta = Fn, G_theta_i = -M - r'_i Fs, G_theta_j = M - r'_j Fs), by term:
//     A  (1 - cos theta) M          the moment of the normal force vs d u_n / d theta (x cos theta)
//     B  r' sin(theta) Fn           the normal force's arm: d u_n / d theta has - r' sin theta
//     C  sin(Theta) Ms              d u_s / d theta has sin(Theta) x (Ms = int f_s x)
//     D  r' (1 - cos Theta) Fs      the tangential arm r' vs r' cos Theta
//     E  Fn (r_j (1-cos ti) + r_i (1-cos tj)) / (ri + rj)   d r' / d delta in u_n
//     Fd Fs (r_j sin Ti + r_i sin Tj) / (ri + rj)          d r' / d delta in u_s
//   (Theta = theta + common, the turns u_s is taken at.)
// usage: ledger ri rj dt t_end [omega0 P kn ks T]; build: g++ -std=c++17 -O2 -Isrc/core ...
#include "plane_contact.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace planedem;
using F = Features<false, true, true, true>;

struct Frozen {    // a state of the contact to integrate over (the law's variables)
  double delta, ti, tj, common, origin;
  double slip[3], normal[3];
  IntervalSet region;
};

struct Integrals {
  double Fn = 0, Fs = 0, M = 0, Ms = 0, En = 0, Es = 0;
};

static double ri, rj, kn, ks;

static Integrals integrate(const Frozen &z)
{
  const double sum = ri + rj, kappa = sum / (ri * rj);
  const double arm_i = ri - z.delta * rj / sum, arm_j = rj - z.delta * ri / sum;
  const TurnTrig a = turn_trig(z.ti), b = turn_trig(z.tj), A = turn_trig(z.ti + z.common),
               B = turn_trig(z.tj + z.common);
  Integrals o;
  for (int m = 0; m < z.region.n; ++m) {
    const detail::GaussNodes g = detail::gauss_nodes(z.region.piece[m].lo, z.region.piece[m].hi);
    for (int k = 0; k < 3; ++k) {
      const double t = g.t[k], w = g.w[k], x = t + z.origin;
      const double overlap = z.delta - 0.5 * kappa * x * x - a.sin * x - arm_i * a.one_minus_cos + b.sin * x -
                        arm_j * b.one_minus_cos + z.normal[0] + (z.normal[1] + z.normal[2] * t) * t;
      const double us = A.one_minus_cos * x - arm_i * A.sin - B.one_minus_cos * x - arm_j * B.sin;
      const double e = us - (z.slip[0] + (z.slip[1] + z.slip[2] * t) * t);
      o.Fn += w * kn * overlap;
      o.M += w * kn * overlap * x;
      o.Fs += w * ks * e;
      o.Ms += w * ks * e * x;
      o.En += w * 0.5 * kn * overlap * overlap;
      o.Es += w * 0.5 * ks * e * e;
    }
  }
  return o;
}

struct Terms {
  double q[3];    // the generalised forces' mismatch G - dE/dq for delta, theta_i, theta_j
  double A[2], B[2], C[2], D[2], E, Fd;
};

static Terms terms(const Frozen &z)
{
  const double sum = ri + rj;
  const double arm_i = ri - z.delta * rj / sum, arm_j = rj - z.delta * ri / sum;
  const TurnTrig a = turn_trig(z.ti), b = turn_trig(z.tj), A = turn_trig(z.ti + z.common),
               B = turn_trig(z.tj + z.common);
  const Integrals I = integrate(z);
  Terms t;
  t.A[0] = -a.one_minus_cos * I.M;
  t.A[1] = b.one_minus_cos * I.M;
  t.B[0] = arm_i * a.sin * I.Fn;
  t.B[1] = arm_j * b.sin * I.Fn;
  t.C[0] = -A.sin * I.Ms;
  t.C[1] = B.sin * I.Ms;
  t.D[0] = -arm_i * A.one_minus_cos * I.Fs;
  t.D[1] = -arm_j * B.one_minus_cos * I.Fs;
  t.E = -I.Fn * (rj * a.one_minus_cos + ri * b.one_minus_cos) / sum;
  t.Fd = -I.Fs * (rj * A.sin + ri * B.sin) / sum;
  t.q[0] = t.E + t.Fd;
  t.q[1] = t.A[0] + t.B[0] + t.C[0] + t.D[0];
  t.q[2] = t.A[1] + t.B[1] + t.C[1] + t.D[1];
  return t;
}

static Frozen frozen_end(const ContactState &s)
{
  Frozen z{s.delta, s.theta_i, s.theta_j, s.common, s.origin, {}, {}, s.region};
  for (int k = 0; k < 3; ++k) {
    z.slip[k] = s.slip[k];
    z.normal[k] = s.normal[k];
  }
  return z;
}

// the start of the step that advance() prepared: the re-anchored reference at the old
// configuration (the turns before the increments), over the region of the step before
static Frozen frozen_start(const ContactState &s)
{
  Frozen z{s.delta_prev, s.theta_i_prev, s.theta_j_prev, s.common, s.origin, {}, {}, s.region};
  for (int k = 0; k < 3; ++k) {
    z.slip[k] = s.slip_prev[k];
    z.normal[k] = s.normal[k];
  }
  return z;
}

int main(int argc, char **argv)
{
  ri = argc > 1 ? atof(argv[1]) : 0.01;
  rj = argc > 2 ? atof(argv[2]) : 0.01;
  const double dt = argc > 3 ? atof(argv[3]) : 1e-6, tend = argc > 4 ? atof(argv[4]) : 0.1;
  const double w0 = argc > 5 ? atof(argv[5]) : 100.0, P = argc > 6 ? atof(argv[6]) : 100.0;
  ContactParams p;
  p.kn = kn = argc > 7 ? atof(argv[7]) : 1e10;
  p.ks = ks = argc > 8 ? atof(argv[8]) : 4e9;
  p.tension = p.cohesion = argc > 9 ? atof(argv[9]) : 1e8;
  p.mu = 0.5;
  const double rho = 2600.0, mj = rho * M_PI * rj * rj, Ij = 0.5 * mj * rj * rj;
  const double kappa = (ri + rj) / (ri * rj);
  const double d0 = std::pow(P / (4.0 / 3.0 * kn * std::sqrt(2.0 / kappa)), 2.0 / 3.0);
  double x = ri + rj - d0, y = 0.0, vx = 0.0, vy = 0.0, w = w0;
  PairGeometry g;
  g.ri = ri;
  g.rj = rj;
  g.mean_mass = mj;
  g.dt = dt;
  ContactState s;
  ContactResult r;
  double fx = 0, fy = 0, tq = 0;
  // the ledger
  double J_common = 0, J_roll = 0, grow_n = 0, grow_s = 0, W = 0, dstored = 0, slip = 0;
  double mis[3] = {0, 0, 0}, mA = 0, mB = 0, mC = 0, mD = 0, mE = 0, mF = 0;
  double chk_energy = 0, dW = 0, cont_mine = 0;
  long rolloffs = 0;
  bool started = false;
  auto forces = [&](double rot_j) {
    const double d = std::hypot(x, y), nx = x / d, ny = y / d;
    g.delta = ri + rj - d;
    if (!started) {
      s = first_touch(nx, ny, g.delta, vx * nx + vy * ny, dt);
      r = evaluate<F>(p, g, s);
      started = true;
    } else {
      const ContactState end_before = s;
      const double sum = ri + rj;
      const double arm_i = ri - s.delta * rj / sum, arm_j = rj - s.delta * ri / sum;
      const detail::ReanchorChoice c = detail::reanchor_choice<F>(p, arm_i, arm_j, s);
      advance<F>(p, ri, rj, s, 0.0, rot_j, nx, ny);
      const double E_before = r.energy;
      const Integrals Ib = integrate(frozen_end(end_before));
      chk_energy = std::max(chk_energy, std::fabs(Ib.En + Ib.Es - E_before) / (E_before + 1e-30));
      const Frozen zs = frozen_start(s);
      const Integrals Is = integrate(zs);
      const double jump = Is.En + Is.Es - E_before;
      if (c.rolled_off) {
        J_roll += jump;
        ++rolloffs;
      } else
        J_common += jump;
      const Terms ts = terms(zs);
      r = evaluate<F>(p, g, s);
      const double dq[3] = {s.delta - s.delta_prev, s.theta_i - s.theta_i_prev,
                            s.theta_j - s.theta_j_prev};
      Frozen ze = frozen_end(s);
      const Integrals Ie = integrate(ze);
      ze.region = zs.region;    // the end of the step over the region of its start
      const Integrals Ieo = integrate(ze);
      grow_n += Ie.En - Ieo.En;
      grow_s += Ie.Es - Ieo.Es;
      const Terms te = terms(ze);
      for (int k = 0; k < 3; ++k) mis[k] += 0.5 * (ts.q[k] + te.q[k]) * dq[k];
      mA += 0.5 * ((ts.A[0] + te.A[0]) * dq[1] + (ts.A[1] + te.A[1]) * dq[2]);
      mB += 0.5 * ((ts.B[0] + te.B[0]) * dq[1] + (ts.B[1] + te.B[1]) * dq[2]);
      mC += 0.5 * ((ts.C[0] + te.C[0]) * dq[1] + (ts.C[1] + te.C[1]) * dq[2]);
      mD += 0.5 * ((ts.D[0] + te.D[0]) * dq[1] + (ts.D[1] + te.D[1]) * dq[2]);
      mE += 0.5 * (ts.E + te.E) * dq[0];
      mF += 0.5 * (ts.Fd + te.Fd) * dq[0];
      {
        const double sum = ri + rj;
        auto G = [&](const Frozen &z, const Integrals &I, double *q) {
          const double a = ri - z.delta * rj / sum, b = rj - z.delta * ri / sum;
          q[0] = I.Fn;
          q[1] = -I.M - a * I.Fs;
          q[2] = I.M - b * I.Fs;
        };
        double gs[3], ge[3];
        Frozen zeo = ze;
        G(zs, Is, gs);
        G(zeo, Ieo, ge);
        double Wm = 0;
        for (int k = 0; k < 3; ++k) Wm += 0.5 * (gs[k] + ge[k]) * dq[k];
        dW += r.work - Wm;
        cont_mine += Ieo.En + Ieo.Es - Is.En - Is.Es - Wm;
      }
      W += r.work;
      dstored += r.energy - E_before;
      slip += r.dissipated_slip;
    }
    const double tx = -ny, ty = nx;
    fx = r.Fn * nx - r.Fs * tx - P * nx;
    fy = r.Fn * ny - r.Fs * ty - P * ny;
    tq = r.Tj;
    return d;
  };
  double d = forces(0.0);
  const double dref = d;
  auto energy = [&]() {
    return 0.5 * mj * (vx * vx + vy * vy) + 0.5 * Ij * w * w + r.energy + P * (d - dref);
  };
  const double E0 = energy();
  const long n = std::lround(tend / dt);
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
  }
  const double gain = energy() - E0;
  const double cont = dstored - W - J_common - J_roll - grow_n - grow_s;
  std::printf("ri %g rj %g dt %g t %g omega0 %g P %g kn %g ks %g T=c %g\n", ri, rj, dt, tend, w0,
              P, kn, ks, p.tension);
  std::printf("E0 %.6g J/m; all figures below / E0\n", E0);
  std::printf("gain (E - E0)            %+.5f\n", gain / E0);
  std::printf("dE_stored - W            %+.5f   (the integrator's share: %+.2e)\n",
              (dstored - W) / E0, (gain - (dstored - W)) / E0);
  std::printf("  J_common (drop common) %+.5f\n", J_common / E0);
  std::printf("  J_rolloff (%6ld times) %+.5f\n", rolloffs, J_roll / E0);
  std::printf("  growth normal          %+.5f\n", grow_n / E0);
  std::printf("  growth tangential      %+.5f\n", grow_s / E0);
  std::printf("  continuous             %+.5f  = -mismatch %+.5f (rest %+.2e)\n", cont / E0,
              -(mis[0] + mis[1] + mis[2]) / E0, (cont + mis[0] + mis[1] + mis[2]) / E0);
  std::printf("    -A (1-cos) M         %+.5f\n", -mA / E0);
  std::printf("    -B r' sin(theta) Fn  %+.5f\n", -mB / E0);
  std::printf("    -C sin(Theta) Ms     %+.5f\n", -mC / E0);
  std::printf("    -D r'(1-cos) Fs      %+.5f\n", -mD / E0);
  std::printf("    -E dr'/ddelta in u_n %+.5f\n", -mE / E0);
  std::printf("    -F dr'/ddelta in u_s %+.5f\n", -mF / E0);
  std::printf("  W - W_mine %+.3e   continuous over the old region, own W %+.5f\n", dW / E0, cont_mine / E0);
  std::printf("  (slip work %.2e, energy check %.1e)\n", slip / E0, chk_energy);
}
