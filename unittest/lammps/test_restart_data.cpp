// Runs continued: in the same process (run 0 repeated, a run split in two) and from restart and
// data files. The continuation follows the uninterrupted run, files of another history layout or
// without their contacts file stop, and read_data adapts the contacts to offset IDs and to a run
// that stores less.
#include "decks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

// What restart and data files do not hold of the test cluster's run, as cluster.lmp sets it.
const std::string cluster_run_settings = R"(
neighbor 0.002 bin
neigh_modify delay 0 every 1 check yes
fix integrate all nve/sphere disc
fix plane all enforce2d
)";

// Reads a restart file of the test cluster, defines what restart files do not hold, runs `steps`.
void continue_cluster(LammpsSession &s, const std::string &file, int steps)
{
  s.cmds("read_restart " + file + "\ncomm_modify vel yes" + cluster_run_settings +
         "compute cp all pair gran/plane/history\nthermo_style custom step c_cp[1] c_cp[3]\n");
  s.cmd("run " + std::to_string(steps));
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

}    // namespace

// The run continued in the same process, the baseline of the continuations from files below:
// run 0 repeated changes no force, and a run split in two follows the run in one.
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
// read_restart. Files from before the stamp carry 0 there; layouts of 38 and 34 values are ones
// earlier versions had (34: the slip offset one quadratic). They are made here by rewriting the
// stamp of a file this version wrote.
TEST(Restart, AnotherHistoryLayoutStops)
{
  const std::string file = tmpdir() + "/stamp.restart";
  {
    LammpsSession s;
    load_cluster(s, 10);
    s.cmd("write_restart " + file);
  }
  std::string bytes = read_text(file);
  const int stamp[5] = {1, 1, 1, 1, 72 << 2};    // all features, 72 values, damage no, rolling
  const std::string needle(reinterpret_cast<const char *>(stamp), sizeof(stamp));
  const size_t at = bytes.find(needle);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(bytes.find(needle, at + 1), std::string::npos);
  for (int old_stamp : {0, 38 << 2, 34 << 2}) {
    std::string patched = bytes;
    std::memcpy(&patched[at + 4 * sizeof(int)], &old_stamp, sizeof(int));
    const std::string old_file = tmpdir() + "/old.restart";
    {
      std::ofstream out(old_file, std::ios::binary);
      out << patched;
    }
    LammpsSession s;
    const std::string msg = error_from([&] { s.cmd("read_restart " + old_file); });
    const std::string stored =
        old_stamp ? "stores " + std::to_string(old_stamp >> 2) + " per-contact history values"
                  : "stores 38 or fewer (an earlier version)";
    EXPECT_NE(msg.find(stored), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot be read"), std::string::npos) << msg;
  }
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
  s.cmds("read_data " + file + " add 1000" + cluster_run_settings + R"(timestep 4e-5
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
    s.cmds("read_restart " + restart +
           "\npair_style gran/plane/history tangential no\ncomm_modify vel yes" +
           cluster_run_settings + "run 500\n");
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

// A contacts file of a layout that an earlier version wrote (with tangential springs and
// cohesion: 34 values, when the slip offset was one quadratic) stops the run with the layout it
// read, the one this version stores for those features, and the cure. Made here by rewriting the
// header of a file this version wrote.
TEST(DataFile, AContactsFileOfAnEarlierLayoutStopsWithTheCure)
{
  const std::string file = tmpdir() + "/earlier.data";
  {
    LammpsSession s;
    load_cluster(s, 10);
    s.cmd("write_data " + file);
  }
  std::string text = read_text(file + ".contacts");
  const std::string now = "layout 72 tangential 1 cohesion 1";
  const size_t at = text.find(now);
  ASSERT_NE(at, std::string::npos) << text.substr(0, 200);
  text.replace(at, now.size(), "layout 34 tangential 1 cohesion 1");
  {
    std::ofstream out(file + ".contacts");
    out << text;
  }
  LammpsSession s;
  const std::string msg = error_from([&] { continue_cluster_from_data(s, file, 10); });
  EXPECT_NE(msg.find("layout 34 with tangential 1 cohesion 1, but this version stores 72"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("write the data file again with this version"), std::string::npos) << msg;
}
