// pair_style gran/plane/history: the LAMMPS adaptor of the planedem contact law
// (src/core/plane_contact.h). Per-contact history lives in FixNeighHistory.
#ifndef LMP_PAIR_GRAN_PLANE_HISTORY_H
#define LMP_PAIR_GRAN_PLANE_HISTORY_H

#include "pair.h"

#include "plane_contact.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixDummy;
class FixNeighHistory;

class PairGranPlaneHistory : public Pair {
 public:
  PairGranPlaneHistory(class LAMMPS *);
  ~PairGranPlaneHistory() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void setup() override;
  void features_in_use(bool &damping_used, bool &cohesion_used, bool &tangential_used) const;
  void finish() override;
  double init_one(int, int) override;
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
  // the key each contact history carries: a hash of the pair's atom IDs, the same from both sides
  static double pair_key(tagint a, tagint b);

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
  // settings
  bool damping = true, cohesion = true, tangential = true, plastic = true;
  bool damage = false;    // keep per-atom d_damage and d_bonds_max (fix property/atom)
  bool rolling = true;    // unbonded contacts keep their rolling moment (ContactParams::rolling)
  // the kernel that runs: a feature switched on by its keyword and used by some coefficient
  // (setup(): a feature no type pair uses is compiled away)
  bool run_damping = true, run_cohesion = true, run_tangential = true;
  bool kernel_logged = false;
  // the coefficients the kernel runs with, per type pair (index itype * (ntypes + 1) + jtype):
  // those of pair_coeff, with the features a keyword switched off set to zero where the
  // history layout keeps them compiled in
  std::vector<planedem::ContactParams> kernel_params;
  int index_damage = -1, index_bonds_max = -1;
  // per type pair
  planedem::ContactParams **params = nullptr;
  int **explicit_flag = nullptr;    // 1 if set by pair_coeff (not mixed)
  double *maxrad = nullptr;         // largest radius per type
  double max_stretch = 0.0;         // largest pull-off stretch T / kn over type pairs
  // what the per-contact history stores: tangential fields, the normal offset and a region of
  // several pieces; fixed by the first force computation (or a restart file)
  bool hist_tangential = true, hist_cohesion = true, history_started = false;
  int size_history = planedem::full_state_size;    // doubles per contact in FixNeighHistory

  std::string history_id;    // NEIGH_HISTORY_PLANE<k>, k counted within this LAMMPS instance
  std::string dummy_id() const { return "NEIGH_HISTORY_PLANE_DUMMY" + history_id.substr(19); }
  FixDummy *fix_dummy = nullptr;
  FixNeighHistory *fix_history = nullptr;

  // cumulative, global over ranks (identical on every rank)
  double broken_total = 0.0, diss_damping_total = 0.0, diss_slip_total = 0.0;
  double released_total = 0.0;
  double overflow_total = 0.0;    // region pieces dropped (not in restart files)
  double work_total = 0.0;        // work of the discs on the contacts
  double lost_total = 0.0;        // bonds that vanished without breaking (not in restart files)
  double clipped_total = 0.0;     // contact-steps clipped at the smaller radius (not in restart)
  double bonds_last = 0.0;        // live bonds after the last force computation
  bool warned_lost = false;
  bool warned_overflow = false;
  double dt_stable = 0.0;
  // this rank's statistics: cumulative entries since the last reduction, the others of the
  // last step
  double pending[NSTAT] = {};
  bigint stab_step = -1;    // step the per-atom timestep bounds were last computed on
  bool warned_dt = false, warned_wide = false;

  // per-atom rows for the stable timestep estimate (stable_timestep.h: disc_rows_size each)
  int nmax_stab = 0;
  double *stab_rows = nullptr;
  bool reverse_rows = false;          // the reverse communication carries them (reporting steps)
  double *contact_count = nullptr;    // contacts with a non-empty region, per atom (damage)

  template <class F> void eval(int eflag, int vflag);
  template <class F> void settle_dropped_bonds(double *stat);
  void add_timestep_rows(int i, int j, double nx, double ny, double delta, double mean_mass,
                         const planedem::ContactParams &p, const planedem::ContactResult &res,
                         bool owns_j);
  planedem::PairGeometry geometry_of(int i, int j, double delta, bool energy) const;
  std::vector<double> partner_buf;     // one atom's partners (FixNeighHistory::pack_exchange)
  std::vector<char> type_bonds_all;    // per type: every type pair with it has a tensile strength
  bigint natoms_last = 0;              // atoms at the last force computation
  template <bool D, bool C, bool T> void dispatch_slip(int eflag, int vflag);
  template <bool D, bool C> void dispatch_tangential(int eflag, int vflag);
  template <bool D> void dispatch_cohesion(int eflag, int vflag);

  void allocate();
  void parse_coeffs(int ilo, int ihi, int jlo, int jhi, int narg, char **arg, int first);
  void read_potential_file(const std::string &file, const std::vector<std::string> &names);
  void reduce_statistics();
  double kinetic_energy() const;    // translational + rotational (discs), all ranks
  // the run's ledger (entries 12, 13, and the line finish() prints)
  double ke_run_start = 0.0, work_run_start = 0.0, fewest_steps = HUGE_VAL, dt_ratio_max = 0.0;
  double fix_energy_run_start = 0.0;    // fix_energy() at the run's first step
  bool fix_energy_recorded = false;
  double fix_energy() const;
  bool reporting_step(int eflag) const;
  static bool is_cumulative(int k);
  // the per-contact history beside data files (pair_gran_plane_history_contacts.cpp)
  std::string contacts_to_load;    // pair_coeff ... contacts FILE, read at the next init
  tagint contacts_offset = 0;      // added to its atom IDs (read_data ... add append / N)
  std::string contacts_written;    // FILE.contacts of the write_data now running
  void write_contacts_for_data_file();
  void request_contacts(const std::string &file);
  void load_contacts();
  void warn_if_contacts_not_written();
  bool command_option(const char *word) const;
  static constexpr int NTOTALS = 5;    // broken, damping, slip, released, work
  void totals_to_array(double *t) const;
  void totals_from_array(const double *t);
  void update_damage();
  void ensure_damage_properties();
  void state_of_pair(int i, int j, planedem::ContactState &state, bool &found);
};

}    // namespace LAMMPS_NS

#endif
