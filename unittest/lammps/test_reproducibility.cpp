// The same result by another path: run 0 repeated, a run split in two, newton on and off, a
// feature switched off against its parameters at zero; and the kernel and history layout that a
// run's coefficients choose.
#include "decks.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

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
