// pair_style gran/plane/history: LAMMPS adaptor of the planedem plane contact law. The physics
// lives in src/core; the class's files are listed in pair_gran_plane_history.h. This one: the
// style's settings, its init, and the kernel that runs. Documentation:
// docs/pair_gran_plane_history.md.

#include "pair_gran_plane_history.h"

#include "stable_timestep.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_dummy.h"
#include "fix_neigh_history.h"
#include "fix_plane_history.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
namespace pd = planedem;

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
  // either may be gone: an error inside replace_fix (a corrupt restart file) leaves neither
  for (const std::string &id : {dummy_id(), history_id})
    if (modify->get_fix_by_id(id)) modify->delete_fix(id);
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

/* ---------------------------------------------------------------------- settings */

void PairGranPlaneHistory::settings(int narg, char **arg)
{
  keywords = pd::FeatureSet();
  rolling = true;
  slip_quadratic = false;
  moment_work = false;
  damage = false;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    // a stray word (a value without its keyword, a number) is named as such, not as a keyword
    // that lacks its value
    static const char *const known = "damping, cohesion, tangential, damage, rolling, slip, moment";
    if (key != "damping" && key != "cohesion" && key != "tangential" && key != "damage" &&
        key != "rolling" && key != "slip" && key != "moment")
      error->all(FLERR,
                 "Pair style {}: unknown keyword {} (the keywords are {}, each with a value)",
                 STYLE, key, known);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Pair style {}: keyword {} needs a value ({})", STYLE, key,
                 key == "slip"     ? "plastic, quadratic or elastic"
                 : key == "moment" ? "paper or work"
                                   : "yes or no");
    if (key == "damping")
      keywords.damping = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "cohesion")
      keywords.cohesion = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "tangential")
      keywords.tangential = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "damage")
      damage = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "rolling")
      rolling = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    else if (key == "moment") {
      const std::string v = arg[iarg + 1];
      if (v != "paper" && v != "work")
        error->all(FLERR, "Pair style {}: moment must be paper or work, not {}", STYLE, v);
      moment_work = v == "work";
    } else if (key == "slip") {
      const std::string v = arg[iarg + 1];
      keywords.plastic = v == "plastic" || v == "quadratic";
      slip_quadratic = v == "quadratic";
      if (v != "plastic" && v != "quadratic" && v != "elastic")
        error->all(FLERR, "Pair style {}: slip must be plastic, quadratic or elastic, not {}",
                   STYLE, v);
    }
  }
  // fix property/atom may precede the box: damage yes before read_data gives the damage of the
  // contacts file a place, and lets read_data ... fix PLANEDEM_DAMAGE NULL PLANEDEM_DAMAGE read
  // the PLANEDEM_DAMAGE section of data files of earlier versions
  if (damage) ensure_damage_properties();
}

/* ---------------------------------------------------------------------- init */

// The commands the style cannot follow, each stopped with its cure.
void PairGranPlaneHistory::check_run_command()
{
  // rerun evaluates each frame as a setup, so the per-contact history (bonds, slip, turns)
  // would never advance: every frame would be a collection of fresh contacts
  if (input->command && std::string(input->command) == "rerun")
    error->all(FLERR,
               "Pair style {} cannot be used with rerun: its contacts carry history (bonds, "
               "slip, turns) that dump frames do not hold; rerun with another pair style, or "
               "continue the run from a restart file",
               STYLE);

  // a line search moves atoms to trial positions and back: each force evaluation would advance
  // the histories as if the atoms had moved there in a step
  const std::string min_style = update->minimize_style ? update->minimize_style : "";
  if (update->whichflag == 2 && (min_style == "cg" || min_style == "sd" || min_style == "hftn"))
    error->all(FLERR,
               "Pair style {} cannot be used with min_style {}: its line searches move atoms to "
               "trial positions and back, and the contact histories (bonds, slip, turns) would "
               "follow each trial as motion; use min_style fire or quickmin, or damped dynamics "
               "(fix viscous)",
               STYLE, update->minimize_style);
  // FixNeighHistory sends the histories of ghost pairs back to their owners with newton on,
  // which CommTiled cannot do (LAMMPS's "Reverse comm fix variable not yet supported")
  if (comm->style == Comm::TILED && force->newton_pair)
    error->all(FLERR,
               "Pair style {} with comm_style tiled needs newton pair off (newton off, or newton "
               "off on to keep newton bond): LAMMPS's tiled communication cannot send contact "
               "histories back to their "
               "owners",
               STYLE);
}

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
  check_run_command();

  // special_bonds: a pair excluded by a weight of 0 (a deck that bonds atoms with a bond style)
  // has no plane contact; a contact cannot be weakened by a fraction
  for (int k = 1; k <= 3; ++k)
    if (force->special_lj[k] != 0.0 && force->special_lj[k] != 1.0)
      error->all(FLERR,
                 "Pair style {} takes special_bonds lj weights of 0 (no contact between the "
                 "pair) or 1 (a full contact), not {} for 1-{} pairs",
                 STYLE, force->special_lj[k], k + 1);

  neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);

  if (!history_started) choose_history_layout();
  if (fix_history == nullptr) {
    // no suffix: NEIGH_HISTORY/omp would be LAMMPS's class (and another style name)
    PlaneHistoryStyle style(modify);
    fix_history = dynamic_cast<FixNeighHistory *>(
        modify->replace_fix(dummy_id(), history_fix_command(size_history), 0));
    fix_history->pair = this;
    fix_dummy = nullptr;
  }
  // its write_restart and its checks of restart files are planedem's (fix_plane_history.h)
  if (!dynamic_cast<FixPlaneHistory *>(fix_history))
    error->all(FLERR, "Pair {}: internal error: the history fix {} is not planedem's", STYLE,
               history_id);

  // largest radius per type: the neighbour cutoff
  const int n = atom->ntypes;
  std::vector<double> local(n + 1, 0.0);
  for (int i = 0; i < atom->nlocal; ++i)
    local[atom->type[i]] = std::max(local[atom->type[i]], atom->radius[i]);
  MPI_Allreduce(local.data(), maxrad, n + 1, MPI_DOUBLE, MPI_MAX, world);

  check_neighbor_skin();
  check_radii_and_timestep();
  warned_dt = warned_wide = false;

  find_damage_properties();
  if (!contacts_to_load.empty()) load_contacts();
  write_contacts_for_data_file();
}

// A disc of zero or negative radius would pass through the others without a contact or a word
// (read_data takes a negative diameter), and a timestep that is not positive would run the
// contact histories backwards: both stop here, for the atoms of the types this style serves.
void PairGranPlaneHistory::check_radii_and_timestep()
{
  if (!(update->dt > 0.0))
    error->all(FLERR,
               "Pair {}: timestep {} is not positive: contact histories (bonds, slip, turns) "
               "advance forward in time; set a positive timestep",
               STYLE, update->dt);
  const int ntypes = atom->ntypes;
  std::vector<char> served(ntypes + 1, 0);
  for (int a = 1; a <= ntypes; ++a)
    for (int b = 1; b <= ntypes; ++b)
      if (setflag[std::min(a, b)][std::max(a, b)]) served[a] = 1;
  for (int i = 0; i < atom->nlocal; ++i)
    if (served[atom->type[i]] && !(atom->radius[i] > 0.0))
      error->one(FLERR,
                 "Pair {}: atom {} has radius {}: plane contacts need discs of positive radius "
                 "(set ... diameter, or the diameter column of the data file)",
                 STYLE, atom->tag[i], atom->radius[i]);
}

// Until the first force computation stores contacts, the history layout follows the
// coefficients: it stores what they use (docs; later runs whose coefficients need more stop in
// setup()). An init before that (reset_atoms, a run with other coefficients that never computed
// forces) may have created the fix with another layout: it holds nothing yet and is created again
// in its place.
void PairGranPlaneHistory::choose_history_layout()
{
  const pd::FeatureSet used = features_in_use();
  stored.tangential = keywords.tangential && used.tangential;
  stored.cohesion = keywords.cohesion && used.cohesion;
  const int size = pd::state_size(stored.tangential, stored.cohesion);
  if (fix_history && size != size_history) {
    PlaneHistoryStyle style(modify);
    fix_history = dynamic_cast<FixNeighHistory *>(modify->add_fix(history_fix_command(size), 0));
    fix_history->pair = this;
  }
  size_history = size;
}

// The command that makes the history fix, with `size` values per contact.
std::string PairGranPlaneHistory::history_fix_command(int size) const
{
  return fmt::format("{} all NEIGH_HISTORY {}", history_id, size);
}

// A bond in tension is at most T / kn beyond touching (no rotation): the neighbour list (radius
// sum + skin) must still hold the pair, else its history would be lost.
void PairGranPlaneHistory::check_neighbor_skin()
{
  const int n = atom->ntypes;
  max_stretch = 0.0;
  if (keywords.cohesion)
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
}

double PairGranPlaneHistory::atom2cut(int i)
{
  return 2.0 * atom->radius[i] + max_stretch;
}

double PairGranPlaneHistory::radii2cut(double r1, double r2)
{
  return r1 + r2 + max_stretch;
}

// Which features some type pair uses. Pairs without explicit coefficients mix those of their
// types, and mixing keeps zeros zero, so the types' own coefficients decide for them.
pd::FeatureSet PairGranPlaneHistory::features_in_use() const
{
  pd::FeatureSet used;
  used.damping = used.cohesion = used.tangential = false;
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) {
      if (!(i == j ? setflag[i][i] : explicit_flag[i][j])) continue;
      const pd::FeatureSet f = pd::features_used(params[i][j]);
      used.damping = used.damping || f.damping;
      used.cohesion = used.cohesion || f.cohesion;
      used.tangential = used.tangential || f.tangential;
    }
  return used;
}

// The kernel that runs leaves out what no type pair uses: dashpots where every zeta is 0,
// cohesion where every c and T is 0, the tangential part where every ks is 0. The results are
// the same as with the feature compiled in (its terms vanish); only the cost differs. Cohesion
// and the tangential part follow the history layout, which the first run fixed.
void PairGranPlaneHistory::setup()
{
  const pd::FeatureSet used = features_in_use();
  auto missing = [&](bool in_use, bool keyword, bool in_history, const char *what,
                     const char *coeff) {
    if (in_use && keyword && !in_history)
      error->all(FLERR,
                 "Pair {}: the coefficients now use {} ({} > 0), which the per-contact history "
                 "does not store: the first run's coefficients did not use it. Give the first "
                 "run a nonzero {} (or run with {} no)",
                 STYLE, what, coeff, coeff, what);
  };
  missing(used.cohesion, keywords.cohesion, stored.cohesion, "cohesion", "c or T");
  missing(used.tangential, keywords.tangential, stored.tangential, "tangential", "ks");
  pd::FeatureSet run = keywords;
  run.damping = keywords.damping && used.damping;
  run.cohesion = keywords.cohesion && used.cohesion;
  run.tangential = keywords.tangential && used.tangential;
  const bool changed = running.damping != run.damping || running.cohesion != run.cohesion ||
                       running.tangential != run.tangential || !kernel_logged;
  running = run;
  const int n = atom->ntypes;
  kernel_params.assign((n + 1) * (n + 1), pd::ContactParams());
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j)
      kernel_params[i * (n + 1) + j] = pd::kernel_coefficients(params[i][j], running);
  type_bonds_all.assign(n + 1, 1);
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j)
      if (!pd::can_bond(kernel_params[i * (n + 1) + j])) type_bonds_all[i] = 0;
  count_loaded_bonds();
  if (changed && comm->me == 0) {
    auto state = [](bool on, bool keyword) { return on ? "yes" : (keyword ? "unused" : "no"); };
    utils::logmesg(lmp,
                   "Pair {} kernel: damping {}, cohesion {}, tangential {}, slip {}, moment {} "
                   "(\"unused\": switched on, but no coefficient uses it); {} history values per "
                   "contact\n",
                   STYLE, state(running.damping, keywords.damping),
                   state(running.cohesion, keywords.cohesion),
                   state(running.tangential, keywords.tangential),
                   keywords.plastic ? (slip_quadratic ? "quadratic" : "plastic") : "elastic",
                   moment_work ? "work" : "paper", size_history);
  }
  kernel_logged = true;
}

double PairGranPlaneHistory::memory_usage()
{
  return (pd::disc_rows_size + 1.0) * nmax_stab * sizeof(double);
}
