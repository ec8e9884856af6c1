// Input: bad decks, coefficients and material files end in errors that name the problem, as does
// a later run whose coefficients need more history; material files give what pair_coeff gives,
// under their units; a feature switched off by its keyword equals its parameters at zero;
// special_bonds weights.
#include "decks.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace {

const std::string ps = "pair_style gran/plane/history\n";

// potentials/ on LAMMPS_POTENTIALS, as tools/lmp sets it: material files found by name
void find_potentials()
{
  setenv("LAMMPS_POTENTIALS", PLANEDEM_POTENTIALS_DIR, 1);
}

// good_setup() in other units
std::string setup_in(const std::string &units)
{
  std::string deck = good_setup();
  return "units " + units + deck.substr(deck.find('\n'));
}

// Two overlapping discs joined by a bond of a bond style: special_bonds lj 0 excludes the pair,
// so there is no plane contact between them (LAMMPS keeps the pair in the list for coul 1);
// with lj 1 the contact acts. A fractional weight stops with an error.
std::string bonded_pair(const std::string &special)
{
  return R"(
units si
dimension 2
atom_style bpm/sphere
atom_modify map array
boundary f f p
comm_modify vel yes
region box block -0.05 0.05 -0.05 0.05 -0.001 0.001
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
create_atoms 1 single -0.0099 0 0
create_atoms 1 single 0.0099 0 0
set type 1 diameter 0.02
set type 1 density/disc 2600
pair_style gran/plane/history
pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 0
bond_style zero
bond_coeff *
special_bonds lj 0 1 1 coul 0 1 1
create_bonds single/bond 1 1 2
)" + special +
         R"(
neighbor 0.001 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 1e-6
compute cp all pair gran/plane/history
thermo_style custom step c_cp[1]
run 0
)";
}

}    // namespace

TEST(BadInput, EndsInErrorsThatNameTheProblem)
{
  EXPECT_NE(error_of(good_setup("3") + ps + good_coeff + "run 0").find("requires a 2d"),
            std::string::npos);
  EXPECT_NE(error_of(good_setup("2", "atomic") + ps + good_coeff + "run 0")
                .find("requires atom attributes radius"),
            std::string::npos);
  EXPECT_NE(error_of(good_setup("2", "sphere", "no") + ps + good_coeff + "run 0")
                .find("comm_modify vel yes"),
            std::string::npos);
  EXPECT_NE(
      error_of(good_setup() + ps + "pair_coeff 1 1 1e10 -5e9 0.1 0.1 0.5 1e5").find("ks must be"),
      std::string::npos);
  EXPECT_NE(error_of(good_setup() + ps + "pair_coeff 1 1 1e10 abc 0.1 0.1 0.5 1e5").find("abc"),
            std::string::npos);
  EXPECT_NE(error_of(good_setup() + "pair_style gran/plane/history frobnicate yes")
                .find("unknown keyword frobnicate"),
            std::string::npos);
  EXPECT_NE(
      error_of(good_setup() + "pair_style gran/plane/history slip sticky").find("slip must be"),
      std::string::npos);
  EXPECT_NE(
      error_of(good_setup() + ps + "pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5").find("expected kn ks"),
      std::string::npos);
  EXPECT_NE(error_of(good_setup() + ps + good_coeff + "neighbor 1e-6 bin\nrun 0").find("skin"),
            std::string::npos);
}

// Messages that used to name the wrong cause, and values that passed silently (issue 9):
// each ends in an error that says what is wrong.
TEST(BadInput, MessagesNameTheRealCause)
{
  // coincident centres and a zero radius were "the timestep is too large or kn too small"
  std::string msg = error_of(good_setup() + ps + good_coeff +
                             "create_atoms 1 single 0.05 0.05 0\n"
                             "set atom 2 diameter 0.02\nrun 0");
  EXPECT_NE(msg.find("coincident centres"), std::string::npos) << msg;
  msg = error_of(good_setup() + ps + good_coeff +
                 "create_atoms 1 single 0.055 0.05 0\nset atom 2 diameter 0\nrun 0");
  EXPECT_NE(msg.find("has radius 0"), std::string::npos) << msg;
  // a material file without the .plane ending was read as numbers ("found 2 values")
  msg = error_of(good_setup() + ps + "pair_coeff * * materials.txt rock");
  EXPECT_NE(msg.find("neither a coefficient nor a potential file"), std::string::npos) << msg;
  // a directory was "has no entry for materials"
  const std::string dir = tmpdir() + "/folder.plane";
  mkdir(dir.c_str(), 0755);
  msg = error_of(good_setup() + ps + "pair_coeff * * " + dir + " rock");
  EXPECT_NE(msg.find("cannot read potential file"), std::string::npos) << msg;
  // a repeated pair of materials silently overrode the first
  const std::string twice = tmpdir() + "/twice.plane";
  write_text(twice,
             "rock rock 1e10 5e9 0.1 0.1 0.5 1e5\n# again\nrock rock 2e10 5e9 0.1 0.1 0.5 1e5\n");
  msg = error_of(good_setup() + ps + "pair_coeff * * " + twice + " rock");
  EXPECT_NE(msg.find("line 3: materials rock rock were given already on line 1"), std::string::npos)
      << msg;
  // kn or zeta near overflow switched the contact off, ks = 1e308 gave NaN
  for (const char *coeff :
       {"pair_coeff 1 1 1e300 5e9 0.1 0.1 0.5 1e5", "pair_coeff 1 1 1e10 1e308 0.1 0.1 0.5 1e5",
        "pair_coeff 1 1 1e10 5e9 0.1 1e308 0.5 1e5"}) {
    msg = error_of(good_setup() + ps + coeff);
    EXPECT_NE(msg.find("out of range"), std::string::npos) << coeff << ": " << msg;
  }
}

// A disc without a positive radius passed through the others without a contact or a word
// when it touched none at the start (read_data takes a negative diameter), and a negative
// timestep was accepted: both stop at the run's start, naming the atom or the timestep.
TEST(BadInput, ADiscWithoutRadiusOrANegativeTimestepStops)
{
  std::string msg = error_of(good_setup() + ps + good_coeff +
                             "create_atoms 1 single 0.09 0.05 0\nset atom 2 diameter 0\nrun 0");
  EXPECT_NE(msg.find("atom 2 has radius 0"), std::string::npos) << msg;
  const std::string data = tmpdir() + "/negative_diameter.data";
  write_text(data, "negative diameter\n\n2 atoms\n1 atom types\n0 0.1 xlo xhi\n0 0.1 ylo yhi\n"
                   "-0.001 0.001 zlo zhi\n\nAtoms # sphere\n\n1 1 0.02 2600 0.03 0.05 0\n"
                   "2 1 -0.02 2600 0.07 0.05 0\n");
  msg = error_of("units si\ndimension 2\natom_style sphere\nboundary p p p\ncomm_modify vel yes\n"
                 "read_data " +
                 data + "\nneighbor 0.001 bin\n" + ps + good_coeff + "run 0");
  EXPECT_NE(msg.find("atom 2 has radius -0.01"), std::string::npos) << msg;
  msg = error_of(good_setup() + ps + good_coeff + "timestep -1e-6\nrun 0");
  EXPECT_NE(msg.find("timestep -1e-06 is not positive"), std::string::npos) << msg;
  // the same deck with a positive timestep and discs of positive radius runs
  EXPECT_EQ(error_of(good_setup() + ps + good_coeff + "timestep 1e-6\nrun 0"), "");
}

// A stray word after the style's keywords (a value without its keyword, a number) was "keyword
// yes needs a value"; it is an unknown keyword, and the message lists the keywords.
TEST(BadInput, AStrayWordAfterTheKeywordsIsNamedAsSuch)
{
  for (const char *style :
       {"pair_style gran/plane/history damping no yes", "pair_style gran/plane/history 0.5",
        "pair_style gran/plane/history yes"}) {
    const std::string msg = error_of(good_setup() + style);
    EXPECT_NE(msg.find("unknown keyword"), std::string::npos) << style << ": " << msg;
    EXPECT_NE(msg.find("the keywords are damping"), std::string::npos) << style << ": " << msg;
  }
  std::string msg = error_of(good_setup() + "pair_style gran/plane/history damping");
  EXPECT_NE(msg.find("keyword damping needs a value (yes or no)"), std::string::npos) << msg;
  msg = error_of(good_setup() + "pair_style gran/plane/history moment");
  EXPECT_NE(msg.find("keyword moment needs a value (paper or work)"), std::string::npos) << msg;
  msg = error_of(good_setup() + "pair_style gran/plane/history moment sideways");
  EXPECT_NE(msg.find("moment must be paper or work, not sideways"), std::string::npos) << msg;
  msg = error_of(good_setup() + "pair_style gran/plane/history slip");
  EXPECT_NE(msg.find("keyword slip needs a value (plastic, quadratic or elastic)"),
            std::string::npos)
      << msg;
}

// rerun would evaluate every dump frame as fresh contacts (its frames are setups, the history
// never advances): it ran without a word, with wrong energies and contact counts
TEST(BadInput, RerunStopsWithAnError)
{
  const std::string dump = tmpdir() + "/rerun.dump";
  const std::string deck = good_setup() + ps + good_coeff +
                           "fix 1 all enforce2d\n"
                           "write_dump all custom " +
                           dump + " id type x y z\nrerun " + dump + " dump x y";
  const std::string error = error_of(deck);
  EXPECT_NE(error.find("cannot be used with rerun"), std::string::npos) << error;
}

// minimize with a line search (cg, sd, hftn) reported bonds vanished and then an overlap that
// blamed the timestep: its trial positions advanced the contact histories. comm_style tiled with
// newton on ended in LAMMPS's "Reverse comm fix variable not yet supported by CommTiled", with no
// cure. Both stop at init, naming the cure; the cures run.
TEST(BadInput, LineSearchMinimizersAndTiledCommWithNewtonOnStop)
{
  const std::string pair = good_setup() + ps + good_coeff +
                           "create_atoms 1 single 0.0699 0.05 0\nset type 1 diameter 0.02\n";
  for (const char *style : {"cg", "sd", "hftn"}) {
    const std::string msg = error_of(pair + "min_style " + style + "\nminimize 0 1e-8 10 100");
    EXPECT_NE(msg.find(std::string("cannot be used with min_style ") + style), std::string::npos)
        << style << ": " << msg;
    EXPECT_NE(msg.find("use min_style fire or quickmin"), std::string::npos) << style;
  }
  EXPECT_EQ(error_of(pair + "min_style fire\nminimize 0 1e-8 10 100"), "");
  const std::string msg = error_of(pair + "comm_style tiled\nrun 0");
  EXPECT_NE(msg.find("with comm_style tiled needs newton pair off"), std::string::npos) << msg;
  EXPECT_EQ(error_of("newton off\n" + pair + "comm_style tiled\nrun 1"), "");
}

// contacts without its file, or before other words, gave the syntax without contacts FILE.
TEST(BadInput, ContactsWithoutItsFileOrNotLastIsNamed)
{
  std::string msg =
      error_of(good_setup() + ps + "pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 1e5 contacts");
  EXPECT_NE(msg.find("contacts needs a file name"), std::string::npos) << msg;
  msg = error_of(good_setup() + ps +
                 "pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 1e5 contacts f.contacts tension 1e5");
  EXPECT_NE(msg.find("contacts FILE comes last on the line"), std::string::npos) << msg;
}

// fix wall/gran with gamman 0 gives NaN forces (LAMMPS's), and the discs' positions become
// NaN: the style reported "coincident centres". It names the non-finite position and the cause.
TEST(BadInput, ANonFinitePositionIsNamedAsSuch)
{
  const std::string msg = error_of(R"(units si
dimension 2
atom_style sphere
boundary p f p
comm_modify vel yes
region box block 0 0.1 0 0.1 -0.001 0.001 units box
create_box 1 box
create_atoms 1 single 0.05 0.015 0 units box
create_atoms 1 single 0.05 0.0349 0 units box
set type 1 diameter 0.02
set type 1 density/disc 2600
neighbor 0.001 bin
neigh_modify every 100000 delay 0 check no
pair_style gran/plane/history
pair_coeff 1 1 1e10 0 0 0 0.5 0
fix 1 all nve/sphere disc
fix 2 all enforce2d
fix w all wall/gran hooke/history 1e7 NULL 0 NULL 0.5 0 yplane 0 NULL
velocity all set 0 -1 0 units box
timestep 1e-6
run 20000
)");
  EXPECT_NE(msg.find("a force or fix made its position non-finite"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fix wall/gran with gamman 0"), std::string::npos) << msg;
}

TEST(BadInput, PotentialFileErrorsCarryTheLineNumber)
{
  EXPECT_NE(error_of(good_setup() + ps + "pair_coeff * * /nonexistent/none.plane rock")
                .find("cannot open"),
            std::string::npos);
  const std::string bad = tmpdir() + "/bad.plane";
  write_text(bad,
             "# a comment\nrock rock 1e10 5e9 0.1 0.1 0.5 1e5\nrock sand 1e10 5e9 x 0.1 0.5 1e5\n");
  std::string msg = error_of(good_setup() + ps + "pair_coeff * * " + bad + " rock");
  EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;
  const std::string trunc = tmpdir() + "/truncated.plane";
  write_text(trunc, "rock rock 1e10 5e9 0.1");
  msg = error_of(good_setup() + ps + "pair_coeff * * " + trunc + " rock");
  EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
  msg = error_of(good_setup() + ps + "pair_coeff * * " + bad + " granite");
  EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;    // file checked before lookup
}

// The first run fixes what the history stores; a later run whose coefficients need more
// stops with an error that names the cause and the cure.
TEST(Kernel, ALaterRunThatNeedsMoreHistoryStops)
{
  const std::string deck = good_setup() + R"(
create_atoms 1 single 0.069 0.05 0
set type 1 diameter 0.02
pair_style gran/plane/history
pair_coeff 1 1 1e10 0 0.1 0.1 0.5 0
comm_modify vel yes
fix 1 all nve/sphere disc
run 1
pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 0
run 1
)";
  const std::string e = error_of(deck);
  EXPECT_NE(e.find("now use tangential (ks > 0), which the per-contact history does not store"),
            std::string::npos)
      << e;
}

TEST(PotentialFile, SameResultAsPairCoeff)
{
  const std::string pot = tmpdir() + "/ok.plane";
  write_text(pot, "# name name kn ks zeta_n zeta_s mu c\nrock rock 1e10 5e9 0.1 0.1 0.5 1e5\n");
  std::vector<std::vector<double>> a, b;
  for (int pass = 0; pass < 2; ++pass) {
    LammpsSession s;
    load_cluster(s, 0);
    if (pass == 1) s.cmd("pair_coeff * * " + pot + " rock");
    s.cmd("run 300");
    (pass == 0 ? a : b) = s.atoms();
  }
  EXPECT_EQ(max_diff(a, b, 0, 8, 1.0), 0.0);
}

// NULL for a type in a potential file leaves the type to another style of pair_style hybrid,
// as LAMMPS's potential files do (it was "no entry for materials rock NULL"); without hybrid,
// the type pairs left without coefficients stop at the run with LAMMPS's error.
TEST(PotentialFile, NullLeavesATypeToAnotherStyle)
{
  const std::string pot = tmpdir() + "/null.plane";
  write_text(pot, "# name name kn ks zeta_n zeta_s mu c\nrock rock 1e10 5e9 0.1 0.1 0.5 1e5\n");
  const std::string run = "fix 1 all nve/sphere disc\nfix 2 all enforce2d\ntimestep 1e-7\n";
  EXPECT_EQ(
      error_of(two_types + run +
               "pair_style hybrid gran/plane/history gran/hooke/history 2e7 NULL 0 NULL 0.5 0\n"
               "pair_coeff * * gran/plane/history " +
               pot +
               " rock NULL\npair_coeff 1 2 gran/hooke/history\n"
               "pair_coeff 2 2 gran/hooke/history\nrun 10\n"),
      "");
  const std::string msg =
      error_of(two_types + run + "pair_style gran/plane/history\npair_coeff * * " + pot +
               " NULL rock\nrun 10\n");
  EXPECT_NE(msg.find("All pair coeffs are not set"), std::string::npos) << msg;
}

// The first line of a material file names its units (LAMMPS's potential file header) and
// LAMMPS checks them against the deck's: a cgs deck read the SI numbers of potentials/ without
// a word (issue 11).
TEST(PotentialFile, OtherUnitsThanTheFilesStop)
{
  find_potentials();
  for (const char *file :
       {"glass_beads.plane glass", "sandstone.plane sandstone", "soil.plane sand"}) {
    const std::string name = std::string(file).substr(0, std::string(file).find(' '));
    for (const char *units : {"cgs", "metal"}) {
      const std::string msg = error_of(setup_in(units) + ps + "pair_coeff * * " + file);
      EXPECT_NE(msg.find("Potential file " + name + " requires si units but " + units +
                         " units are in use"),
                std::string::npos)
          << msg;
    }
    // the same deck in SI units reads it, without a warning
    const std::string log = tmpdir() + "/units_si.log";
    EXPECT_EQ(error_of(good_setup() + ps + "pair_coeff * * " + file + "\nrun 0"), "") << file;
    {
      LammpsSession s(log);
      s.cmds(good_setup() + ps + "pair_coeff * * " + file);
    }
    const std::string text = read_text(log);
    EXPECT_NE(text.find("Reading potential file " + name + " with DATE: "), std::string::npos)
        << text;
    EXPECT_EQ(text.find("WARNING"), std::string::npos) << text;
  }
}

// Under the file's units the values are those of the file's line (soil.plane's clay: the same
// trajectories as its numbers given to pair_coeff).
TEST(PotentialFile, TheFilesUnitsReadAsBefore)
{
  find_potentials();
  std::vector<std::vector<double>> a, b;
  for (int pass = 0; pass < 2; ++pass) {
    LammpsSession s;
    load_cluster(s, 0);
    s.cmd(pass == 0 ? "pair_coeff 1 1 1e10 4e9 0.3 0.3 0.5 1e5 tension 1e5"
                    : "pair_coeff * * soil.plane clay");
    s.cmd("run 300");
    (pass == 0 ? a : b) = s.atoms();
  }
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(max_diff(a, b, 0, 8, 1.0), 0.0);
}

// A material file without UNITS: in its first line (as LAMMPS allows for its potential files)
// is read in the deck's units, and the log says so.
TEST(PotentialFile, NoUnitsTagWarnsAndReadsTheDecksUnits)
{
  const std::string pot = tmpdir() + "/nounits.plane";
  write_text(pot, "# rock, no header\nrock rock 1e10 5e9 0.1 0.1 0.5 1e5\n");
  for (const char *units : {"si", "cgs"}) {
    const std::string log = tmpdir() + "/nounits_" + units + ".log";
    {
      LammpsSession s(log);
      s.cmds(setup_in(units) + ps + "pair_coeff * * " + pot + " rock\nrun 0");
      EXPECT_EQ(s.equal("count(all)"), 1.0);
    }
    const std::string text = read_text(log);
    EXPECT_NE(text.find("WARNING: Pair coeff gran/plane/history: potential file " + pot +
                        " has no UNITS: in its first line: its values are taken as " + units +
                        " units (the units in use)"),
              std::string::npos)
        << text;
  }
}

// A switched-off feature runs another kernel but must equal its parameters at zero.
TEST(Features, SwitchedOffEqualsZeroParameters)
{
  struct Case {
    const char *style, *coeff;
  } cases[] = {
      {"pair_style gran/plane/history damping no", "pair_coeff 1 1 1e10 5e9 0 0 0.5 1e5"},
      {"pair_style gran/plane/history cohesion no", "pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 0"},
      {"pair_style gran/plane/history tangential no", "pair_coeff 1 1 1e10 0 0.1 0 0.5 1e5"},
  };
  for (const auto &c : cases) {
    std::vector<std::vector<double>> off, zero;
    for (int pass = 0; pass < 2; ++pass) {
      LammpsSession s;
      load_cluster(s, 0);
      s.cmd(pass == 0 ? c.style : "pair_style gran/plane/history");
      s.cmd(c.coeff);
      s.cmd("run 400");
      (pass == 0 ? off : zero) = s.atoms();
    }
    EXPECT_LT(max_diff(off, zero, 0, 5, 1.0), 1e-13) << c.style;
  }
}

TEST(SpecialBonds, APairExcludedByWeightZeroHasNoContact)
{
  double f_excluded = 0.0, f_included = 0.0, n_excluded = -1, n_included = -1;
  for (int pass = 0; pass < 2; ++pass) {
    LammpsSession s;
    s.cmds(bonded_pair(pass == 0 ? "special_bonds lj 0 1 1 coul 1 1 1"
                                 : "special_bonds lj 1 1 1 coul 1 1 1"));
    const auto a = s.atoms();
    (pass == 0 ? f_excluded : f_included) = a[1][5];
    (pass == 0 ? n_excluded : n_included) = s.compute_vector("cp", 0);
  }
  EXPECT_EQ(f_excluded, 0.0);
  EXPECT_EQ(n_excluded, 0.0);
  EXPECT_LT(f_included, 0.0);    // the contact pushes atom 1 to -x
  EXPECT_EQ(n_included, 1.0);
}

TEST(SpecialBonds, AFractionalWeightStops)
{
  const std::string e = error_of(bonded_pair("special_bonds lj 0.5 1 1 coul 1 1 1"));
  EXPECT_NE(e.find("special_bonds lj weights of 0 (no contact between the pair) or 1"),
            std::string::npos)
      << e;
}
