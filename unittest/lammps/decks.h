// Set-up shared by the LAMMPS tests: a scratch folder, the decks that several test files build
// on, and the test cluster (cluster.lmp). Each builder returns LAMMPS commands, one a line, for
// LammpsSession::cmds; a test appends what is its own.
#pragma once

#include "lammps_session.h"

#include <cstdlib>
#include <string>

inline const std::string test_dir = PLANEDEM_TEST_DIR;
inline constexpr double kPi = 3.14159265358979323846;

// One folder per test process for the files the tests write and read back.
inline std::string tmpdir()
{
  static std::string dir;
  if (dir.empty()) {
    char templ[] = "/tmp/planedem-test-XXXXXX";
    dir = mkdtemp(templ);
  }
  return dir;
}

// A 2d granular deck in SI units, before its box: boundaries periodic, or fixed in x and y.
inline std::string granular_deck(const char *boundary)
{
  return fmt::format("units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                     "boundary {}\ncomm_modify vel yes\n",
                     boundary);
}
inline const std::string periodic_deck = granular_deck("p p p");
inline const std::string fixed_deck = granular_deck("f f p");

// The fixed deck with its box, a square of side 2 half centred on the origin.
inline std::string disc_box(double half)
{
  return fixed_deck + fmt::format("region box block {} {} {} {} -0.001 0.001\ncreate_box 1 box\n",
                                  -half, half, -half, half);
}
// The box of the two-disc tests.
inline const std::string two_disc_box = disc_box(0.05);

// Two discs (2600 kg/m^3 per unit thickness) on the x axis, disc 1 at the origin and disc 2 at
// x2, in a box of half side `half`.
inline std::string two_discs(double x2, double diameter = 0.02, double half = 0.05)
{
  return disc_box(half) + fmt::format(R"(
create_atoms 1 single 0 0 0
create_atoms 1 single {} 0 0
set type 1 diameter {}
set type 1 density/disc 2600
)",
                                      x2, diameter);
}

// Two discs of diameter 0.02 (2600 kg/m^3 per unit thickness) centred at -x and +x, flying at
// each other with speed v each; the deck adds the pair style, coefficients and timestep.
inline std::string head_on(double x, double v, const std::string &pair)
{
  return two_disc_box + fmt::format(R"(
create_atoms 1 single {} 0 0
create_atoms 1 single {} 0 0
set type 1 diameter 0.02
set type 1 density/disc 2600
group left id 1
group right id 2
velocity left set {} 0 0 units box
velocity right set {} 0 0 units box
{}
neighbor 0.001 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
)",
                                    -x, x, v, -v, pair);
}

// Two discs at rest, overlapping by `delta`, held in place, with the computes the tests read:
// cp (compute pair), pls (sums of pair/local p1 to p5) and press (the virial pressure).
inline std::string two_discs_at_rest(double delta, const std::string &coeff,
                                     const std::string &style = "pair_style gran/plane/history")
{
  return two_discs(0.02 - delta) + fmt::format(R"(
{}
{}
neighbor 0.001 bin
fix 2 all enforce2d
compute cp all pair gran/plane/history
compute pl all pair/local p1 p2 p3 p4 p5
compute pls all reduce sum c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] inputs local
compute press all pressure NULL virial
thermo_style custom step pe c_pls[1] c_pls[4] c_pls[5] c_press[1]
)",
                                               style, coeff);
}

// The test cluster (cluster.lmp) run for `steps` (0: set up only).
inline void load_cluster(LammpsSession &s, int steps, const std::string &newton = "on",
                         const std::string &tag = "run")
{
  s.var("steps", std::to_string(steps));
  s.var("newton", newton);
  s.var("out", tmpdir());
  s.var("tag", tag);
  s.file(test_dir + "/cluster.lmp");
}

// Two discs of atom types 1 and 2, 0.0199 apart (overlapping by 1e-4), in a periodic box; no
// pair style yet.
inline const std::string two_types = R"(units si
dimension 2
atom_style sphere
boundary p p p
comm_modify vel yes
region box block 0 0.1 0 0.1 -0.001 0.001 units box
create_box 2 box
create_atoms 1 single 0.05 0.05 0 units box
create_atoms 2 single 0.0699 0.05 0 units box
set group all diameter 0.02
set group all density/disc 2600
neighbor 0.001 bin
)";

// The message of the error the deck ends in, or "" when it runs through.
inline std::string error_of(const std::string &deck)
{
  return error_from([&] {
    LammpsSession s;
    s.cmds(deck);
  });
}

// One disc in a periodic box: a deck that runs once a pair style and coefficients are added;
// the tests of bad input change one thing in it.
inline std::string good_setup(const std::string &dim = "2", const std::string &style = "sphere",
                              const std::string &vel = "yes")
{
  return "units si\ndimension " + dim + "\natom_style " + style +
         "\nboundary p p p\ncomm_modify vel " + vel +
         "\nregion box block 0 0.1 0 0.1 -0.001 0.001\ncreate_box 1 box\n"
         "create_atoms 1 single 0.05 0.05 0\n" +
         (style == "sphere" ? "set type 1 diameter 0.02\n" : "mass 1 1.0\n") +
         "neighbor 0.001 bin\n";
}

inline const char *good_coeff = "pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 1e5\n";
