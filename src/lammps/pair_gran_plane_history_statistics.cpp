// pair_style gran/plane/history: compute pair's entries (the statistics of the contacts, reduced
// over ranks on the steps that report them) and the run's ledger (its energy balance and the
// resolution of its contacts).

#include "pair_gran_plane_history.h"

#include "stable_timestep.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "modify.h"
#include "output.h"
#include "timer.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
namespace pd = planedem;

// This step's statistics join those pending since the last reduction; a reporting step reduces
// them. A setup starts the run's ledger; the run's first step records the fixes' energy.
void PairGranPlaneHistory::record_statistics(const double *stat, bool report, bool advancing)
{
  for (int k = 0; k < NSTAT; ++k) pending[k] = is_cumulative(k) ? pending[k] + stat[k] : stat[k];
  if (report) reduce_statistics();
  if (!advancing) {    // a run begins: its ledger starts here
    ke_run_start = kinetic_energy();
    work_run_start = work_total;
    fewest_steps = HUGE_VAL;
    dt_ratio_max = 0.0;
    stored_run_start = stored_energy();
    pvector[BALANCE] = 0.0;
    fix_energy_recorded = false;
  } else if (!fix_energy_recorded) {
    // the fixes computed their energies after the setup's forces: those of the run's start
    fix_energy_run_start = fix_energy();
    fix_energy_recorded = true;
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
  if (stab_step == update->ntimestep) reduce_timestep();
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

  count_lost_bonds(global[FORMED], global[BROKEN], global[BONDS]);
  pvector[LOST] = root ? lost_total : 0.0;
  pvector[RESOLVED] = (root && std::isfinite(fewest_steps)) ? fewest_steps : 0.0;
  clipped_total += global[CLIPPED];
  pvector[CLIPPED] = root ? clipped_total : 0.0;

  warn_of_statistics();
}

// The stable timestep estimate and the shortest undamped contact period, from the per-atom rows
// compute() filled on this step.
void PairGranPlaneHistory::reduce_timestep()
{
  // the estimate, and the shortest undamped contact period
  // and the shortest two-disc normal period of the contacts of every step since the last one
  double local_min[3] = {HUGE_VAL, HUGE_VAL, pd::shortest_period(pair_omega2_max)}, global_min[3];
  pair_omega2_max = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    const double *rows = &stab_rows[i * pd::disc_rows_size];
    const double lambda = pd::stiffness_bound(rows), gamma = pd::damping_bound(rows);
    if (lambda > 0.0 || gamma > 0.0) {
      local_min[0] = std::min(local_min[0], pd::stable_timestep(lambda, gamma));
      local_min[1] = std::min(local_min[1], pd::shortest_period(lambda));
    }
  }
  MPI_Allreduce(local_min, global_min, 3, MPI_DOUBLE, MPI_MIN, world);
  dt_stable = global_min[0];
  if (std::isfinite(global_min[1]) && update->dt > 0.0)
    dt_ratio_max = std::max(dt_ratio_max, update->dt / dt_stable);
  const double period = std::min(global_min[1], global_min[2]);
  if (std::isfinite(period) && update->dt > 0.0)
    fewest_steps = std::min(fewest_steps, period / update->dt);
}

// Bond bookkeeping: every bond that existed after the last computation either still exists or
// broke (counted); the others vanished with their history (deleted atoms, pairs that left the
// neighbour list: moved by hand, renumbered, stretched past the cutoff between runs).
void PairGranPlaneHistory::count_lost_bonds(double formed, double broken, double bonds)
{
  const bool root = comm->me == 0;
  const double lost = bonds_last + formed - broken - bonds;
  bonds_last = bonds;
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
}

void PairGranPlaneHistory::warn_of_statistics()
{
  const bool root = comm->me == 0;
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
  // the energy in play: kinetic, stored in the contacts (a static packing's), work and fixes
  const double stored = stored_energy();
  const double scale = std::max({ke, ke_run_start, std::fabs(stored), std::fabs(stored_run_start),
                                 std::fabs(work_total - work_run_start), std::fabs(fixes)});
  if (comm->me == 0) {
    pvector[BALANCE] = change;
    const double loop = timer->get_wall(Timer::TOTAL), pair = timer->get_wall(Timer::PAIR);
    std::string resolution = "no contacts";
    if (std::isfinite(fewest_steps))
      resolution = fmt::format(
          "{:.3g} steps per contact period at the fewest ({})", fewest_steps,
          dt_ratio_max > 0.0
              ? fmt::format("dt {:.3g} times the stable estimate at most", dt_ratio_max)
              : std::string("no contact on the steps that estimate the stable timestep"));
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

// The energy stored in the contacts at the last force computation that tallied it (0 where none
// did), over all ranks.
double PairGranPlaneHistory::stored_energy()
{
  double mine = eflag_global ? eng_vdwl : 0.0, all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// entries summed over steps (the others describe the current step)
bool PairGranPlaneHistory::is_cumulative(int k)
{
  return k == BROKEN || k == DISS_DAMPING || k == DISS_SLIP || k == RELEASED || k == OVERFLOW ||
         k == WORK || k == FORMED || k == CLIPPED;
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

// The energy the fixes report (fix_modify energy yes: gravity, walls, ...) and the energy they
// exchanged with the system (thermostats, their ecouple), summed over all ranks by the fixes.
double PairGranPlaneHistory::fix_energy() const
{
  return modify->energy_global() + modify->energy_couple();
}

// Kinetic energy of all atoms, translation and rotation, with a disc's moment of inertia.
double PairGranPlaneHistory::kinetic_energy() const
{
  double local = 0.0;
  double **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; ++i) {
    const double m = atom->rmass[i], r = atom->radius[i];
    local += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1]) +
             0.5 * pd::disc_inertia(m, r) * omega[i][2] * omega[i][2];
  }
  double all = 0.0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}
