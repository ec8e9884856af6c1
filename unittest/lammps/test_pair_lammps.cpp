// pair_style gran/plane/history inside LAMMPS: closed forms, reproducibility, restart,
// newton, input errors and timestep stability.
#include "lammps_session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace {

const std::string test_dir = PLANEDEM_TEST_DIR;
const double kPi = 3.14159265358979323846;

std::string tmpdir()
{
  static std::string dir;
  if (dir.empty()) {
    char templ[] = "/tmp/planedem-test-XXXXXX";
    dir = mkdtemp(templ);
  }
  return dir;
}

// A 2d granular deck in SI units, before its box: boundaries periodic, or fixed in x and y.
std::string granular_deck(const char *boundary)
{
  return fmt::format("units si\ndimension 2\natom_style sphere\natom_modify map array\n"
                     "boundary {}\ncomm_modify vel yes\n",
                     boundary);
}
const std::string periodic_deck = granular_deck("p p p");
const std::string fixed_deck = granular_deck("f f p");

// Two discs on the x axis; everything else as the deck says.
const std::string two_disc_box = fixed_deck + R"(
region box block -0.05 0.05 -0.05 0.05 -0.001 0.001
create_box 1 box
)";

// Two discs of diameter 0.02 (2600 kg/m^3 per unit thickness) centred at -x and +x, flying at
// each other with speed v each; the deck adds the pair style, coefficients and timestep.
std::string head_on(double x, double v, const std::string &pair)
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

std::vector<std::vector<double>> read_columns(const std::string &path)
{
  std::vector<std::vector<double>> rows;
  FILE *fp = fopen(path.c_str(), "r");
  if (!fp) return rows;
  char line[512];
  while (fgets(line, sizeof(line), fp)) {
    if (line[0] == '#') continue;
    std::vector<double> row;
    char *p = line, *end;
    for (double v = strtod(p, &end); p != end; v = strtod(p, &end)) {
      row.push_back(v);
      p = end;
    }
    if (!row.empty()) rows.push_back(row);
  }
  fclose(fp);
  return rows;
}

void load_cluster(LammpsSession &s, int steps, const std::string &newton = "on",
                  const std::string &tag = "run")
{
  s.var("steps", std::to_string(steps));
  s.var("newton", newton);
  s.var("out", tmpdir());
  s.var("tag", tag);
  s.file(test_dir + "/cluster.lmp");
}

}    // namespace

// Head-on collision, no damping or cohesion: the 3/2-power law's closed forms (MODEL.md).
TEST(Collision, HeadOnMatchesThreeHalvesPowerClosedForm)
{
  const double r = 0.01, rho = 2600, kn = 1e11, v = 0.05;    // each disc at v: V = 2v
  const double m = rho * kPi * r * r, mred = m / 2, V = 2 * v, kappa = 2 / r;
  const double K = 4.0 / 3.0 * kn * std::sqrt(2 / kappa);
  const double dmax = std::pow(5 * mred * V * V / (4 * K), 0.4);
  const double tc = 2 * 1.4716 * dmax / V;
  const double dt = tc / 100;
  const std::string out = tmpdir() + "/collision.txt";
  {
    LammpsSession s;
    s.cmds(two_disc_box);
    s.cmds(fmt::format(R"(
create_atoms 1 single {} 0 0
create_atoms 1 single {} 0 0
set type 1 diameter 0.02
set type 1 density/disc {}
velocity all set 0 0 0
group left id 1
velocity left set {} 0 0
group right id 2
velocity right set {} 0 0
pair_style gran/plane/history damping no cohesion no tangential no
pair_coeff 1 1 {} 0 0 0 0 0
neighbor 0.001 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep {}
variable ov equal 0.02-(x[2]-x[1])
fix p all print 1 "$(step) ${{ov}}" file {} screen no
run {}
)",
                       -r - 2.5 * V * dt / 2, r + 2.5 * V * dt / 2, rho, v, -v, kn, dt, out, 160));
  }
  const auto rows = read_columns(out);
  ASSERT_GT(rows.size(), 150u);
  double maxov = 0, t_in = -1, t_out = -1;
  for (size_t k = 1; k < rows.size(); ++k) {
    const double a = rows[k - 1][1], b = rows[k][1];
    maxov = std::max(maxov, b);
    const double tk = rows[k][0] * dt;
    if (a <= 0 && b > 0 && t_in < 0) t_in = tk - dt * b / (b - a);
    if (a > 0 && b <= 0 && t_out < 0) t_out = tk - dt * b / (b - a);
  }
  ASSERT_GT(t_in, 0);
  ASSERT_GT(t_out, t_in);
  EXPECT_NEAR(maxov / dmax, 1.0, 0.01);
  EXPECT_NEAR((t_out - t_in) / tc, 1.0, 0.01);
}

// Quasi-static pull-off of a bonded pair (positions prescribed): the largest tensile force.
TEST(PullOff, LargestTensileForceMatchesClosedForm)
{
  const double r = 0.01, kn = 1e11, T = 1e6, kappa = 2 / r;
  const double dmax = T / kn, nsteps = 2000, dt = 1e-6, u = dmax / (nsteps * dt);
  const std::string out = tmpdir() + "/pulloff.txt";
  {
    LammpsSession s;
    s.cmds(two_disc_box);
    s.cmds(fmt::format(R"(
create_atoms 1 single 0 0 0
create_atoms 1 single 0.02 0 0
set type 1 diameter 0.02
set type 1 density/disc 2600
group fixed id 1
group mover id 2
pair_style gran/plane/history damping no
pair_coeff 1 1 {} {} 0 0 0.5 {}
neighbor 0.001 bin
timestep {}
fix f1 fixed move linear 0 0 0
fix f2 mover move linear {} 0 0
fix 2 all enforce2d
variable f1 equal fx[1]
variable ov equal 0.02-(x[2]-x[1])
fix p all print 1 "${{ov}} ${{f1}}" file {} screen no
run {}
unfix f2
fix f2 mover move linear {} 0 0
run {}
)",
                       kn, kn / 2, T, dt, -u, out, (int)nsteps, u, (int)(2.3 * nsteps)));
  }
  const auto rows = read_columns(out);
  ASSERT_GT(rows.size(), 6000u);
  double fmax = 0, at = 0;
  for (const auto &row : rows)
    if (row[1] > fmax) {    // force on disc 1 along +x: tension pulls it towards disc 2
      fmax = row[1];
      at = row[0];
    }
  const double closed = 4.0 / 3.0 * T * std::sqrt(T / (kn * kappa));
  EXPECT_NEAR(fmax / closed, 1.0, 0.01);
  EXPECT_NEAR(at, -T / (2 * kn), 0.01 * T / kn);
  // beyond pull-off (delta < -T/kn) the bond is gone: no force
  EXPECT_LT(rows.back()[0], -T / kn);
  EXPECT_EQ(rows.back()[1], 0.0);
}

TEST(Reproducibility, RunZeroTwiceGivesIdenticalForces)
{
  std::vector<std::vector<double>> a, b, c;
  {
    LammpsSession s;
    load_cluster(s, 300);
    s.cmd("run 0");
    a = s.atoms();
    s.cmd("run 0");
    b = s.atoms();
  }
  EXPECT_EQ(max_diff(a, b, 5, 8, 1.0), 0.0);
  // and the forces of run 0 are those of the last step of the run before
  {
    LammpsSession t;
    load_cluster(t, 300);
    c = t.atoms();
  }
  double fscale = 0;
  for (const auto &row : c)
    if (!row.empty()) fscale = std::max(fscale, std::fabs(row[5]) + std::fabs(row[6]));
  EXPECT_LT(max_diff(a, c, 5, 8, fscale), 1e-12);
}

TEST(Reproducibility, SplitRunAgreesWithOneRun)
{
  std::vector<std::vector<double>> one, two;
  {
    LammpsSession s;
    load_cluster(s, 1000);
    one = s.atoms();
  }
  {
    LammpsSession s;
    load_cluster(s, 500);
    s.cmd("run 500");
    two = s.atoms();
  }
  EXPECT_LT(max_diff(one, two, 0, 2, 0.2), 1e-12);
}

// Reads a restart file of the test cluster, defines what restart files do not hold, runs `steps`.
void continue_cluster(LammpsSession &s, const std::string &file, int steps)
{
  s.cmds("read_restart " + file + R"(
comm_modify vel yes
neighbor 0.002 bin
neigh_modify delay 0 every 1 check yes
fix integrate all nve/sphere disc
fix plane all enforce2d
compute cp all pair gran/plane/history
thermo_style custom step c_cp[1] c_cp[3]
)");
  s.cmd("run " + std::to_string(steps));
}

TEST(Restart, ContinuesLikeTheUninterruptedRun)
{
  std::vector<std::vector<double>> one, two;
  double broken_one = 0, broken_two = 0, contacts_one = 0, contacts_two = 0;
  const std::string file = tmpdir() + "/cluster.restart";
  {
    LammpsSession s;
    load_cluster(s, 1000);
    one = s.atoms();
    contacts_one = s.compute_vector("cp", 0);
    broken_one = s.compute_vector("cp", 2);
  }
  {
    LammpsSession s;
    load_cluster(s, 500);
    s.cmd("write_restart " + file);
  }
  {
    LammpsSession s;
    continue_cluster(s, file, 500);
    two = s.atoms();
    contacts_two = s.compute_vector("cp", 0);
    broken_two = s.compute_vector("cp", 2);
  }
  EXPECT_LT(max_diff(one, two, 0, 2, 0.2), 1e-12);
  EXPECT_EQ(contacts_one, contacts_two);
  EXPECT_EQ(broken_one, broken_two);
}

// A restart file from a version with another history layout cannot be read as this one's: its
// stamp (the last settings flag: damage, rolling, and the history size from bit 2) stops
// read_restart. Files from before the stamp carry 0 there; a layout of 38 values is one an
// earlier version had. Both are made here by rewriting the stamp of a file this version wrote.
TEST(Restart, AnotherHistoryLayoutStops)
{
  const std::string file = tmpdir() + "/stamp.restart";
  {
    LammpsSession s;
    load_cluster(s, 10);
    s.cmd("write_restart " + file);
  }
  std::string bytes = read_text(file);
  const int stamp[5] = {1, 1, 1, 1, 34 << 2};    // all features, 34 values, damage no, rolling
  const std::string needle(reinterpret_cast<const char *>(stamp), sizeof(stamp));
  const size_t at = bytes.find(needle);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(bytes.find(needle, at + 1), std::string::npos);
  for (int old_stamp : {0, 38 << 2}) {
    std::string patched = bytes;
    std::memcpy(&patched[at + 4 * sizeof(int)], &old_stamp, sizeof(int));
    const std::string old_file = tmpdir() + "/old.restart";
    {
      std::ofstream out(old_file, std::ios::binary);
      out << patched;
    }
    LammpsSession s;
    const std::string msg = error_from([&] { s.cmd("read_restart " + old_file); });
    const std::string stored = old_stamp ? "stores 38 per-contact history values"
                                         : "stores 38 or fewer (an earlier version)";
    EXPECT_NE(msg.find(stored), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot be read"), std::string::npos) << msg;
  }
}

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

// ---------------------------------------------------------------- bad input

namespace {

std::string error_of(const std::string &deck)
{
  return error_from([&] {
    LammpsSession s;
    s.cmds(deck);
  });
}

std::string good_setup(const std::string &dim = "2", const std::string &style = "sphere",
                       const std::string &vel = "yes")
{
  return "units si\ndimension " + dim + "\natom_style " + style +
         "\nboundary p p p\ncomm_modify vel " + vel +
         "\nregion box block 0 0.1 0 0.1 -0.001 0.001\ncreate_box 1 box\n"
         "create_atoms 1 single 0.05 0.05 0\n" +
         (style == "sphere" ? "set type 1 diameter 0.02\n" : "mass 1 1.0\n") +
         "neighbor 0.001 bin\n";
}

const char *good_coeff = "pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 1e5\n";

}    // namespace

TEST(BadInput, EndsInErrorsThatNameTheProblem)
{
  const std::string ps = "pair_style gran/plane/history\n";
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
  const std::string ps = "pair_style gran/plane/history\n";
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
  FILE *fp = fopen(twice.c_str(), "w");
  fprintf(fp, "rock rock 1e10 5e9 0.1 0.1 0.5 1e5\n# again\nrock rock 2e10 5e9 0.1 0.1 0.5 1e5\n");
  fclose(fp);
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

// rerun would evaluate every dump frame as fresh contacts (its frames are setups, the history
// never advances): it ran without a word, with wrong energies and contact counts
TEST(BadInput, RerunStopsWithAnError)
{
  const std::string dump = tmpdir() + "/rerun.dump";
  const std::string deck = good_setup() + "pair_style gran/plane/history\n" + good_coeff +
                           "fix 1 all enforce2d\n"
                           "write_dump all custom " +
                           dump + " id type x y z\nrerun " + dump + " dump x y";
  const std::string error = error_of(deck);
  EXPECT_NE(error.find("cannot be used with rerun"), std::string::npos) << error;
}

TEST(BadInput, PotentialFileErrorsCarryTheLineNumber)
{
  const std::string ps = "pair_style gran/plane/history\n";
  EXPECT_NE(error_of(good_setup() + ps + "pair_coeff * * /nonexistent/none.plane rock")
                .find("cannot open"),
            std::string::npos);
  const std::string bad = tmpdir() + "/bad.plane";
  FILE *fp = fopen(bad.c_str(), "w");
  fprintf(fp,
          "# a comment\nrock rock 1e10 5e9 0.1 0.1 0.5 1e5\nrock sand 1e10 5e9 x 0.1 0.5 1e5\n");
  fclose(fp);
  std::string msg = error_of(good_setup() + ps + "pair_coeff * * " + bad + " rock");
  EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;
  const std::string trunc = tmpdir() + "/truncated.plane";
  fp = fopen(trunc.c_str(), "w");
  fprintf(fp, "rock rock 1e10 5e9 0.1");
  fclose(fp);
  msg = error_of(good_setup() + ps + "pair_coeff * * " + trunc + " rock");
  EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
  msg = error_of(good_setup() + ps + "pair_coeff * * " + bad + " granite");
  EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;    // file checked before lookup
}

TEST(PotentialFile, SameResultAsPairCoeff)
{
  const std::string pot = tmpdir() + "/ok.plane";
  FILE *fp = fopen(pot.c_str(), "w");
  fprintf(fp, "# name name kn ks zeta_n zeta_s mu c\nrock rock 1e10 5e9 0.1 0.1 0.5 1e5\n");
  fclose(fp);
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

// ---------------------------------------------------------------- outputs

namespace {

// Two discs at rest, overlapping by `delta`, held in place.
std::string two_discs_at_rest(double delta, const std::string &coeff)
{
  return two_disc_box + fmt::format(R"(
create_atoms 1 single 0 0 0
create_atoms 1 single {} 0.0 0
set type 1 diameter 0.02
set type 1 density/disc 2600
pair_style gran/plane/history
{}
neighbor 0.001 bin
fix 2 all enforce2d
compute cp all pair gran/plane/history
compute pl all pair/local p1 p2 p3 p4 p5
compute pls all reduce sum c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] inputs local
compute press all pressure NULL virial
thermo_style custom step pe c_pls[1] c_pls[4] c_pls[5] c_press[1]
)",
                                    0.02 - delta, coeff);
}

}    // namespace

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

// A bond that still holds while its discs are further apart than the skin (spun open like a
// hinge: one disc spinning at 1000 rad/s while it moves off) leaves the list at a rebuild.
// With a rebuild every step, no step sees it in the list beyond the skin; the run stops instead
// of losing the bond (it used to count it as lost with a warning and run on).
TEST(Bookkeeping, ABondDroppedByARebuildWhileItHoldsStopsTheRun)
{
  LammpsSession s;
  s.cmds(two_disc_box + R"(
create_atoms 1 single 0 0 0
create_atoms 1 single 0.0198 0 0
set type 1 diameter 0.02
set type 1 density/disc 2600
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
  s.cmds(two_disc_box + fmt::format(R"(
create_atoms 1 single 0 0 0
create_atoms 1 single {} 0 0
set type 1 diameter 0.01
set type 1 density/disc 2600
pair_style gran/plane/history
pair_coeff 1 1 1e12 0 0.1 0 0 0 tension 2e6
neighbor 0.0005 bin
timestep 1e-8
compute cp all pair gran/plane/history
compute pl all pair/local p1 p4
compute pls all reduce sum c_pl[1] c_pl[2] inputs local
thermo_style custom step c_cp[1] c_pls[1] c_pls[2]
run 10
)",
                                    0.01 - d0));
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

// Reads the test cluster back from a data file that write_data wrote (its bonds come from the
// contacts file the data file's coefficients name), as cluster_from_data.lmp does.
void continue_cluster_from_data(LammpsSession &s, const std::string &file, int steps)
{
  s.var("data", file);
  s.var("steps", std::to_string(steps));
  s.var("out", tmpdir());
  s.var("tag", "from_data");
  s.file(test_dir + "/cluster_from_data.lmp");
}

// write_data / read_data keep every bond, slip and turn: the cluster continued from a data file
// follows the uninterrupted run to round-off, with the same contact and broken-bond counts and
// no bond lost. Before, read_data started fresh contacts: every bond was gone.
TEST(DataFile, ContinuesLikeTheUninterruptedRun)
{
  std::vector<std::vector<double>> one, two;
  double counts_one[3], counts_two[3];
  const std::string file = tmpdir() + "/cluster.data";
  {
    LammpsSession s;
    load_cluster(s, 1000);
    one = s.atoms();
    for (int k = 0; k < 3; ++k) counts_one[k] = s.compute_vector("cp", k);
  }
  {
    LammpsSession s;
    load_cluster(s, 500);
    ASSERT_GT(s.compute_vector("cp", 1), 0.0);    // bonds in tension are written
    s.cmd("write_data " + file);
  }
  {
    LammpsSession s;
    continue_cluster_from_data(s, file, 500);
    two = s.atoms();
    for (int k = 0; k < 3; ++k) counts_two[k] = s.compute_vector("cp", k);
    EXPECT_EQ(s.compute_vector("cp", 9), 0.0);
  }
  EXPECT_LT(max_diff(one, two, 0, 2, 0.2), 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(counts_one[k], counts_two[k]) << "entry " << k + 1;
}

// read_data ... add N offsets the atom IDs of the file, and its contacts with them: the cluster
// read with its IDs offset by 1000 continues like the uninterrupted run (without the offset its
// contacts would name atoms that do not exist, and start afresh).
TEST(DataFile, ReadDataAddOffsetsTheContacts)
{
  std::vector<std::vector<double>> one, two;
  const std::string file = tmpdir() + "/offset.data";
  {
    LammpsSession s;
    load_cluster(s, 1000);
    one = s.atoms();
  }
  {
    LammpsSession s;
    load_cluster(s, 500);
    s.cmd("write_data " + file);
  }
  LammpsSession s;
  s.cmds(periodic_deck);
  s.cmds(R"(
region box block 0 0.2 0 0.2 -0.001 0.001 units box
create_box 1 box
pair_style gran/plane/history
)");
  s.cmds("read_data " + file + " add 1000" + R"(
neighbor 0.002 bin
neigh_modify delay 0 every 1 check yes
fix integrate all nve/sphere disc
fix plane all enforce2d
timestep 4e-5
compute cp all pair gran/plane/history
thermo_style custom step c_cp[1] c_cp[10]
run 500
)");
  two = s.atoms(1000);
  EXPECT_LT(max_diff(one, two, 0, 2, 0.2), 1e-12);
  EXPECT_EQ(s.compute_vector("cp", 9), 0.0);
}

// A data file read into a run whose history stores less (tangential no: no slip fields) has
// its contacts converted: the run equals the same continuation from a restart file, which
// keeps the full layout and runs the tangential part at zero.
TEST(DataFile, ARunThatStoresLessConvertsTheContacts)
{
  std::vector<std::vector<double>> from_restart, from_data;
  const std::string data = tmpdir() + "/layout.data", restart = tmpdir() + "/layout.restart";
  {
    LammpsSession s;
    load_cluster(s, 500);
    s.cmd("write_data " + data);
    s.cmd("write_restart " + restart);
  }
  {
    LammpsSession s;
    s.cmds("read_restart " + restart + "\npair_style gran/plane/history tangential no");
    s.cmds(R"(
comm_modify vel yes
neighbor 0.002 bin
neigh_modify delay 0 every 1 check yes
fix integrate all nve/sphere disc
fix plane all enforce2d
run 500
)");
    from_restart = s.atoms();
  }
  const std::string log = tmpdir() + "/layout.log";
  {
    LammpsSession s(log);
    s.var("pair_options", "\"tangential no\"");
    continue_cluster_from_data(s, data, 500);
    from_data = s.atoms();
  }
  EXPECT_NE(read_text(log).find("tangential no"), std::string::npos);
  EXPECT_NE(read_text(log).find("25 history values per contact"), std::string::npos);
  EXPECT_LT(max_diff(from_restart, from_data, 0, 2, 0.2), 1e-12);
}

// The contacts file is named in the data file; read without it, the run stops naming the file
// (instead of starting fresh contacts); write_data noinit, which cannot write it, warns.
TEST(DataFile, AMissingContactsFileStopsAndNoinitWarns)
{
  const std::string file = tmpdir() + "/moved.data", log = tmpdir() + "/noinit.log";
  {
    LammpsSession s(log);
    load_cluster(s, 10);
    s.cmd("write_data " + file);
    s.cmd("write_data " + tmpdir() + "/noinit.data noinit");
  }
  EXPECT_NE(read_text(log).find("write_data noinit does not write the per-contact history"),
            std::string::npos);
  std::remove((file + ".contacts").c_str());
  LammpsSession s;
  const std::string msg = error_from([&] { continue_cluster_from_data(s, file, 10); });
  EXPECT_NE(msg.find("cannot open " + file + ".contacts"), std::string::npos) << msg;
  EXPECT_NE(msg.find("keep the two together"), std::string::npos) << msg;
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
  s.cmds(R"(
group mover id 2
fix f2 mover move linear 0.01 0 0
timestep 1e-6
run 1500
)");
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

// A disc pressed on a fixed disc slides round it at the friction cap (fix move rotate), then
// stops: static friction holds the spring at the cap, in the direction of sliding. Before the
// cap held the spring, the dashpot that acted while sliding was left out of the spring, and
// the force fell to 0.1 of the cap at 0.1 m/s and reversed to -1.0 of it at 1 m/s.
TEST(Friction, AfterSlidingStopsTheForceStaysAtTheCap)
{
  const double kn = 1e10, delta = 3e-6, mu = 0.5;
  for (double speed : {0.1, 1.0}) {
    LammpsSession s;
    s.cmds(two_discs_at_rest(delta, fmt::format("pair_coeff 1 1 {} 5e9 0 0.3 {} 0", kn, mu)));
    const double omega = speed / 0.01;    // the contact point of disc 2 slides at omega * r_1
    s.cmds(fmt::format(R"(
group mover id 2
fix turn mover move rotate 0 0 0 0 0 1 {}
timestep 1e-6
run 2000
)",
                       2 * kPi / omega));
    const double Fn = s.equal("c_pls[1]"), Fs_sliding = s.equal("c_pls[2]");
    ASSERT_GT(Fn, 0.0);
    EXPECT_NEAR(std::fabs(Fs_sliding) / (mu * Fn), 1.0, 1e-6) << speed;
    s.cmds(R"(
unfix turn
velocity all set 0 0 0
set atom 2 omega 0 0 0
run 20
)");
    // within the tilt that the turn of each sliding step gives u_n (sin(omega dt) x): the cap
    // itself moves by that much when the turn stops (2e-4 at 0.1 m/s, 2e-3 at 1 m/s)
    const double Fs_stopped = s.equal("c_pls[2]");
    EXPECT_NEAR(Fs_stopped / Fs_sliding, 1.0, 5e-3) << speed;
  }
}

// A disc pressed onto a fixed disc by a radial force (no gravity) and set rolling round it
// without slip, no cohesion. The paper's moment of the distributed normal force resists the
// rolling: the disc slows down and stops, and its kinetic energy never grows. With `rolling no`
// (as before this version) nothing resists pure rolling: it rolls on.
TEST(Rolling, ADiscRollingRoundAFixedDiscSlowsDownAndStops)
{
  const double kn = 1e10, r = 0.01, F = 20.0, v = 0.05;
  const double delta = std::cbrt(std::pow(3 * F / (4 * kn * std::sqrt(r)), 2));    // F_n = F
  for (const char *rolling : {"yes", "no"}) {
    LammpsSession s;
    std::string deck =
        two_discs_at_rest(delta, fmt::format("pair_coeff 1 1 {} 5e9 0.2 0.2 0.5 0", kn));
    deck.replace(deck.find("pair_style gran/plane/history"), 29,
                 std::string("pair_style gran/plane/history rolling ") + rolling);
    s.cmds(deck);
    s.cmds(fmt::format(R"(
group mover id 2
velocity mover set 0 {} 0 units box
set atom 2 omega 0 0 {}
variable fx atom -{}*x/sqrt(x*x+y*y)
variable fy atom -{}*y/sqrt(x*x+y*y)
fix press mover addforce v_fx v_fy 0
fix move mover nve/sphere disc
compute ke mover ke
compute erot mover erotate/sphere
variable kin equal c_ke+c_erot
timestep 1e-6
run 0
)",
                       v, v / r, F, F));
    const double kin0 = s.equal("v_kin");
    ASSERT_GT(kin0, 0.0);
    double most = kin0;
    for (int k = 0; k < 20; ++k) {
      s.cmd("run 5000");
      most = std::max(most, s.equal("v_kin"));
    }
    EXPECT_LT(most, 1.001 * kin0) << rolling;    // never gains energy
    if (std::string(rolling) == "yes")
      EXPECT_LT(s.equal("v_kin"), 0.2 * kin0);    // rolled to a stop (or nearly)
    else
      EXPECT_GT(s.equal("v_kin"), 0.9 * kin0);    // rolling no: nothing resists pure rolling
  }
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

// ---------------------------------------------------------------- conservation

namespace {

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

// A weak contact (kn = 1e6) hit at 1 m/s with zeta = 1: the width consistent with the damping is
// the whole plane, and the first step's force must not spike above the next ones. (Falling back
// to the tiny elastic width gave 1625 N/m at first touch against 280 the step after.)
TEST(FirstTouch, AFastHitOnAWeakContactDoesNotSpike)
{
  LammpsSession s;
  s.cmds(head_on(0.0100025, 0.5,
                 "pair_style gran/plane/history cohesion no tangential no\n"
                 "pair_coeff 1 1 1e6 0 1.0 0 0 0") +
         R"(
timestep 1e-5
compute pl all pair/local p1 p4
compute pls all reduce sum c_pl[1] c_pl[2] inputs local
thermo_style custom step c_pls[1]
)");
  std::vector<double> fn;
  for (int k = 0; k < 6; ++k) {
    s.cmd("run 1");
    fn.push_back(s.equal("c_pls[1]"));
  }
  int first = 0;
  while (first < 6 && fn[first] == 0.0) ++first;
  ASSERT_LT(first, 4) << "no contact";
  std::printf("[ touch    ] F_n of the first steps: %.4g %.4g %.4g N/m\n", fn[first], fn[first + 1],
              fn[first + 2]);
  EXPECT_LT(fn[first], 1.5 * fn[first + 1]) << fn[first] << " then " << fn[first + 1];
  EXPECT_LT(fn[first + 1], 1.5 * fn[first + 2]);
}

// A disc spinning against a bonded neighbour rolls round it (the bond rolls like a zipper:
// tearing behind, bonding ahead). Gravity-free and undamped, nothing can feed it energy: its
// kinetic + rotational + stored energy must not grow, and the discs must not sink into each
// other. Before bonds were re-anchored it gained 160 times its energy (docs/model.md).
TEST(Conservation, ASpinningDiscRollsRoundABondedNeighbourWithoutGainingEnergy)
{
  for (const char *spin : {"100", "-100", "1000"}) {
    LammpsSession s;
    s.cmds(spinning_pair(spin) + R"(
compute erot all erotate/sphere
compute cp all pair gran/plane/history
thermo_style custom step ke c_erot pe
run 0
)");
    // erotate/sphere takes a sphere's inertia (2/5 m r^2); nve/sphere disc integrates discs
    auto mechanical = [&]() { return s.equal("ke") + 1.25 * s.equal("c_erot") + s.equal("pe"); };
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
      {"disc spinning against a bonded neighbour", spinning_pair("100"),
       0.05}};    // 2.2% measured: the work of the paper's moment on the turning bond
  for (const Case &c : cases) {
    LammpsSession s;
    s.cmds(c.deck + R"(
compute erot all erotate/sphere
compute cp all pair gran/plane/history
thermo_style custom step ke c_erot pe c_cp[9]
run 0
)");
    // erotate/sphere takes a sphere's inertia (2/5 m r^2); nve/sphere disc integrates discs
    auto kinetic = [&]() { return s.equal("ke") + 1.25 * s.equal("c_erot"); };
    const double k0 = kinetic(), w0 = s.compute_vector("cp", 8);
    double worst = 0.0, most_work = 0.0;
    for (int k = 0; k < 30; ++k) {
      s.cmd("run 2000");
      const double work = s.compute_vector("cp", 8) - w0;
      worst = std::max(worst, std::fabs(kinetic() + work - k0));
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

// pair_style ... damage yes: per-atom d_damage = 1 - contacts now / most contacts ever
// Two discs bonded at the pull-off stretch T / kn, with damage yes; disc 2 moves away at
// 0.01 m/s (fix move): pulled beyond pull-off after about 1000 steps of 1e-6 s.
std::string damaged_pair(double kn, double T)
{
  return two_disc_box + fmt::format(R"(
create_atoms 1 single 0 0 0
create_atoms 1 single {} 0.0 0
set type 1 diameter 0.02
set type 1 density/disc 2600
pair_style gran/plane/history damage yes
pair_coeff 1 1 {} 0 0 0 0 {}
neighbor 0.001 bin
fix 2 all enforce2d
group mover id 2
fix f2 mover move linear 0.01 0 0
timestep 1e-6
)",
                                    0.02 - T / kn, kn, T);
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

// The per-atom damage goes through a data file: write_data writes the PLANEDEM_DAMAGE section;
// pair_style ... damage yes before read_data defines the property it is read into.
TEST(Output, DamageRoundTripsThroughADataFile)
{
  const std::string file = tmpdir() + "/damage.data";
  {
    LammpsSession s;
    s.cmds(damaged_pair(1e10, 1e5) + "run 3000\nwrite_data " + file + "\n");
  }
  LammpsSession s;
  s.cmds(fixed_deck);
  s.cmds(fmt::format(R"(
pair_style gran/plane/history damage yes
read_data {} fix PLANEDEM_DAMAGE NULL PLANEDEM_DAMAGE
compute dmg all property/atom d_damage d_bonds_max
compute sum all reduce sum c_dmg[1] c_dmg[2]
thermo_style custom step c_sum[1] c_sum[2]
neighbor 0.001 bin
run 0
)",
                     file));
  EXPECT_EQ(s.equal("c_sum[1]"), 2.0);    // both detached, as written
  EXPECT_EQ(s.equal("c_sum[2]"), 2.0);    // each had one bond at most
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
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("kernel: damping yes, cohesion unused, tangential yes, slip plastic"),
            std::string::npos);
  EXPECT_NE(text.find("24 history values per contact"), std::string::npos);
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

// A restart file of a reduced history layout (unbonded contacts: 23 values) continues like the
// uninterrupted run.
TEST(Restart, AnUnbondedLayoutContinuesLikeTheUninterruptedRun)
{
  std::vector<std::vector<double>> one, two;
  const std::string file = tmpdir() + "/unbonded.restart";
  const char *coeff = "pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 0";
  {
    LammpsSession s;
    load_cluster(s, 0);
    s.cmd(coeff);
    s.cmd("run 600");
    one = s.atoms();
  }
  {
    LammpsSession s;
    load_cluster(s, 0);
    s.cmd(coeff);
    s.cmd("run 300");
    s.cmd("write_restart " + file);
  }
  {
    LammpsSession s;
    continue_cluster(s, file, 300);
    two = s.atoms();
  }
  EXPECT_LT(max_diff(one, two, 0, 2, 0.2), 1e-12);
}

// ---------------------------------------------------------------- units of material files

namespace {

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

}    // namespace

// The first line of a material file names its units (LAMMPS's potential file header) and
// LAMMPS checks them against the deck's: a cgs deck read the SI numbers of potentials/ without
// a word (issue 11).
TEST(PotentialFile, OtherUnitsThanTheFilesStop)
{
  find_potentials();
  const std::string ps = "pair_style gran/plane/history\n";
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
  FILE *fp = fopen(pot.c_str(), "w");
  fprintf(fp, "# rock, no header\nrock rock 1e10 5e9 0.1 0.1 0.5 1e5\n");
  fclose(fp);
  const std::string ps = "pair_style gran/plane/history\n";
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

TEST(Stability, AFastImpactStopsInsteadOfPassingThrough)
{
  const std::string e =
      error_of(head_on(0.0101, 50.0,
                       "pair_style gran/plane/history damping no cohesion no tangential no\n"
                       "pair_coeff 1 1 1e9 0 0 0 0 0") +
               "timestep 1e-7\nrun 20000\n");
  EXPECT_NE(e.find("more than the smaller radius"), std::string::npos) << e;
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

// The modulus form (pair_coeff ... modulus E kratio ...) takes kn = E / (r_i + r_j) per contact:
// a bonded pair and the same pair scaled up 10 times (formed at an overlap scaled alike) have
// the same bond modulus (the slope of force against approach while the region stays fixed,
// kn b) and the same strength (pull-off peak over the diameter), within 2%; with a fixed kn
// (the stiffness form) they differ by the scale's square root. Closed form of the strength:
// F_max / d = 2/3 T sqrt(T / E) (the PullOff closed form with kn = E / d, kappa = 4 / d).
struct BondScale {
  double modulus, strength;
};

BondScale bond_at_scale(double scale, bool modulus_form)
{
  const double d = 0.02 * scale, E = 1e9, T = 1e6, kratio = 2.0;
  const double kn = modulus_form ? E / d : E / 0.02;    // the stiffness form: kn of scale 1
  const double D = T / kn, nsteps = 1000, dt = 1e-6, u = D / (nsteps * dt);
  const std::string out = tmpdir() + fmt::format("/bond_scale_{}_{}.txt", scale, modulus_form);
  const std::string coeff =
      modulus_form ? fmt::format("pair_coeff 1 1 modulus {} {} 0 0 0.5 {}", E, kratio, T)
                   : fmt::format("pair_coeff 1 1 {} {} 0 0 0.5 {}", kn, kn / kratio, T);
  {
    LammpsSession s;
    s.cmds(fixed_deck);
    s.cmds(fmt::format(R"(
region box block {} {} {} {} -0.001 0.001
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single {} 0 0
set type 1 diameter {}
set type 1 density/disc 2600
group fixed id 1
group mover id 2
pair_style gran/plane/history damping no
{}
neighbor {} bin
timestep {}
fix f1 fixed move linear 0 0 0
fix f2 mover move linear {} 0 0
fix 2 all enforce2d
variable f1 equal fx[1]
variable ov equal {}-(x[2]-x[1])
fix p all print 1 "${{ov}} ${{f1}}" file {} screen no
run {}
unfix f2
fix f2 mover move linear {} 0 0
run {}
)",
                       -3 * d, 3 * d, -3 * d, 3 * d, d, d, coeff, 0.05 * d, dt, -u, d, out,
                       (int)nsteps, u, (int)(2.3 * nsteps)));
  }
  const auto rows = read_columns(out);
  double fmax = 0.0, f_top = NAN, f_low = NAN;
  for (size_t k = nsteps; k < rows.size(); ++k) {    // the pull
    fmax = std::max(fmax, rows[k][1]);
    if (std::isnan(f_top) && rows[k][0] < 0.9 * D) f_top = rows[k][1];
    if (std::isnan(f_low) && rows[k][0] < 0.3 * D) f_low = rows[k][1];
  }
  // force on disc 1 along +x: -F_n (compression pushes it to -x, tension pulls it to +x)
  return {(f_low - f_top) / (0.6 * D), fmax / d};
}

TEST(Materials, TheModulusFormGivesTheSameBondAtEverySize)
{
  const BondScale small = bond_at_scale(1.0, true), large = bond_at_scale(10.0, true);
  EXPECT_GT(small.modulus, 0.0);
  EXPECT_NEAR(large.modulus / small.modulus, 1.0, 0.02);
  EXPECT_NEAR(large.strength / small.strength, 1.0, 0.02);
  const double E = 1e9, T = 1e6;
  EXPECT_NEAR(small.strength / (2.0 / 3.0 * T * std::sqrt(T / E)), 1.0, 0.01);
  // the stiffness form of the same material at scale 1 is a different material at scale 10
  const BondScale fixed_small = bond_at_scale(1.0, false), fixed_large = bond_at_scale(10.0, false);
  EXPECT_NEAR(fixed_small.strength / small.strength, 1.0, 0.01);    // same kn at scale 1
  EXPECT_NEAR(fixed_large.strength / fixed_small.strength, 1.0 / std::sqrt(10.0), 0.02);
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

// Every run reports its energy balance (entry 12: change of kinetic energy plus the work on the
// contacts; zero but for the integration error in a closed scene) and its worst resolution
// (entry 13: fewest steps per contact period): the balance of a head-on collision stopped near
// its largest overlap falls as dt^2, and a run at twice the stable estimate shows fewer than pi
// steps per period.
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
