// The per-contact history in data files. A data file has no place for it that a pair style can
// fill (read_data takes sections only from fixes that exist before the box, which ours cannot),
// so write_data writes it beside the data file, FILE.contacts, and names that file in the data
// file's pair coefficients (`contacts FILE.contacts`); read_data hands the name back through
// pair_coeff and the first run loads it. docs/pair_gran_plane_history.md, "Data files".

#include "pair_gran_plane_history.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "input.h"
#include "memory.h"
#include "platform.h"
#include "update.h"
#include "utils.h"

#include <cstring>
#include <map>

using namespace LAMMPS_NS;
namespace pd = planedem;

static const char *const STYLE = "gran/plane/history";
static const char *const HEADER = "# planedem per-contact history (pair_style gran/plane/history)";

// write_data FILE [options] calls init() on every rank before rank 0 writes the coefficients:
// the one collective moment of write_data. The contacts go to FILE.contacts now; write_data()
// then names the file in the coefficients.
void PairGranPlaneHistory::write_contacts_for_data_file()
{
  contacts_written.clear();
  if (!input->command || strcmp(input->command, "write_data") != 0 || input->narg < 1) return;
  const bool nocoeff = command_option("nocoeff");
  if (command_option("noinit")) return;    // no init(): write_data() warns
  // the data file's name as write_data makes it ('*' is the timestep)
  std::string path = input->arg[0];
  const size_t star = path.find('*');
  if (star != std::string::npos) path.replace(star, 1, std::to_string(update->ntimestep));
  path += ".contacts";

  // each contact once, from the atom with the smaller ID: i j values (in i's view)
  const int dnum = size_history;
  std::vector<double> mine,
      entry(1 + static_cast<size_t>(fix_history->get_maxpartner()) * (dnum + 1));
  tagint *tag = atom->tag;
  for (int i = 0; i < atom->nlocal; ++i) {
    fix_history->pack_exchange(i, entry.data());
    const int n = static_cast<int>(entry[0]);
    for (int k = 0; k < n; ++k) {
      const double *e = &entry[1 + k * (dnum + 1)];
      const tagint j = static_cast<tagint>(ubuf(e[0]).i);
      if (j < tag[i]) continue;
      mine.push_back(static_cast<double>(tag[i]));
      mine.push_back(static_cast<double>(j));
      mine.insert(mine.end(), e + 1, e + 1 + dnum);
    }
  }
  const int row = dnum + 2;
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (comm->me == 0) {
    for (int p = 1; p < comm->nprocs; ++p) offsets[p] = offsets[p - 1] + counts[p - 1];
    all.resize(offsets.back() + counts.back());
  }
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
              0, world);
  if (nocoeff) {
    if (comm->me == 0 && !all.empty())
      error->warning(FLERR,
                     "Pair {}: write_data nocoeff: the per-contact history of {} contacts is not "
                     "written (it is named in the coefficients); read_data will start fresh "
                     "contacts",
                     STYLE, all.size() / row);
    return;
  }
  int ok = 1;
  if (comm->me == 0) {
    FILE *fp = fopen(path.c_str(), "w");
    if (!fp) {
      ok = 0;
    } else {
      fmt::print(fp,
                 "{}, written by write_data at step {}; read_data of the data file reads it "
                 "back through its pair coefficients (contacts {})\n",
                 HEADER, update->ntimestep, platform::path_basename(path));
      fmt::print(fp, "layout {} tangential {} cohesion {} contacts {}\n", dnum,
                 hist_tangential ? 1 : 0, hist_cohesion ? 1 : 0, all.size() / row);
      fmt::print(fp,
                 "totals broken {:.17g} damping {:.17g} slip {:.17g} released {:.17g} work "
                 "{:.17g}\n",
                 broken_total, diss_damping_total, diss_slip_total, released_total, work_total);
      for (size_t r = 0; r < all.size(); r += row) {
        fmt::print(fp, "{} {}", static_cast<tagint>(all[r]), static_cast<tagint>(all[r + 1]));
        for (int k = 0; k < dnum; ++k) fmt::print(fp, " {:.17g}", all[r + 2 + k]);
        fputc('\n', fp);
      }
      ok = fclose(fp) == 0;
      utils::logmesg(lmp, "Pair {}: {} contacts (their bonds, slip, turns) written to {}\n", STYLE,
                     all.size() / row, path);
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok)
    error->all(FLERR, "Pair {}: cannot write the per-contact history to {}: {}", STYLE, path,
               utils::getsyserror());
  contacts_written = path;
}

// write_data noinit skips init(), which writes the contacts: say what the file lacks
void PairGranPlaneHistory::warn_if_contacts_not_written()
{
  if (command_option("noinit")) contacts_written.clear();    // that of an earlier write_data
  if (contacts_written.empty() && (bonds_last > 0.0 || pvector[CONTACTS] > 0.0))
    error->warning(FLERR,
                   "Pair {}: write_data noinit does not write the per-contact history: the {} "
                   "bonds and the slip, turns and regions of all {} contacts are lost when this "
                   "file is read (read_data starts fresh contacts)",
                   STYLE, bonds_last, pvector[CONTACTS]);
}

// Whether the command now running (write_data, read_data) has this keyword after its file name.
bool PairGranPlaneHistory::command_option(const char *word) const
{
  for (int k = 1; k < input->narg; ++k)
    if (strcmp(input->arg[k], word) == 0) return true;
  return false;
}

// pair_coeff ... contacts FILE: read FILE at the next init. Inside read_data, a relative name
// is taken beside the data file (write_data names it so), and the atom IDs are offset as
// read_data offsets those of the file: `add N` by N, `add append` by the largest ID before it
// (write_data puts the coefficients before the atoms, so that is the largest ID now).
void PairGranPlaneHistory::request_contacts(const std::string &file)
{
  std::string path = file;
  contacts_offset = 0;
  if (input->command && strcmp(input->command, "read_data") == 0 && input->narg >= 1) {
    if (!file.empty() && file[0] != '/') {
      const std::string dir = platform::path_dirname(input->arg[0]);
      if (dir != ".") path = platform::path_join(dir, file);
    }
    for (int k = 1; k + 1 < input->narg; ++k) {
      if (strcmp(input->arg[k], "add") != 0) continue;
      if (strcmp(input->arg[k + 1], "append") == 0) {
        tagint mine = 0;
        for (int i = 0; i < atom->nlocal; ++i) mine = std::max(mine, atom->tag[i]);
        MPI_Allreduce(&mine, &contacts_offset, 1, MPI_LMP_TAGINT, MPI_MAX, world);
      } else if (strcmp(input->arg[k + 1], "merge") != 0) {
        contacts_offset = utils::tnumeric(FLERR, input->arg[k + 1], false, lmp);
      }
    }
  }
  contacts_to_load = path;
}

// Loads contacts_to_load into FixNeighHistory's per-atom partner lists (each contact on both its
// atoms, the other in its own view), as a restart does; the next setup puts them into the
// neighbor list. The file's layout is converted to the run's: fields the run does not store are
// dropped, fields it adds start at zero. Rank 0 reads; the contacts travel in chunks.
void PairGranPlaneHistory::load_contacts()
{
  const std::string path = contacts_to_load;
  const tagint offset = contacts_offset;
  contacts_to_load.clear();
  FILE *fp = nullptr;
  int head[4] = {0, 0, 0, 0};     // layout, tangential, cohesion, number of contacts
  double totals[NTOTALS] = {};    // the cumulative counters (restart files hold them too)
  std::string why;
  int line = 0;
  char buf[16384];
  if (comm->me == 0) {
    fp = fopen(path.c_str(), "r");
    if (!fp) {
      why = fmt::format("cannot open {}: {}", path, utils::getsyserror());
    } else {
      const bool h1 = fgets(buf, sizeof(buf), fp) && strncmp(buf, HEADER, strlen(HEADER)) == 0;
      const bool h2 = h1 && fgets(buf, sizeof(buf), fp) &&
                      sscanf(buf, "layout %d tangential %d cohesion %d contacts %d", &head[0],
                             &head[1], &head[2], &head[3]) == 4 &&
                      head[0] == pd::state_size(head[1], head[2]) && head[3] >= 0;
      const bool h3 = h2 && fgets(buf, sizeof(buf), fp) &&
                      sscanf(buf, "totals broken %lg damping %lg slip %lg released %lg work %lg",
                             &totals[0], &totals[1], &totals[2], &totals[3], &totals[4]) == 5;
      line = 3;
      if (!h1)
        why = fmt::format("{} line 1: not a planedem contacts file", path);
      else if (!h2)
        why = fmt::format("{} line 2: expected \"layout N tangential 0|1 cohesion 0|1 contacts "
                          "M\" of a known layout",
                          path);
      else if (!h3)
        why = fmt::format("{} line 3: expected \"totals broken B damping D slip S released R "
                          "work W\"",
                          path);
    }
  }
  auto check = [&](std::string &message) {
    int len = static_cast<int>(message.size());
    MPI_Bcast(&len, 1, MPI_INT, 0, world);
    if (len == 0) return;
    if (fp) fclose(fp);
    message.resize(len);
    MPI_Bcast(&message[0], len, MPI_CHAR, 0, world);
    error->all(FLERR,
               "Pair {}: the per-contact history named by pair_coeff ... contacts: {} (write_data "
               "writes it beside the data file; keep the two together)",
               STYLE, message);
  };
  check(why);
  MPI_Bcast(head, 4, MPI_INT, 0, world);
  MPI_Bcast(totals, NTOTALS, MPI_DOUBLE, 0, world);
  totals_from_array(totals);
  const int dnum_file = head[0], row = dnum_file + 2, ncontacts = head[3];
  const bool tang_file = head[1], coh_file = head[2];

  // per local atom: partner tag and history in the run's layout
  const int dnum = size_history;
  std::map<int, std::vector<std::pair<tagint, std::vector<double>>>> add;
  std::vector<double> out(dnum), chunk;
  bigint with_i = 0, with_j = 0;    // contacts whose atom i (j) is here
  const int chunk_rows = 65536;
  for (int first = 0; first < ncontacts; first += chunk_rows) {
    const int rows = std::min(chunk_rows, ncontacts - first);
    chunk.assign(static_cast<size_t>(rows) * row, 0.0);
    if (comm->me == 0) {
      for (int r = 0; r < rows && why.empty(); ++r) {
        ++line;
        if (!fgets(buf, sizeof(buf), fp)) {
          why = fmt::format("{} ends after {} of {} contacts", path, first + r, ncontacts);
          break;
        }
        const char *q = buf;
        char *end;
        for (int k = 0; k < row && why.empty(); ++k) {
          chunk[static_cast<size_t>(r) * row + k] = k < 2 ? strtoll(q, &end, 10) : strtod(q, &end);
          if (end == q)
            why =
                fmt::format("{} line {}: expected 2 atom IDs and {} values", path, line, dnum_file);
          q = end;
        }
      }
    }
    check(why);
    MPI_Bcast(chunk.data(), rows * row, MPI_DOUBLE, 0, world);
    for (int r = 0; r < rows; ++r) {
      const double *e = &chunk[static_cast<size_t>(r) * row];
      const tagint ti = static_cast<tagint>(e[0]) + offset, tj = static_cast<tagint>(e[1]) + offset;
      const int i = atom->map(ti), j = atom->map(tj);
      const bool i_here = i >= 0 && i < atom->nlocal, j_here = j >= 0 && j < atom->nlocal;
      with_i += i_here;
      with_j += j_here;
      if (!i_here && !j_here) continue;
      pd::ContactState st = pd::unpack(tang_file, coh_file, e + 2);
      if (offset != 0) st.pair_key = pair_key(ti, tj);    // the key of the IDs they have now
      if (i_here) {
        pd::pack(hist_tangential, hist_cohesion, st, out.data());
        add[i].emplace_back(tj, out);
      }
      if (j_here) {
        pd::swap_view(st);
        pd::pack(hist_tangential, hist_cohesion, st, out.data());
        add[j].emplace_back(ti, out);
      }
    }
  }
  if (fp) fclose(fp);

  // contacts of atoms that do not exist (deleted since, or the file of another system)
  bigint local[2] = {with_i, with_j}, found[2];
  MPI_Allreduce(local, found, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  const bigint left_out = ncontacts - std::min(found[0], found[1]);
  if (left_out > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair {}: at least {} of the {} contacts in {} name atoms that do not exist: "
                   "they are left out",
                   STYLE, left_out, ncontacts, path);

  // merge into the partner lists (a contact already stored for the pair is replaced)
  fix_history->init();    // its per-atom pages, as before unpack_restart
  std::vector<double> merged;
  for (auto &kv : add) {
    const int i = kv.first;
    merged.resize(1 + (static_cast<size_t>(fix_history->get_maxpartner()) + kv.second.size()) *
                          (dnum + 1));
    fix_history->pack_exchange(i, merged.data());
    int n = static_cast<int>(merged[0]);
    for (auto &entry : kv.second) {
      int k = 0;
      while (k < n && static_cast<tagint>(ubuf(merged[1 + k * (dnum + 1)]).i) != entry.first) ++k;
      double *slot = &merged[1 + k * (dnum + 1)];
      slot[0] = ubuf(entry.first).d;
      std::copy(entry.second.begin(), entry.second.end(), slot + 1);
      if (k == n) ++n;
    }
    merged[0] = n;
    fix_history->unpack_exchange(i, merged.data());
  }
  history_started = true;    // the layout now holds contacts
  if (comm->me == 0)
    utils::logmesg(lmp, "Pair {}: {} contacts read from {}\n", STYLE, ncontacts - left_out, path);
}
