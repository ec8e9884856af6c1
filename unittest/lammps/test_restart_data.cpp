// Runs continued: in the same process (run 0 repeated, a run split in two) and from restart and
// data files. The continuation follows the uninterrupted run, files of another history layout or
// without their contacts file stop, and read_data adapts the contacts to offset IDs and to a run
// that stores less.
#include "decks.h"
#include "pair_gran_plane_history.h"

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

namespace {

// The contacts file of the test cluster written to a data file at step 10: its text.
std::string cluster_contacts_at_step_10(const std::string &file)
{
  {
    LammpsSession s;
    load_cluster(s, 10);
    s.cmd("write_data " + file);
  }
  return read_text(file + ".contacts");
}

// The lines of a text, and the text of lines.
std::vector<std::string> lines_of(const std::string &text)
{
  std::vector<std::string> lines;
  size_t at = 0;
  while (at < text.size()) {
    const size_t end = text.find('\n', at);
    lines.push_back(text.substr(at, end - at));
    at = end == std::string::npos ? text.size() : end + 1;
  }
  return lines;
}

std::string text_of(const std::vector<std::string> &lines)
{
  std::string text;
  for (const std::string &l : lines) text += l + "\n";
  return text;
}

// The header's line 2 with another number of contacts.
std::string with_count(const std::string &line2, size_t count)
{
  return line2.substr(0, line2.rfind(' ') + 1) + std::to_string(count);
}

// The test cluster read back from `data` with atom_modify map `map`, `between` done before the
// run of 10 steps; its atoms and compute pair entries 1 and 10 (contacts, lost bonds).
struct Continued {
  std::vector<std::vector<double>> atoms;
  double contacts = 0.0, lost = 0.0;
};

Continued continue_with(const std::string &data, const std::string &map, const std::string &between,
                        const std::string &log)
{
  LammpsSession s(log);
  s.cmds("units si\ndimension 2\natom_style sphere\natom_modify map " + map +
         "\nboundary p p p\ncomm_modify vel yes\npair_style gran/plane/history\nread_data " + data +
         cluster_run_settings + "timestep 4e-5\ncompute cp all pair gran/plane/history\n" +
         "thermo_style custom step c_cp[1] c_cp[10]\n" + between + "\nrun 10");
  return {s.atoms(), s.compute_vector("cp", 0), s.compute_vector("cp", 9)};
}

}    // namespace

// Contacts that name atoms that do not exist: an ID above the largest crashed the reader (map
// hash) or was misread (map array); after delete_atoms of the highest IDs, 1 rank reported "at
// least" a count below the true one. Such rows are left out and counted exactly, and the run
// goes on as from the file without them.
TEST(DataFile, ContactsOfAtomsThatDoNotExistAreLeftOutAndCountedExactly)
{
  const std::string file = tmpdir() + "/missing.data";
  std::vector<std::string> lines = lines_of(cluster_contacts_at_step_10(file));
  const size_t rows = lines.size() - 3;
  ASSERT_GT(rows, 50u);
  const std::string original = text_of(lines);
  const std::string values = lines[3].substr(lines[3].find(' ', lines[3].find(' ') + 1));
  lines.push_back("1000000000 3" + values);
  lines.push_back("7 2000000000" + values);
  lines[1] = with_count(lines[1], rows + 2);
  const std::string log = tmpdir() + "/missing.log";
  for (const char *map : {"array", "hash"}) {
    write_text(file + ".contacts", original);
    const Continued plain = continue_with(file, map, "", log);
    write_text(file + ".contacts", text_of(lines));
    const Continued extra = continue_with(file, map, "", log);
    EXPECT_NE(read_text(log).find(fmt::format("2 of the {} contacts in", rows + 2)),
              std::string::npos)
        << map;
    EXPECT_EQ(extra.lost, 0.0) << map;
    EXPECT_EQ(extra.contacts, plain.contacts) << map;
    EXPECT_EQ(max_diff(plain.atoms, extra.atoms, 0, 2, 0.2), 0.0) << map;
  }
  // the highest IDs deleted before the first run: the rows that name them, counted here
  write_text(file + ".contacts", original);
  const int natoms = static_cast<int>(continue_with(file, "array", "", log).atoms.size()) - 1;
  const int keep = natoms - 5;
  size_t naming = 0;
  for (size_t r = 3; r < 3 + rows; ++r) {
    long a = 0, b = 0;
    ASSERT_EQ(std::sscanf(lines[r].c_str(), "%ld %ld", &a, &b), 2);
    if (a > keep || b > keep) ++naming;
  }
  ASSERT_GT(naming, 5u);
  continue_with(file, "array",
                fmt::format("group gone id > {}\ndelete_atoms group gone compress no", keep), log);
  EXPECT_NE(read_text(log).find(fmt::format("{} of the {} contacts in", naming, rows)),
            std::string::npos)
      << naming;
}

// A bond that the contacts file names between atoms far apart leaves the neighbor list at the
// first setup: it was dropped without a word; it is counted as lost (compute pair entry 10),
// with the warning.
TEST(DataFile, ABondNamedBetweenAtomsFarApartIsCountedAsLost)
{
  const std::string file = tmpdir() + "/far.data", log = tmpdir() + "/far.log";
  std::vector<std::string> lines = lines_of(cluster_contacts_at_step_10(file));
  const Continued plain = continue_with(file, "array", "", log);
  ASSERT_EQ(plain.lost, 0.0);
  // a row added for atoms 1 and the last (IDs by position: the far corners of the patch)
  const std::string values = lines[3].substr(lines[3].find(' ', lines[3].find(' ') + 1));
  lines.push_back(fmt::format("1 {}{}", plain.atoms.size() - 1, values));
  lines[1] = with_count(lines[1], lines.size() - 3);
  write_text(file + ".contacts", text_of(lines));
  const Continued far = continue_with(file, "array", "", log);
  EXPECT_EQ(far.lost, 1.0);
  EXPECT_EQ(far.contacts, plain.contacts);
  EXPECT_NE(read_text(log).find("1 bonds vanished without breaking"), std::string::npos);
}

// Lines that do not fit the header, and values that are not finite: a header of layout 15 over
// lines of 72 values dropped the bonds, NaN in the totals turned up in compute pair. Each stops,
// naming the line.
TEST(DataFile, AContactsFileWithLinesThatDoNotFitOrNotFiniteValuesStops)
{
  const std::string file = tmpdir() + "/unfit.data";
  const std::vector<std::string> lines = lines_of(cluster_contacts_at_step_10(file));
  const auto stop_of = [&](std::vector<std::string> edited) {
    write_text(file + ".contacts", text_of(edited));
    LammpsSession s;
    return error_from([&] { continue_cluster_from_data(s, file, 10); });
  };
  std::vector<std::string> edited = lines;
  const size_t at = edited[1].find("layout 72 tangential 1 cohesion 1");
  ASSERT_NE(at, std::string::npos) << edited[1];
  edited[1].replace(at, 33, "layout 15 tangential 0 cohesion 0");
  std::string msg = stop_of(edited);
  EXPECT_NE(msg.find("line 4: more than the 2 atom IDs and 15 values of layout 15"),
            std::string::npos)
      << msg;
  edited = lines;
  edited[2] = "totals broken nan damping 0 slip 0 released 0 work 0";
  msg = stop_of(edited);
  EXPECT_NE(msg.find("line 3: the totals hold nan"), std::string::npos) << msg;
  // a row with its k-th history value (from 1) replaced by `value`
  const auto with_value = [](const std::string &row, int k, const std::string &value) {
    size_t at = 0;
    for (int w = 0; w < k + 1; ++w) at = row.find(' ', at) + 1;
    return row.substr(0, at) + value + row.substr(row.find(' ', at));
  };
  edited = lines;
  edited[5] = with_value(edited[5], 2, "nan");
  msg = stop_of(edited);
  EXPECT_NE(msg.find("line 6: value 2 is nan"), std::string::npos) << msg;
  // 1e300 as the approach (the fifth value) was taken as a move by hand
  edited = lines;
  edited[5] = with_value(edited[5], 5, "1e300");
  msg = stop_of(edited);
  EXPECT_NE(msg.find("line 6: value 5 is 1e+300"), std::string::npos) << msg;
  edited = lines;
  edited[4] = "0" + edited[4].substr(edited[4].find(' '));
  msg = stop_of(edited);
  EXPECT_NE(msg.find("line 5: atom ID 0 is not positive"), std::string::npos) << msg;
}

// replicate after read_data: each copy of the cluster keeps its bonds, slip and turns, and the
// bonds across the old periodic seam join the neighbouring copies. The cluster never touches its
// periodic images, so the copies run as the periodic original does: 4 or 3 times its contacts,
// bonds and energies. Before, the copies started fresh contacts and the bonds across the seam
// were gone without a word.
TEST(DataFile, ReplicateCopiesTheContactsIntoEveryCopy)
{
  const std::string file = tmpdir() + "/replicate.data", log = tmpdir() + "/replicate.log";
  {
    LammpsSession s;
    load_cluster(s, 500);    // drifted across the periodic boundaries: bonds cross the seams
    s.cmd("write_data " + file);
  }
  const auto continued = [&](const std::string &between) {
    LammpsSession s(log);
    s.cmds("units si\ndimension 2\natom_style sphere\natom_modify map array\nboundary p p p\n"
           "comm_modify vel yes\npair_style gran/plane/history\nread_data " +
           file + "\n" + between + cluster_run_settings +
           "timestep 4e-5\ncompute cp all pair gran/plane/history\n"
           "thermo_style custom step pe ke c_cp[1] c_cp[2] c_cp[10]\nrun 100");
    return std::vector<double>{s.compute_vector("cp", 0), s.compute_vector("cp", 1),
                               s.compute_vector("cp", 9), s.equal("pe"), s.equal("ke")};
  };
  const std::vector<double> one = continued("");
  ASSERT_GT(one[1], 20.0);    // bonds
  ASSERT_EQ(one[2], 0.0);
  for (const auto &grid : {std::make_pair(2, 2), std::make_pair(3, 1)}) {
    const double copies = grid.first * grid.second;
    const std::vector<double> many =
        continued(fmt::format("replicate {} {} 1", grid.first, grid.second));
    EXPECT_NE(read_text(log).find(fmt::format("each given to the {} x {} copies of replicate",
                                              grid.first, grid.second)),
              std::string::npos);
    EXPECT_EQ(many[0], copies * one[0]) << copies;                              // contacts
    EXPECT_EQ(many[1], copies * one[1]) << copies;                              // bonds
    EXPECT_EQ(many[2], 0.0) << copies;                                          // none lost
    EXPECT_LT(std::fabs(many[3] / (copies * one[3]) - 1.0), 1e-9) << copies;    // pe
    EXPECT_LT(std::fabs(many[4] / (copies * one[4]) - 1.0), 1e-9) << copies;    // ke
  }
  // a triclinic box: the copies' places are not followed; it stops, naming the cure
  const std::string msg =
      error_from([&] { continued("change_box all triclinic\nreplicate 2 1 1"); });
  EXPECT_NE(msg.find("replicate of a triclinic box"), std::string::npos) << msg;
}

// write_data without pair ij writes each type's coefficients with itself, and a cross pair given
// its own coefficients (rock steel) is mixed when the file is read back: the warning names
// the type pairs lost. A cross pair that a potential file mixes is not lost: neither this warning
// nor LAMMPS's "Not all mixed pair coeffs" (which counted every cross pair of a potential file).
TEST(DataFile, WriteDataNamesTheCrossPairsItCannotKeep)
{
  const std::string pair = two_types + "pair_style gran/plane/history\n";
  const std::string log = tmpdir() + "/cross.log", data = tmpdir() + "/cross.data";
  const std::string mixed_file = tmpdir() + "/mixed.plane", cross_file = tmpdir() + "/cross.plane";
  write_text(cross_file,
             "# UNITS: si\nrock rock 1e10 5e9 0.1 0.1 0.5 1e5\n"
             "steel steel 1e13 4e12 0.1 0.1 0.3 0\nrock steel 1e12 4e11 0.1 0.1 0.3 0\n");
  write_text(mixed_file, "# UNITS: si\nrock rock 1e10 5e9 0.1 0.1 0.5 1e5\n"
                         "soft soft 2e9 1e9 0.1 0.1 0.5 1e5\n");
  {
    LammpsSession s(log);
    s.cmds(pair + "pair_coeff * * " + cross_file + " rock steel\nrun 0\nwrite_data " + data +
           "\nwrite_data " + data + ".ij pair ij");
  }
  std::string text = read_text(log);
  EXPECT_NE(text.find("those given for type pairs 1 2 differ from their mixing"), std::string::npos)
      << text;
  EXPECT_EQ(text.find("those given", text.find("write_data " + data + ".ij")), std::string::npos);
  {
    LammpsSession s(log);
    s.cmds(pair + "pair_coeff * * " + mixed_file + " rock soft\nrun 0\nwrite_data " + data);
  }
  text = read_text(log);
  EXPECT_EQ(text.find("those given for type pairs"), std::string::npos) << text;
  EXPECT_EQ(text.find("Not all mixed pair coeffs"), std::string::npos) << text;
}

// A restart file whose contact history holds NaN or 1e300 (corrupt bytes: here the key of the
// pair's history, found by its value, overwritten) blamed the coefficients or atoms moved by hand
// at the first step; it stops where the history is read (the first run's init), naming the atoms
// and the cure.
TEST(Restart, ACorruptHistoryStopsWhereItIsRead)
{
  const std::string file = tmpdir() + "/corrupt.restart";
  {
    LammpsSession s;
    s.cmds(two_discs_at_rest(3e-6, "pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 1e5"));
    s.cmds("run 10\nwrite_restart " + file);
  }
  const double key = LAMMPS_NS::PairGranPlaneHistory::pair_key(1, 2);
  char pattern[sizeof(double)];
  std::memcpy(pattern, &key, sizeof(double));
  for (const double bad : {std::nan(""), 1e300}) {
    std::string bytes = read_text(file);
    size_t at = 0;
    int replaced = 0;
    while ((at = bytes.find(std::string(pattern, sizeof(double)), at)) != std::string::npos) {
      std::memcpy(&bytes[at], &bad, sizeof(double));
      ++replaced;
    }
    ASSERT_EQ(replaced, 2);    // the pair's history on each of its atoms
    const std::string corrupt = tmpdir() + "/corrupt2.restart";
    write_text(corrupt, bytes);
    LammpsSession s;
    const std::string msg =
        error_from([&] { s.cmds("read_restart " + corrupt + "\ncomm_modify vel yes\nrun 0"); });
    EXPECT_NE(msg.find("the restart file's contact history of atoms"), std::string::npos) << msg;
    EXPECT_NE(msg.find("the file is corrupt"), std::string::npos) << msg;
  }
}
