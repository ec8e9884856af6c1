// Timestep stability and its guards: bounded at 0.8 of the stable estimate (also on stiff and
// extreme cases), a warning at twice it, and impacts that overlap too far.
#include "decks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace {

// A head-on impact fast enough to overlap the discs beyond the smaller radius stops with an
// error instead of passing them through each other; a slower one between unequal discs, whose
// region reaches the smaller radius before the overlap does, is counted (entry 11) and goes on.
std::string unequal_head_on(double v, double dsmall)
{
  return two_disc_box + fmt::format(R"(
create_atoms 1 single -0.021 0 0
create_atoms 1 single {} 0 0
set atom 1 diameter 0.04
set atom 2 diameter {}
set type 1 density/disc 2600
velocity all set 0 0 0 units box
group right id 2
velocity right set {} 0 0 units box
pair_style gran/plane/history damping no cohesion no tangential no
pair_coeff 1 1 1e9 0 0 0 0 0
neighbor 0.001 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
compute cp all pair gran/plane/history
thermo_style custom step c_cp[1] c_cp[11]
thermo 100
timestep 2e-7
run 6000
)",
                                    0.5 * dsmall + 0.0005, dsmall, -v);
}

}    // namespace

TEST(Stability, BoundedAtFourFifthsDetectedAtTwiceTheEstimate)
{
  double est = 0;
  {
    LammpsSession s;
    load_cluster(s, 200);
    est = s.compute_vector("cp", 5);
    ASSERT_GT(est, 0);
    s.cmd(fmt::format("timestep {}", 0.8 * est));
    const double ke0 = s.equal("ke");
    s.cmd("run 3000");
    const double ke1 = s.equal("ke");
    EXPECT_TRUE(std::isfinite(ke1));
    EXPECT_LT(std::fabs(ke1 - ke0), 0.05 * ke0);
  }
  const std::string log = tmpdir() + "/unstable.log";
  {
    LammpsSession s(log);
    load_cluster(s, 200);
    est = s.compute_vector("cp", 5);
    s.cmd(fmt::format("timestep {}", 2 * est));
    try {
      s.cmd("run 3000");
    } catch (LAMMPS_NS::LAMMPSException &) {
      // diverging is fine once it was announced
    }
  }
  const std::string text = read_text(log);
  EXPECT_NE(text.find("exceeds the stable timestep estimate"), std::string::npos) << text;
}

TEST(Stability, AFastImpactStopsInsteadOfPassingThrough)
{
  const std::string e =
      error_of(head_on(0.0101, 50.0,
                       "pair_style gran/plane/history damping no cohesion no tangential no\n"
                       "pair_coeff 1 1 1e9 0 0 0 0 0") +
               "timestep 1e-7\nrun 20000\n");
  EXPECT_NE(e.find("more than the smaller radius"), std::string::npos) << e;
}

// A timestep far above the stable one for the coefficients (kn = 1e100, the largest kn taken;
// or dt = 1e-3): a contact that forms between two reports (thermo 100) threw the discs out of the
// box, and the run ended in LAMMPS's "Lost atoms" with nothing from the style. It stops at the
// step the force would move a disc beyond the skin, naming the timestep and kn; the same
// collision at a stable timestep runs through.
TEST(Stability, AContactForceThatThrowsADiscBeyondTheSkinStops)
{
  for (const auto &[kn, dt] : {std::make_pair("1e100", "1e-6"), std::make_pair("1e10", "1e-3")}) {
    const std::string e = error_of(
        head_on(0.0101, 0.1,
                fmt::format("pair_style gran/plane/history\npair_coeff 1 1 {} 0 0 0 0.5 0", kn)) +
        fmt::format("timestep {}\nthermo 100\nrun 20000\n", dt));
    EXPECT_NE(e.find("moves the lighter disc by"), std::string::npos) << kn << " " << e;
    EXPECT_NE(e.find("reduce the timestep or kn"), std::string::npos) << kn << " " << e;
  }
  EXPECT_EQ(error_of(head_on(0.0101, 0.1,
                             "pair_style gran/plane/history\npair_coeff 1 1 1e10 0 0 0 0.5 0") +
                     "timestep 1e-6\nthermo 100\nrun 20000\n"),
            "");
}

TEST(Stability, ARegionClippedAtTheSmallerRadiusIsCounted)
{
  // small disc r = 0.005 on a large one r = 0.02: the region reaches |x| = 0.005 at an overlap
  // of kappa r^2 / 2 = 3.1e-3, below the smaller radius
  LammpsSession s;
  s.cmds(unequal_head_on(18.0, 0.01));
  EXPECT_GT(s.compute_vector("cp", 10), 0.0);
  // and the small disc came back
  const auto a = s.atoms();
  EXPECT_GT(a[2][2], 0.0);
}

// Stability on stiff and extreme cases (unittest/lammps/extreme.lmp): a bonded patch vibrating at
// 0.8 of the stable timestep estimate, with a disc 8 times larger, kn 1e10 to 1e14, discs of
// 20 um in the modulus form, no dashpots or overdamped ones. The energy (kinetic, rotational,
// stored) never grows beyond round-off of the integrator (1%), nothing is lost, and every run
// ends without an error. A bond formed anew in a setup after the timestep changed counts once.
TEST(Stability, ExtremeCasesStayBoundedAtFourFifthsOfTheEstimate)
{
  const std::vector<std::vector<std::pair<std::string, std::string>>> cases = {
      {},
      {{"ratio", "8"}},
      {{"kn", "1e14"}},
      {{"d", "2e-5"}, {"modulus", "1e9"}},
      {{"zeta", "0"}},
      {{"zeta", "1"}},
      {{"zeta", "0"}, {"ratio", "8"}, {"kn", "1e13"}},
  };
  for (const auto &c : cases) {
    std::string name;
    LammpsSession s;
    for (const auto &kv : c) {
      s.var(kv.first, kv.second);
      name += kv.first + "=" + kv.second + " ";
    }
    s.var("steps", "3000");
    s.file(test_dir + "/extreme.lmp");
    const double e0 = s.equal("v_e0"), e1 = s.equal("v_etot");
    EXPECT_TRUE(std::isfinite(e1)) << name;
    EXPECT_GT(e0, 0.0) << name;
    EXPECT_LT(e1, 1.01 * e0) << name;
    EXPECT_EQ(s.compute_vector("cp", 9), 0.0) << name;    // no bond lost
    EXPECT_GT(s.compute_vector("cp", 0), 0.0) << name;
  }
}
