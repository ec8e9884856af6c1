// One contact's step (contact_step.h): a move between runs that the dashpots do not read as a
// rate (against the 3/2-power law of a contact at rest), the rule itself, setup and report never
// changing the history, a bond formed on first touch when cohesive, the checks of the history
// and the clearing of a separated contact.
#include "contact_step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace planedem;

namespace {

using Damped = Features<true, false, false, true>;    // dashpots only
using Full = Features<true, true, true, true>;
using NoCohesion = Features<true, false, true, true>;

const double radius = 0.01, kappa = 2.0 / radius, pair_key = 42.0;

StepInput input_at(double delta, StepMode mode, bool touching)
{
  StepInput in;
  in.geometry.ri = in.geometry.rj = radius;
  in.geometry.mean_mass = 0.3;
  in.geometry.dt = 1e-6;
  in.geometry.delta = delta;
  in.nx = 1.0;
  in.ny = 0.0;
  in.pair_key = pair_key;
  in.touching = touching;
  in.mode = mode;
  return in;
}

// F_n of a central contact at rest (no dashpot force): the 3/2-power law
double at_rest(double kn, double delta)
{
  return 4.0 / 3.0 * kn * std::sqrt(2.0 / kappa) * std::pow(delta, 1.5);
}

double rel(double a, double b)
{
  return std::fabs(a - b) / std::fabs(b);
}

bool same_history(const double *a, const double *b)
{
  return std::memcmp(a, b, sizeof(double) * full_state_size) == 0;
}

}    // namespace

// A contact at rest is moved by hand between runs (the approach changes in no time): the
// springs see the move, the dashpots do not read it as a rate, in the report, in the setup
// (which stores the moved approaches, both of them) and in the first step of the next run.
// Without the rule the dashpot would add eta * jump / dt, a thousand times the spring force.
TEST(ContactStep, AMoveBetweenRunsIsNotReadAsARate)
{
  ContactParams p;
  p.kn = 1e8;
  p.zeta_n = 0.5;
  const double d0 = std::ldexp(1.0, -17), d1 = 1.5 * d0;    // exact in binary: no round-off
  double h[full_state_size] = {};
  ContactState s;
  StepOutcome o = step<Damped>(p, input_at(d0, StepMode::advance, false), s, h);
  ASSERT_TRUE(o.touching);
  for (int k = 0; k < 3; ++k) o = step<Damped>(p, input_at(d0, StepMode::advance, true), s, h);
  EXPECT_LT(rel(o.result.Fn, at_rest(p.kn, d0)), 1e-12);
  double before[full_state_size];
  std::copy(h, h + full_state_size, before);
  o = step<Damped>(p, input_at(d1, StepMode::report, true), s, h);
  EXPECT_LT(rel(o.result.Fn, at_rest(p.kn, d1)), 1e-12);
  EXPECT_TRUE(same_history(h, before));    // a report stores nothing
  o = step<Damped>(p, input_at(d1, StepMode::setup, true), s, h);
  EXPECT_LT(rel(o.result.Fn, at_rest(p.kn, d1)), 1e-12);
  const ContactState stored = unpack<Damped::tangential, Damped::cohesion>(h);
  EXPECT_EQ(stored.delta, d1);
  EXPECT_EQ(stored.delta_prev, d1);
  o = step<Damped>(p, input_at(d1, StepMode::advance, true), s, h);
  EXPECT_LT(rel(o.result.Fn, at_rest(p.kn, d1)), 1e-12);
  EXPECT_EQ(o.problem, StepProblem::none);
}

// The rule itself: a change of approach below 1e-10 of the radius sum is round-off, not a move;
// a move shifts the approach now and one step before alike.
TEST(ContactStep, FollowMoveBetweenRunsShiftsBothApproaches)
{
  ContactState s;
  s.delta = 1e-5;
  s.delta_prev = 0.75e-5;
  s.nx = 1.0;
  EXPECT_FALSE(follow_move_between_runs(s, 1e-5 + 1e-13, 0.02, 1.0, 0.0));
  EXPECT_EQ(s.delta, 1e-5);
  EXPECT_EQ(s.delta_prev, 0.75e-5);
  EXPECT_TRUE(follow_move_between_runs(s, 1.25e-5, 0.02, 1.0, 0.0));
  EXPECT_DOUBLE_EQ(s.delta, 1.25e-5);
  EXPECT_DOUBLE_EQ(s.delta_prev, 1e-5);
}

// A turn of the line of centres between runs is the discs turning with it: the stored n axis
// becomes the current one, so that the next step sees no turn of the n axis. A turn of round-off
// size is not a move.
TEST(ContactStep, FollowMoveBetweenRunsTakesATurnOfTheLineOfCentresAsRigid)
{
  ContactState s;
  s.delta = 1e-5;
  s.delta_prev = 1e-5;
  s.nx = 1.0;
  s.ny = 0.0;
  EXPECT_FALSE(follow_move_between_runs(s, 1e-5, 0.02, std::cos(1e-14), std::sin(1e-14)));
  EXPECT_EQ(s.ny, 0.0);
  for (const double turn : {1e-6, 0.0175, 1.5, -3.0}) {
    s.nx = 1.0;
    s.ny = 0.0;
    EXPECT_TRUE(follow_move_between_runs(s, 1e-5, 0.02, std::cos(turn), std::sin(turn))) << turn;
    EXPECT_EQ(s.nx, std::cos(turn)) << turn;
    EXPECT_EQ(s.ny, std::sin(turn)) << turn;
    EXPECT_EQ(s.delta, 1e-5) << turn;
  }
}

// Along a random path of a bond (pressed, pulled into tension, bent and sheared), a report and
// a setup at the stored approach never change the history, and give the same forces, nor does a
// setup with other coefficients and another timestep; a report of a pair without a history
// stores nothing either.
TEST(ContactStep, SetupAndReportNeverChangeTheHistory)
{
  ContactParams p;
  p.kn = 1e8, p.ks = 4e7, p.mu = 0.5, p.cohesion = 1e4, p.tension = 1e4, p.zeta_n = 0.3;
  p.zeta_s = 0.2;
  std::mt19937_64 rng(54);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double h[full_state_size] = {}, before[full_state_size];
  ContactState s;
  bool touching = false;
  int compared = 0;
  for (int k = 0; k < 300; ++k) {
    const double delta = 1e-5 * std::sin(0.05 * k) + 2e-6 * U(rng);
    StepInput in = input_at(delta, StepMode::advance, touching);
    in.rot_i = 1e-4 * U(rng);
    in.rot_j = 1e-4 * U(rng);
    touching = step<Full>(p, in, s, h).touching;
    if (!touching) continue;
    std::copy(h, h + full_state_size, before);
    const StepOutcome report = step<Full>(p, input_at(delta, StepMode::report, true), s, h);
    EXPECT_TRUE(same_history(h, before)) << k;
    const StepOutcome setup = step<Full>(p, input_at(delta, StepMode::setup, true), s, h);
    EXPECT_TRUE(same_history(h, before)) << k;
    EXPECT_EQ(report.result.Fn, setup.result.Fn) << k;
    EXPECT_EQ(report.result.Fs, setup.result.Fs) << k;
    EXPECT_EQ(report.result.M, setup.result.M) << k;
    EXPECT_TRUE(setup.touching);
    ++compared;
  }
  EXPECT_GT(compared, 100);
  // between runs the coefficients and the timestep may change: a setup evaluates with them and
  // keeps the stored state
  ASSERT_TRUE(touching);
  const double stored_delta = unpack<true, true>(h).delta;
  ContactParams changed = p;
  changed.kn *= 2.0;
  changed.tension *= 0.5;
  StepInput later = input_at(stored_delta, StepMode::setup, true);
  later.geometry.dt *= 3.0;
  std::copy(h, h + full_state_size, before);
  const StepOutcome setup = step<Full>(changed, later, s, h);
  EXPECT_TRUE(setup.touching);
  EXPECT_TRUE(same_history(h, before));
  double none[full_state_size] = {};
  const StepOutcome o = step<Full>(p, input_at(1e-6, StepMode::report, false), s, none);
  EXPECT_FALSE(o.touching);
  EXPECT_GT(o.result.Fn, 0.0);
  for (double v : none) EXPECT_EQ(v, 0.0);
}

// A cohesive pair that touches forms a bond at once, in a step or in a setup, with the pair's
// key in its new history; it is not formed again later. No bond without a tensile strength or
// with cohesion compiled out.
TEST(ContactStep, ABondFormsOnFirstTouchWhenCohesive)
{
  ContactParams p;
  p.kn = 1e8, p.ks = 4e7, p.mu = 0.5, p.cohesion = 1e4, p.tension = 1e4;
  const double delta = 1e-6, width = 2.0 * std::sqrt(2.0 * delta / kappa);
  for (StepMode mode : {StepMode::advance, StepMode::setup}) {
    double h[full_state_size] = {};
    ContactState s;
    StepOutcome o = step<Full>(p, input_at(delta, mode, false), s, h);
    EXPECT_TRUE(o.touching);
    EXPECT_TRUE(o.bond);
    EXPECT_TRUE(o.formed);
    EXPECT_LT(rel(o.result.width, width), 1e-12);
    const ContactState stored = unpack<true, true>(h);
    EXPECT_EQ(stored.pair_key, pair_key);
    EXPECT_LT(rel(stored.region.width(), width), 1e-12);
    o = step<Full>(p, input_at(delta, mode, true), s, h);
    EXPECT_TRUE(o.bond);
    EXPECT_FALSE(o.formed);
  }
  double h[full_state_size] = {};
  ContactState s;
  StepOutcome o = step<NoCohesion>(p, input_at(delta, StepMode::advance, false), s, h);
  EXPECT_TRUE(o.touching);
  EXPECT_FALSE(o.bond);
  EXPECT_FALSE(o.formed);
  p.tension = 0.0;    // shear cohesion alone
  double h2[full_state_size] = {};
  o = step<Full>(p, input_at(delta, StepMode::advance, false), s, h2);
  EXPECT_TRUE(o.touching);
  EXPECT_FALSE(o.bond);
}

// The checks of the history: another pair's key, an approach that jumped farther than one step
// can move it (both unless the copy is known to be the pair's), a contact held farther apart than
// the neighbour list reaches, and one beyond the model's validity; a contact that separated
// clears its history.
TEST(ContactStep, TheChecksOfTheHistoryAndItsEnd)
{
  ContactParams p;
  p.kn = 1e8, p.cohesion = 1e4, p.tension = 1e4;
  double h[full_state_size] = {}, before[full_state_size];
  ContactState s;
  ASSERT_TRUE(step<Full>(p, input_at(1e-5, StepMode::advance, false), s, h).touching);
  std::copy(h, h + full_state_size, before);
  StepInput in = input_at(1e-5, StepMode::advance, true);
  in.pair_key = 43.0;
  StepOutcome o = step<Full>(p, in, s, h);
  EXPECT_EQ(o.problem, StepProblem::other_pair);
  EXPECT_TRUE(same_history(h, before));
  in = input_at(2e-5, StepMode::advance, true);
  in.max_jump = 5e-6;
  EXPECT_EQ(step<Full>(p, in, s, h).problem, StepProblem::misfit);
  EXPECT_TRUE(same_history(h, before));
  // apart by more than one step can move: a hand move between runs, a tear within a step
  double torn[full_state_size];
  std::copy(before, before + full_state_size, torn);
  in = input_at(-1e-5, StepMode::setup, true);
  in.max_jump = 5e-6;
  EXPECT_EQ(step<Full>(p, in, s, torn).problem, StepProblem::misfit);
  in.mode = StepMode::advance;
  EXPECT_EQ(step<Full>(p, in, s, torn).problem, StepProblem::none);
  in.check_history = false;
  in.pair_key = 43.0;
  EXPECT_EQ(step<Full>(p, in, s, h).problem, StepProblem::none);
  // pulled to 1e-7 apart, within the bond's stretch T / kn = 1e-4: held farther than 1e-8
  in = input_at(-1e-7, StepMode::advance, true);
  in.max_gap = 1e-8;
  o = step<Full>(p, in, s, h);
  EXPECT_TRUE(o.result.alive);
  EXPECT_EQ(o.problem, StepProblem::held_apart);
  EXPECT_EQ(step<Full>(p, input_at(1.5 * radius, StepMode::report, true), s, h).problem,
            StepProblem::too_deep);
  // without cohesion, separated: the history is cleared
  p.cohesion = p.tension = 0.0;
  double g[full_state_size] = {};
  ASSERT_TRUE(step<NoCohesion>(p, input_at(1e-6, StepMode::advance, false), s, g).touching);
  o = step<NoCohesion>(p, input_at(-1e-6, StepMode::advance, true), s, g);
  EXPECT_FALSE(o.touching);
  for (double v : g) EXPECT_EQ(v, 0.0);
}
