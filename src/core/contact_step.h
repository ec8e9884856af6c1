// One contact's step, history in and history out: what the adaptor calls for every pair of its
// neighbour list, for a bond the list has just dropped, and to report a pair's forces. It owns
// the contact's life: first touch, the checks that the history is this pair's, re-anchoring and
// the step's increments, the rule for a move between runs, the evaluation, what counts as a
// bond, and what is stored.
#pragma once

#include "history_layout.h"
#include "plane_contact.h"

#include <cmath>

namespace planedem {

enum class StepMode {
  advance,    // a timestep: re-anchor, add the step's increments, evaluate, store
  // the start of a run (LAMMPS setup): evaluate the stored step again, following a move made
  // between runs; store only contacts that start here
  setup,
  report    // evaluate the stored step again (the forces of the last step); store nothing
};

// Why a step's result cannot be used: the adaptor stops the run, naming the cause.
enum class StepProblem {
  none,
  other_pair,    // the history carries another pair's key: atoms were renumbered
  misfit,        // its approach differs from the pair's by more than max_jump: moved by hand
  not_finite,    // the forces are not finite
  too_deep,      // an overlap beyond the smaller radius, far outside the model
  held_apart     // the contact holds farther apart than max_gap
};

struct StepInput {
  PairGeometry geometry;              // the approach now
  double nx = 0.0, ny = 0.0;          // the n direction now
  double rot_i = 0.0, rot_j = 0.0;    // the elements' rotations over the step
  double vn = 0.0;               // normal relative speed, > 0 apart: a first touch's approach rate
  double pair_key = 0.0;         // the key the pair's history must carry
  double max_jump = HUGE_VAL;    // the largest change of approach one step can bring
  double max_gap = HUGE_VAL;     // the farthest beyond touching a contact may hold
  bool touching = false;         // the pair has a history
  // the history comes from the pair's own entry and must fit it (key, max_jump): false for a
  // copy that is known to be the pair's
  bool check_history = true;
  StepMode mode = StepMode::advance;
};

struct StepOutcome {
  ContactResult result;
  StepProblem problem = StepProblem::none;
  bool touching = false;    // the pair has a history after the step
  bool bond = false;        // a bond now: it can hold tension and has a region
  bool formed = false;      // a bond that formed in this step
};

// Between runs the pair can move only by hand (displace_atoms, set ... x, change_box ...
// remap): a move in no time, which the dashpots must not read as a rate. The stored approaches
// follow it; the springs see it. A turn of the line of centres is taken as the discs turning
// with it (displace_atoms ... rotate turns the positions, not the discs, whose turn the adaptor
// sees only through omega): a rigid rotation is no deformation of the contact. Returns whether
// the state changed.
inline bool follow_move_between_runs(ContactState &s, double delta, double radsum, double nx,
                                     double ny)
{
  const double jump = delta - s.delta;
  const bool moved = std::fabs(jump) > 1e-10 * radsum;
  const bool turned = std::fabs(s.nx * ny - s.ny * nx) > 1e-12 || s.nx * nx + s.ny * ny < 0.0;
  if (moved) {
    s.delta += jump;
    s.delta_prev += jump;
  }
  if (turned) {
    s.nx = nx;
    s.ny = ny;
  }
  return moved || turned;
}

namespace detail {

  template <class F>
  inline StepProblem problem_of(const ContactResult &res, double delta, double max_gap)
  {
    if (!std::isfinite(res.Fn) || !std::isfinite(res.Fs) || !std::isfinite(res.M))
      return StepProblem::not_finite;
    if (res.flags & (too_deep | beyond_validity)) return StepProblem::too_deep;
    if (res.alive && -delta > max_gap) return StepProblem::held_apart;
    return StepProblem::none;
  }

}    // namespace detail

namespace detail {

  // The evaluation and what follows it: what counts as a bond, what is stored. The result is
  // built in place (one step per pair: no copy of it, no coefficients copied unless resolved).
  template <class F>
  inline StepOutcome finish_step(const ContactParams &p, const StepInput &in, ContactState &s,
                                 double *history, bool was_bond)
  {
    const PairGeometry &g = in.geometry;
    const bool advancing = in.mode == StepMode::advance;
    StepOutcome out{evaluate<F>(p, g, s)};
    const ContactResult &res = out.result;
    out.problem = problem_of<F>(res, g.delta, in.max_gap);
    out.touching = in.touching;
    // a setup keeps the stored state of an existing contact: it is a bond as stored, and one
    // that forms only in the setup's evaluation (after a change of timestep or coefficients)
    // forms at the first step
    const bool counts_now = advancing || !in.touching;
    out.bond = F::cohesion && can_bond(p) && (counts_now ? res.width > 0.0 : was_bond);
    out.formed = out.bond && !was_bond && counts_now;
    if (in.mode == StepMode::report) return out;
    if (advancing && !res.alive) {
      out.touching = false;
      for (int k = 0; k < state_size(F::tangential, F::cohesion); ++k) history[k] = 0.0;
    } else if (res.alive && (advancing || !in.touching)) {
      // setup: a pair that touches now starts its contact here (nothing is advanced; the first
      // step accumulates from this state, and run 0 again re-evaluates it)
      pack<F::tangential, F::cohesion>(s, history);
      out.touching = true;
    }
    return out;
  }

  inline StepOutcome refused(StepProblem problem)
  {
    StepOutcome out;
    out.problem = problem;
    out.touching = true;
    return out;
  }

}    // namespace detail

// One step of the contact whose history (in the layout of F) is `history`, with the type pair's
// kernel coefficients `ptype`. `s` is scratch that holds the contact's state on return (one
// state serves every contact: nothing is constructed per pair).
// Always inlined into the adaptor's force loop: left to the compiler's heuristics it stayed a
// call per pair (+15-20% pair time on bench/compare.py).
template <class F>
[[gnu::always_inline]] inline StepOutcome step(const ContactParams &ptype, const StepInput &in,
                                               ContactState &s, double *history)
{
  const PairGeometry &g = in.geometry;
  if (!in.touching) {
    s = first_touch(in.nx, in.ny, g.delta, in.vn, g.dt);
    s.pair_key = in.pair_key;
  } else {
    unpack_into<F::tangential, F::cohesion>(history, s);
    if (in.check_history) {
      // the history is found by the atom IDs: renumbering hands it to whichever pair has them
      if (s.pair_key != in.pair_key) return detail::refused(StepProblem::other_pair);
      // it is the last step's: its approach differs from the pair's by one step's motion. In a
      // step, discs that moved apart by more than that are torn apart (the list keeps them up
      // to its cutoff): only a move between runs, or an approach, is not the motion of a step
      const double jump = g.delta - s.delta;    // > 0: closer
      const bool torn = in.mode == StepMode::advance && jump < 0.0;
      if (std::fabs(jump) > in.max_jump && !torn) return detail::refused(StepProblem::misfit);
    }
    if (in.mode == StepMode::advance)
      advance<F>(ptype, g.ri, g.rj, s, in.rot_i, in.rot_j, in.nx, in.ny);
    else if (follow_move_between_runs(s, g.delta, g.ri + g.rj, in.nx, in.ny) &&
             in.mode == StepMode::setup)
      pack<F::tangential, F::cohesion>(s, history);
  }
  const bool was_bond = in.touching && !s.region.empty();
  if (ptype.modulus > 0.0)
    return detail::finish_step<F>(at_radii(ptype, g.ri, g.rj), in, s, history, was_bond);
  return detail::finish_step<F>(ptype, in, s, history, was_bond);
}

}    // namespace planedem
