// Conservation: momentum and angular momentum of the bonded cluster, and the energy ledgers
// (kinetic, stored, the dissipation counters and the work on the contacts) of collisions, a
// tearing bond and a disc rolling round a bonded neighbour.
#include "decks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

// A disc (diameter 5 mm, a soil-like bond) bonded to a free neighbour and spinning at omega
// (rad/s): the bond rolls round like a zipper.
std::string spinning_pair(const std::string &omega)
{
  return two_disc_box + fmt::format(R"(
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 0.004998 0 0 units box
set type 1 diameter 0.005
set type 1 density/disc 2650
pair_style gran/plane/history
pair_coeff 1 1 1e10 4e9 0 0 0.5 5e4 tension 5e4
neighbor 0.001 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
set atom 2 omega 0 0 {}
timestep 1e-6
)",
                                    omega);
}

struct Totals {
  double px, py, L, E;
};

// momentum, angular momentum about the origin (unwrapped, discs I = m r^2 / 2), energy
Totals totals(LammpsSession &s, double pe_and_dissipation)
{
  auto *atom = s.lmp->atom;
  const auto rows = s.atoms();
  Totals t{0, 0, 0, pe_and_dissipation};
  for (int i = 0; i < atom->nlocal; ++i) {
    const auto &row = rows[atom->tag[i]];
    const double m = atom->rmass[i], r = atom->radius[i];
    t.px += m * row[2];
    t.py += m * row[3];
    t.L += m * (row[0] * row[3] - row[1] * row[2]) + 0.5 * m * r * r * row[4];
    t.E += 0.5 * m * (row[2] * row[2] + row[3] * row[3]) + 0.25 * m * r * r * row[4] * row[4];
  }
  return t;
}

// The computes of the kinetic, rotational and stored energy (and compute pair cp), reported
// with `columns`, and run 0 to evaluate them.
std::string energy_output(const std::string &columns)
{
  return "compute erot all erotate/sphere\ncompute cp all pair gran/plane/history\n"
         "thermo_style custom step ke c_erot pe" +
         columns + "\nrun 0\n";
}

// Translational and rotational kinetic energy of discs: erotate/sphere takes a sphere's inertia
// (2/5 m r^2), nve/sphere disc integrates discs (1/2 m r^2).
double kinetic_energy(LammpsSession &s)
{
  return s.equal("ke") + 1.25 * s.equal("c_erot");
}

}    // namespace

TEST(Conservation, MomentumAndAngularMomentumOfTheBondedCluster)
{
  LammpsSession s;
  load_cluster(s, 0);
  s.cmd("run 0");
  const Totals t0 = totals(s, 0);
  s.cmd("run 1000");
  const Totals t1 = totals(s, 0);
  const double p = std::hypot(t0.px, t0.py);
  EXPECT_LT(std::fabs(t1.px - t0.px) / p, 1e-12);
  EXPECT_LT(std::fabs(t1.py - t0.py) / p, 1e-12);
  EXPECT_LT(std::fabs(t1.L - t0.L) / std::fabs(t0.L), 1e-10);
}

// Central collisions (no rotation, where the model has an energy): kinetic + stored energy
// + dashpot work (entry 4) + spring energy released by the region rule (entry 7) stays
// constant up to the integrator's error, with and without a bond that breaks.
TEST(Conservation, DissipationCountersCloseTheEnergyBalanceOfCentralCollisions)
{
  for (const char *c : {"0", "1e5"}) {
    LammpsSession s;
    s.cmds(head_on(0.01001, 0.05,
                   fmt::format("pair_style gran/plane/history tangential no\n"
                               "pair_coeff 1 1 1e11 0 0.3 0 0 {}",
                               c)) +
           R"(
timestep 1e-8
compute cp all pair gran/plane/history
thermo_style custom step ke pe c_cp[4] c_cp[7]
run 0
)");
    auto energy = [&]() {
      return s.equal("ke") + s.equal("pe") + s.compute_vector("cp", 3) + s.compute_vector("cp", 6);
    };
    const double e0 = energy();
    s.cmd("run 60000");
    const double e1 = energy();
    const double damp = s.compute_vector("cp", 3), released = s.compute_vector("cp", 6);
    EXPECT_GT(damp, 0.1 * e0);    // meaningful only if the dashpots took a good part
    EXPECT_EQ(s.compute_vector("cp", 0), 0.0) << "the discs must have separated";
    EXPECT_EQ(s.compute_vector("cp", 2), c[0] == '0' ? 0.0 : 1.0);
    EXPECT_LT(std::fabs(e1 - e0) / e0, 1e-3)
        << "c " << c << " damping " << damp << " released " << released;
  }
}

// Without dashpots, a bond that breaks in a head-on rebound closes the balance of kinetic +
// stored energy + entry 7 to round-off: the parts of the region that tear off take k_n u0 u / 2
// with them (consistent with the trapezoid the integrator's work is). Taking them at the strain
// of the step before left 6e-5 of the energy, first order in dt.
TEST(Conservation, ATearingBondWithoutDashpotsBalancesToRoundOff)
{
  LammpsSession s;
  s.cmds(head_on(0.01001, 0.05,
                 "pair_style gran/plane/history tangential no damping no\n"
                 "pair_coeff 1 1 1e11 0 0 0 0 1e5") +
         R"(
timestep 4e-8
compute cp all pair gran/plane/history
thermo_style custom step ke pe c_cp[7]
run 0
)");
  auto energy = [&]() { return s.equal("ke") + s.equal("pe") + s.compute_vector("cp", 6); };
  const double e0 = energy();
  s.cmd("run 15000");
  EXPECT_EQ(s.compute_vector("cp", 2), 1.0);                     // the bond broke
  EXPECT_GT(std::fabs(s.compute_vector("cp", 6)), 1e-3 * e0);    // and took energy with it
  EXPECT_LT(std::fabs(energy() - e0), 1e-9 * e0);
}

// A disc spinning against a bonded neighbour rolls round it (the bond rolls like a zipper:
// tearing behind, bonding ahead). Gravity-free and undamped, nothing can feed it energy: its
// kinetic + rotational + stored energy must not grow, and the discs must not sink into each
// other. Before bonds were re-anchored it gained 160 times its energy (docs/model.md).
TEST(Conservation, ASpinningDiscRollsRoundABondedNeighbourWithoutGainingEnergy)
{
  for (const char *spin : {"100", "-100", "1000"}) {
    LammpsSession s;
    s.cmds(spinning_pair(spin) + energy_output(""));
    auto mechanical = [&]() { return kinetic_energy(s) + s.equal("pe"); };
    const double e0 = mechanical();
    double most = e0, closest = 1.0;
    for (int k = 0; k < 50; ++k) {
      s.cmd("run 2000");
      most = std::max(most, mechanical());
      closest = std::min(closest, s.equal("sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)"));
    }
    EXPECT_LT(most, e0 * (1 + 1e-3)) << "spin " << spin;
    EXPECT_GT(closest, 0.005 * (1 - 1e-3)) << "spin " << spin;    // no sinking: < 0.1% of d
    EXPECT_GT(std::fabs(s.equal("atan2(y[2]-y[1],x[2]-x[1])")), 0.3) << "it did not roll round";
  }
}

// compute pair entry 9, the work the discs did on the contacts, closes the energy ledger of
// every contact: kinetic + rotational energy + entry 9 is conserved (to the integrator's
// error), whether the contacts turn or not. What stored energy and the dissipation counters
// (entries 4, 5, 7) leave of entry 9 is the work of the model's non-conservative kinematics:
// near zero for central collisions, and for a disc spinning against a bonded neighbour the
// amount by which the counters overstate its dissipation (docs/model.md).
TEST(Conservation, KineticEnergyPlusTheWorkOnTheContactsIsConserved)
{
  struct Case {
    const char *name;
    std::string deck;
    double kinematic_bound;    // |work - pe - counters| / work at most
  };
  const Case cases[] = {
      {"central collision, bond breaks",
       head_on(0.01001, 0.05,
               "pair_style gran/plane/history tangential no\n"
               "pair_coeff 1 1 1e11 0 0.3 0 0 1e5") +
           "timestep 1e-8\n",
       1e-2},
      // 7.8% measured: the work of the paper's moment on the turning bond. (2.2% while the
      // material joining the bond's region came with strained tangential springs, energy
      // without work that offset most of it: bench/spin_energy.md.)
      {"disc spinning against a bonded neighbour", spinning_pair("100"), 0.1}};
  for (const Case &c : cases) {
    LammpsSession s;
    s.cmds(c.deck + energy_output(" c_cp[9]"));
    const double k0 = kinetic_energy(s), w0 = s.compute_vector("cp", 8);
    double worst = 0.0, most_work = 0.0;
    for (int k = 0; k < 30; ++k) {
      s.cmd("run 2000");
      const double work = s.compute_vector("cp", 8) - w0;
      worst = std::max(worst, std::fabs(kinetic_energy(s) + work - k0));
      most_work = std::max(most_work, std::fabs(work));
    }
    ASSERT_GT(most_work, 0.1 * k0) << c.name;    // the contacts took a good part of it
    EXPECT_LT(worst, 1e-3 * k0) << c.name;
    const double work = s.compute_vector("cp", 8) - w0;
    const double counted = s.equal("pe") + s.compute_vector("cp", 3) + s.compute_vector("cp", 4) +
                           s.compute_vector("cp", 6);
    EXPECT_LT(std::fabs(work - counted), c.kinematic_bound * std::fabs(work))
        << c.name << ": work " << work << ", stored and counted " << counted;
    std::printf("[ ledger   ] %s: work on the contacts %.6g, stored + counted %.6g (%+.1f%%)\n",
                c.name, work, counted, 100 * (counted - work) / work);
  }
}

// issue 19, item 3, in LAMMPS: a disc bonded to a fixed one, pressed with 100 N/m and spun at
// 100 rad/s, undamped (bench/spin_energy/test_energy_under_spin.cpp in the core). Kinetic,
// rotational (the disc's m r^2 / 2, as fix nve/sphere disc), stored and the pressing force's
// energy: with moment work it gains nothing (sampled every 1000 steps over 0.02 s; at most a
// loss of a few percent, the slip offset's merges), with the paper's moment it swings by more
// than 5% of its energy. pair_style names the moment in the log, and restart files keep it.
TEST(Conservation, ASpinningBondGainsNoEnergyWithMomentWork)
{
  const double P = 100.0, kn = 1e10, r = 0.01;
  const double delta0 = std::pow(P / (4.0 / 3.0 * kn * std::sqrt(r)), 2.0 / 3.0);
  const std::string log = tmpdir() + "/moment.log", file = tmpdir() + "/moment.restart";
  const auto swing = [&](const char *moment) {
    LammpsSession s(log);
    s.cmds(two_discs(0.02 - delta0) + fmt::format(R"(
pair_style gran/plane/history moment {}
pair_coeff 1 1 {} 4e9 0 0 0.5 1e8 tension 1e8
neighbor 0.02 bin
group mover id 2
fix 1 mover nve/sphere disc
fix 2 all enforce2d
fix press mover addforce {} 0 0
set atom 2 omega 0 0 100
timestep 2e-7
compute pa all property/atom mass radius omegaz
variable erot atom 0.25*c_pa[1]*c_pa[2]^2*c_pa[3]^2
compute er all reduce sum v_erot
variable x2 equal x[2]
thermo_style custom step ke c_er pe v_x2
run 0
)",
                                                  moment, kn, -P));
    const double x0 = s.equal("v_x2");
    const auto energy = [&] {
      return s.equal("ke") + s.equal("c_er") + s.equal("pe") + P * (s.equal("v_x2") - x0);
    };
    const double E0 = energy();
    double most = 0.0, least = 0.0;
    for (int k = 0; k < 100; ++k) {
      s.cmd("run 1000");
      const double e = (energy() - E0) / E0;
      most = std::max(most, e);
      least = std::min(least, e);
    }
    if (std::string(moment) == "work") s.cmd("write_restart " + file);
    return std::make_pair(most, least);
  };
  const auto work = swing("work");
  EXPECT_NE(read_text(log).find("slip plastic, moment work"), std::string::npos);
  EXPECT_LT(work.first, 1e-5);
  EXPECT_GT(work.second, -0.06);
  const auto paper = swing("paper");
  std::printf("[ spin     ] (E - E0) / E0 within [%+.3e, %+.3e] with moment work, [%+.3e, %+.3e] "
              "with the paper's\n",
              work.second, work.first, paper.second, paper.first);
  EXPECT_GT(std::max(paper.first, -paper.second), 0.05);
  {
    LammpsSession s(log);
    s.cmds("read_restart " + file + "\ncomm_modify vel yes\nneighbor 0.02 bin\nrun 0");
  }
  EXPECT_NE(read_text(log).find("moment work"), std::string::npos);
}
