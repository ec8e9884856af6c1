// pair_style ... moment work (virtual_work.h): a bond's resultants are the derivatives of its
// stored energy. Reference: central finite differences of the energy the law itself stores
// (normal and tangential springs), at a fixed region and offset, on random bonded states that
// a trajectory of turns and approaches left; and at zero turns the paper's resultants.
#include "contact_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace planedem;

namespace {

using Undamped = Features<false, true, true, true>;

ContactParams bond(bool work)
{
  ContactParams p;
  p.kn = 1e10;
  p.ks = 4e9;
  p.tension = 1e8;
  p.cohesion = 1e8;
  p.mu = 0.5;
  p.moment_work = work;
  return p;
}

PairGeometry geometry(double ri, double rj, double delta)
{
  PairGeometry g;
  g.ri = ri;
  g.rj = rj;
  g.delta = delta;
  g.mean_mass = 1.0;
  g.dt = 1e-6;
  return g;
}

// A bond formed at delta0 and taken through `steps` random turns and approaches; its state.
ContactState bonded_state(const ContactParams &p, double ri, double rj, double delta0,
                          std::mt19937_64 &rng, int steps, double turn)
{
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<double> h(full_state_size, 0.0);
  ContactState s;
  StepInput in;
  in.geometry = geometry(ri, rj, delta0);
  in.nx = 1.0;
  in.check_history = false;
  for (int k = 0; k < steps; ++k) {
    in.touching = k > 0;
    if (k > 0) {
      in.geometry.delta = delta0 * (1.0 + 0.3 * U(rng));
      in.rot_i = turn * U(rng);
      in.rot_j = turn * U(rng);
    }
    step<Undamped>(p, in, s, h.data());
  }
  return unpack<Undamped::tangential, Undamped::cohesion>(h.data());
}

// The stored energy and the resultants at (delta, theta_i, theta_j) from state s, region and
// offsets as s holds them (the step re-evaluated, nothing advanced).
ContactResult at(const ContactParams &p, const ContactState &s, double ri, double rj, double delta,
                 double dti = 0.0, double dtj = 0.0)
{
  ContactState c = s;
  c.theta_i += dti;
  c.theta_j += dtj;
  c.theta_i_prev = c.theta_i;
  c.theta_j_prev = c.theta_j;
  c.delta_prev = delta;
  c.slip_prev = c.slip;
  return evaluate<Undamped>(p, geometry(ri, rj, delta), c);
}

struct Mismatch {
  double n = 0.0, i = 0.0, j = 0.0;    // |dE/dq - G_q| / force scale
};

// G_delta = F_n, G_theta_i = -T_i, G_theta_j = -T_j against dE/dq.
Mismatch mismatch(const ContactParams &p, const ContactState &s, double ri, double rj)
{
  const double d = s.delta, hd = 1e-6 * d, ht = 1e-7;
  const ContactResult r = at(p, s, ri, rj, d);
  const double dEd = (at(p, s, ri, rj, d + hd).energy - at(p, s, ri, rj, d - hd).energy) / (2 * hd);
  const double dEi = (at(p, s, ri, rj, d, ht).energy - at(p, s, ri, rj, d, -ht).energy) / (2 * ht);
  const double dEj =
      (at(p, s, ri, rj, d, 0.0, ht).energy - at(p, s, ri, rj, d, 0.0, -ht).energy) / (2 * ht);
  // force scale: the compressive force of the region at formation, and that times the radius
  const double F = std::fabs(r.Fn) + std::fabs(r.Fs) + p.kn * r.width * d;
  const double T = F * std::min(ri, rj);
  return {std::fabs(dEd - r.Fn) / F, std::fabs(dEi + r.Ti) / T, std::fabs(dEj + r.Tj) / T};
}

}    // namespace

// On 200 random bonds (equal and unequal discs, turned by up to about 0.03 rad, the common turn
// included), the resultants with moment work are the derivatives of the stored energy to 1e-5 of
// the force scale (measured: 8e-8, the differences' own error); the paper's are not, at first order
// in the kept turns (term B of bench/spin_energy.md: 1e-3 to 1e-1 here).
TEST(VirtualWork, TheResultantsAreTheDerivativesOfTheStoredEnergy)
{
  std::mt19937_64 rng(19);
  double worst_work = 0.0, worst_paper = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const double ri = 0.01, rj = trial % 2 ? 0.01 : 0.003, delta0 = 2e-6;
    const ContactState s = bonded_state(bond(true), ri, rj, delta0, rng, 20, 3e-3);
    ASSERT_FALSE(s.region.empty()) << trial;
    const ContactState sp = s;
    const Mismatch w = mismatch(bond(true), s, ri, rj), q = mismatch(bond(false), sp, ri, rj);
    worst_work = std::max({worst_work, w.n, w.i, w.j});
    worst_paper = std::max({worst_paper, q.n, q.i, q.j});
  }
  std::printf("[ vw       ] worst mismatch: moment work %.3g, paper %.3g\n", worst_work,
              worst_paper);
  EXPECT_LT(worst_work, 1e-6);
  EXPECT_GT(worst_paper, 1e-3);
}

// At zero turns the virtual-work resultants are the paper's (to round-off), and in every state
// the torques satisfy T_i + T_j = (r'_i + r'_j) F_s: angular momentum is exact.
TEST(VirtualWork, AtZeroTurnsTheResultantsAreThePapersAndAngularMomentumIsExact)
{
  const double ri = 0.01, rj = 0.004;
  for (const double delta : {2e-6, 5e-7, -1e-7}) {
    ContactState s = first_touch(1.0, 0.0, 2e-6);
    ContactResult paper = evaluate<Undamped>(bond(false), geometry(ri, rj, 2e-6), s);
    ContactState a = s, b = s;
    paper = evaluate<Undamped>(bond(false), geometry(ri, rj, delta), a);
    const ContactResult work = evaluate<Undamped>(bond(true), geometry(ri, rj, delta), b);
    const double scale = std::fabs(paper.Fn) + 1e-30;
    EXPECT_LT(std::fabs(work.Fn - paper.Fn), 1e-14 * scale) << delta;
    EXPECT_LT(std::fabs(work.Fs - paper.Fs), 1e-14 * scale) << delta;
    EXPECT_LT(std::fabs(work.Ti - paper.Ti), 1e-14 * scale * ri) << delta;
  }
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const ContactState s = bonded_state(bond(true), ri, rj, 2e-6, rng, 15, 3e-3);
    const ContactResult r = at(bond(true), s, ri, rj, s.delta);
    const double sum = ri + rj, arm_i = ri - s.delta * rj / sum, arm_j = rj - s.delta * ri / sum;
    EXPECT_LT(std::fabs(r.Ti + r.Tj - (arm_i + arm_j) * r.Fs),
              1e-12 * (std::fabs(r.Ti) + std::fabs(r.Tj) + 1e-30))
        << trial;
  }
}

// Two equal discs bonded at the overlap delta0 (region |x| <= a, delta0 = a^2 / r) and turned
// oppositely by theta. Without load (at delta0 / 3, where F_n = 0 over that region) moment work
// bends the bond as the paper's closed form does, -(4/3) k_n a^3 theta; at the formation overlap,
// pressed by F_n = (4/3) k_n a delta0, the normal force's torque about the material's place,
// r theta F_n, cancels it: the stored energy has no bending stiffness there (E''(0) = 0,
// docs/model.md), where the paper's moment keeps -(4/3) k_n a^3 theta.
TEST(VirtualWork, ABondBendsAsThePapersWithoutLoadAndNotAtItsFormationOverlap)
{
  const double r = 0.01, delta0 = 1e-6, a = std::sqrt(delta0 * r), theta = 1e-5;
  ContactParams p = bond(true);
  p.ks = 0.0;
  const double closed = -4.0 / 3.0 * p.kn * a * a * a * theta;
  const auto bent = [&](const ContactParams &q, double delta) {
    ContactState s = first_touch(1.0, 0.0, delta0);
    evaluate<Undamped>(q, geometry(r, r, delta0), s);    // the region |x| <= a
    s.theta_i = s.theta_i_prev = theta;
    s.theta_j = s.theta_j_prev = -theta;
    s.delta_prev = delta;
    return evaluate<Undamped>(q, geometry(r, r, delta), s);
  };
  const ContactResult unloaded = bent(p, delta0 / 3.0), pressed = bent(p, delta0);
  EXPECT_LT(std::fabs(unloaded.Fn), 1e-5 * p.kn * a * delta0);    // the turns part: r theta^2
  EXPECT_NEAR(unloaded.Ti / closed, 1.0, 1e-3);
  EXPECT_LT(std::fabs(pressed.Ti / closed), 1e-3);
  ContactParams paper = p;
  paper.moment_work = false;
  EXPECT_NEAR(bent(paper, delta0).Ti / closed, 1.0, 1e-3);
}
