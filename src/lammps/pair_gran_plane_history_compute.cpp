// pair_style gran/plane/history, the force computation: for each listed pair, gather what the
// core's step takes, take the step (contact_step.h), scatter its forces and tally its statistics.

#include "pair_gran_plane_history.h"

#include "stable_timestep.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "fix_plane_history.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
namespace pd = planedem;

void PairGranPlaneHistory::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  history_started = true;
  pd::with_features(kernel_features(),
                    [&](auto features) { eval<decltype(features)>(eflag, vflag); });
}

// Adds a pair's step to this step's statistics; a pair seen from both sides (newton off, ghost
// j) counts half on each side. Always inlined, as gather_pair and the step (contact_step.h).
[[gnu::always_inline]] inline void PairGranPlaneHistory::tally(const pd::StepOutcome &out,
                                                               bool advancing, int i, int j,
                                                               bool owns_j, double *stat)
{
  const pd::ContactResult &res = out.result;
  const double share = owns_j ? 1.0 : 0.5;
  if (out.bond) stat[BONDS] += share;
  if (out.formed) stat[FORMED] += share;
  if (advancing) {
    if (res.broken) stat[BROKEN] += share;
    if (res.flags & pd::region_overflow) stat[OVERFLOW] += share;
    if (res.flags & pd::too_wide) stat[CLIPPED] += share;
    stat[DISS_DAMPING] += share * res.dissipated_damping;
    stat[DISS_SLIP] += share * res.dissipated_slip;
    stat[RELEASED] += share * res.released;
    stat[WORK] += share * res.work;
  }
  if (!res.alive) return;
  if (res.width > 0.0) {
    stat[CONTACTS] += share;
    if (damage) {
      contact_count[i] += 1.0;
      if (owns_j) contact_count[j] += 1.0;
    }
  }
  if (res.tension_width > 0.0) stat[TENSION] += share;
}

template <class F> void PairGranPlaneHistory::eval(int eflag, int /*vflag*/)
{
  const bool advancing = !update->setupflag;    // setup re-evaluates, never advances history
  if (advancing)
    if (auto *store = dynamic_cast<FixPlaneHistory *>(fix_history)) store->steps_update_the_list();
  const bool report = begin_force_computation(eflag);
  double stat[NSTAT] = {};
  if (F::cohesion && advancing && neighbor->ago == 0) settle_dropped_bonds(stat);
  natoms_last = atom->natoms;

  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal, ntypes1 = atom->ntypes + 1;
  const pd::ContactParams *coefficients = kernel_params.data();
  pd::StepInput in;
  in.mode = advancing ? pd::StepMode::advance : pd::StepMode::setup;
  in.max_jump = in.max_gap = neighbor->skin;
  in.geometry.energy = eflag != 0;
  pd::ContactState state;    // one state serves every contact: nothing is constructed per pair
  // a force F moves a disc of mass m by F dt^2 / (2 m) in one step from rest: beyond the skin,
  // the neighbor lists can no longer follow (the timestep is far beyond the stable one)
  const double *rmass = atom->rmass;
  const double half_dt2 = 0.5 * update->dt * update->dt, skin = neighbor->skin;
  const double flying = half_dt2 * half_dt2 / (skin * skin);
  double omega2_max = 0.0;    // kept local: the member would be stored every pair

  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    int *touch = fix_history->firstflag[i];
    double *histories = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      // a pair that special_bonds weights 0 has no contact (the weights are 0 or 1)
      if (sbmask(jlist[jj]) && force->special_lj[sbmask(jlist[jj])] == 0.0) {
        touch[jj] = 0;
        continue;
      }
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1];    // from i to j
      const double rsq = dx * dx + dy * dy, radsum = radius[i] + radius[j];
      if (!touch[jj] && rsq >= radsum * radsum) continue;

      gather_pair(i, j, rsq, dx, dy, touch[jj], in);
      const pd::ContactParams &ptype = coefficients[type[i] * ntypes1 + type[j]];
      const pd::StepOutcome out = pd::step<F>(ptype, in, state, &histories[size_history * jj]);
      touch[jj] = out.touching;
      if (out.problem != pd::StepProblem::none) stop_on(out.problem, i, j, state, in);
      const pd::ContactResult &res = out.result;
      if ((res.flags & pd::too_wide) && !warned_wide) warn_clipped(i, j);

      const bool owns_j = force->newton_pair || j < nlocal;
      tally(out, advancing, i, j, owns_j, stat);
      if (!res.alive) continue;
      const double m = std::min(rmass[i], rmass[j]);
      if ((res.Fn * res.Fn + res.Fs * res.Fs) * flying > m * m) stop_on_flying(i, j, res);
      const double kn =
          ptype.modulus > 0.0 ? ptype.modulus / (in.geometry.ri + in.geometry.rj) : ptype.kn;
      omega2_max =
          std::max(omega2_max, kn * res.width * (rmass[i] + rmass[j]) / (rmass[i] * rmass[j]));
      // scatter: the force on i is -Fn n + Fs t, t = (-ny, nx)
      const double fx = -res.Fn * in.nx - res.Fs * in.ny;
      const double fy = -res.Fn * in.ny + res.Fs * in.nx;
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
      if (report) add_timestep_rows(i, j, in.nx, in.ny, in.geometry.delta, ptype, res, owns_j);
    }
  }
  pair_omega2_max = std::max(pair_omega2_max, omega2_max);
  end_force_computation(report, advancing, stat);
}

// What the step takes of the pair (i, j), rsq apart along (dx, dy) from i to j: its geometry, its
// n axis and normal relative speed, the turns of the discs over the step and its key.
[[gnu::always_inline]] inline void PairGranPlaneHistory::gather_pair(int i, int j, double rsq,
                                                                     double dx, double dy,
                                                                     bool touching,
                                                                     pd::StepInput &in)
{
  const double *radius = atom->radius, *rmass = atom->rmass;
  if (!(radius[i] > 0.0) || !(radius[j] > 0.0) || !(rsq > 0.0)) stop_on_bad_geometry(i, j);
  const double r = std::sqrt(rsq), dt = update->dt;
  double **v = atom->v, **omega = atom->omega;
  pd::PairGeometry &g = in.geometry;    // its energy flag is the step's
  g.ri = radius[i];
  g.rj = radius[j];
  g.delta = g.ri + g.rj - r;
  g.mean_mass = 0.5 * (rmass[i] + rmass[j]);
  g.dt = dt;
  in.nx = dx / r;
  in.ny = dy / r;
  in.vn = (v[j][0] - v[i][0]) * in.nx + (v[j][1] - v[i][1]) * in.ny;    // > 0 apart
  in.rot_i = omega[i][2] * dt;
  in.rot_j = omega[j][2] * dt;
  in.pair_key = pair_key(atom->tag[i], atom->tag[j]);
  in.touching = touching;
}

// Stops the run where a pair has no plane contact: a disc without a radius, or two discs without
// a direction between them.
[[gnu::noinline]] void PairGranPlaneHistory::stop_on_bad_geometry(int i, int j)
{
  const tagint *tag = atom->tag;
  const double ri = atom->radius[i], rj = atom->radius[j];
  double **x = atom->x;
  for (const int a : {i, j})
    if (!std::isfinite(x[a][0]) || !std::isfinite(x[a][1]))
      error->one(FLERR,
                 "Pair {}: atom {} is at ({}, {}): a force or fix made its position non-finite "
                 "before this pair style saw it (e.g. fix wall/gran with gamman 0 gives NaN "
                 "forces: give it a damping coefficient, or use fix wall/region or walls of "
                 "frozen discs)",
                 STYLE, tag[a], x[a][0], x[a][1]);
  if (!(ri > 0.0) || !(rj > 0.0))
    error->one(FLERR,
               "Pair {}: atom {} has radius {}: plane contacts need discs of positive "
               "radius (set ... diameter)",
               STYLE, ri > 0.0 ? tag[j] : tag[i], ri > 0.0 ? rj : ri);
  error->one(FLERR,
             "Pair {}: atoms {} and {} have coincident centres: the contact has no "
             "direction (two atoms created at the same place?)",
             STYLE, tag[i], tag[j]);
}

// Stops the run where a pair's step cannot be used, naming the cause and the cure.
[[gnu::noinline]] void PairGranPlaneHistory::stop_on(pd::StepProblem problem, int i, int j,
                                                     const pd::ContactState &state,
                                                     const pd::StepInput &in)
{
  using P = pd::StepProblem;
  const tagint *tag = atom->tag;
  const double ri = atom->radius[i], rj = atom->radius[j], delta = in.geometry.delta;
  if (problem == P::other_pair)
    // FixNeighHistory finds a pair's history by the atom IDs: renumbering atoms (delete_atoms
    // compress yes, reset_atoms id) hands it to whichever pair has the IDs now
    error->one(FLERR,
               "Pair {}: atoms {} and {} hold the contact history of another pair: atoms "
               "were renumbered while contacts carried history (delete_atoms with compress "
               "yes, reset_atoms id); use delete_atoms ... compress no, or renumber before "
               "contacts form",
               STYLE, tag[i], tag[j]);
  if (problem == P::misfit)
    error->one(FLERR,
               "Pair {}: the contact history of atoms {} and {} does not fit them (approach "
               "{:.6g} stored, {:.6g} now): atoms were moved by hand while in contact "
               "(displace_atoms, set ... x: move them with fix move or velocities), or "
               "approached by more than the skin in one step (a diverging run, or speeds too "
               "high for the timestep)",
               STYLE, tag[i], tag[j], state.delta, delta);
  if (problem == P::not_finite)
    error->one(FLERR,
               "Pair {}: the contact force between atoms {} and {} is not finite (overlap "
               "{:.6g}, radii {:.6g} {:.6g}): check the coefficients and the timestep",
               STYLE, tag[i], tag[j], delta, ri, rj);
  if (problem == P::too_deep)
    error->one(FLERR,
               "Pair {}: atoms {} and {} overlap by {:.6g}, more than the smaller radius "
               "{:.6g}: far outside the plane contact model, and a fast impact would pass "
               "the discs through each other. Reduce the timestep or the impact speed, or "
               "raise kn (compute pair entry 11 counts contacts clipped at the smaller "
               "radius before this)",
               STYLE, tag[i], tag[j], delta, std::min(ri, rj));
  if (problem == P::held_apart)
    error->one(FLERR,
               "Pair {}: bonded atoms {} and {} are {:.10g} apart beyond touching, more than "
               "the neighbor skin {:.10g}; the bond would be lost: increase the skin",
               STYLE, tag[i], tag[j], -delta, neighbor->skin);
}

// Stops the run where a contact force would throw a disc beyond the neighbor skin in one step:
// the run diverges at the next steps (LAMMPS would stop with "Lost atoms").
[[gnu::noinline]] void PairGranPlaneHistory::stop_on_flying(int i, int j,
                                                            const pd::ContactResult &res)
{
  const double m = std::min(atom->rmass[i], atom->rmass[j]), dt = update->dt;
  error->one(FLERR,
             "Pair {}: the contact force between atoms {} and {} ({:.6g} normal, {:.6g} "
             "tangential) moves the lighter disc by {:.6g} in one step, more than the neighbor "
             "skin {:.6g}: the timestep {:.6g} is far above the stable timestep of these "
             "coefficients (compute pair entry 6 estimates it); reduce the timestep or kn",
             STYLE, atom->tag[i], atom->tag[j], res.Fn, res.Fs,
             0.5 * std::hypot(res.Fn, res.Fs) * dt * dt / m, neighbor->skin, dt);
}

[[gnu::noinline]] void PairGranPlaneHistory::warn_clipped(int i, int j)
{
  warned_wide = true;
  error->warning(FLERR,
                 "Pair {}: contact region of atoms {} and {} reached the smaller radius "
                 "and was clipped there (parabolic gap no longer valid; compute pair "
                 "entry 11 counts such contacts and steps)",
                 STYLE, atom->tag[i], atom->tag[j]);
}

// The per-atom buffers of this step; returns whether it reports (reporting_step()): the
// statistics and the stable timestep estimate are reduced over ranks only then, and in between
// the cumulative totals accumulate locally.
bool PairGranPlaneHistory::begin_force_computation(int eflag)
{
  if (atom->nmax > nmax_stab) {
    nmax_stab = atom->nmax;
    memory->destroy(stab_rows);
    memory->destroy(contact_count);
    memory->create(stab_rows, nmax_stab * pd::disc_rows_size, "pair:stab_rows");
    memory->create(contact_count, nmax_stab, "pair:contact_count");
  }
  const bool report = reporting_step(eflag);
  if (report) stab_step = update->ntimestep;
  const int nclear = force->newton_pair ? atom->nlocal + atom->nghost : atom->nlocal;
  if (report) std::fill(stab_rows, stab_rows + nclear * pd::disc_rows_size, 0.0);
  if (report || damage) std::fill(contact_count, contact_count + nclear, 0.0);
  return report;
}

void PairGranPlaneHistory::end_force_computation(bool report, bool advancing, const double *stat)
{
  if (force->newton_pair && (report || damage)) {
    reverse_rows = report;    // the timestep rows travel only on steps that use them
    comm->reverse_comm(this);
  }
  if (damage) update_damage();
  record_statistics(stat, report, advancing);
}

// The force of the last step on the pair (i, j), evaluated again by the kernel that ran, with
// the coefficients it ran with; svector: Fn, Fs, M, width, tension fraction.
double PairGranPlaneHistory::single(int i, int j, int /*itype*/, int /*jtype*/, double rsq,
                                    double /*factor_coul*/, double factor_lj, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; ++k) svector[k] = 0.0;
  if (factor_lj == 0.0) return 0.0;    // excluded by special_bonds: no contact
  double energy = 0.0;
  pd::with_features(kernel_features(),
                    [&](auto features) { energy = single_with<decltype(features)>(i, j, rsq); });
  fforce = svector[0] / std::sqrt(rsq);    // force on i along x_i - x_j
  return energy;
}

template <class F> double PairGranPlaneHistory::single_with(int i, int j, double rsq)
{
  std::vector<double> history(size_history);
  pd::StepInput in;
  in.mode = pd::StepMode::report;
  in.check_history = false;
  in.geometry.energy = true;
  double **x = atom->x;
  const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1];
  const bool touching = history_of_pair(i, j, history.data());
  // not in the history (yet): an overlapping pair is a contact at first touch, as compute()
  // evaluates it (e.g. during setup, when history is not written)
  const double radsum = atom->radius[i] + atom->radius[j];
  if ((!touching && std::sqrt(rsq) >= radsum) || kernel_params.empty()) return 0.0;
  gather_pair(i, j, rsq, dx, dy, touching, in);
  const pd::ContactParams &ptype =
      kernel_params[atom->type[i] * (atom->ntypes + 1) + atom->type[j]];
  pd::ContactState state;
  const pd::ContactResult res = pd::step<F>(ptype, in, state, history.data()).result;
  svector[0] = res.Fn;
  svector[1] = res.Fs;
  svector[2] = res.M;
  svector[3] = res.width;
  svector[4] = res.width > 0 ? res.tension_width / res.width : 0.0;
  return res.energy;
}
