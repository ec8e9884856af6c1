// pair_style gran/plane/history: LAMMPS adaptor of the planedem plane contact law.
// The physics lives in src/core; this file maps LAMMPS atoms, neighbor lists and
// FixNeighHistory onto it. Documentation: docs/pair_gran_plane_history.md.

#include "pair_gran_plane_history.h"

#include "material_table.h"
#include "stable_timestep.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "output.h"
#include "platform.h"
#include "timer.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <map>

using namespace LAMMPS_NS;
namespace pd = planedem;

static const char *const STYLE = "gran/plane/history";

// The pair's key in its history: a hash of the two atom IDs, the same from both sides, that a
// double holds exactly (53 bits of a 64-bit mix of the IDs; 0 is left for "no key").
double PairGranPlaneHistory::pair_key(tagint a, tagint b)
{
  const uint64_t lo = static_cast<uint64_t>(std::min(a, b));
  const uint64_t hi = static_cast<uint64_t>(std::max(a, b));
  const uint64_t mixed = (lo * 0x9E3779B97F4A7C15ULL) ^ (hi * 0xBF58476D1CE4E5B9ULL + (lo << 7));
  return static_cast<double>(mixed >> 11) + 1.0;
}

// What the law takes of the pair (i, j) at approach delta this step.
pd::PairGeometry PairGranPlaneHistory::geometry_of(int i, int j, double delta, bool energy) const
{
  pd::PairGeometry g;
  g.ri = atom->radius[i];
  g.rj = atom->radius[j];
  g.delta = delta;
  g.mean_mass = 0.5 * (atom->rmass[i] + atom->rmass[j]);
  g.dt = update->dt;
  g.energy = energy;
  return g;
}

// A contact that starts now, from the pair's normal relative speed.
static pd::ContactState new_contact(double **v, int i, int j, double nx, double ny, double delta,
                                    double dt)
{
  const double vn = (v[j][0] - v[i][0]) * nx + (v[j][1] - v[i][1]) * ny;    // > 0 apart
  return pd::first_touch(nx, ny, delta, vn, dt);
}

PairGranPlaneHistory::PairGranPlaneHistory(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 1;
  no_virial_fdotr_compute = 1;    // torques: tally the virial pair by pair
  finitecutflag = 1;
  beyond_contact = 1;    // bonds hold beyond r_i + r_j: keep history of every listed pair
  nondefault_history_transfer = 1;    // j's view: swap thetas, mirror x (swap_view)
  restartinfo = 1;
  writedata = 1;
  comm_reverse = pd::disc_rows_size + 1;    // timestep rows, contact count

  single_extra = 5;    // Fn, Fs, M, width, tension fraction
  svector = new double[single_extra];
  nextra = RESOLVED + 1;    // compute pair entries 1 to 13
  pvector = new double[nextra];
  for (int k = 0; k < nextra; ++k) pvector[k] = 0.0;

  // The history fix ID is numbered within this LAMMPS instance (not process-wide like
  // instance_me), so that a restart file read by another instance finds its history.
  int k = 0;
  while (modify->get_fix_by_id("NEIGH_HISTORY_PLANE" + std::to_string(k)) ||
         modify->get_fix_by_id("NEIGH_HISTORY_PLANE_DUMMY" + std::to_string(k)))
    ++k;
  history_id = "NEIGH_HISTORY_PLANE" + std::to_string(k);
  // placeholder, replaced by FixNeighHistory in init_style(), keeps the fix order of the deck
  fix_dummy = dynamic_cast<FixDummy *>(
      modify->add_fix("NEIGH_HISTORY_PLANE_DUMMY" + std::to_string(k) + " all DUMMY"));
}

PairGranPlaneHistory::~PairGranPlaneHistory()
{
  if (copymode) return;
  delete[] svector;
  delete[] pvector;
  pvector = nullptr;
  if (!fix_history)
    modify->delete_fix(dummy_id());
  else
    modify->delete_fix(history_id);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(explicit_flag);
    memory->sfree(params);
    delete[] maxrad;
  }
  memory->destroy(stab_rows);
  memory->destroy(contact_count);
}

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

/* ---------------------------------------------------------------------- settings */

void PairGranPlaneHistory::settings(int narg, char **arg)
{
  damping = cohesion = tangential = plastic = rolling = true;
  damage = false;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "Pair style {}: keyword {} needs a value", STYLE, key);
    if (key == "damping")
      damping = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "cohesion")
      cohesion = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "tangential")
      tangential = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "damage")
      damage = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "rolling")
      rolling = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "slip") {
      const std::string v = arg[iarg + 1];
      if (v == "plastic")
        plastic = true;
      else if (v == "elastic")
        plastic = false;
      else
        error->all(FLERR, "Pair style {}: slip must be plastic or elastic, not {}", STYLE, v);
    } else
      error->all(FLERR, "Pair style {}: unknown keyword {}", STYLE, key);
  }
  // fix property/atom may precede the box: damage yes before read_data lets read_data read the
  // PLANEDEM_DAMAGE section of a data file written with it (read_data ... fix PLANEDEM_DAMAGE
  // NULL PLANEDEM_DAMAGE)
  if (damage) ensure_damage_properties();
}

// Per-atom damage lives in custom properties (fix property/atom), so that dumps can name them
// (d_damage), and they migrate with the atoms and go into restart files.
void PairGranPlaneHistory::ensure_damage_properties()
{
  int flag, cols;
  if (atom->find_custom("damage", flag, cols) < 0)
    modify->add_fix("PLANEDEM_DAMAGE all property/atom d_damage d_bonds_max ghost no");
}

/* ---------------------------------------------------------------------- coefficients */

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

  const int n = atom->ntypes;
  for (int i = 1; i <= n; ++i)
    for (int j = i; j <= n; ++j) {
      auto hit = table.find({names[i - 1], names[j - 1]});
      if (hit != table.end()) {
        params[i][j] = params[j][i] = hit->second;
      } else {
        auto a = table.find({names[i - 1], names[i - 1]});
        auto b = table.find({names[j - 1], names[j - 1]});
        if (a == table.end() || b == table.end())
          error->all(FLERR, "Pair coeff {}: {} has no entry for materials {} {}", STYLE, file,
                     names[i - 1], names[j - 1]);
        if (!pd::is_mixable(a->second, b->second))
          error->all(FLERR,
                     "Pair coeff {}: {} gives materials {} and {} in different forms (kn ks, "
                     "modulus E kratio) and no line for the pair: they cannot be mixed",
                     STYLE, file, names[i - 1], names[j - 1]);
        params[i][j] = params[j][i] = pd::mix(a->second, b->second);
      }
      setflag[i][j] = 1;
      explicit_flag[i][j] = explicit_flag[j][i] = 1;
    }
}

// Mixing for I != J without its own pair_coeff (docs): stiffnesses in series (harmonic mean),
// damping ratios and friction geometric, strengths the weaker one.

/* ---------------------------------------------------------------------- init */

void PairGranPlaneHistory::init_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Pair style {} requires a 2d simulation (dimension 2)", STYLE);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Pair style {} requires atom attributes radius, rmass, omega and torque "
               "(atom_style sphere)",
               STYLE);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style {} requires ghost atoms store velocity: use comm_modify vel yes",
               STYLE);
  if (atom->tag_enable == 0) error->all(FLERR, "Pair style {} requires atom IDs", STYLE);
  // rerun evaluates each frame as a setup, so the per-contact history (bonds, slip, turns)
  // would never advance: every frame would be a collection of fresh contacts
  if (input->command && std::string(input->command) == "rerun")
    error->all(FLERR,
               "Pair style {} cannot be used with rerun: its contacts carry history (bonds, "
               "slip, turns) that dump frames do not hold; rerun with another pair style, or "
               "continue the run from a restart file",
               STYLE);

  // special_bonds: a pair excluded by a weight of 0 (a deck that bonds atoms with a bond style)
  // has no plane contact; a contact cannot be weakened by a fraction
  for (int k = 1; k <= 3; ++k)
    if (force->special_lj[k] != 0.0 && force->special_lj[k] != 1.0)
      error->all(FLERR,
                 "Pair style {} takes special_bonds lj weights of 0 (no contact between the "
                 "pair) or 1 (a full contact), not {} for 1-{} pairs",
                 STYLE, force->special_lj[k], k + 1);

  neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);

  if (!history_started) {
    // Until the first force computation stores contacts, the history layout follows the
    // coefficients: it stores what they use (docs; later runs whose coefficients need more
    // stop in setup()). An init before that (reset_atoms, a run with other coefficients that
    // never computed forces) may have created the fix with another layout: it holds nothing
    // yet and is created again in its place.
    bool damping_used, cohesion_used, tangential_used;
    features_in_use(damping_used, cohesion_used, tangential_used);
    hist_tangential = tangential && tangential_used;
    hist_cohesion = cohesion && cohesion_used;
    const int size = pd::state_size(hist_tangential, hist_cohesion);
    if (fix_history && size != size_history) {
      fix_history = dynamic_cast<FixNeighHistory *>(
          modify->add_fix(fmt::format("{} all NEIGH_HISTORY {}", history_id, size)));
      fix_history->pair = this;
    }
    size_history = size;
  }
  if (fix_history == nullptr) {
    auto cmd = fmt::format("{} all NEIGH_HISTORY {}", history_id, size_history);
    fix_history = dynamic_cast<FixNeighHistory *>(modify->replace_fix(dummy_id(), cmd, 1));
    fix_history->pair = this;
    fix_dummy = nullptr;
  }

  // largest radius per type: the neighbour cutoff
  const int n = atom->ntypes;
  std::vector<double> local(n + 1, 0.0);
  for (int i = 0; i < atom->nlocal; ++i)
    local[atom->type[i]] = std::max(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(local.data(), maxrad, n + 1, MPI_DOUBLE, MPI_MAX, world);

  // a bond in tension is at most T / kn beyond touching (no rotation): the neighbour list
  // (radius sum + skin) must still hold the pair, else its history would be lost
  max_stretch = 0.0;
  if (cohesion)
    for (int i = 1; i <= n; ++i)
      for (int j = i; j <= n; ++j)
        if (setflag[i][j] || (setflag[i][i] && setflag[j][j]))
          // the modulus form: the softest contact is that of the largest discs
          max_stretch =
              std::max(max_stretch, pd::pull_off_stretch(params[i][j], maxrad[i], maxrad[j]));
  if (max_stretch >= neighbor->skin)
    error->all(FLERR,
               "Pair style {}: the pull-off stretch of a bond ({:.8g}) reaches the neighbor skin "
               "({:.8g}); bonds would be lost: use a skin above {:.8g} (neighbor command)",
               STYLE, max_stretch, neighbor->skin, 1.5 * max_stretch);
  warned_dt = warned_wide = false;

  index_damage = index_bonds_max = -1;
  if (damage) {
    ensure_damage_properties();    // e.g. after read_restart
    int flag, cols;
    index_damage = atom->find_custom("damage", flag, cols);
    const bool ok1 = index_damage >= 0 && flag == 1 && cols == 0;
    index_bonds_max = atom->find_custom("bonds_max", flag, cols);
    const bool ok2 = index_bonds_max >= 0 && flag == 1 && cols == 0;
    if (!ok1 || !ok2)
      error->all(FLERR, "Pair style {} damage yes needs per-atom doubles d_damage and d_bonds_max",
                 STYLE);
  }
  if (!contacts_to_load.empty()) load_contacts();
  write_contacts_for_data_file();
}

double PairGranPlaneHistory::init_one(int i, int j)
{
  if (!explicit_flag[i][j]) {
    if (!setflag[i][i] || !setflag[j][j])
      error->all(FLERR, "Pair {}: no coefficients for atom types {} {}", STYLE, i, j);
    if (!pd::is_mixable(params[i][i], params[j][j]))
      error->all(FLERR,
                 "Pair {}: atom types {} and {} give one stiffnesses (kn ks) and the other the "
                 "modulus form (modulus E kratio): they cannot be mixed; give pair_coeff {} {} "
                 "its own coefficients",
                 STYLE, i, j, i, j);
    params[i][j] = params[j][i] = pd::mix(params[i][i], params[j][j]);
  }
  params[i][j].rolling = params[j][i].rolling = rolling;
  const double cut = maxrad[i] + maxrad[j] + max_stretch;
  return cut > 0.0 ? cut : 0.0;
}

double PairGranPlaneHistory::atom2cut(int i)
{
  return 2.0 * atom->radius[i] + max_stretch;
}

double PairGranPlaneHistory::radii2cut(double r1, double r2)
{
  return r1 + r2 + max_stretch;
}

// The kernel that runs leaves out what no type pair uses: dashpots where every zeta is 0,
// cohesion where every c and T is 0, the tangential part where every ks is 0. The results are
// the same as with the feature compiled in (its terms vanish); only the cost differs.
// Which features some type pair uses: a nonzero zeta (damping), c or T (cohesion), ks
// (tangential). Pairs without explicit coefficients mix those of their types, and mixing keeps
// zeros zero, so the types' own coefficients decide for them.
void PairGranPlaneHistory::features_in_use(bool &damping_used, bool &cohesion_used,
                                           bool &tangential_used) const
{
  damping_used = cohesion_used = tangential_used = false;
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) {
      if (!(i == j ? setflag[i][i] : explicit_flag[i][j])) continue;
      const pd::ContactParams &p = params[i][j];
      damping_used = damping_used || p.zeta_n > 0.0 || p.zeta_s > 0.0;
      cohesion_used = cohesion_used || p.cohesion > 0.0 || p.tension > 0.0;
      tangential_used = tangential_used || p.ks > 0.0 || (p.modulus > 0.0 && p.kratio > 0.0);
    }
}

// The kernel that runs leaves out what no type pair uses: dashpots where every zeta is 0,
// cohesion where every c and T is 0, the tangential part where every ks is 0. The results are
// the same as with the feature compiled in (its terms vanish); only the cost differs. Cohesion
// and the tangential part follow the history layout, which the first run fixed.
void PairGranPlaneHistory::setup()
{
  bool damping_used, cohesion_used, tangential_used;
  features_in_use(damping_used, cohesion_used, tangential_used);
  auto missing = [&](bool used, bool keyword, bool stored, const char *what, const char *coeff) {
    if (used && keyword && !stored)
      error->all(FLERR,
                 "Pair {}: the coefficients now use {} ({} > 0), which the per-contact history "
                 "does not store: the first run's coefficients did not use it. Give the first "
                 "run a nonzero {} (or run with {} no)",
                 STYLE, what, coeff, coeff, what);
  };
  missing(cohesion_used, cohesion, hist_cohesion, "cohesion", "c or T");
  missing(tangential_used, tangential, hist_tangential, "tangential", "ks");
  const bool run_d = damping && damping_used;
  const bool run_c = cohesion && cohesion_used, run_t = tangential && tangential_used;
  const bool changed =
      run_damping != run_d || run_cohesion != run_c || run_tangential != run_t || !kernel_logged;
  run_damping = run_d;
  run_cohesion = run_c;
  run_tangential = run_t;
  // The kernel reads and writes the history in its own layout, so it compiles in what the
  // layout stores; a feature switched off by its keyword (pair_style given again between runs)
  // then runs with its coefficients at zero, which is the same law.
  const int n = atom->ntypes;
  kernel_params.assign((n + 1) * (n + 1), pd::ContactParams());
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      pd::ContactParams q = params[i][j];
      if (!run_tangential) q.ks = q.kratio = 0.0;
      if (!run_cohesion) q.cohesion = q.tension = 0.0;
      if (!run_damping) q.zeta_n = q.zeta_s = 0.0;
      kernel_params[i * (n + 1) + j] = q;
    }
  type_bonds_all.assign(n + 1, 1);
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j)
      if (!(kernel_params[i * (n + 1) + j].tension > 0.0)) type_bonds_all[i] = 0;
  if (changed && comm->me == 0) {
    auto state = [](bool on, bool keyword) { return on ? "yes" : (keyword ? "unused" : "no"); };
    utils::logmesg(lmp,
                   "Pair {} kernel: damping {}, cohesion {}, tangential {}, slip {} (\"unused\": "
                   "switched on, but no coefficient uses it); {} history values per contact\n",
                   STYLE, state(run_damping, damping), state(run_cohesion, cohesion),
                   state(run_tangential, tangential), plastic ? "plastic" : "elastic",
                   size_history);
  }
  kernel_logged = true;
}

/* ---------------------------------------------------------------------- compute */

template <bool D> void PairGranPlaneHistory::dispatch_cohesion(int eflag, int vflag)
{
  if (hist_cohesion)
    dispatch_tangential<D, true>(eflag, vflag);
  else
    dispatch_tangential<D, false>(eflag, vflag);
}

template <bool D, bool C> void PairGranPlaneHistory::dispatch_tangential(int eflag, int vflag)
{
  if (hist_tangential)
    dispatch_slip<D, C, true>(eflag, vflag);
  else
    dispatch_slip<D, C, false>(eflag, vflag);
}

template <bool D, bool C, bool T> void PairGranPlaneHistory::dispatch_slip(int eflag, int vflag)
{
  if (plastic)
    eval<pd::Features<D, C, T, true>>(eflag, vflag);
  else
    eval<pd::Features<D, C, T, false>>(eflag, vflag);
}

void PairGranPlaneHistory::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  history_started = true;
  if (run_damping)
    dispatch_cohesion<true>(eflag, vflag);
  else
    dispatch_cohesion<false>(eflag, vflag);
}

template <class F> void PairGranPlaneHistory::eval(int eflag, int /*vflag*/)
{
  double **x = atom->x;
  double **f = atom->f;
  double **torque = atom->torque;
  double **omega = atom->omega;
  double **v = atom->v;
  double *radius = atom->radius;
  int *type = atom->type;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const double dt = update->dt;
  const bool advancing = !update->setupflag;    // setup re-evaluates, never advances history
  const int dnum = size_history;
  const pd::ContactParams *kparams = kernel_params.data();
  const int ntp1 = atom->ntypes + 1;

  if (atom->nmax > nmax_stab) {
    nmax_stab = atom->nmax;
    memory->destroy(stab_rows);
    memory->destroy(contact_count);
    memory->create(stab_rows, nmax_stab * pd::disc_rows_size, "pair:stab_rows");
    memory->create(contact_count, nmax_stab, "pair:contact_count");
  }
  // The statistics and the stable timestep estimate are reduced over ranks only on steps that
  // report them (reporting_step()); in between the cumulative totals accumulate locally.
  const bool report = reporting_step(eflag);
  if (report) stab_step = update->ntimestep;
  const int nclear = force->newton_pair ? nall : nlocal;
  if (report) std::fill(stab_rows, stab_rows + nclear * pd::disc_rows_size, 0.0);
  if (report || damage) std::fill(contact_count, contact_count + nclear, 0.0);

  double stat[NSTAT] = {};
  if (F::cohesion && advancing && neighbor->ago == 0) settle_dropped_bonds<F>(stat);
  natoms_last = atom->natoms;
  int **firsttouch = fix_history->firstflag;
  double **firsthist = fix_history->firstvalue;
  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  // one state and one set of coefficients serve every contact: nothing is constructed per pair
  pd::ContactState state;
  pd::ContactParams pradii;

  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], radi = radius[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = firsttouch[i];
    double *allhist = firsthist[i];

    for (int jj = 0; jj < jnum; ++jj) {
      // a pair that special_bonds weights 0 has no contact (the weights are 0 or 1)
      if (sbmask(jlist[jj]) && force->special_lj[sbmask(jlist[jj])] == 0.0) {
        touch[jj] = 0;
        continue;
      }
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - xi, dy = x[j][1] - yi;    // from i to j
      const double rsq = dx * dx + dy * dy;
      const double radsum = radi + radius[j];
      if (!touch[jj] && rsq >= radsum * radsum) continue;

      double *hist = &allhist[dnum * jj];
      const double r = std::sqrt(rsq);
      if (!(radi > 0.0) || !(radius[j] > 0.0))
        error->one(FLERR,
                   "Pair {}: atom {} has radius {}: plane contacts need discs of positive "
                   "radius (set ... diameter)",
                   STYLE, radi > 0.0 ? tag[j] : tag[i], radi > 0.0 ? radius[j] : radi);
      if (!(r > 0.0))
        error->one(FLERR,
                   "Pair {}: atoms {} and {} have coincident centres: the contact has no "
                   "direction (two atoms created at the same place?)",
                   STYLE, tag[i], tag[j]);
      const double nx = dx / r, ny = dy / r;
      const double key = pair_key(tag[i], tag[j]);
      if (!touch[jj]) {
        state = new_contact(v, i, j, nx, ny, radsum - r, dt);
        state.pair_key = key;
      } else {
        pd::unpack_into<F::tangential, F::cohesion>(hist, state);
        // FixNeighHistory finds a pair's history by the atom IDs: renumbering atoms
        // (delete_atoms compress yes, reset_atoms id) hands it to whichever pair has the IDs now
        if (state.pair_key != key)
          error->one(FLERR,
                     "Pair {}: atoms {} and {} hold the contact history of another pair: atoms "
                     "were renumbered while contacts carried history (delete_atoms with compress "
                     "yes, reset_atoms id); use delete_atoms ... compress no, or renumber before "
                     "contacts form",
                     STYLE, tag[i], tag[j]);
        // the history is the last step's: its approach can differ from the pair's only by one
        // step's motion, far less than the skin (renumbering is caught by the key above)
        if (std::fabs(state.delta - (radsum - r)) > neighbor->skin)
          error->one(FLERR,
                     "Pair {}: the contact history of atoms {} and {} does not fit them (approach "
                     "{:.6g} stored, {:.6g} now): atoms were moved by hand while in contact "
                     "(displace_atoms, set ... x: move them with fix move or velocities), or "
                     "moved more than the skin in one step (a diverging run, or speeds too high "
                     "for the timestep)",
                     STYLE, tag[i], tag[j], state.delta, radsum - r);
        if (advancing) {
          pd::advance<F>(kparams[itype * ntp1 + type[j]], radi, radius[j], state, omega[i][2] * dt,
                         omega[j][2] * dt, nx, ny);
        } else {
          // Between runs the approach can only change by hand (displace_atoms, set ... x,
          // change_box ... remap): a move in no time, which the dashpots must not read as a rate
          // (it tore bonds apart). The stored approaches follow it; the springs see it.
          const double jump = (radsum - r) - state.delta;
          if (std::fabs(jump) > 1e-10 * radsum) {
            state.delta += jump;
            state.delta_prev += jump;
            pd::pack<F::tangential, F::cohesion>(state, hist);
          }
        }
      }
      const int jtype = type[j];
      const bool was_bond = touch[jj] && !state.region.empty();
      const pd::PairGeometry g = geometry_of(i, j, radsum - r, eflag != 0);
      // the modulus form takes kn and ks from this pair's radii
      const pd::ContactParams &ptype = kparams[itype * ntp1 + jtype];
      if (ptype.modulus > 0.0) pradii = pd::at_radii(ptype, radi, radius[j]);
      const pd::ContactParams &p = ptype.modulus > 0.0 ? pradii : ptype;
      const pd::ContactResult res = pd::evaluate<F>(p, g, state);

      if (!std::isfinite(res.Fn) || !std::isfinite(res.Fs) || !std::isfinite(res.M))
        error->one(FLERR,
                   "Pair {}: the contact force between atoms {} and {} is not finite (overlap "
                   "{:.6g}, radii {:.6g} {:.6g}): check the coefficients and the timestep",
                   STYLE, tag[i], tag[j], g.delta, radi, radius[j]);
      if (res.flags & (pd::too_deep | pd::beyond_validity))
        error->one(FLERR,
                   "Pair {}: atoms {} and {} overlap by {:.6g}, more than the smaller radius "
                   "{:.6g}: far outside the plane contact model, and a fast impact would pass "
                   "the discs through each other. Reduce the timestep or the impact speed, or "
                   "raise kn (compute pair entry 11 counts contacts clipped at the smaller "
                   "radius before this)",
                   STYLE, tag[i], tag[j], g.delta, std::min(radi, radius[j]));
      if ((res.flags & pd::too_wide) && !warned_wide) {
        warned_wide = true;
        error->warning(FLERR,
                       "Pair {}: contact region of atoms {} and {} reached the smaller radius "
                       "and was clipped there (parabolic gap no longer valid; compute pair "
                       "entry 11 counts such contacts and steps)",
                       STYLE, tag[i], tag[j]);
      }
      if (res.alive && r - radsum > neighbor->skin)
        error->one(FLERR,
                   "Pair {}: bonded atoms {} and {} are {:.10g} apart beyond touching, more than "
                   "the neighbor skin {:.10g}; the bond would be lost: increase the skin",
                   STYLE, tag[i], tag[j], r - radsum, neighbor->skin);

      // a pair seen from both sides (newton off, ghost j) counts half on each side
      const bool owns_j = force->newton_pair || j < nlocal;
      const double w = owns_j ? 1.0 : 0.5;
      // bonds (pairs that can hold tension and have a region), for the bookkeeping of
      // reduce_statistics: live = live before + formed - broken
      // (a setup keeps the stored state of an existing contact: it is a bond as stored, and one
      // that forms only in the setup's evaluation, after a change of timestep or coefficients,
      // forms at the first step)
      const bool is_bond =
          F::cohesion && p.tension > 0.0 && (advancing || !touch[jj] ? res.width > 0.0 : was_bond);
      if (is_bond) stat[BONDS] += w;
      if (is_bond && !was_bond && (advancing || !touch[jj])) stat[FORMED] += w;
      if (!advancing) {
        // setup: a pair that touches now starts its contact here (nothing is advanced; the
        // first step accumulates from this state, and run 0 again re-evaluates it)
        if (!touch[jj] && res.alive) {
          pd::pack<F::tangential, F::cohesion>(state, hist);
          touch[jj] = 1;
        }
      } else {
        if (res.alive) {
          pd::pack<F::tangential, F::cohesion>(state, hist);
          touch[jj] = 1;
        } else {
          touch[jj] = 0;
          for (int k = 0; k < dnum; ++k) hist[k] = 0.0;
        }
        if (res.broken) stat[BROKEN] += w;
        if (res.flags & pd::region_overflow) stat[OVERFLOW] += w;
        if (res.flags & pd::too_wide) stat[CLIPPED] += w;
        stat[DISS_DAMPING] += w * res.dissipated_damping;
        stat[DISS_SLIP] += w * res.dissipated_slip;
        stat[RELEASED] += w * res.released;
        stat[WORK] += w * res.work;
      }
      if (!res.alive) continue;
      if (res.width > 0.0) {
        stat[CONTACTS] += w;
        if (damage) {
          contact_count[i] += 1.0;
          if (owns_j) contact_count[j] += 1.0;
        }
      }
      if (res.tension_width > 0.0) stat[TENSION] += w;

      // force on i: -Fn n + Fs t, t = (-ny, nx)
      const double fx = -res.Fn * nx - res.Fs * ny;
      const double fy = -res.Fn * ny + res.Fs * nx;
      f[i][0] += fx;
      f[i][1] += fy;
      torque[i][2] += res.Ti;
      if (owns_j) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        torque[j][2] += res.Tj;
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, force->newton_pair, eflag ? res.energy : 0.0, 0.0, fx, fy, 0.0,
                     -dx, -dy, 0.0);

      if (!report) continue;
      add_timestep_rows(i, j, nx, ny, g.delta, g.mean_mass, p, res, owns_j);
    }
  }
  if (force->newton_pair && (report || damage)) {
    reverse_rows = report;    // the timestep rows travel only on steps that use them
    comm->reverse_comm(this);
  }
  if (damage) update_damage();
  for (int k = 0; k < NSTAT; ++k) pending[k] = is_cumulative(k) ? pending[k] + stat[k] : stat[k];
  if (report) reduce_statistics();
  if (!advancing) {    // a run begins: its ledger starts here
    ke_run_start = kinetic_energy();
    work_run_start = work_total;
    fewest_steps = HUGE_VAL;
    dt_ratio_max = 0.0;
    pvector[BALANCE] = 0.0;
    fix_energy_recorded = false;
  } else if (!fix_energy_recorded) {
    // the fixes computed their energies after the setup's forces: those of the run's start
    fix_energy_run_start = fix_energy();
    fix_energy_recorded = true;
  }
}

// The energy the fixes report (fix_modify energy yes: gravity, walls, ...) and the energy they
// exchanged with the system (thermostats, their ecouple), summed over all ranks by the fixes.
double PairGranPlaneHistory::fix_energy() const
{
  return modify->energy_global() + modify->energy_couple();
}

// A rebuild keeps the pairs closer than their radius sum plus the skin, so a bond pulled further
// apart within the last step left the list with its history. Each such bond is evaluated here as
// the list would have: torn off, it counts as broken; still holding (bent open like a hinge, with
// one side in compression), it would be lost, and the run stops. FixNeighHistory keeps every
// contact on both its atoms until the next rebuild, so each side counts half.
template <class F> void PairGranPlaneHistory::settle_dropped_bonds(double *stat)
{
  double **x = atom->x, **omega = atom->omega;
  double *radius = atom->radius;
  int *type = atom->type;
  tagint *tag = atom->tag;
  const double skin = neighbor->skin, dt = update->dt;
  const int dnum = size_history, ntp1 = atom->ntypes + 1;
  // A partner that is not even a ghost moved out of reach within the step (and broke, as no
  // rotation holds a bond open that far), unless atoms were deleted: then the bookkeeping
  // counts its bond as lost. Its type is unknown here: the bond broke if every type pair of
  // this atom's type has a tensile strength; if some have none, it may not have been a bond.
  const bool none_deleted = atom->natoms == natoms_last;
  partner_buf.resize(1 + static_cast<size_t>(fix_history->get_maxpartner()) * (dnum + 1));
  for (int i = 0; i < atom->nlocal; ++i) {
    fix_history->pack_exchange(i, partner_buf.data());
    const int npartner = static_cast<int>(partner_buf[0]);
    for (int k = 0; k < npartner; ++k) {
      const double *entry = &partner_buf[1 + k * (dnum + 1)];
      int j = atom->map(static_cast<tagint>(ubuf(entry[0]).i));
      if (j < 0) {
        if (none_deleted && type_bonds_all[type[i]] &&
            !pd::unpack<F::tangential, F::cohesion>(entry + 1).region.empty())
          stat[BROKEN] += 0.5;
        continue;
      }
      j = domain->closest_image(i, j);
      // the list's own test (npair_bin.cpp), in its arithmetic
      const double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1], delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = radius[i] + radius[j], cut = radsum + skin;
      if (rsq < cut * cut) continue;    // still listed: compute() evaluates it
      pd::ContactState state = pd::unpack<F::tangential, F::cohesion>(entry + 1);
      if (state.region.empty()) continue;
      const double r = std::sqrt(rsq), nx = -delx / r, ny = -dely / r;
      const pd::ContactParams &ptype = kernel_params[type[i] * ntp1 + type[j]];
      pd::advance<F>(ptype, radius[i], radius[j], state, omega[i][2] * dt, omega[j][2] * dt, nx,
                     ny);
      const pd::PairGeometry g = geometry_of(i, j, radsum - r, true);
      const pd::ContactParams p = pd::at_radii(ptype, radius[i], radius[j]);
      const pd::ContactResult res = pd::evaluate<F>(p, g, state);
      if (res.alive)
        error->one(FLERR,
                   "Pair {}: bonded atoms {} and {} are {:.10g} apart beyond touching (the "
                   "neighbor skin is {:.10g}) and their bond still holds (bent open like a "
                   "hinge): the neighbor list just dropped the pair and the bond would be lost; "
                   "use a skin above {:.3g} (neighbor command)",
                   STYLE, tag[i], tag[j], r - radsum, skin, 2.0 * (r - radsum));
      stat[BROKEN] += 0.5 * res.broken;
      stat[DISS_DAMPING] += 0.5 * res.dissipated_damping;
      stat[DISS_SLIP] += 0.5 * res.dissipated_slip;
      stat[RELEASED] += 0.5 * res.released;
      stat[WORK] += 0.5 * res.work;
    }
  }
}

// The stable timestep: contact (i, j)'s rows of the assembly's matrices (stable_timestep.h),
// stiffened to the overlap its relative speed carries it to. Only reporting steps call it; out of
// line, so that the per-step loop stays as compact as without it.
[[gnu::noinline]] void PairGranPlaneHistory::add_timestep_rows(int i, int j, double nx, double ny,
                                                               double delta, double mean_mass,
                                                               const pd::ContactParams &p,
                                                               const pd::ContactResult &res,
                                                               bool owns_j)
{
  const double *rmass = atom->rmass, *radius = atom->radius;
  double **v = atom->v;
  pd::ContactModes modes;
  modes.nx = nx;
  modes.ny = ny;
  modes.mi = rmass[i];
  modes.mj = rmass[j];
  modes.Ii = 0.5 * rmass[i] * radius[i] * radius[i];
  modes.Ij = 0.5 * rmass[j] * radius[j] * radius[j];
  modes.arm = pd::lever_arms(radius[i], radius[j], delta);
  modes.Kn = res.stiff_n;
  modes.Ks = res.stiff_s;
  modes.Kr = res.stiff_r;
  // the law's dashpots over the region: eta b for the normal and tangential channels, eta_n
  // int x^2 for the rolling one (b* the width they are taken from)
  if (res.damping_width > 0.0) {
    const double b = res.damping_width;
    const double eta_n = pd::dashpot_per_length(p.zeta_n, p.kn, b, mean_mass);
    modes.Cn = eta_n * res.width;
    modes.Cr = p.kn > 0.0 ? eta_n * res.stiff_r / p.kn : 0.0;
    if (res.stiff_s > 0.0)
      modes.Cs = pd::dashpot_per_length(p.zeta_s, p.ks, b, mean_mass) * res.width;
  }
  const double vn = (v[j][0] - v[i][0]) * nx + (v[j][1] - v[i][1]) * ny;
  pd::stiffen_to_reach(modes, p.kn, (radius[i] + radius[j]) / (radius[i] * radius[j]), delta, vn,
                       std::min(radius[i], radius[j]));
  pd::add_contact(modes, &stab_rows[i * pd::disc_rows_size],
                  owns_j ? &stab_rows[j * pd::disc_rows_size] : nullptr);
}

// Steps on which the statistics are reduced: those on which LAMMPS tallies energy (thermo
// output, and every step a compute pair is invoked on: compute pair requires energy to be
// tallied on its step), setup, the last step of a run and restart steps (restart files carry
// the totals). finish() reduces what accumulated since at the end of every run.
bool PairGranPlaneHistory::reporting_step(int eflag) const
{
  const bigint now = update->ntimestep;
  return eflag || update->setupflag || now == update->laststep ||
         (output->restart_flag && now == output->next_restart);
}

// At the end of every run: the run's energy balance, the worst resolution of its contacts and
// the pair style's share of the loop time, in one line next to LAMMPS's timing.
void PairGranPlaneHistory::finish()
{
  reduce_statistics();
  const double ke = kinetic_energy();
  const double fixes = fix_energy_recorded ? fix_energy() - fix_energy_run_start : 0.0;
  const double change = ke - ke_run_start + (work_total - work_run_start) + fixes;
  const double scale = std::max(std::max(ke, ke_run_start),
                                std::max(std::fabs(work_total - work_run_start), std::fabs(fixes)));
  if (comm->me == 0) {
    pvector[BALANCE] = change;
    const double loop = timer->get_wall(Timer::TOTAL), pair = timer->get_wall(Timer::PAIR);
    std::string resolution = "no contacts";
    if (std::isfinite(fewest_steps))
      resolution = fmt::format("{:.3g} steps per contact period at the fewest (dt {:.3g} times "
                               "the stable estimate at most)",
                               fewest_steps, dt_ratio_max);
    utils::logmesg(lmp,
                   "Pair {}: energy balance of the run: kinetic energy {:+.6g}, work on the "
                   "contacts {:+.6g} and energy of the fixes {:+.6g} (those with fix_modify "
                   "energy yes, thermostats' ecouple), together {:+.4g} ({:.3g} of the energy; "
                   "the work of fixes that report no energy (fix viscous, move, setforce, "
                   "wall/gran), of other forces and the integration error, compute pair entry "
                   "12); {} (entry 13); pair {:.1f}% of the loop time\n",
                   STYLE, ke - ke_run_start, work_total - work_run_start, fixes, change,
                   scale > 0.0 ? std::fabs(change) / scale : 0.0, resolution,
                   loop > 0.0 ? 100.0 * pair / loop : 0.0);
  }
}

// Kinetic energy of all atoms, translation and rotation, with a disc's moment of inertia
// m r^2 / 2 (the dimension is 2).
double PairGranPlaneHistory::kinetic_energy() const
{
  double local = 0.0;
  double **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; ++i) {
    const double m = atom->rmass[i], r = atom->radius[i];
    local += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1]) +
             0.25 * m * r * r * omega[i][2] * omega[i][2];
  }
  double all = 0.0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// entries summed over steps (the others describe the current step)
bool PairGranPlaneHistory::is_cumulative(int k)
{
  return k == BROKEN || k == DISS_DAMPING || k == DISS_SLIP || k == RELEASED || k == OVERFLOW ||
         k == WORK || k == FORMED || k == CLIPPED;
}

// damage = 1 - (contacts now) / (most contacts the atom ever had): 0 intact, 1 detached
void PairGranPlaneHistory::update_damage()
{
  double *dmg = atom->dvector[index_damage];
  double *most = atom->dvector[index_bonds_max];
  for (int i = 0; i < atom->nlocal; ++i) {
    most[i] = std::max(most[i], contact_count[i]);
    dmg[i] = most[i] > 0.0 ? 1.0 - contact_count[i] / most[i] : 0.0;
  }
}

// Global statistics: one sum and one min reduction per step. Every rank keeps the global
// cumulative totals (so restart files carry them); compute pair sums pvector over ranks, so
// only rank 0 reports them.
void PairGranPlaneHistory::reduce_statistics()
{
  // the sums since the last reduction; the timestep estimate only where compute() filled the
  // per-atom bounds on this step (finish() reduces the sums alone)
  double global[NSTAT];
  MPI_Allreduce(pending, global, NSTAT, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < NSTAT; ++k)
    if (is_cumulative(k)) pending[k] = 0.0;
  if (stab_step == update->ntimestep) {
    // the estimate, and the shortest undamped contact period
    double local_min[2] = {HUGE_VAL, HUGE_VAL}, global_min[2];
    for (int i = 0; i < atom->nlocal; ++i) {
      const double *rows = &stab_rows[i * pd::disc_rows_size];
      const double lambda = pd::stiffness_bound(rows), gamma = pd::damping_bound(rows);
      if (lambda > 0.0 || gamma > 0.0) {
        local_min[0] = std::min(local_min[0], pd::stable_timestep(lambda, gamma));
        local_min[1] = std::min(local_min[1], pd::shortest_period(lambda));
      }
    }
    MPI_Allreduce(local_min, global_min, 2, MPI_DOUBLE, MPI_MIN, world);
    dt_stable = global_min[0];
    if (std::isfinite(global_min[1]) && update->dt > 0.0) {
      fewest_steps = std::min(fewest_steps, global_min[1] / update->dt);
      dt_ratio_max = std::max(dt_ratio_max, update->dt / dt_stable);
    }
  }
  broken_total += global[BROKEN];
  diss_damping_total += global[DISS_DAMPING];
  diss_slip_total += global[DISS_SLIP];
  released_total += global[RELEASED];
  overflow_total += global[OVERFLOW];
  work_total += global[WORK];

  const bool root = comm->me == 0;
  pvector[CONTACTS] = root ? global[CONTACTS] : 0.0;
  pvector[TENSION] = root ? global[TENSION] : 0.0;
  pvector[BROKEN] = root ? broken_total : 0.0;
  pvector[DISS_DAMPING] = root ? diss_damping_total : 0.0;
  pvector[DISS_SLIP] = root ? diss_slip_total : 0.0;
  pvector[RELEASED] = root ? released_total : 0.0;
  pvector[DT_STABLE] = (root && std::isfinite(dt_stable)) ? dt_stable : 0.0;
  pvector[OVERFLOW] = root ? overflow_total : 0.0;
  pvector[WORK] = root ? work_total : 0.0;

  // bond bookkeeping: every bond that existed after the last computation either still exists
  // or broke (counted); the others vanished with their history (deleted atoms, pairs that left
  // the neighbour list: moved by hand, renumbered, stretched past the cutoff between runs)
  const double lost = bonds_last + global[FORMED] - global[BROKEN] - global[BONDS];
  bonds_last = global[BONDS];
  if (lost > 0.25) {
    lost_total += lost;
    if (!warned_lost) {
      warned_lost = true;
      if (root)
        error->warning(FLERR,
                       "Pair {}: {} bonds vanished without breaking (compute pair entry 10 counts "
                       "them): their atoms were deleted, or their pairs left the neighbor list "
                       "(atoms moved by hand, renumbered, or pulled apart beyond the cutoff)",
                       STYLE, lost);
    }
  }
  pvector[LOST] = root ? lost_total : 0.0;
  pvector[RESOLVED] = (root && std::isfinite(fewest_steps)) ? fewest_steps : 0.0;
  clipped_total += global[CLIPPED];
  pvector[CLIPPED] = root ? clipped_total : 0.0;

  if (overflow_total > 0.0 && !warned_overflow) {
    warned_overflow = true;
    if (root)
      error->warning(FLERR,
                     "Pair {}: a contact region needed more than {} pieces and its narrowest "
                     "piece in tension was dropped (compute pair entry 8 counts these); the "
                     "compressed part is always kept",
                     STYLE, pd::IntervalSet::capacity);
  }

  if (std::isfinite(dt_stable) && update->dt > dt_stable && !warned_dt) {
    warned_dt = true;
    if (root)
      error->warning(FLERR,
                     "Pair {}: timestep {:.6g} exceeds the stable timestep estimate {:.6g} of "
                     "the current contacts; the run may become unstable",
                     STYLE, update->dt, dt_stable);
  }
}

int PairGranPlaneHistory::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    if (reverse_rows)
      for (int k = 0; k < pd::disc_rows_size; ++k) buf[m++] = stab_rows[i * pd::disc_rows_size + k];
    buf[m++] = contact_count[i];
  }
  return m;
}

void PairGranPlaneHistory::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    if (reverse_rows)
      for (int c = 0; c < pd::disc_rows_size; ++c)
        stab_rows[j * pd::disc_rows_size + c] += buf[m++];
    contact_count[j] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- history */

void PairGranPlaneHistory::transfer_history(double *source, double *target, int, int)
{
  pd::ContactState s = pd::unpack(hist_tangential, hist_cohesion, source);
  pd::swap_view(s);
  pd::pack(hist_tangential, hist_cohesion, s, target);
}

// The state of pair (i, j) in i's frame, from whichever neighbor list holds it.
void PairGranPlaneHistory::state_of_pair(int i, int j, pd::ContactState &state, bool &found)
{
  found = false;
  for (int pass = 0; pass < 2 && !found; ++pass) {
    const int a = pass == 0 ? i : j, b = pass == 0 ? j : i;
    if (a >= atom->nlocal) continue;
    const int jnum = list->numneigh[a];
    int *jlist = list->firstneigh[a];
    for (int jj = 0; jj < jnum; ++jj) {
      if ((jlist[jj] & NEIGHMASK) != b) continue;
      if (!fix_history->firstflag[a][jj]) return;
      state = pd::unpack(hist_tangential, hist_cohesion,
                         &fix_history->firstvalue[a][size_history * jj]);
      if (pass == 1) pd::swap_view(state);
      found = true;
      break;
    }
  }
}

double PairGranPlaneHistory::single(int i, int j, int itype, int jtype, double rsq,
                                    double /*factor_coul*/, double factor_lj, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; ++k) svector[k] = 0.0;
  if (factor_lj == 0.0) return 0.0;    // excluded by special_bonds: no contact
  pd::ContactState state;
  bool found = false;
  state_of_pair(i, j, state, found);
  const double r = std::sqrt(rsq);
  if (!found) {
    // not in the history (yet): an overlapping pair is a contact at first touch, as compute()
    // evaluates it (e.g. during setup, when history is not written)
    const double radsum = atom->radius[i] + atom->radius[j];
    if (r >= radsum) return 0.0;
    double **x = atom->x;
    const double nx = (x[j][0] - x[i][0]) / r, ny = (x[j][1] - x[i][1]) / r;
    state = new_contact(atom->v, i, j, nx, ny, radsum - r, update->dt);
  }

  const pd::PairGeometry g = geometry_of(i, j, atom->radius[i] + atom->radius[j] - r, true);
  const pd::ContactParams p = pd::at_radii(params[itype][jtype], g.ri, g.rj);
  // re-evaluate the last step (no advance): the forces of the last compute(); a switched-off
  // feature is the same as its parameters at zero
  pd::ContactParams q = p;
  if (!tangential) q.ks = 0.0;
  if (!damping) q.zeta_n = q.zeta_s = 0.0;
  if (!cohesion) q.cohesion = q.tension = 0.0;
  const pd::ContactResult res =
      plastic ? pd::evaluate<pd::Features<true, true, true, true>>(q, g, state)
              : pd::evaluate<pd::Features<true, true, true, false>>(q, g, state);
  fforce = res.Fn / r;    // force on i along x_i - x_j
  svector[0] = res.Fn;
  svector[1] = res.Fs;
  svector[2] = res.M;
  svector[3] = res.width;
  svector[4] = res.width > 0 ? res.tension_width / res.width : 0.0;
  return res.energy;
}

/* ---------------------------------------------------------------------- restart, data */

// The last flag carries damage (bit 0), rolling off (bit 1) and the per-contact history size
// above, so that a file written with another history layout stops at read_restart instead of
// being misread (files written before this stamp carry 0 there).
void PairGranPlaneHistory::write_restart_settings(FILE *fp)
{
  int flags[5] = {damping, cohesion, tangential, plastic,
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
  damping = flags[0];
  cohesion = flags[1];
  tangential = flags[2];
  plastic = flags[3];
  const int layout = flags[4] >> 2;
  bool found = false;
  for (int t = 0; t < 2 && !found; ++t)
    for (int c = 0; c < 2 && !found; ++c)
      if (layout == pd::state_size(t, c)) {
        hist_tangential = t;
        hist_cohesion = c;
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

// The cumulative counters that restart files and contacts files carry, in this order.
void PairGranPlaneHistory::totals_to_array(double *t) const
{
  const double v[NTOTALS] = {broken_total, diss_damping_total, diss_slip_total, released_total,
                             work_total};
  std::copy(v, v + NTOTALS, t);
}

void PairGranPlaneHistory::totals_from_array(const double *t)
{
  broken_total = t[0];
  diss_damping_total = t[1];
  diss_slip_total = t[2];
  released_total = t[3];
  work_total = t[4];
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

void PairGranPlaneHistory::write_data(FILE *fp)
{
  warn_if_contacts_not_written();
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

double PairGranPlaneHistory::memory_usage()
{
  return (pd::disc_rows_size + 1.0) * nmax_stab * sizeof(double);
}
