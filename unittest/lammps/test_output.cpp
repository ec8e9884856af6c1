// What a run reports: energy, virial, compute pair/local and compute pair of simple contacts,
// write_data of the coefficients, the per-atom damage, the cumulative statistics, the kernel and
// history layout the log names, and the run's energy balance and resolution.
#include "decks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

// Disc 2 of a two-disc deck pulled away from disc 1 at 0.01 m/s (fix move), steps of 1e-6 s.
const std::string pulled_apart =
    "group mover id 2\nfix f2 mover move linear 0.01 0 0\ntimestep 1e-6\n";

// pair_style ... damage yes: per-atom d_damage = 1 - contacts now / most contacts ever
// Two discs bonded at the pull-off stretch T / kn, with damage yes; disc 2 moves away at
// 0.01 m/s (fix move): pulled beyond pull-off after about 1000 steps of 1e-6 s.
std::string damaged_pair(double kn, double T)
{
  return two_discs(0.02 - T / kn) +
         fmt::format(R"(
pair_style gran/plane/history damage yes
pair_coeff 1 1 {} 0 0 0 0 {}
neighbor 0.001 bin
fix 2 all enforce2d
)",
                     kn, T) +
         pulled_apart;
}

}    // namespace

TEST(Output, EnergyVirialAndPairLocalOfAStaticContact)
{
  const double kn = 1e10, delta = 3e-6, r = 0.01, kappa = 2 / r;
  LammpsSession s;
  s.cmds(two_discs_at_rest(delta, fmt::format("pair_coeff 1 1 {} 5e9 0 0 0.5 1e5", kn)));
  s.cmd("run 0");
  const double a = std::sqrt(2 * delta / kappa);
  const double Fn = 4.0 / 3.0 * kn * a * delta;
  const double E = 8.0 / 15.0 * kn * std::sqrt(2 / kappa) * std::pow(delta, 2.5);
  EXPECT_NEAR(s.equal("pe") / E, 1.0, 1e-9);
  EXPECT_NEAR(s.equal("c_pls[1]") / Fn, 1.0, 1e-9);         // F_n per contact
  EXPECT_NEAR(s.equal("c_pls[4]") / (2 * a), 1.0, 1e-9);    // width
  EXPECT_EQ(s.equal("c_pls[5]"), 0.0);                      // nothing in tension
  EXPECT_NEAR(s.equal("fx[1]") / -Fn, 1.0, 1e-9);           // disc 1 pushed to -x
  // virial pressure: P_xx = (x_1 - x_2) f_1x / area (2d)
  const double area = 0.1 * 0.1, d = 0.02 - delta;
  EXPECT_NEAR(s.equal("c_press[1]") / ((-d) * (-Fn) / area), 1.0, 1e-9);
}

TEST(Output, PairLocalSeesTensionAndComputePairCountsBrokenBonds)
{
  const double kn = 1e10, T = 1e5;
  LammpsSession s;
  s.cmds(two_discs_at_rest(T / kn, fmt::format("pair_coeff 1 1 {} 0 0 0 0 {}", kn, T)));
  s.cmds(pulled_apart + "run 1500\n");
  // pulled by 1.5e-5: delta = -5e-6, inside the tensile limit T/kn = 1e-5: all in tension
  EXPECT_EQ(s.compute_vector("cp", 0), 1.0);
  EXPECT_EQ(s.compute_vector("cp", 1), 1.0);
  EXPECT_NEAR(s.equal("c_pls[5]"), 1.0, 1e-12);
  EXPECT_LT(s.equal("c_pls[1]"), 0.0);
  EXPECT_EQ(s.compute_vector("cp", 2), 0.0);
  s.cmd("run 1000");    // delta = -1.5e-5: beyond the limit
  EXPECT_EQ(s.compute_vector("cp", 0), 0.0);
  EXPECT_EQ(s.compute_vector("cp", 2), 1.0);
}

TEST(Output, WriteDataRoundTripsTheCoefficients)
{
  const std::string data = tmpdir() + "/cluster.data";
  std::vector<std::vector<double>> a, b;
  {
    LammpsSession s;
    load_cluster(s, 0);
    s.cmd("pair_style gran/plane/history");    // a new pair style starts without history
    s.cmd("pair_coeff 1 1 2e10 7e9 0.2 0.3 0.4 2e5 tension 1.5e5");
    s.cmd("run 0");
    a = s.atoms();
    s.cmd("write_data " + data);
  }
  {
    LammpsSession s;
    s.cmds(periodic_deck);
    s.cmds(R"(
pair_style gran/plane/history
)");
    s.cmd("read_data " + data);
    s.cmds(R"(
neighbor 0.002 bin
timestep 4e-5
fix plane all enforce2d
run 0
)");
    b = s.atoms();
  }
  const std::string text = read_text(data);
  EXPECT_NE(text.find("1 20000000000 7000000000 0.2 0.3 0.4 200000 tension 150000"),
            std::string::npos)
      << text.substr(0, 2000);
  // the data file keeps density, not mass: masses (damping law) may differ in the last digit;
  // it keeps no contact history either, but after run 0 all contacts are at first touch
  double fscale = 0;
  for (const auto &row : a)
    if (!row.empty()) fscale = std::max(fscale, std::fabs(row[5]) + std::fabs(row[6]));
  EXPECT_LT(max_diff(a, b, 5, 8, fscale), 1e-12);
}

TEST(Output, DamagePerAtomFollowsTheBrokenBonds)
{
  LammpsSession s;
  s.cmds(damaged_pair(1e10, 1e5) + R"(
compute cp all pair gran/plane/history
compute dmg all property/atom d_damage
compute dsum all reduce sum c_dmg
thermo_style custom step c_cp[1] c_dsum
run 1000
)");
  EXPECT_EQ(s.compute_vector("cp", 0), 1.0);
  EXPECT_EQ(s.equal("c_dsum"), 0.0);    // bonded: intact
  s.cmd("run 2000");                    // pulled beyond pull-off
  EXPECT_EQ(s.compute_vector("cp", 2), 1.0);
  EXPECT_EQ(s.equal("c_dsum"), 2.0);    // both discs lost their only bond
}

// The per-atom damage goes through a data file, in its contacts file: pair_style ... damage yes
// before read_data is all it takes (the data file's own PLANEDEM_DAMAGE section needed read_data
// ... fix PLANEDEM_DAMAGE NULL PLANEDEM_DAMAGE, and without it read_data stopped with LAMMPS's
// "Unknown identifier"). A data file of that older form still reads with the fix keyword.
TEST(Output, DamageRoundTripsThroughADataFile)
{
  const std::string file = tmpdir() + "/damage.data";
  {
    LammpsSession s;
    s.cmds(damaged_pair(1e10, 1e5) + "run 3000\nwrite_data " + file + "\n");
  }
  EXPECT_EQ(read_text(file).find("PLANEDEM_DAMAGE"), std::string::npos);
  const auto damage_after_reading = [&](const std::string &read_options) {
    LammpsSession s;
    s.cmds(fixed_deck);
    s.cmds(fmt::format(R"(
pair_style gran/plane/history damage yes
read_data {} {}
compute dmg all property/atom d_damage d_bonds_max
compute sum all reduce sum c_dmg[1] c_dmg[2]
thermo_style custom step c_sum[1] c_sum[2]
neighbor 0.001 bin
run 0
)",
                       file, read_options));
    return std::make_pair(s.equal("c_sum[1]"), s.equal("c_sum[2]"));
  };
  auto sums = damage_after_reading("");
  EXPECT_EQ(sums.first, 2.0);     // both detached, as written
  EXPECT_EQ(sums.second, 2.0);    // each had one bond at most
  // the older form: the damage in a section of the data file, none in its contacts file
  std::string contacts = read_text(file + ".contacts");
  const size_t block = contacts.find("\ndamage ");
  ASSERT_NE(block, std::string::npos);
  write_text(file + ".contacts", contacts.substr(0, block + 1));
  write_text(file, read_text(file) + "\nPLANEDEM_DAMAGE\n\n1 1 1\n2 1 1\n");
  sums = damage_after_reading("fix PLANEDEM_DAMAGE NULL PLANEDEM_DAMAGE");
  EXPECT_EQ(sums.first, 2.0);
  EXPECT_EQ(sums.second, 2.0);
}

// The cumulative entries of compute pair accumulate on each rank between the steps that report
// them: reported every step or every 7th, the totals at the end agree to round-off.
TEST(Statistics, CumulativeTotalsDoNotDependOnHowOftenTheyAreReported)
{
  const int entries[] = {2, 3, 4, 6, 8};    // broken, dashpot, slip, released, work
  std::vector<double> every, seventh;
  for (int pass = 0; pass < 2; ++pass) {
    LammpsSession s;
    load_cluster(s, 0);
    s.cmd("thermo_style custom step c_cp[3] c_cp[4] c_cp[5] c_cp[7] c_cp[9]");
    s.cmd(pass == 0 ? "thermo 1" : "thermo 7");
    s.cmd("run 400");
    for (int k : entries) (pass == 0 ? every : seventh).push_back(s.compute_vector("cp", k));
  }
  for (size_t k = 0; k < every.size(); ++k)
    EXPECT_NEAR(every[k], seventh[k], 1e-12 * std::fabs(every[k])) << "entry " << entries[k] + 1;
  EXPECT_GT(every[1], 0.0);    // the dashpots worked: the comparison is not between zeros
  EXPECT_NE(every[4], 0.0);
}

// The log names the kernel that runs, and a feature switched on but used by no coefficient.
TEST(Kernel, TheLogNamesTheKernelAndTheHistoryLayout)
{
  const std::string log = tmpdir() + "/kernel.log";
  {
    LammpsSession s(log);
    load_cluster(s, 0);
    s.cmd("pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 0");
    s.cmd("run 10");
  }
  const std::string text = read_text(log);
  EXPECT_NE(text.find("kernel: damping yes, cohesion unused, tangential yes, slip plastic"),
            std::string::npos);
  EXPECT_NE(text.find("62 history values per contact"), std::string::npos);
}

// slip quadratic runs the plastic kernel with the offset as one quadratic (docs/model.md), says
// so in the log, and a restart file keeps it.
TEST(Kernel, SlipQuadraticIsNamedAndKeptByARestart)
{
  const std::string log = tmpdir() + "/quadratic.log", again = tmpdir() + "/quadratic2.log";
  const std::string file = tmpdir() + "/quadratic.restart";
  {
    LammpsSession s(log);
    load_cluster(s, 0);
    s.cmd("pair_style gran/plane/history slip quadratic");
    s.cmd("pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 0");
    s.cmd("run 10");
    s.cmd("write_restart " + file);
  }
  EXPECT_NE(read_text(log).find("tangential yes, slip quadratic"), std::string::npos);
  {
    LammpsSession s(again);
    s.cmd("read_restart " + file);
    s.cmd("comm_modify vel yes");
    s.cmd("fix integrate all nve/sphere disc");
    s.cmd("fix plane all enforce2d");
    s.cmd("run 10");
  }
  EXPECT_NE(read_text(again).find("tangential yes, slip quadratic"), std::string::npos);
}

// A disc dropped under gravity onto a disc held in place, bouncing: the energy of fix gravity
// (fix_modify energy yes) closes the run's balance (entry 12) to the integration error; without
// it, the balance is off by the work of gravity, which the log then says it does not count.
TEST(RunReport, TheBalanceCountsTheEnergyOfFixesThatReportIt)
{
  auto drop = [](bool energy, double &balance, double &ke_scale) {
    LammpsSession s;
    s.cmds(two_disc_box + R"(
create_atoms 1 single 0 0 0
create_atoms 1 single 0 0.0202 0
set type 1 diameter 0.02
set type 1 density/disc 2600
group top id 2
pair_style gran/plane/history damping no cohesion no tangential no
pair_coeff 1 1 1e10 0 0 0 0 0
neighbor 0.001 bin
fix 1 top nve/sphere disc
fix 2 all enforce2d
fix g top gravity 9.81 vector 0 -1 0
compute cp all pair gran/plane/history
timestep 1e-6
)");
    if (energy) s.cmd("fix_modify g energy yes");
    s.cmd("run 200000");    // falls 0.2 mm in 6.4 ms, bounces, and falls back
    balance = s.compute_vector("cp", 11);
    ke_scale = 0.5 * 2600 * kPi * 1e-4 * 9.81 * 2e-4;    // m g h
  };
  double with, without, scale;
  drop(true, with, scale);
  drop(false, without, scale);
  EXPECT_LT(std::fabs(with), 1e-4 * scale) << with;
  EXPECT_GT(std::fabs(without), 0.1 * scale) << without;
}

// Every run reports its energy balance (entry 12: change of kinetic energy plus the work on the
// contacts; zero but for the integration error in a closed scene) and its worst resolution
// (entry 13: fewest steps per contact period): the balance of a head-on collision stopped near
// its largest overlap falls as dt^2, and a run at twice the stable estimate shows fewer than pi
// steps per period.
TEST(RunReport, TheEnergyBalanceFallsAsDtSquaredAndTheResolutionFlagsLargeSteps)
{
  auto collide = [](double dt, double &balance, double &steps) {
    LammpsSession s;
    s.cmds(head_on(0.0102, 0.5,
                   "pair_style gran/plane/history damping no cohesion no tangential no\n"
                   "pair_coeff 1 1 1e10 0 0 0 0 0"));
    s.cmd("compute cp all pair gran/plane/history");
    s.cmd(fmt::format("timestep {}", dt));
    s.cmd(fmt::format("run {}", (int)std::lround(6.4e-4 / dt)));    // into the contact
    balance = s.compute_vector("cp", 11);
    steps = s.compute_vector("cp", 12);
  };
  double b1, s1, b2, s2;
  collide(4e-6, b1, s1);
  collide(2e-6, b2, s2);
  EXPECT_NE(b1, 0.0);
  const double order = std::log2(std::fabs(b1 / b2));
  EXPECT_GT(order, 1.7) << b1 << " " << b2;
  EXPECT_LT(order, 2.3) << b1 << " " << b2;
  EXPECT_NEAR(s2 / s1, 2.0, 0.2);    // half the step: twice the steps per period
  // twice the stable estimate without dashpots: fewer than pi steps per period (velocity Verlet
  // needs pi; dashpots lower the estimate below 2 / omega)
  LammpsSession s;
  load_cluster(s, 0);
  s.cmd("pair_coeff 1 1 1e10 5e9 0 0 0.5 1e5");
  s.cmd("run 0");
  s.cmd(fmt::format("timestep {}", 2.0 * s.compute_vector("cp", 5)));
  try {
    s.cmd("run 20");
  } catch (LAMMPS_NS::LAMMPSException &) {
  }
  EXPECT_LT(s.compute_vector("cp", 12), M_PI);
}

// The run report of a collision whose contact begins and ends between two reports (thermo every
// 10^5 steps) said "no contacts": the resolution counts every step's contacts, by the pair's own
// normal period 2 pi sqrt(m_reduced / (kn b)), shortest at the largest width b of the 3/2-power
// law's closed form. A packing at rest reported its balance (round-off) as "1 of the energy": the
// scale includes the energy stored in its contacts.
TEST(RunReport, ACollisionBetweenReportsAndAPackingAtRestAreReportedAsSuch)
{
  const double kn = 1e10, r = 0.01, v = 1.0, dt = 1e-7;
  const double m_reduced = 0.5 * 2600.0 * kPi * r * r, kappa = 2.0 / r;
  const double delta_max =
      std::pow(15.0 * m_reduced * v * v / (16.0 * kn * std::sqrt(2.0 / kappa)), 0.4);
  const double width = 2.0 * std::sqrt(2.0 * delta_max / kappa);
  const double steps = 2.0 * kPi * std::sqrt(m_reduced / (kn * width)) / dt;
  const std::string log = tmpdir() + "/between_reports.log";
  {
    LammpsSession s(log);
    s.cmds(head_on(0.0102, 0.5 * v,
                   fmt::format("pair_style gran/plane/history damping no cohesion no tangential "
                               "no\npair_coeff 1 1 {} 0 0 0 0 0",
                               kn)));
    s.cmds(fmt::format("compute cp all pair gran/plane/history\ntimestep {}\nthermo 100000\n"
                       "run 30000",
                       dt));
    EXPECT_EQ(s.compute_vector("cp", 0), 0.0);    // the contact has ended
    EXPECT_NEAR(s.compute_vector("cp", 12) / steps, 1.0, 1e-6)
        << s.compute_vector("cp", 12) << " " << steps;
  }
  EXPECT_EQ(read_text(log).find("no contacts (entry 13)"), std::string::npos);
  // a compressed hexagonal packing at rest
  {
    LammpsSession s(log);
    s.cmds(R"(units si
dimension 2
atom_style sphere
boundary p p p
comm_modify vel yes
region box block 0 0.199 0 0.17233905535 -0.001 0.001 units box
create_box 1 box
lattice custom 0.0199 a1 1 0 0 a2 0 1.7320508075688772 0 a3 0 0 1 basis 0 0 0 basis 0.5 0.5 0
create_atoms 1 box
set type 1 diameter 0.02
set type 1 density/disc 2600
pair_style gran/plane/history
pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 0
neighbor 0.001 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 1e-7
run 100
)");
  }
  const std::string text = read_text(log);
  const size_t at = text.find(" of the energy;");
  ASSERT_NE(at, std::string::npos) << text;
  const double fraction = std::stod(text.substr(text.rfind('(', at) + 1));
  EXPECT_LT(fraction, 1e-9) << text.substr(text.rfind('(', at), 40);
}
