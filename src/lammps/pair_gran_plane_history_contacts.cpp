// pair_style gran/plane/history: the per-contact history outside the force loop. Its key and its
// transfer between the two atoms' views, the state of one pair, the bonds the neighbour list has
// just dropped, and the history in data files.
//
// A data file has no place for the history that a pair style can fill (read_data takes sections
// only from fixes that exist before the box, which ours cannot), so write_data writes it beside the
// data file, FILE.contacts, and names that file in the data file's pair coefficients (`contacts
// FILE.contacts`); read_data hands the name back through pair_coeff and the first run loads it.
// docs/pair_gran_plane_history.md, "Data files".

#include "pair_gran_plane_history.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "input.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "platform.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

using namespace LAMMPS_NS;
namespace pd = planedem;

static const char *const HEADER = "# planedem per-contact history (pair_style gran/plane/history)";

void PairGranPlaneHistory::transfer_history(double *source, double *target, int, int)
{
  pd::ContactState s = pd::unpack(stored.tangential, stored.cohesion, source);
  pd::swap_view(s);
  pd::pack(stored.tangential, stored.cohesion, s, target);
}

// The history of pair (i, j) in i's frame, from whichever neighbor list holds it; false where
// none does (or the pair does not touch).
bool PairGranPlaneHistory::history_of_pair(int i, int j, double *history)
{
  for (int pass = 0; pass < 2; ++pass) {
    const int a = pass == 0 ? i : j, b = pass == 0 ? j : i;
    if (a >= atom->nlocal) continue;
    const int jnum = list->numneigh[a];
    const int *jlist = list->firstneigh[a];
    for (int jj = 0; jj < jnum; ++jj) {
      if ((jlist[jj] & NEIGHMASK) != b) continue;
      if (!fix_history->firstflag[a][jj]) return false;
      const double *h = &fix_history->firstvalue[a][size_history * jj];
      if (pass == 0) {
        std::copy(h, h + size_history, history);
      } else {
        pd::ContactState state = pd::unpack(stored.tangential, stored.cohesion, h);
        pd::swap_view(state);
        pd::pack(stored.tangential, stored.cohesion, state, history);
      }
      return true;
    }
  }
  return false;
}

// A rebuild keeps the pairs closer than their radius sum plus the skin, so a bond pulled further
// apart within the last step left the list with its history. Each such bond is stepped here as
// the list would have: torn off, it counts as broken; still holding (bent open like a hinge, with
// one side in compression), it would be lost, and the run stops. FixNeighHistory keeps every
// contact on both its atoms until the next rebuild, so each side counts half.
void PairGranPlaneHistory::settle_dropped_bonds(double *stat)
{
  pd::with_features(kernel_features(),
                    [&](auto features) { settle_dropped_bonds_with<decltype(features)>(stat); });
}

template <class F> void PairGranPlaneHistory::settle_dropped_bonds_with(double *stat)
{
  double **x = atom->x, **omega = atom->omega;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const double skin = neighbor->skin, dt = update->dt;
  const int nvalues = size_history, ntypes1 = atom->ntypes + 1;
  // A partner that is not even a ghost moved out of reach within the step (and broke, as no
  // rotation holds a bond open that far), unless atoms were deleted: then the bookkeeping
  // counts its bond as lost. Its type is unknown here: the bond broke if every type pair of
  // this atom's type has a tensile strength; if some have none, it may not have been a bond.
  const bool none_deleted = atom->natoms == natoms_last;
  partner_buf.resize(1 + static_cast<size_t>(fix_history->get_maxpartner()) * (nvalues + 1));
  pd::StepInput in;
  in.check_history = false;    // each partner's entry is its own
  in.max_gap = -HUGE_VAL;      // a dropped bond that still holds is lost
  pd::ContactState state;
  for (int i = 0; i < atom->nlocal; ++i) {
    fix_history->pack_exchange(i, partner_buf.data());
    const int npartner = static_cast<int>(partner_buf[0]);
    for (int k = 0; k < npartner; ++k) {
      double *entry = &partner_buf[1 + k * (nvalues + 1)];
      int j = atom->map(static_cast<tagint>(ubuf(entry[0]).i));
      const bool bonded = !pd::unpack<F::tangential, F::cohesion>(entry + 1).region.empty();
      if (j < 0) {
        if (none_deleted && type_bonds_all[type[i]] && bonded) stat[BROKEN] += 0.5;
        continue;
      }
      j = domain->closest_image(i, j);
      // the list's own test (npair_bin.cpp), in its arithmetic
      const double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1], delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = radius[i] + radius[j], cut = radsum + skin;
      if (rsq < cut * cut || !bonded) continue;    // listed: compute() steps it
      const double r = std::sqrt(rsq);
      in.geometry.ri = radius[i];
      in.geometry.rj = radius[j];
      in.geometry.delta = radsum - r;
      in.geometry.mean_mass = 0.5 * (atom->rmass[i] + atom->rmass[j]);
      in.geometry.dt = dt;
      in.nx = -delx / r;
      in.ny = -dely / r;
      in.rot_i = omega[i][2] * dt;
      in.rot_j = omega[j][2] * dt;
      in.touching = true;
      const pd::ContactResult res =
          pd::step<F>(kernel_params[type[i] * ntypes1 + type[j]], in, state, entry + 1).result;
      if (res.alive)
        error->one(FLERR,
                   "Pair {}: bonded atoms {} and {} are {:.10g} apart beyond touching (the "
                   "neighbor skin is {:.10g}) and their bond still holds (bent open like a "
                   "hinge): the neighbor list just dropped the pair and the bond would be lost; "
                   "use a skin above {:.3g} (neighbor command)",
                   STYLE, atom->tag[i], atom->tag[j], r - radsum, skin, 2.0 * (r - radsum));
      stat[BROKEN] += 0.5 * res.broken;
      stat[DISS_DAMPING] += 0.5 * res.dissipated_damping;
      stat[DISS_SLIP] += 0.5 * res.dissipated_slip;
      stat[RELEASED] += 0.5 * res.released;
      stat[WORK] += 0.5 * res.work;
    }
  }
}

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

  const std::vector<double> all = gather_contacts();
  const std::vector<double> damage_rows = gather_damage();
  const int row = size_history + 2;
  if (nocoeff) {
    if (comm->me == 0 && (!all.empty() || !damage_rows.empty()))
      error->warning(FLERR,
                     "Pair {}: write_data nocoeff: the per-contact history of {} contacts{} is "
                     "not written (it is named in the coefficients); read_data will start fresh "
                     "contacts",
                     STYLE, all.size() / row,
                     damage_rows.empty() ? "" : " and the per-atom damage");
    return;
  }
  write_contacts_file(path, all, damage_rows);
  contacts_written = path;
}

// Every rank's values, one after the other in rank order, on rank 0 (empty elsewhere).
std::vector<double> PairGranPlaneHistory::gathered_on_root(const std::vector<double> &mine)
{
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
  return all;
}

// Every contact once, from the atom with the smaller ID, on rank 0: rows of i, j and the values
// (in i's view).
std::vector<double> PairGranPlaneHistory::gather_contacts()
{
  const int nvalues = size_history;
  std::vector<double> mine,
      entry(1 + static_cast<size_t>(fix_history->get_maxpartner()) * (nvalues + 1));
  tagint *tag = atom->tag;
  for (int i = 0; i < atom->nlocal; ++i) {
    fix_history->pack_exchange(i, entry.data());
    const int n = static_cast<int>(entry[0]);
    for (int k = 0; k < n; ++k) {
      const double *e = &entry[1 + k * (nvalues + 1)];
      const tagint j = static_cast<tagint>(ubuf(e[0]).i);
      if (j < tag[i]) continue;
      mine.push_back(static_cast<double>(tag[i]));
      mine.push_back(static_cast<double>(j));
      mine.insert(mine.end(), e + 1, e + 1 + nvalues);
    }
  }
  return gathered_on_root(mine);
}

// With damage yes, every atom's damage on rank 0: rows of ID, d_damage, d_bonds_max.
std::vector<double> PairGranPlaneHistory::gather_damage()
{
  if (index_damage < 0) return {};
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i) {
    mine.push_back(static_cast<double>(atom->tag[i]));
    mine.push_back(atom->dvector[index_damage][i]);
    mine.push_back(atom->dvector[index_bonds_max][i]);
  }
  return gathered_on_root(mine);
}

// Rank 0 writes the rows of gather_contacts() to path, after the header load_contacts() reads,
// and those of gather_damage() after a line "damage N".
void PairGranPlaneHistory::write_contacts_file(const std::string &path,
                                               const std::vector<double> &all,
                                               const std::vector<double> &damage_rows)
{
  const int nvalues = size_history, row = nvalues + 2;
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
      fmt::print(fp, "layout {} tangential {} cohesion {} contacts {}\n", nvalues,
                 stored.tangential ? 1 : 0, stored.cohesion ? 1 : 0, all.size() / row);
      fmt::print(fp,
                 "totals broken {:.17g} damping {:.17g} slip {:.17g} released {:.17g} work "
                 "{:.17g}\n",
                 broken_total, diss_damping_total, diss_slip_total, released_total, work_total);
      for (size_t r = 0; r < all.size(); r += row) {
        fmt::print(fp, "{} {}", static_cast<tagint>(all[r]), static_cast<tagint>(all[r + 1]));
        for (int k = 0; k < nvalues; ++k) fmt::print(fp, " {:.17g}", all[r + 2 + k]);
        fputc('\n', fp);
      }
      if (!damage_rows.empty()) {
        fmt::print(fp, "damage {}\n", damage_rows.size() / 3);
        for (size_t r = 0; r < damage_rows.size(); r += 3)
          fmt::print(fp, "{} {:.17g} {:.17g}\n", static_cast<tagint>(damage_rows[r]),
                     damage_rows[r + 1], damage_rows[r + 2]);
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
}

// write_data noinit skips init(), which writes the contacts: say what the file lacks
void PairGranPlaneHistory::warn_if_contacts_not_written()
{
  if (command_option("noinit")) contacts_written.clear();    // that of an earlier write_data
  if (contacts_written.empty() && (bonds_last > 0.0 || pvector[CONTACTS] > 0.0 || damage))
    error->warning(FLERR,
                   "Pair {}: write_data noinit does not write the per-contact history: the {} "
                   "bonds and the slip, turns and regions of all {} contacts{} are lost when this "
                   "file is read (read_data starts fresh contacts)",
                   STYLE, bonds_last, pvector[CONTACTS],
                   damage ? ", and the per-atom damage," : "");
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
  contacts_atoms = atom;
  contacts_prd[0] = domain->prd[0];
  contacts_prd[1] = domain->prd[1];
}

// Whether replicate made new atoms since the contacts file was named, and how: its copies along
// x and y (the box grew by whole numbers of its lengths) and the largest atom ID before (the
// largest now over the number of copies, as replicate numbers the copies).
PairGranPlaneHistory::Replication
PairGranPlaneHistory::replication_of_contacts(const std::string &path)
{
  Replication rep;
  if (contacts_atoms == nullptr || contacts_atoms == static_cast<const void *>(atom)) return rep;
  if (domain->triclinic)
    error->all(FLERR,
               "Pair {}: replicate of a triclinic box after read_data of the contacts file {}: "
               "its contacts cannot be followed into the copies; replicate the data file's "
               "system before it carries contacts, or use an orthogonal box",
               STYLE, path);
  rep.nx = static_cast<int>(std::lround(domain->prd[0] / contacts_prd[0]));
  rep.ny = static_cast<int>(std::lround(domain->prd[1] / contacts_prd[1]));
  const tagint copies = static_cast<tagint>(rep.nx) * rep.ny;
  const bool whole =
      rep.nx >= 1 && rep.ny >= 1 &&
      std::fabs(rep.nx * contacts_prd[0] - domain->prd[0]) <= 1e-9 * domain->prd[0] &&
      std::fabs(rep.ny * contacts_prd[1] - domain->prd[1]) <= 1e-9 * domain->prd[1];
  if (!whole || atom->map_tag_max % copies != 0)
    error->all(FLERR,
               "Pair {}: the atoms were replaced since the contacts file {} was named (box {} x {} "
               "then, {} x {} now), but not by a replicate this style can follow: read the data "
               "file again after the change, or start from the input deck",
               STYLE, path, contacts_prd[0], contacts_prd[1], domain->prd[0], domain->prd[1]);
  rep.maxtag = atom->map_tag_max / copies;
  return rep;
}

// The ID of the partner of a contact after a replicate: the copy of the partner's original ID
// whose centre is where the partner's is, x + (radsum - delta) n from the atom at x. replicate
// puts copy (ix, iy) of an atom at its first copy's place, at0, shifted by ix and iy box lengths
// of before (in the periodic box now).
tagint PairGranPlaneHistory::partner_copy(const double *x, double radsum, double delta, double nx,
                                          double ny, tagint partner, const double *at0,
                                          const Replication &rep) const
{
  const double d = radsum - delta, at[2] = {x[0] + d * nx, x[1] + d * ny};
  const int copies[2] = {rep.nx, rep.ny};
  int cell[2];
  for (int k = 0; k < 2; ++k) {
    const long c = std::lround((at[k] - at0[k]) / contacts_prd[k]) % copies[k];
    cell[k] = static_cast<int>(c < 0 ? c + copies[k] : c);
  }
  return partner + (static_cast<tagint>(cell[1]) * rep.nx + cell[0]) * rep.maxtag;
}

// Loads contacts_to_load into FixNeighHistory's per-atom partner lists (each contact on both its
// atoms, the other in its own view), as a restart does; the next setup puts them into the
// neighbor list. The file's layout is converted to the run's: fields the run does not store are
// dropped, fields it adds start at zero. Rank 0 reads; the contacts travel in chunks.
void PairGranPlaneHistory::load_contacts()
{
  const std::string path = contacts_to_load;
  contacts_to_load.clear();
  FILE *fp = nullptr;
  int head[4] = {0, 0, 0, 0};     // layout, tangential, cohesion, number of contacts
  double totals[NTOTALS] = {};    // the cumulative counters (restart files hold them too)
  std::string why;
  if (comm->me == 0) why = read_contacts_header(path, fp, head, totals);
  stop_if_unreadable(why, fp);
  MPI_Bcast(head, 4, MPI_INT, 0, world);
  MPI_Bcast(totals, NTOTALS, MPI_DOUBLE, 0, world);
  totals_from_array(totals);
  const int dnum_file = head[0], row = dnum_file + 2, ncontacts = head[3];

  const Replication rep = replication_of_contacts(path);
  contacts_atoms = nullptr;
  ContactsByAtom add;     // per local atom: partner tag and history in the run's layout
  bigint left_out = 0;    // contacts that name an atom that does not exist
  std::vector<double> chunk;
  int line = 3;
  const int chunk_rows = 65536;
  for (int first = 0; first < ncontacts; first += chunk_rows) {
    const int rows = std::min(chunk_rows, ncontacts - first);
    chunk.assign(static_cast<size_t>(rows) * row, 0.0);
    if (comm->me == 0) why = read_contact_rows(fp, path, first, rows, ncontacts, row, line, chunk);
    stop_if_unreadable(why, fp);
    MPI_Bcast(chunk.data(), rows * row, MPI_DOUBLE, 0, world);
    left_out += keep_local_contacts(chunk, rows, head, rep, add);
  }
  const bigint damaged = load_damage(fp, path, line);
  if (fp) fclose(fp);

  // contacts of atoms that do not exist (deleted since, or the file of another system)
  if (left_out > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair {}: {} of the {} contacts in {} name atoms that do not exist (deleted "
                   "since the file was written, or IDs of another system): they are left out",
                   STYLE, left_out, ncontacts, path);
  merge_contacts(add);
  history_started = true;    // the layout now holds contacts
  if (comm->me == 0)
    utils::logmesg(
        lmp, "Pair {}: {} contacts read from {}{}\n", STYLE, ncontacts - left_out, path,
        rep.nx * rep.ny > 1
            ? fmt::format(", each given to the {} x {} copies of replicate", rep.nx, rep.ny)
            : std::string());
  if (damaged > 0 && comm->me == 0)
    utils::logmesg(lmp, "Pair {}: the damage of {} atoms read from {}\n", STYLE, damaged, path);
}

// Rank 0: opens path and reads its three header lines into head (layout, tangential, cohesion,
// contacts) and totals; returns why it cannot be read, or nothing.
std::string PairGranPlaneHistory::read_contacts_header(const std::string &path, FILE *&fp,
                                                       int *head, double *totals)
{
  char buf[16384];
  fp = fopen(path.c_str(), "r");
  if (!fp) return fmt::format("cannot open {}: {}", path, utils::getsyserror());
  const bool h1 = fgets(buf, sizeof(buf), fp) && strncmp(buf, HEADER, strlen(HEADER)) == 0;
  const bool parsed = h1 && fgets(buf, sizeof(buf), fp) &&
                      sscanf(buf, "layout %d tangential %d cohesion %d contacts %d", &head[0],
                             &head[1], &head[2], &head[3]) == 4;
  const bool h2 = parsed && head[0] == pd::state_size(head[1], head[2]) && head[3] >= 0;
  const bool h3 = h2 && fgets(buf, sizeof(buf), fp) &&
                  sscanf(buf, "totals broken %lg damping %lg slip %lg released %lg work %lg",
                         &totals[0], &totals[1], &totals[2], &totals[3], &totals[4]) == 5;
  if (!h1) return fmt::format("{} line 1: not a planedem contacts file", path);
  if (parsed && !h2 && head[3] >= 0 && (head[1] == 0 || head[1] == 1) &&
      (head[2] == 0 || head[2] == 1))
    return fmt::format("{} line 2: layout {} with tangential {} cohesion {}, but this version "
                       "stores {} values for it (with tangential springs, files of versions "
                       "whose slip offset was one quadratic, 24 or 34 values, cannot be read): "
                       "write the data file again with this version, or start from the input deck",
                       path, head[0], head[1], head[2], pd::state_size(head[1], head[2]));
  if (!h2)
    return fmt::format("{} line 2: expected \"layout N tangential 0|1 cohesion 0|1 contacts "
                       "M\" of a known layout",
                       path);
  if (!h3)
    return fmt::format("{} line 3: expected \"totals broken B damping D slip S released R "
                       "work W\"",
                       path);
  for (int k = 0; k < NTOTALS; ++k)
    if (!std::isfinite(totals[k]))
      return fmt::format("{} line 3: the totals hold {}: they are finite sums", path, totals[k]);
  return {};
}

// Rank 0: reads the rows first .. first + rows - 1 of the contacts into chunk (row values each:
// two atom IDs and the history); returns why they cannot be read, or nothing.
std::string PairGranPlaneHistory::read_contact_rows(FILE *fp, const std::string &path, int first,
                                                    int rows, int ncontacts, int row, int &line,
                                                    std::vector<double> &chunk)
{
  char buf[16384];
  for (int r = 0; r < rows; ++r) {
    ++line;
    if (!fgets(buf, sizeof(buf), fp))
      return fmt::format("{} ends after {} of {} contacts", path, first + r, ncontacts);
    const char *q = buf;
    char *end;
    for (int k = 0; k < row; ++k) {
      double &value = chunk[static_cast<size_t>(r) * row + k];
      value = k < 2 ? strtoll(q, &end, 10) : strtod(q, &end);
      if (end == q)
        return fmt::format("{} line {}: expected 2 atom IDs and {} values (layout {})", path, line,
                           row - 2, row - 2);
      if (k < 2 && !(value >= 1.0))
        return fmt::format("{} line {}: atom ID {} is not positive", path, line, value);
      // no stored value of a contact comes near 1e100 in any units (the coefficients' limit)
      if (k >= 2 && !(std::fabs(value) <= 1e100))
        return fmt::format("{} line {}: value {} is {}: a history holds finite numbers of at "
                           "most 1e100 (a corrupt or edited file)",
                           path, line, k - 1, value);
      q = end;
    }
    while (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n') ++q;
    if (*q != '\0')
      return fmt::format("{} line {}: more than the 2 atom IDs and {} values of layout {} (the "
                         "header's layout does not fit the file's lines)",
                         path, line, row - 2, row - 2);
  }
  return {};
}

// After the contacts: the per-atom damage ("damage N", then N rows of ID, d_damage,
// d_bonds_max), where the file has it (written with damage yes) and this run keeps damage;
// returns how many atoms it set. Rank 0 reads; the rows travel in chunks.
bigint PairGranPlaneHistory::load_damage(FILE *fp, const std::string &path, int line)
{
  char buf[256];
  int count = 0;
  std::string why;
  if (comm->me == 0 && fp && fgets(buf, sizeof(buf), fp)) {
    ++line;
    const bool blank = strspn(buf, " \t\r\n") == strlen(buf);    // the end, as a blank line
    if (!blank && (sscanf(buf, "damage %d", &count) != 1 || count < 0))
      why = fmt::format("{} line {}: expected \"damage N\" or the end of the file", path, line);
  }
  stop_if_unreadable(why, fp);
  MPI_Bcast(&count, 1, MPI_INT, 0, world);
  bigint set = 0;
  std::vector<double> chunk;
  const int chunk_rows = 65536;
  for (int first = 0; first < count; first += chunk_rows) {
    const int rows = std::min(chunk_rows, count - first);
    chunk.assign(3 * static_cast<size_t>(rows), 0.0);
    if (comm->me == 0)
      for (int r = 0; r < rows && why.empty(); ++r) {
        ++line;
        double *v = &chunk[3 * static_cast<size_t>(r)];
        if (!fgets(buf, sizeof(buf), fp) || sscanf(buf, "%lg %lg %lg", &v[0], &v[1], &v[2]) != 3)
          why = fmt::format("{} line {}: expected an atom ID, its damage and its most bonds", path,
                            line);
      }
    stop_if_unreadable(why, fp);
    MPI_Bcast(chunk.data(), 3 * rows, MPI_DOUBLE, 0, world);
    if (index_damage < 0) continue;    // this run keeps no damage
    for (int r = 0; r < rows; ++r) {
      const tagint t = static_cast<tagint>(chunk[3 * r]) + contacts_offset;
      if (t < 1 || t > atom->map_tag_max) continue;
      const int i = atom->map(t);
      if (i < 0 || i >= atom->nlocal) continue;
      atom->dvector[index_damage][i] = chunk[3 * r + 1];
      atom->dvector[index_bonds_max][i] = chunk[3 * r + 2];
      ++set;
    }
  }
  bigint all = 0;
  MPI_Allreduce(&set, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return all;
}

// Every rank stops with rank 0's reason (broadcast) where it has one.
void PairGranPlaneHistory::stop_if_unreadable(std::string &message, FILE *fp)
{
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
}

// The contacts of a chunk whose atoms are here, in the run's layout and each atom's view, for
// the rows whose two atoms both exist (somewhere: the ranks agree on that row by row, and on the
// two atoms' types and radii); returns how many rows name an atom that does not exist. After a
// replicate (rep), each row is a contact of each copy of its atom i with the copy of its atom j
// that touches it. Counts the kept contacts that have a region by their type pair (on the rank
// of atom i), for setup() to tell the bonds among them.
bigint PairGranPlaneHistory::keep_local_contacts(const std::vector<double> &chunk, int rows,
                                                 const int *head, const Replication &rep,
                                                 ContactsByAtom &add)
{
  const int row = head[0] + 2, ntypes1 = atom->ntypes + 1, ncopies = rep.nx * rep.ny;
  const bool tang_file = head[1], coh_file = head[2];
  const tagint offset = contacts_offset;
  // an ID beyond the largest would index past atom->map's array (map array)
  const auto local_index = [&](tagint t) {
    if (t < 1 || t > atom->map_tag_max) return -1;
    const int i = atom->map(t);
    return i < atom->nlocal ? i : -1;
  };
  const auto id_of = [&](int r, int k) {
    return static_cast<tagint>(chunk[static_cast<size_t>(r) * row + k]) + offset;
  };
  // the types (0 where the atom does not exist) of atoms i and j of each row; after a
  // replicate, the radius and the place of each one's first copy (radius, x, y)
  const size_t nvalues = 2 * static_cast<size_t>(std::max(rows, 1));
  std::vector<int> mine(nvalues, 0), types(nvalues, 0);
  std::vector<double> my_places(3 * nvalues, 0.0), places(3 * nvalues, 0.0);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < 2; ++k) {
      const int i = local_index(id_of(r, k));
      if (i < 0) continue;
      mine[2 * r + k] = atom->type[i];
      double *place = &my_places[3 * (2 * r + k)];
      place[0] = atom->radius[i];
      place[1] = atom->x[i][0];
      place[2] = atom->x[i][1];
    }
  MPI_Allreduce(mine.data(), types.data(), 2 * rows, MPI_INT, MPI_MAX, world);
  // each atom is on one rank: the sum is its value
  if (ncopies > 1)
    MPI_Allreduce(my_places.data(), places.data(), 6 * rows, MPI_DOUBLE, MPI_SUM, world);
  if (loaded_regions.empty()) loaded_regions.assign(ntypes1 * ntypes1, 0.0);
  bigint missing = 0;
  std::vector<double> out(size_history);
  for (int r = 0; r < rows; ++r) {
    // after a replicate, an ID above the largest before it is a copy's, not the file's atom
    const bool beyond = ncopies > 1 && (id_of(r, 0) > rep.maxtag || id_of(r, 1) > rep.maxtag);
    if (types[2 * r] == 0 || types[2 * r + 1] == 0 || beyond) {
      ++missing;
      continue;
    }
    const double *e = &chunk[static_cast<size_t>(r) * row];
    const pd::ContactState st = pd::unpack(tang_file, coh_file, e + 2);
    pd::ContactState swapped = st;
    pd::swap_view(swapped);
    const double radsum = places[6 * r] + places[6 * r + 3];
    for (int copy = 0; copy < ncopies; ++copy) {
      for (int side = 0; side < 2; ++side) {
        const tagint self = id_of(r, side) + copy * rep.maxtag, other = id_of(r, 1 - side);
        const int a = local_index(self);
        if (a < 0) continue;
        pd::ContactState view = side == 0 ? st : swapped;
        const tagint partner = ncopies > 1
                                   ? partner_copy(atom->x[a], radsum, view.delta, view.nx, view.ny,
                                                  other, &places[3 * (2 * r + 1 - side) + 1], rep)
                                   : other;
        if (side == 0 && !view.region.empty())
          loaded_regions[types[2 * r] * ntypes1 + types[2 * r + 1]] += 1.0;
        // the key of the IDs they have now
        if (offset != 0 || ncopies > 1) view.pair_key = pair_key(self, partner);
        pd::pack(stored.tangential, stored.cohesion, view, out.data());
        add[a].emplace_back(partner, out);
      }
    }
  }
  return missing;
}

// After a contacts file was loaded, with this run's coefficients: the bonds among the loaded
// contacts join the bookkeeping's count of live bonds, so that one the first force computation
// does not find (its pair left the neighbor list: too far apart) is counted as lost, with the
// bookkeeping's warning.
void PairGranPlaneHistory::count_loaded_bonds()
{
  if (loaded_regions.empty()) return;
  const int ntypes1 = atom->ntypes + 1;
  double mine = 0.0, all = 0.0;
  if (stored.cohesion && running.cohesion)
    for (int a = 1; a < ntypes1; ++a)
      for (int b = 1; b < ntypes1; ++b)
        if (pd::can_bond(kernel_params[a * ntypes1 + b])) mine += loaded_regions[a * ntypes1 + b];
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  bonds_last += all;
  loaded_regions.clear();
}

// Merges the loaded contacts into the partner lists (a contact already stored for the pair is
// replaced).
void PairGranPlaneHistory::merge_contacts(ContactsByAtom &add)
{
  const int nvalues = size_history;
  fix_history->init();    // its per-atom pages, as before unpack_restart
  std::vector<double> merged;
  for (auto &kv : add) {
    const int i = kv.first;
    merged.resize(1 + (static_cast<size_t>(fix_history->get_maxpartner()) + kv.second.size()) *
                          (nvalues + 1));
    fix_history->pack_exchange(i, merged.data());
    int n = static_cast<int>(merged[0]);
    for (auto &entry : kv.second) {
      int k = 0;
      while (k < n && static_cast<tagint>(ubuf(merged[1 + k * (nvalues + 1)]).i) != entry.first)
        ++k;
      double *slot = &merged[1 + k * (nvalues + 1)];
      slot[0] = ubuf(entry.first).d;
      std::copy(entry.second.begin(), entry.second.end(), slot + 1);
      if (k == n) ++n;
    }
    merged[0] = n;
    fix_history->unpack_exchange(i, merged.data());
  }
}
