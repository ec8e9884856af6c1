// Fuzz driver of the contact-law core: seeded random trajectories over all 16 feature sets and
// both rolling settings, ordinary and extreme (weak contacts with large tensile stretch, radius
// ratios up to 1:20, turns up to 0.2 rad per step), a quarter of them with moment work
// (virtual_work.h: the cap and the reference apply to the others), checking at every evaluation
//   - finite outputs and state;
//   - angular momentum: T_i + T_j = (r'_i + r'_j) F_s, with r'_i + r'_j the centre distance;
//   - swap symmetry: the same contact seen from j gives the same forces, mirrored;
//   - idempotence: evaluating again from the returned state changes nothing;
//   - the resultant cap |F_s| <= c b + mu (F_n + T b_tension);
//   - stored energy >= 0, dissipation >= 0;
// and on a sample of evaluations the agreement of F_n, F_s and M with an independent
// long-double point-wise reference (pointwise_reference.h) to 1e-6 of the force scale.
//
//   fuzz_contact [--evaluations N] [--seed S] [--reference-every K]
// prints a summary, a digest of every result and state (FNV-1a over their bits: two builds of
// the law that print the same digest computed the same numbers, which guards a refactoring
// bitwise) and "N passed, M failed" (trajectories); exit status 1 on any failure.
#include "driver.h"
#include "plane_contact.h"
#include "pointwise_reference.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

using namespace planedem;

namespace {

struct Options {
  long evaluations = 200000;
  std::uint64_t seed = 1;
  int reference_every = 50;
};

struct Tally {
  long evaluations = 0, references = 0, trajectories = 0, failed_trajectories = 0;
  long overflow = 0, too_wide = 0;
  double worst_fn = 0, worst_fs = 0, worst_m = 0;    // reference errors / scale
  int reported = 0;
  std::uint64_t digest = 14695981039346656037ULL;    // FNV-1a offset basis

  void hash(const void *data, std::size_t n)
  {
    const auto *b = static_cast<const unsigned char *>(data);
    for (std::size_t k = 0; k < n; ++k) digest = (digest ^ b[k]) * 1099511628211ULL;
  }
};

struct Trajectory {
  ContactParams p;
  double ri, rj, mass, dt;
  int features;    // bits: damping, cohesion, tangential, plastic
  bool extreme;
  int steps;
  // kinematics: delta(k) = d0 + amp sin(w k + ph) + drift k; rotations per step
  double d0, amp, w, ph, drift, rot_common, rot_rel, rot_noise;
};

Trajectory random_trajectory(std::mt19937_64 &rng)
{
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto logu = [&](double a, double b) { return a * std::pow(b / a, U(rng)); };
  Trajectory t;
  t.features = static_cast<int>(rng() % 16);
  t.extreme = U(rng) < 0.3;
  t.ri = logu(1e-3, 5e-2);
  t.rj = t.ri * logu(1.0, t.extreme ? 20.0 : 3.0);
  if (U(rng) < 0.5) std::swap(t.ri, t.rj);
  const double rmin = std::min(t.ri, t.rj);
  t.mass = 2600.0 * 3.14159 * t.ri * t.rj;
  t.p.kn = t.extreme ? logu(1e5, 1e7) : logu(1e7, 1e11);
  t.p.ks = t.p.kn * logu(0.1, 1.0);
  t.p.mu = U(rng);
  // tensile strength as a stretch T / kn: from a small fraction of the disc to beyond its size
  const double stretch = t.extreme ? rmin * logu(0.1, 10.0) : rmin * logu(1e-5, 1e-2);
  t.p.tension = U(rng) < 0.2 ? 0.0 : t.p.kn * stretch;
  t.p.cohesion = t.p.tension * logu(0.1, 2.0);
  t.p.rolling = U(rng) < 0.8;
  t.p.zeta_n = U(rng) < 0.2 ? 0.0 : logu(0.01, 1.5);
  t.p.zeta_s = U(rng) < 0.2 ? 0.0 : logu(0.01, 1.5);
  // timestep: a fraction of the pair's period over a typical width
  const double period = std::sqrt(t.mass / (t.p.kn * rmin));
  t.dt = period * logu(1e-3, 0.2);
  t.steps = 20 + static_cast<int>(rng() % 400);
  const double depth = rmin * logu(1e-6, t.extreme ? 0.2 : 0.02);
  t.d0 = depth * (U(rng) - 0.2);
  t.amp = depth * U(rng);
  t.w = logu(1e-3, 1.0);
  t.ph = 6.2831853 * U(rng);
  t.drift = depth * (U(rng) - 0.5) * 2.0 / t.steps;
  const double turn = t.extreme ? logu(1e-6, 0.2) : logu(1e-8, 1e-2);
  t.rot_common = turn * (U(rng) - 0.5);
  t.rot_rel = turn * (U(rng) - 0.5);
  t.rot_noise = turn * U(rng);
  t.p.moment_work = U(rng) < 0.25;    // drawn last: the other draws are those of before
  return t;
}

bool finite_state(const ContactState &s)
{
  double h[full_state_size];
  pack<true, true>(s, h);
  for (double v : h)
    if (!std::isfinite(v)) return false;
  return true;
}

struct Check {
  Tally &tally;
  const Trajectory &t;
  int step;
  bool ok = true;
  void fail(const char *what, double a, double b)
  {
    ok = false;
    if (tally.reported < 12) {
      ++tally.reported;
      std::printf("FAIL %s: %.17g vs %.17g (features %d extreme %d step %d ri %.3g rj %.3g kn "
                  "%.3g T %.3g dt %.3g)\n",
                  what, a, b, t.features, t.extreme, step, t.ri, t.rj, t.p.kn, t.p.tension, t.dt);
    }
  }
};

template <class F>
void check_evaluation(const Trajectory &t, const PairGeometry &g, const ContactState &before,
                      ContactState &s, const ContactResult &r, bool with_reference, Check &c)
{
  const double scaleF = std::fabs(r.Fn) + std::fabs(r.Fs) + 1e-300;
  const double outs[] = {
      r.Fn,       r.Fs,    r.M,   r.Ti, r.Tj, r.energy, r.dissipated_damping, r.dissipated_slip,
      r.released, r.width, r.work};
  for (double v : outs)
    if (!std::isfinite(v)) c.fail("non-finite output", v, 0);
  if (!finite_state(s)) c.fail("non-finite state", 0, 0);
  {
    double h[full_state_size];
    pack<true, true>(s, h);
    c.tally.hash(outs, sizeof(outs));
    c.tally.hash(&r.flags, sizeof(r.flags));
    c.tally.hash(h, sizeof(h));
  }
  if (r.flags & too_deep) return;
  if (r.flags & region_overflow) ++c.tally.overflow;
  if (r.flags & too_wide) ++c.tally.too_wide;

  // angular momentum
  const double dist = t.ri + t.rj - g.delta;
  if (std::fabs(r.Ti + r.Tj - dist * r.Fs) >
      1e-12 * (std::fabs(r.Fs) * dist + std::fabs(r.M)) + 1e-300)
    c.fail("angular momentum", r.Ti + r.Tj, dist * r.Fs);

  // idempotence
  {
    ContactState again = s;
    const ContactResult r2 = evaluate<F>(t.p, g, again);
    if (r2.Fn != r.Fn || r2.Fs != r.Fs || r2.M != r.M || again.region.n != s.region.n)
      c.fail("idempotence (Fn)", r2.Fn, r.Fn);
    double ha[full_state_size], hb[full_state_size];
    pack<true, true>(again, ha);
    pack<true, true>(s, hb);
    for (int k = 0; k < full_state_size; ++k)
      if (ha[k] != hb[k]) c.fail("idempotence (state)", ha[k], hb[k]);
  }

  // swap symmetry: j's view of the state the step started from
  {
    ContactState mirrored = before;
    swap_view(mirrored);
    PairGeometry gj = g;
    std::swap(gj.ri, gj.rj);
    const ContactResult rj = evaluate<F>(t.p, gj, mirrored);
    const double tol = 1e-7 * (scaleF + r.width * (t.p.kn * 1e-12));
    if (std::fabs(rj.Fn - r.Fn) > tol) c.fail("swap Fn", rj.Fn, r.Fn);
    if (std::fabs(rj.Fs - r.Fs) > tol) c.fail("swap Fs", rj.Fs, r.Fs);
    const double ext =
        std::max(std::fabs(region_in_plane(s).lo()), std::fabs(region_in_plane(s).hi()));
    if (std::fabs(rj.M + r.M) > tol * (ext + r.width)) c.fail("swap M", -rj.M, r.M);
  }

  // moment work changes a bond's F_s at first order in its turns (virtual_work.h): the cap and
  // the paper's integrals hold for the others
  const bool papers = !(F::cohesion && t.p.moment_work && can_bond(t.p));

  // resultant cap
  if constexpr (F::tangential) {
    const double coh = F::cohesion ? t.p.cohesion : 0.0;
    const double T = F::cohesion ? t.p.tension : 0.0;
    const double bound = coh * r.width + t.p.mu * (r.Fn + T * r.tension_width);
    if (papers && std::fabs(r.Fs) > std::max(bound, 0.0) + 1e-9 * (scaleF + coh * r.width))
      c.fail("|Fs| above the cap", std::fabs(r.Fs), bound);
  }
  const double energy_tol = 1e-9 * (std::fabs(r.energy) + scaleF * (r.width + 1e-300));
  if (r.energy < -energy_tol) c.fail("negative energy", r.energy, 0);
  if (r.dissipated_damping < -energy_tol) c.fail("negative damping work", r.dissipated_damping, 0);
  if (r.dissipated_slip < -energy_tol) c.fail("negative slip work", r.dissipated_slip, 0);

  if (!with_reference || s.region.empty() || !papers) return;
  ++c.tally.references;
  const pointwise::Output ref =
      pointwise::integrate(test_support::pointwise_input<F>(t.p, g, before, s, r));
  const double scale = static_cast<double>(ref.scale) + 1e-300;
  const double scale_m = static_cast<double>(ref.scale_m) + 1e-300;
  const double efn = std::fabs(r.Fn - static_cast<double>(ref.Fn)) / scale;
  const double efs = std::fabs(r.Fs - static_cast<double>(ref.Fs)) / scale;
  const double em = std::fabs(r.M - static_cast<double>(ref.M)) / scale_m;
  c.tally.worst_fn = std::max(c.tally.worst_fn, efn);
  c.tally.worst_fs = std::max(c.tally.worst_fs, efs);
  c.tally.worst_m = std::max(c.tally.worst_m, em);
  if (efn > 1e-6) c.fail("reference Fn", r.Fn, static_cast<double>(ref.Fn));
  if (efs > 1e-6) c.fail("reference Fs", r.Fs, static_cast<double>(ref.Fs));
  if (em > 1e-6) c.fail("reference M", r.M, static_cast<double>(ref.M));
}

template <class F>
void run(const Trajectory &t, std::mt19937_64 &rng, const Options &opt, Tally &tally)
{
  std::normal_distribution<double> N(0.0, 1.0);
  PairGeometry g;
  g.ri = t.ri;
  g.rj = t.rj;
  g.mean_mass = t.mass;
  g.dt = t.dt;
  ContactState s;
  bool started = false;
  bool ok = true;
  const double rmin = std::min(t.ri, t.rj);
  for (int k = 0; k < t.steps && tally.evaluations < opt.evaluations; ++k) {
    const double delta =
        std::min(t.d0 + t.amp * std::sin(t.w * k + t.ph) + t.drift * k, 0.3 * rmin);
    const double dti = t.rot_common + 0.5 * t.rot_rel + t.rot_noise * N(rng);
    const double dtj = t.rot_common - 0.5 * t.rot_rel + t.rot_noise * N(rng);
    if (!started) {
      if (delta <= 0.0) continue;
      s = first_touch(1.0, 0.0, delta - std::fabs(t.amp * t.w) - 1e-3 * delta);
      started = true;
    } else {
      advance<F>(t.p, g.ri, g.rj, s, dti, dtj, 1.0, 0.0);
    }
    const ContactState before = s;
    g.delta = delta;
    const ContactResult r = evaluate<F>(t.p, g, s);
    ++tally.evaluations;
    Check c{tally, t, k};
    check_evaluation<F>(t, g, before, s, r, tally.evaluations % opt.reference_every == 0, c);
    ok = ok && c.ok;
    if (!r.alive) started = false;
  }
  ++tally.trajectories;
  if (!ok) ++tally.failed_trajectories;
}

template <bool D, bool C, bool T, bool P>
void dispatch4(const Trajectory &t, std::mt19937_64 &rng, const Options &o, Tally &tally)
{
  run<Features<D, C, T, P>>(t, rng, o, tally);
}

void dispatch(const Trajectory &t, std::mt19937_64 &rng, const Options &o, Tally &tally)
{
  switch (t.features) {
#define PLANEDEM_CASE(n)                                                                           \
  case n:                                                                                          \
    dispatch4<(n & 1) != 0, (n & 2) != 0, (n & 4) != 0, (n & 8) != 0>(t, rng, o, tally);           \
    break;
    PLANEDEM_CASE(0)
    PLANEDEM_CASE(1)
    PLANEDEM_CASE(2)
    PLANEDEM_CASE(3)
    PLANEDEM_CASE(4)
    PLANEDEM_CASE(5)
    PLANEDEM_CASE(6)
    PLANEDEM_CASE(7)
    PLANEDEM_CASE(8)
    PLANEDEM_CASE(9) PLANEDEM_CASE(10) PLANEDEM_CASE(11) PLANEDEM_CASE(12) PLANEDEM_CASE(13)
        PLANEDEM_CASE(14) PLANEDEM_CASE(15)
#undef PLANEDEM_CASE
  }
}

}    // namespace

int main(int argc, char **argv)
{
  Options opt;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--evaluations"))
      opt.evaluations = std::atol(argv[a + 1]);
    else if (!std::strcmp(argv[a], "--seed"))
      opt.seed = std::strtoull(argv[a + 1], nullptr, 10);
    else if (!std::strcmp(argv[a], "--reference-every"))
      opt.reference_every = std::max(1, std::atoi(argv[a + 1]));
    else {
      std::fprintf(stderr, "usage: %s [--evaluations N] [--seed S] [--reference-every K]\n",
                   argv[0]);
      return 2;
    }
  }
  std::mt19937_64 rng(opt.seed);
  Tally tally;
  while (tally.evaluations < opt.evaluations) dispatch(random_trajectory(rng), rng, opt, tally);
  std::printf("fuzz_contact: seed %" PRIu64 ", %ld evaluations in %ld trajectories, %ld compared "
              "with the point-wise reference\n",
              opt.seed, tally.evaluations, tally.trajectories, tally.references);
  std::printf("worst reference error / force scale: Fn %.3g, Fs %.3g, M %.3g\n", tally.worst_fn,
              tally.worst_fs, tally.worst_m);
  std::printf("region overflow in %ld evaluations, region clipped at r_min in %ld\n",
              tally.overflow, tally.too_wide);
  std::printf("digest of the results: %016" PRIx64 "\n", tally.digest);
  std::printf("%ld passed, %ld failed\n", tally.trajectories - tally.failed_trajectories,
              tally.failed_trajectories);
  return tally.failed_trajectories == 0 ? 0 : 1;
}
