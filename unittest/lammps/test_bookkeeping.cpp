// Bookkeeping of bonds and contact histories: a bond that leaves the neighbour list is counted
// as broken or lost, or stops the run when it still holds; a contact moved by hand, and atoms
// renumbered under their histories, stop the run; newton on and off lose no bond and give the
// same run.
#include "decks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

// Bond bookkeeping (compute pair entry 10): bonds that vanish without breaking are counted and
// warned about. A bond whose disc is moved out of the neighbour list by hand used to vanish
// without a word, counted neither as broken nor anywhere else.
TEST(Bookkeeping, ABondPulledOutOfTheListIsCountedAsLost)
{
  const double kn = 1e10, T = 1e5;
  LammpsSession s;
  s.cmds(two_discs_at_rest(3e-6, fmt::format("pair_coeff 1 1 {} 0 0 0 0 {}", kn, T)));
  s.cmds("run 10");
  ASSERT_EQ(s.compute_vector("cp", 0), 1.0);    // one contact, a bond
  EXPECT_EQ(s.compute_vector("cp", 9), 0.0);
  s.cmds("group mover id 2\ndisplace_atoms mover move 0.005 0 0 units box\nrun 1");
  EXPECT_EQ(s.compute_vector("cp", 0), 0.0);
  EXPECT_EQ(s.compute_vector("cp", 2), 0.0);    // not broken by the tensile limit
  EXPECT_EQ(s.compute_vector("cp", 9), 1.0);    // but lost, and said so
}

// A bond torn apart by more than the skin within one step (discs separating at 200 m/s) leaves
// the neighbour list at the rebuild that step triggers. It is torn off, so it counts as broken,
// not as lost (it used to count as lost, and before that as nothing).
TEST(Bookkeeping, ABondTornApartWithinOneStepCountsAsBroken)
{
  LammpsSession s;
  s.cmds(two_discs_at_rest(3e-6, "pair_coeff 1 1 1e10 0 0 0 0 1e5"));
  s.cmds("fix 1 all nve/sphere disc\ntimestep 1e-5\nrun 10");
  ASSERT_EQ(s.compute_vector("cp", 1), 1.0);    // a bond, in tension or not
  ASSERT_EQ(s.compute_vector("cp", 0), 1.0);
  // 1e-3 m each per step: 2e-3 apart after one step, twice the skin
  s.cmds("group left id 1\ngroup right id 2\nvelocity left set -100 0 0 units box\n"
         "velocity right set 100 0 0 units box\nrun 3");
  EXPECT_EQ(s.compute_vector("cp", 0), 0.0);
  EXPECT_EQ(s.compute_vector("cp", 2), 1.0);    // broken
  EXPECT_EQ(s.compute_vector("cp", 9), 0.0);    // not lost
}

// A bond torn apart by 1.0 to 1.35 skins in one step stays in the neighbour list for that step;
// its history's approach differs from the pair's by more than the skin, which is a hand move
// only between runs. In a run it is the tear: the bond counts as broken, as below and above that
// range (it stopped with "moved by hand" at 101 to 130 m/s with skin 2e-5 and dt 1e-7).
TEST(Bookkeeping, ABondTornByAboutOneSkinInOneStepCountsAsBroken)
{
  for (const double speed : {95.0, 105.0, 120.0, 130.0, 140.0, 300.0}) {
    LammpsSession s;
    s.cmds(two_discs_at_rest(3e-6, "pair_coeff 1 1 1e10 0 0 0 0 1e5"));
    s.cmds("neighbor 2e-5 bin\nneigh_modify delay 0 every 1 check yes\n"
           "fix 1 all nve/sphere disc\ntimestep 1e-7\nrun 10");
    ASSERT_EQ(s.compute_vector("cp", 1), 1.0) << speed;    // a bond
    const std::string msg = error_from([&] {
      s.cmds(fmt::format("group left id 1\ngroup right id 2\nvelocity left set {} 0 0 units box\n"
                         "velocity right set {} 0 0 units box\nrun 5",
                         -speed, speed));
    });
    ASSERT_EQ(msg, "") << speed;
    EXPECT_EQ(s.compute_vector("cp", 0), 0.0) << speed;    // no contact
    EXPECT_EQ(s.compute_vector("cp", 2), 1.0) << speed;    // broken
    EXPECT_EQ(s.compute_vector("cp", 9), 0.0) << speed;    // not lost
  }
}

// A bond that still holds while its discs are further apart than the skin (spun open like a
// hinge: one disc spinning at 1000 rad/s while it moves off) leaves the list at a rebuild.
// With a rebuild every step, no step sees it in the list beyond the skin; the run stops instead
// of losing the bond (it used to count it as lost with a warning and run on).
TEST(Bookkeeping, ABondDroppedByARebuildWhileItHoldsStopsTheRun)
{
  LammpsSession s;
  s.cmds(two_discs(0.0198) + R"(
group left id 1
group right id 2
pair_style gran/plane/history
pair_coeff 1 1 1e10 0 0 0 0 0 tension 1e5
neighbor 2e-5 bin
neigh_modify delay 0 every 1 check no
timestep 1e-6
fix 2 all enforce2d
compute cp all pair gran/plane/history
run 10
fix m right move linear 0.01 0 0
set atom 2 omega 0 0 1000
)");
  const std::string msg = error_from([&] { s.cmd("run 30000"); });
  EXPECT_NE(msg.find("their bond still holds (bent open like a hinge)"), std::string::npos) << msg;
}

// A disc in contact moved by hand by more than the skin, but still in the neighbour list: its
// contact history no longer fits it, and the run stops saying why (it went on as if the
// material points had moved with it).
TEST(Bookkeeping, AContactMovedByHandStopsTheRun)
{
  LammpsSession s;
  s.cmds(two_discs_at_rest(2e-4, "pair_coeff 1 1 1e10 0 0 0 0 1e5"));
  s.cmds("run 10\ngroup mover id 2\ndisplace_atoms mover move 0.0011 0 0 units box");
  const std::string msg = error_from([&] { s.cmd("run 1"); });
  EXPECT_NE(msg.find("does not fit them"), std::string::npos) << msg;
}

// A bonded disc moved by hand within the skin (set ... x) to the bond's force-free approach,
// delta0 / 3 for a bond formed at delta0 (docs/calibration.md): the move takes no time, so the
// dashpots must not read it as a rate. The bond keeps its width and carries no force; before,
// the dashpot read the move as a separation at 133 m/s and tore the bond off.
TEST(Bookkeeping, ABondMovedByHandWithinTheSkinKeepsItsBond)
{
  const double d0 = 2e-6;
  LammpsSession s;
  s.cmds(two_discs(0.01 - d0, 0.01) + R"(
pair_style gran/plane/history
pair_coeff 1 1 1e12 0 0.1 0 0 0 tension 2e6
neighbor 0.0005 bin
timestep 1e-8
compute cp all pair gran/plane/history
compute pl all pair/local p1 p4
compute pls all reduce sum c_pl[1] c_pl[2] inputs local
thermo_style custom step c_cp[1] c_pls[1] c_pls[2]
run 10
)");
  const double width = s.equal("c_pls[2]"), force = s.equal("c_pls[1]");
  ASSERT_GT(force, 0.0);
  s.cmds(fmt::format("set atom 2 x {:.17g}\nrun 0", 0.01 - d0 / 3));
  EXPECT_EQ(s.compute_vector("cp", 0), 1.0);
  EXPECT_DOUBLE_EQ(s.equal("c_pls[2]"), width);
  EXPECT_LT(std::fabs(s.equal("c_pls[1]")), 1e-9 * force);
  s.cmd("run 10");    // and the run goes on from there
  EXPECT_EQ(s.compute_vector("cp", 0), 1.0);
  EXPECT_DOUBLE_EQ(s.equal("c_pls[2]"), width);
}

// A bonded block at rest turned rigidly by hand between runs (displace_atoms ... rotate) runs on
// as it would have unturned: the same bonds, the same energies. A rigid rotation of both discs is
// no deformation of their contact (before, 1 degree broke 10 of 85 bonds at once, 10 degrees all
// of them: the discs were taken as not turning while their line of centres turned).
TEST(Bookkeeping, ABlockTurnedRigidlyByHandKeepsItsBonds)
{
  const auto block_after = [](const std::string &between) {
    LammpsSession s;
    s.cmds(R"(
units si
dimension 2
atom_style sphere
boundary f f p
comm_modify vel yes
region box block -0.1 0.3 -0.1 0.3 -0.001 0.001 units box
create_box 1 box
lattice custom 0.019998 a1 1 0 0 a2 0 1.7320508075688772 0 a3 0 0 1 basis 0 0 0 basis 0.5 0.5 0
region patch block 0.03 0.15 0.04 0.14 -0.001 0.001 units box
create_atoms 1 region patch
set type 1 diameter 0.02
set type 1 density/disc 2600
pair_style gran/plane/history
pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 1e5
neighbor 0.002 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 4e-5
compute cp all pair gran/plane/history
thermo_style custom step ke pe c_cp[2]
run 10
velocity all set 0 0 0 units box
set group all omega 0 0 0
)");
    s.cmds(between + "\nrun 20");
    return std::vector<double>{s.compute_vector("cp", 1), s.compute_vector("cp", 2),
                               s.compute_vector("cp", 9), s.equal("pe"), s.equal("ke")};
  };
  const std::vector<double> unturned = block_after("");
  ASSERT_EQ(unturned[0], 85.0);    // every neighbour pair of the block is bonded
  ASSERT_EQ(unturned[1], 0.0);
  ASSERT_GT(unturned[3], 0.0);
  for (const char *angle : {"1", "10", "90", "-135"}) {
    const std::vector<double> turned =
        block_after(fmt::format("displace_atoms all rotate 0.09 0.09 0 0 0 1 {} units box", angle));
    EXPECT_EQ(turned[0], unturned[0]) << angle;                            // bonds
    EXPECT_EQ(turned[1], 0.0) << angle;                                    // none broken
    EXPECT_EQ(turned[2], 0.0) << angle;                                    // none lost
    EXPECT_LT(std::fabs(turned[3] / unturned[3] - 1.0), 1e-6) << angle;    // pe
    EXPECT_LT(std::fabs(turned[4] / unturned[4] - 1.0), 1e-6) << angle;    // ke
  }
}

TEST(Bookkeeping, ABondedClusterLosesNoBondWithNewtonOnOrOff)
{
  for (const char *newton : {"on", "off"}) {
    LammpsSession s;
    load_cluster(s, 1000, newton);
    EXPECT_GT(s.compute_vector("cp", 1), 0.0) << newton;    // bonds exist
    EXPECT_EQ(s.compute_vector("cp", 9), 0.0) << newton;
  }
}

// The bonded cluster with newton pair on and off: the same trajectory, to round-off.
TEST(Newton, PairOnAndOffAgree)
{
  std::vector<std::vector<double>> on, off;
  {
    LammpsSession s;
    load_cluster(s, 1000, "on");
    on = s.atoms();
  }
  {
    LammpsSession s;
    load_cluster(s, 1000, "off");
    off = s.atoms();
  }
  EXPECT_LT(max_diff(on, off, 0, 2, 0.2), 1e-12);
}

// Renumbering atoms while contacts carry history hands each history to whichever pair now has
// the IDs (FixNeighHistory finds histories by ID): in a lattice the approaches are alike, so
// only the pair key notices. The run stops with an error that names the commands and the cure.
TEST(Bookkeeping, RenumberingAtomsWithContactsStops)
{
  const char *cases[] = {"reset_atoms id sort yes", "delete_atoms group gone compress yes"};
  for (const char *renumber : cases) {
    std::string e;
    try {
      LammpsSession s;
      load_cluster(s, 0);
      s.cmd("run 300");
      s.cmd("group gone id 20:30");
      s.cmd(renumber);
      s.cmd("run 10");
    } catch (LAMMPS_NS::LAMMPSException &ex) {
      e = ex.what();
    }
    EXPECT_NE(e.find("hold the contact history of another pair: atoms were renumbered"),
              std::string::npos)
        << renumber << ": " << e;
  }
  // delete_atoms compress no keeps the IDs: the run goes on
  LammpsSession s;
  load_cluster(s, 0);
  s.cmd("run 300");
  s.cmd("group gone id 20:30");
  const double before = s.compute_vector("cp", 0);
  s.cmd("delete_atoms group gone compress no");
  s.cmd("run 10");
  const double after = s.compute_vector("cp", 0);
  EXPECT_GT(after, 0.0);
  EXPECT_LT(after, before);
  EXPECT_GT(s.compute_vector("cp", 9), 0.0);    // the deleted atoms' bonds: lost, counted
}
