// pair_style gran/plane/history: the LAMMPS adaptor of the planedem contact law (src/core: the
// physics, contact_step.h the step of one contact). Per-contact history lives in
// FixNeighHistory. One class, its members defined by concept:
//   pair_gran_plane_history.cpp               settings, init, the kernel that runs
//   pair_gran_plane_history_compute.cpp       the force computation: gather, step, scatter, tally
//   pair_gran_plane_history_coefficients.cpp  pair_coeff, mixing, potential files, restart and
//                                             data-file I/O of the coefficients
//   pair_gran_plane_history_contacts.cpp      the per-contact history outside the force loop:
//                                             contacts files, dropped bonds, the state of a pair
//   pair_gran_plane_history_statistics.cpp    compute pair's entries and the run's ledger
//   pair_gran_plane_history_timestep.cpp      the stable timestep's rows and their communication
//   pair_gran_plane_history_damage.cpp        per-atom damage
// No two of these files call each other's functions.
#ifndef LMP_PAIR_GRAN_PLANE_HISTORY_H
#define LMP_PAIR_GRAN_PLANE_HISTORY_H

#include "pair.h"

#include "contact_step.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixDummy;
class FixNeighHistory;

class PairGranPlaneHistory : public Pair {
 public:
  static constexpr const char *STYLE = "gran/plane/history";

  PairGranPlaneHistory(class LAMMPS *);
  ~PairGranPlaneHistory() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void check_run_command();
  void setup() override;
  void finish() override;
  double init_one(int, int) override;
  std::string cross_pairs_unlike_their_mixing() const;
  double single(int, int, int, int, double, double, double, double &) override;
  void transfer_history(double *, double *, int, int) override;
  double atom2cut(int) override;
  double radii2cut(double, double) override;

  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;

  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  // The key each contact history carries: a hash of the pair's atom IDs, the same from both
  // sides, that a double holds exactly (53 bits of a 64-bit mix of the IDs; 0 is left for "no
  // key"). Inline: the force loop takes it for every pair.
  static double pair_key(tagint a, tagint b)
  {
    const uint64_t lo = static_cast<uint64_t>(std::min(a, b));
    const uint64_t hi = static_cast<uint64_t>(std::max(a, b));
    const uint64_t mixed = (lo * 0x9E3779B97F4A7C15ULL) ^ (hi * 0xBF58476D1CE4E5B9ULL + (lo << 7));
    return static_cast<double>(mixed >> 11) + 1.0;
  }

  // compute pair gran/plane/history entries (pvector)
  enum Stat {
    CONTACTS,
    TENSION,
    BROKEN,
    DISS_DAMPING,
    DISS_SLIP,
    DT_STABLE,
    RELEASED,
    OVERFLOW,
    WORK,
    LOST,        // bonds that vanished without breaking (entry 10)
    CLIPPED,     // contact-steps with the region clipped at the smaller radius (entry 11)
    BALANCE,     // change of kinetic energy + work on the contacts since the run began (12)
    RESOLVED,    // fewest steps per contact period seen in the run (13)
    BONDS,       // live bonds now (not an entry)
    FORMED,      // bonds formed in this step (not an entry)
    NSTAT
  };

 protected:
  // ---- settings and the kernel (pair_gran_plane_history.cpp)
  planedem::FeatureSet keywords;    // switched on by pair_style's keywords
  // switched on and used by some coefficient (setup(): a feature no type pair uses is compiled
  // away)
  planedem::FeatureSet running;
  // what the per-contact history stores (its tangential and cohesion fields; the other two are
  // unused); fixed by the first force computation (or a restart file)
  planedem::FeatureSet stored;
  bool history_started = false;
  int size_history = planedem::full_state_size;    // doubles per contact in FixNeighHistory
  bool damage = false;    // keep per-atom d_damage and d_bonds_max (fix property/atom)
  bool rolling = true;    // unbonded contacts keep their rolling moment (ContactParams::rolling)
  bool slip_quadratic = false;    // slip quadratic (ContactParams::slip_quadratic)
  bool moment_work = false;       // moment work (ContactParams::moment_work)
  bool kernel_logged = false;
  // the coefficients the kernel runs with, per type pair (index itype * (ntypes + 1) + jtype):
  // those of pair_coeff, with the features that do not run set to zero where the history layout
  // keeps them compiled in
  std::vector<planedem::ContactParams> kernel_params;
  std::vector<char> type_bonds_all;    // per type: every type pair with it has a tensile strength
  double max_stretch = 0.0;            // largest pull-off stretch T / kn over type pairs

  std::string history_id;    // NEIGH_HISTORY_PLANE<k>, k counted within this LAMMPS instance
  std::string history_fix_command(int size) const;
  std::string dummy_id() const { return "NEIGH_HISTORY_PLANE_DUMMY" + history_id.substr(19); }
  FixDummy *fix_dummy = nullptr;
  FixNeighHistory *fix_history = nullptr;

  planedem::FeatureSet features_in_use() const;
  // The kernel compiled for the run: the dashpots where they run, cohesion and the tangential
  // part as the history layout stores them (a feature that does not run is then its
  // coefficients at zero), and the slip rule.
  planedem::FeatureSet kernel_features() const
  {
    planedem::FeatureSet f;
    f.damping = running.damping;
    f.cohesion = stored.cohesion;
    f.tangential = stored.tangential;
    f.plastic = keywords.plastic;
    return f;
  }
  void choose_history_layout();
  void check_neighbor_skin();
  void check_radii_and_timestep();

  // ---- coefficients (pair_gran_plane_history_coefficients.cpp)
  planedem::ContactParams **params = nullptr;    // per type pair
  int **explicit_flag = nullptr;                 // 1 if set by pair_coeff (not mixed)
  double *maxrad = nullptr;                      // largest radius per type
  void allocate();
  void parse_coeffs(int ilo, int ihi, int jlo, int jhi, int narg, char **arg, int first);
  void read_potential_file(const std::string &file, const std::vector<std::string> &names);
  planedem::ContactParams mixed(const planedem::ContactParams &a, const planedem::ContactParams &b,
                                const std::string &why) const;

  // ---- the force computation (pair_gran_plane_history_compute.cpp)
  template <class F> void eval(int eflag, int vflag);
  template <class F> double single_with(int i, int j, double rsq);
  bool begin_force_computation(int eflag);
  void end_force_computation(bool report, bool advancing, const double *stat);
  void gather_pair(int i, int j, double rsq, double dx, double dy, bool touching,
                   planedem::StepInput &in);
  void stop_on_bad_geometry(int i, int j);
  void stop_on_flying(int i, int j, const planedem::ContactResult &res);
  void tally(const planedem::StepOutcome &out, bool advancing, int i, int j, bool owns_j,
             double *stat);
  void stop_on(planedem::StepProblem problem, int i, int j, const planedem::ContactState &state,
               const planedem::StepInput &in);
  void warn_clipped(int i, int j);

  // ---- the per-contact history outside the force loop (pair_gran_plane_history_contacts.cpp)
  std::vector<double> partner_buf;    // one atom's partners (FixNeighHistory::pack_exchange)
  bigint natoms_last = 0;             // atoms at the last force computation
  std::string contacts_to_load;       // pair_coeff ... contacts FILE, read at the next init
  tagint contacts_offset = 0;         // added to its atom IDs (read_data ... add append / N)
  // the atoms and the box when the file was named: replicate between then and the load makes new
  // atoms, and the contacts are replicated with them
  const void *contacts_atoms = nullptr;
  double contacts_prd[2] = {0.0, 0.0};
  struct Replication {
    int nx = 1, ny = 1;    // copies along x and y (1, 1: none)
    tagint maxtag = 0;     // the largest atom ID before: copy (ix, iy) adds (iy nx + ix) maxtag
  };
  Replication replication_of_contacts(const std::string &path);
  std::string contacts_written;    // FILE.contacts of the write_data now running
  void settle_dropped_bonds(double *stat);
  template <class F> void settle_dropped_bonds_with(double *stat);
  bool history_of_pair(int i, int j, double *history);
  void write_contacts_for_data_file();
  void write_contacts_file(const std::string &path, const std::vector<double> &all,
                           const std::vector<double> &damage_rows);
  std::vector<double> gather_damage();
  std::vector<double> gathered_on_root(const std::vector<double> &mine);
  bigint load_damage(FILE *fp, const std::string &path, int line);
  std::vector<double> gather_contacts();
  void request_contacts(const std::string &file);
  void load_contacts();
  // per local atom: its loaded contacts, each the partner's ID and the history in the run's layout
  using ContactsByAtom = std::map<int, std::vector<std::pair<tagint, std::vector<double>>>>;
  std::string read_contacts_header(const std::string &path, FILE *&fp, int *head, double *totals);
  std::string read_contact_rows(FILE *fp, const std::string &path, int first, int rows,
                                int ncontacts, int row, int &line, std::vector<double> &chunk);
  void stop_if_unreadable(std::string &message, FILE *fp);
  bigint keep_local_contacts(const std::vector<double> &chunk, int rows, const int *head,
                             const Replication &rep, ContactsByAtom &add);
  tagint partner_copy(const double *x, double radsum, double delta, double nx, double ny,
                      tagint partner, const double *at0, const Replication &rep) const;
  void count_loaded_bonds();
  // contacts loaded from a contacts file that have a region, by type pair: count_loaded_bonds()
  std::vector<double> loaded_regions;
  void merge_contacts(ContactsByAtom &add);
  void warn_if_contacts_not_written();
  bool command_option(const char *word) const;

  // ---- compute pair's entries and the run's ledger (pair_gran_plane_history_statistics.cpp)
  // cumulative, global over ranks (identical on every rank)
  double broken_total = 0.0, diss_damping_total = 0.0, diss_slip_total = 0.0;
  double released_total = 0.0;
  double overflow_total = 0.0;    // region pieces dropped (not in restart files)
  double work_total = 0.0;        // work of the discs on the contacts
  double lost_total = 0.0;        // bonds that vanished without breaking (not in restart files)
  double clipped_total = 0.0;     // contact-steps clipped at the smaller radius (not in restart)
  double bonds_last = 0.0;        // live bonds after the last force computation
  bool warned_lost = false, warned_overflow = false, warned_dt = false, warned_wide = false;
  double dt_stable = 0.0;
  // this rank's statistics: cumulative entries since the last reduction, the others of the
  // last step
  double pending[NSTAT] = {};
  bigint stab_step = -1;    // step the per-atom timestep bounds were last computed on
  // the run's ledger (entries 12, 13, and the line finish() prints)
  double ke_run_start = 0.0, work_run_start = 0.0, fewest_steps = HUGE_VAL, dt_ratio_max = 0.0;
  // the largest squared angular frequency kn b / m_reduced of a pair's normal oscillation on
  // this rank since the last reduction: every step's contacts count toward entry 13
  double pair_omega2_max = 0.0;
  double stored_run_start = 0.0;        // the contacts' stored energy at the run's start
  double fix_energy_run_start = 0.0;    // fix_energy() at the run's first step
  bool fix_energy_recorded = false;
  static constexpr int NTOTALS = 5;    // broken, damping, slip, released, work
  void totals_to_array(double *t) const;
  void totals_from_array(const double *t);
  bool reporting_step(int eflag) const;
  static bool is_cumulative(int k);
  void record_statistics(const double *stat, bool report, bool advancing);
  void reduce_statistics();
  void reduce_timestep();
  void count_lost_bonds(double formed, double broken, double bonds);
  double stored_energy();
  void warn_of_statistics();
  double kinetic_energy() const;    // translational + rotational (discs), all ranks
  double fix_energy() const;

  // ---- the stable timestep's rows (pair_gran_plane_history_timestep.cpp)
  // per-atom rows for the stable timestep estimate (stable_timestep.h: disc_rows_size each)
  int nmax_stab = 0;
  double *stab_rows = nullptr;
  bool reverse_rows = false;          // the reverse communication carries them (reporting steps)
  double *contact_count = nullptr;    // contacts with a non-empty region, per atom (damage)
  void add_timestep_rows(int i, int j, double nx, double ny, double delta,
                         const planedem::ContactParams &ptype, const planedem::ContactResult &res,
                         bool owns_j);

  // ---- damage (pair_gran_plane_history_damage.cpp)
  int index_damage = -1, index_bonds_max = -1;
  void ensure_damage_properties();
  void find_damage_properties();
  void update_damage();
};

}    // namespace LAMMPS_NS

#endif
