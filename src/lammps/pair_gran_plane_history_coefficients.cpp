// pair_style gran/plane/history: the coefficients of the type pairs. pair_coeff (numbers or a
// material file), mixing, and their restart and data-file I/O.

#include "pair_gran_plane_history.h"

#include "material_table.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "platform.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;
namespace pd = planedem;

void PairGranPlaneHistory::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(explicit_flag, n + 1, n + 1, "pair:explicit_flag");
  params = static_cast<pd::ContactParams **>(
      memory->smalloc(sizeof(pd::ContactParams *) * (n + 1), "pair:params"));
  // one contiguous block of (n+1)^2 plain structs
  auto *block = static_cast<pd::ContactParams *>(
      memory->smalloc(sizeof(pd::ContactParams) * (n + 1) * (n + 1), "pair:params_block"));
  for (int i = 0; i <= n; ++i) params[i] = block + i * (n + 1);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      setflag[i][j] = 0;
      explicit_flag[i][j] = 0;
      params[i][j] = pd::ContactParams();
    }
  maxrad = new double[n + 1];
}

// pair_coeff I J kn ks zeta_n zeta_s mu c [tension T]: the values start at arg[first]
void PairGranPlaneHistory::parse_coeffs(int ilo, int ihi, int jlo, int jhi, int narg, char **arg,
                                        int first)
{
  pd::ContactParams p;
  const std::string why =
      pd::parse_coefficients(std::vector<std::string>(arg + first, arg + narg), p);
  if (!why.empty()) error->all(FLERR, "Pair coeff {}: {}", STYLE, why);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      params[i][j] = params[j][i] = p;
      setflag[i][j] = 1;
      explicit_flag[i][j] = explicit_flag[j][i] = 1;
      ++count;
    }
  if (count == 0) error->all(FLERR, "Pair coeff {}: no type pair in the given range", STYLE);
}

void PairGranPlaneHistory::coeff(int narg, char **arg)
{
  if (narg < 3) error->all(FLERR, "Pair coeff {}: too few arguments", STYLE);
  if (!allocated) allocate();

  if (narg >= 3 && utils::strmatch(arg[2], "\\.plane$")) {
    if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
      error->all(FLERR, "Pair coeff {} with a potential file must be pair_coeff * * file names",
                 STYLE);
    if (narg != 3 + atom->ntypes)
      error->all(FLERR, "Pair coeff {}: the file {} needs one material name per atom type ({})",
                 STYLE, arg[2], atom->ntypes);
    std::vector<std::string> names(arg + 3, arg + narg);
    read_potential_file(arg[2], names);
    return;
  }
  if (!utils::is_double(arg[2]) && strcmp(arg[2], "modulus") != 0)
    error->all(FLERR,
               "Pair coeff {}: {} is neither a coefficient nor a potential file: material files "
               "end in .plane (pair_coeff * * file.plane names), coefficients are kn ks zeta_n "
               "zeta_s mu c [tension T] or modulus E kratio zeta_n zeta_s mu c [tension T]",
               STYLE, arg[2]);
  // a data file's coefficients name the per-contact history written beside it
  for (int k = 3; k < narg; ++k) {
    if (strcmp(arg[k], "contacts") != 0) continue;
    if (k == narg - 1)
      error->all(FLERR, "Pair coeff {}: contacts needs a file name (... [tension T] contacts FILE)",
                 STYLE);
    if (k != narg - 2)
      error->all(FLERR,
                 "Pair coeff {}: contacts FILE comes last on the line (... [tension T] contacts "
                 "FILE), not before {}",
                 STYLE, arg[k + 2]);
  }
  if (narg >= 5 && strcmp(arg[narg - 2], "contacts") == 0) {
    request_contacts(arg[narg - 1]);
    narg -= 2;
  }
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  parse_coeffs(ilo, ihi, jlo, jhi, narg, arg, 2);
}

// Lines "name_a name_b kn ks zeta_n zeta_s mu c [tension T]"; '#' starts a comment. The first
// line is LAMMPS's potential file header ("# DATE: ... UNITS: si ..."): utils::open_potential
// stops with LAMMPS's error when its UNITS differ from the deck's (no conversion: every value
// of a material file would need its own factor); a file without UNITS is taken as the deck's
// units, with a warning.
void PairGranPlaneHistory::read_potential_file(const std::string &file,
                                               const std::vector<std::string> &names)
{
  // rank 0 reads and checks; everything travels as text so errors carry the line number
  std::string content;
  int ok = 1;
  std::string why;
  if (comm->me == 0) {
    FILE *fp = utils::open_potential(file, lmp, nullptr);
    if (!fp) {
      ok = 0;
      why = fmt::format("cannot open potential file {}: {}", file, utils::getsyserror());
    } else {
      char buf[4096];
      size_t n;
      while ((n = fread(buf, 1, sizeof(buf), fp)) > 0) content.append(buf, n);
      if (ferror(fp)) {
        ok = 0;
        why = fmt::format("cannot read potential file {}: {}", file, utils::getsyserror());
      }
      fclose(fp);
      if (ok &&
          utils::get_potential_units(utils::get_potential_file_path(file), "potential").empty())
        error->warning(FLERR,
                       "Pair coeff {}: potential file {} has no UNITS: in its first line: its "
                       "values are taken as {} units (the units in use)",
                       STYLE, file, update->unit_style);
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok) error->all(FLERR, "Pair coeff {}: {}", STYLE, why);
  int len = content.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  content.resize(len);
  MPI_Bcast(&content[0], len, MPI_CHAR, 0, world);

  pd::MaterialTable table;
  const std::string bad = pd::read_material_lines(content, table);
  if (!bad.empty()) error->all(FLERR, "Pair coeff {}: {} {}", STYLE, file, bad);

  // NULL: a type this style does not serve (pair_style hybrid), as LAMMPS's potential files
  const int n = atom->ntypes;
  for (int i = 1; i <= n; ++i)
    for (int j = i; j <= n; ++j) {
      if (names[i - 1] == "NULL" || names[j - 1] == "NULL") continue;
      auto hit = table.find({names[i - 1], names[j - 1]});
      if (hit != table.end()) {
        params[i][j] = params[j][i] = hit->second;
      } else {
        auto a = table.find({names[i - 1], names[i - 1]});
        auto b = table.find({names[j - 1], names[j - 1]});
        if (a == table.end() || b == table.end())
          error->all(FLERR, "Pair coeff {}: {} has no entry for materials {} {}", STYLE, file,
                     names[i - 1], names[j - 1]);
        params[i][j] = params[j][i] = mixed(
            a->second, b->second,
            fmt::format("Pair coeff {}: {} gives materials {} and {} in different forms (kn ks, "
                        "modulus E kratio) and no line for the pair: they cannot be mixed",
                        STYLE, file, names[i - 1], names[j - 1]));
      }
      setflag[i][j] = 1;
      explicit_flag[i][j] = explicit_flag[j][i] = 1;
    }
}

// Mixing for I != J without its own line (docs): stiffnesses in series (harmonic mean), damping
// ratios and friction geometric, strengths the weaker one; `why` is the error where the two are
// given in forms that cannot be mixed.
pd::ContactParams PairGranPlaneHistory::mixed(const pd::ContactParams &a,
                                              const pd::ContactParams &b,
                                              const std::string &why) const
{
  if (!pd::is_mixable(a, b)) error->all(FLERR, why);
  return pd::mix(a, b);
}

double PairGranPlaneHistory::init_one(int i, int j)
{
  if (!explicit_flag[i][j]) {
    if (!setflag[i][i] || !setflag[j][j])
      error->all(FLERR, "Pair {}: no coefficients for atom types {} {}", STYLE, i, j);
    params[i][j] = params[j][i] =
        mixed(params[i][i], params[j][j],
              fmt::format("Pair {}: atom types {} and {} give one stiffnesses (kn ks) and the "
                          "other the modulus form (modulus E kratio): they cannot be mixed; give "
                          "pair_coeff {} {} its own coefficients",
                          STYLE, i, j, i, j));
  }
  // LAMMPS's mixed_flag (write_data ... pair ii warns when it is 0) counts every cross pair
  // set explicitly, those a potential file mixes too; Pair::init() calls this pair last, after
  // its count: only the pairs that mixing would not give back count
  if (i == atom->ntypes && j == i) mixed_flag = cross_pairs_unlike_their_mixing().empty();
  params[i][j].rolling = params[j][i].rolling = rolling;
  params[i][j].slip_quadratic = params[j][i].slip_quadratic = slip_quadratic;
  params[i][j].moment_work = params[j][i].moment_work = moment_work;
  const double cut = maxrad[i] + maxrad[j] + max_stretch;
  return cut > 0.0 ? cut : 0.0;
}

/* ---------------------------------------------------------------------- restart, data */

// The last flag carries damage (bit 0), rolling off (bit 1) and the per-contact history size
// above, so that a file written with another history layout stops at read_restart instead of
// being misread (files written before this stamp carry 0 there).
void PairGranPlaneHistory::write_restart_settings(FILE *fp)
{
  // slip: 0 elastic, 1 plastic, 2 quadratic; + 4: moment work
  int flags[5] = {keywords.damping, keywords.cohesion, keywords.tangential,
                  (keywords.plastic ? (slip_quadratic ? 2 : 1) : 0) | (moment_work ? 4 : 0),
                  damage | (rolling ? 0 : 2) | (size_history << 2)};
  fwrite(flags, sizeof(int), 5, fp);
  double totals[NTOTALS];
  totals_to_array(totals);
  fwrite(totals, sizeof(double), NTOTALS, fp);
}

void PairGranPlaneHistory::read_restart_settings(FILE *fp)
{
  int flags[5] = {1, 1, 1, 1, 0};
  double totals[NTOTALS] = {};
  if (comm->me == 0) {
    utils::sfread(FLERR, flags, sizeof(int), 5, fp, nullptr, error);
    utils::sfread(FLERR, totals, sizeof(double), NTOTALS, fp, nullptr, error);
  }
  MPI_Bcast(flags, 5, MPI_INT, 0, world);
  MPI_Bcast(totals, NTOTALS, MPI_DOUBLE, 0, world);
  keywords.damping = flags[0];
  keywords.cohesion = flags[1];
  keywords.tangential = flags[2];
  keywords.plastic = (flags[3] & 3) != 0;
  slip_quadratic = (flags[3] & 3) == 2;
  moment_work = (flags[3] & 4) != 0;
  const int layout = flags[4] >> 2;
  bool found = false;
  for (int t = 0; t < 2 && !found; ++t)
    for (int c = 0; c < 2 && !found; ++c)
      if (layout == pd::state_size(t, c)) {
        stored.tangential = t;
        stored.cohesion = c;
        size_history = layout;
        history_started = found = true;
      }
  if (!found)
    error->all(FLERR,
               "Pair {}: this restart file stores {} per-contact history values, a layout this "
               "version does not have ({}, {}, {} or {}); it cannot be read (start again from "
               "the input deck or a data file)",
               STYLE, layout ? std::to_string(layout) : "38 or fewer (an earlier version)",
               pd::state_size(false, false), pd::state_size(true, false),
               pd::state_size(false, true), pd::state_size(true, true));
  damage = flags[4] & 1;
  rolling = !(flags[4] & 2);
  totals_from_array(totals);
}

// Coefficients in restart files: one double each, in the order of pd::to_array (not the
// struct's bytes, whose layout is the compiler's); `rolling` comes from the restart flags.
static constexpr int NCOEFF = pd::coefficient_count;

void PairGranPlaneHistory::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        fwrite(&explicit_flag[i][j], sizeof(int), 1, fp);
        double v[NCOEFF];
        pd::to_array(params[i][j], v);
        fwrite(v, sizeof(double), NCOEFF, fp);
      }
    }
}

void PairGranPlaneHistory::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        double v[NCOEFF];
        if (me == 0) {
          utils::sfread(FLERR, &explicit_flag[i][j], sizeof(int), 1, fp, nullptr, error);
          utils::sfread(FLERR, v, sizeof(double), NCOEFF, fp, nullptr, error);
        }
        MPI_Bcast(&explicit_flag[i][j], 1, MPI_INT, 0, world);
        MPI_Bcast(v, NCOEFF, MPI_DOUBLE, 0, world);
        params[i][j] = pd::from_array(v);
        params[i][j].rolling = rolling;
        params[i][j].slip_quadratic = slip_quadratic;
        params[i][j].moment_work = moment_work;
        params[j][i] = params[i][j];
        explicit_flag[j][i] = explicit_flag[i][j];
      }
    }
}

static void write_contacts_keyword(FILE *fp, const std::string &written);

static void write_coeff_line(FILE *fp, const pd::ContactParams &p, const std::string &contacts)
{
  if (p.modulus > 0.0)
    fmt::print(fp, " modulus {:.16g} {:.16g}", p.modulus, p.kratio);
  else
    fmt::print(fp, " {:.16g} {:.16g}", p.kn, p.ks);
  fmt::print(fp, " {:.16g} {:.16g} {:.16g} {:.16g} tension {:.16g}", p.zeta_n, p.zeta_s, p.mu,
             p.cohesion, p.tension);
  write_contacts_keyword(fp, contacts);
  fputc('\n', fp);
}

// The first coefficient line names the per-contact history that init() wrote beside the data
// file (pair_gran_plane_history_contacts.cpp); read_data gives the name back to coeff().
static void write_contacts_keyword(FILE *fp, const std::string &written)
{
  if (!written.empty()) fmt::print(fp, " contacts {}", platform::path_basename(written));
}

// The type pairs I != J whose coefficients are not those that mixing their I I and J J lines
// gives ("1 2, 1 3"), or nothing: what a data file of the I I lines alone (pair ii) would lose.
std::string PairGranPlaneHistory::cross_pairs_unlike_their_mixing() const
{
  std::string pairs;
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i + 1; j <= atom->ntypes; ++j) {
      if (!explicit_flag[i][j]) continue;
      double given[pd::coefficient_count], mixed_back[pd::coefficient_count];
      pd::to_array(params[i][j], given);
      const bool mixable = pd::is_mixable(params[i][i], params[j][j]);
      if (mixable) pd::to_array(pd::mix(params[i][i], params[j][j]), mixed_back);
      if (!mixable || !std::equal(given, given + pd::coefficient_count, mixed_back))
        pairs += fmt::format("{}{} {}", pairs.empty() ? "" : ", ", i, j);
    }
  return pairs;
}

void PairGranPlaneHistory::write_data(FILE *fp)
{
  warn_if_contacts_not_written();
  const std::string lost = cross_pairs_unlike_their_mixing();
  if (!lost.empty())
    error->warning(FLERR,
                   "Pair {}: write_data writes the coefficients of each type with itself (pair "
                   "ii): those given for type pairs {} differ from their mixing and are not in the "
                   "file; use write_data ... pair ij",
                   STYLE, lost);
  for (int i = 1; i <= atom->ntypes; ++i) {
    fmt::print(fp, "{}", i);
    write_coeff_line(fp, params[i][i], i == 1 ? contacts_written : std::string());
  }
}

void PairGranPlaneHistory::write_data_all(FILE *fp)
{
  warn_if_contacts_not_written();
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) {
      fmt::print(fp, "{} {}", i, j);
      write_coeff_line(fp, params[i][j], i == 1 && j == 1 ? contacts_written : std::string());
    }
}
