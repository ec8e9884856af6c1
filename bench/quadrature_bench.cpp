// Exact integration against N-point quadrature at equal cost (issue 10): the core's kernel
// (src/core, piecewise polynomials over the contact region between its root-found break
// points) against the same law on N midpoint elements with their own state, as PFC's flat joint
// does (support/quadrature_law.h), both driven along the same deterministic trajectory:
//   compressed  an unbonded contact pressed in while it rolls and shears below the cap
//   broken      a bond pulled and bent until its tension side has broken part of the way
//   sliding     an unbonded contact sheared past the friction cap into gross sliding
// For each N the errors in F_n, F_s and M against the kernel, at the end of the path and the
// largest over it, relative to the force scale (the largest |F_n| + |F_s| of the path; for M
// that times the interface half-length L); the kernel's own error against the long-double
// point-wise reference (support/pointwise_reference.h, 65536 midpoints per piece of the
// region, Richardson-extrapolated with 32768, on every 10th step and the last), relative to
// that reference's own scale (the integral of |f_n| + |f_s|); and the cost of one step
// (advance + evaluate) in ns: the whole path repeated for about 10 ms, in R rounds that time
// every variant in turn (all see the same load of a shared machine); best, median and worst.
//
//   quadrature_bench [--repeats R (rounds, default 21)] [--quick]
// prints a table and `row ...` lines for bench/quadrature.py.
#include "driver.h"
#include "plane_contact.h"
#include "pointwise_reference.h"
#include "quadrature_law.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <vector>

using namespace planedem;

namespace {

volatile double sink = 0.0;

struct Step {
  double delta, rot_i, rot_j;
};

struct Scenario {
  const char *name;
  ContactParams p;
  double r = 0.01;
  std::vector<Step> path;
};

// the three loading paths; discs of radius 1 cm, kn = 1e10 Pa/m, ks = kn / 2, mu = 0.5
std::vector<Scenario> scenarios()
{
  std::vector<Scenario> out;
  ContactParams base;
  base.kn = 1e10;
  base.ks = 5e9;
  base.mu = 0.5;
  {    // pressed from 2e-6 to 1e-5 m, rolled by 0.02 rad (relative), sheared by 1.5e-4 rad
    Scenario s{"compressed", base, 0.01, {}};
    const int n = 100;
    for (int k = 0; k < n; ++k) {
      const double d = 2e-6 + 8e-6 * k / (n - 1);
      const double rel = k ? 0.02 / (n - 1) : 0.0, com = k ? 1.5e-4 / (n - 1) : 0.0;
      s.path.push_back({d, com + 0.5 * rel, com - 0.5 * rel});
    }
    out.push_back(s);
  }
  {    // bonded at 1e-5 m, pulled back to 2e-6 m and bent by 0.01 rad: T = kn x 3e-6 m
    Scenario s{"broken", base, 0.01, {}};
    s.p.tension = s.p.cohesion = 3e4;
    const int n = 150;
    for (int k = 0; k < n; ++k) {
      const double d = 1e-5 - 8e-6 * k / (n - 1);
      const double rel = k ? 0.01 / (n - 1) : 0.0, com = k ? 1e-4 / (n - 1) : 0.0;
      s.path.push_back({d, com + 0.5 * rel, com - 0.5 * rel});
    }
    out.push_back(s);
  }
  {    // held at 1e-5 m, both discs turned the same way by 1e-3 rad (and 0.005 relative)
    Scenario s{"sliding", base, 0.01, {}};
    const int n = 100;
    for (int k = 0; k < n; ++k) {
      const double rel = k ? 0.005 / (n - 1) : 0.0, com = k ? 1e-3 / (n - 1) : 0.0;
      s.path.push_back({1e-5, com + 0.5 * rel, com - 0.5 * rel});
    }
    out.push_back(s);
  }
  return out;
}

struct Trace {
  std::vector<double> Fn, Fs, M;
  double L = 0.0;                              // largest |x| of the region over the path
  double ref_fn = 0, ref_fs = 0, ref_m = 0;    // the kernel against the point-wise reference
  int sliding_steps = 0;                       // steps in gross sliding
  double width_first = 0, width_last = 0;      // region width at the first and the last step
};

using Unbonded = Features<false, false, true, true>;
using Bonded = Features<false, true, true, true>;

// The kernel along the path; every `reference_every`-th step (and the last) also against the
// long-double point-wise reference with `per_piece` midpoints per piece of the region.
// the pair of a scenario: two equal discs of unit mean mass, dt 1e-6 s
PairGeometry geometry_of(const Scenario &sc, bool energy)
{
  PairGeometry g;
  g.ri = g.rj = sc.r;
  g.mean_mass = 1.0;
  g.dt = 1e-6;
  g.energy = energy;
  return g;
}

template <class F>
Trace run_exact(const Scenario &sc, int reference_every, int per_piece, bool energy = false)
{
  Trace tr;
  PairGeometry g = geometry_of(sc, energy);
  ContactState s;
  const int n = static_cast<int>(sc.path.size());
  for (int k = 0; k < n; ++k) {
    const Step &st = sc.path[k];
    if (k == 0)
      s = first_touch(1.0, 0.0, st.delta);
    else
      advance<F>(sc.p, g.ri, g.rj, s, st.rot_i, st.rot_j, 1.0, 0.0);
    const ContactState before = s;
    g.delta = st.delta;
    const ContactResult r = evaluate<F>(sc.p, g, s);
    if (s.normal[0] != 0.0 || s.normal[1] != 0.0 || s.normal[2] != 0.0) {
      std::fprintf(stderr, "%s: the contact rolled off its width (outside the comparison)\n",
                   sc.name);
      std::exit(1);
    }
    tr.Fn.push_back(r.Fn);
    tr.Fs.push_back(r.Fs);
    tr.M.push_back(r.M);
    tr.sliding_steps += s.gross_sliding;
    const IntervalSet R = region_in_plane(s);
    if (k == 0) tr.width_first = R.width();
    tr.width_last = R.width();
    tr.L = std::max({tr.L, std::fabs(R.lo()), std::fabs(R.hi())});
    if (reference_every > 0 && (k % reference_every == 0 || k == n - 1)) {
      // without dashpots (the kernel runs without them here)
      const pointwise::Input in = test_support::pointwise_input<F>(sc.p, g, before, s, r);
      // the midpoint rule's h^2 term taken out by Richardson extrapolation from h and h / 2
      const pointwise::Output o1 = pointwise::integrate(in, per_piece / 2);
      const pointwise::Output o = pointwise::integrate(in, per_piece);
      auto rich = [](long double fine, long double coarse) {
        return static_cast<double>((4 * fine - coarse) / 3);
      };
      const double sc_f = static_cast<double>(o.scale), sc_m = static_cast<double>(o.scale_m);
      tr.ref_fn = std::max(tr.ref_fn, std::fabs(r.Fn - rich(o.Fn, o1.Fn)) / sc_f);
      tr.ref_fs = std::max(tr.ref_fs, std::fabs(r.Fs - rich(o.Fs, o1.Fs)) / sc_f);
      tr.ref_m = std::max(tr.ref_m, std::fabs(r.M - rich(o.M, o1.M)) / sc_m);
    }
  }
  return tr;
}

Trace run_elements(const Scenario &sc, int N, double L, bool project = false)
{
  Trace tr;
  quadrature::Law law(quadrature::params_of(sc.p), sc.r, sc.r, L, N);
  law.project_slip = project;
  const int n = static_cast<int>(sc.path.size());
  for (int k = 0; k < n; ++k) {
    const Step &st = sc.path[k];
    if (k > 0 && !law.advance(st.rot_i, st.rot_j)) {
      std::fprintf(stderr, "%s, N = %d: the elements rolled off their width\n", sc.name, N);
      std::exit(1);
    }
    const quadrature::Result r = law.evaluate(st.delta);
    tr.Fn.push_back(r.Fn);
    tr.Fs.push_back(r.Fs);
    tr.M.push_back(r.M);
    tr.sliding_steps += r.gross_sliding;
  }
  return tr;
}

// One pass along the whole path (returns nothing; the resultants go to `sink`).
using Pass = std::function<void()>;

template <class F> Pass exact_pass(const Scenario &sc)
{
  return [&sc] {
    PairGeometry g = geometry_of(sc, false);
    ContactState s;
    double acc = 0.0;
    const int n = static_cast<int>(sc.path.size());
    for (int k = 0; k < n; ++k) {
      const Step &st = sc.path[k];
      if (k == 0)
        s = first_touch(1.0, 0.0, st.delta);
      else
        advance<F>(sc.p, g.ri, g.rj, s, st.rot_i, st.rot_j, 1.0, 0.0);
      g.delta = st.delta;
      const ContactResult r = evaluate<F>(sc.p, g, s);
      acc += r.Fn + r.Fs + r.M;
    }
    sink = sink + acc;
  };
}

Pass element_pass(const Scenario &sc, std::shared_ptr<quadrature::Law> law)
{
  return [&sc, law] {
    law->reset();
    double acc = 0.0;
    const int n = static_cast<int>(sc.path.size());
    for (int k = 0; k < n; ++k) {
      const Step &st = sc.path[k];
      if (k > 0) law->advance(st.rot_i, st.rot_j);
      const quadrature::Result r = law->evaluate(st.delta);
      acc += r.Fn + r.Fs + r.M;
    }
    sink = sink + acc;
  };
}

// ns per step of each pass: `rounds` rounds, each timing every pass in turn (repeated to about
// `target_s` seconds), so that all of them see the same load of a shared machine; the best,
// median and worst round of each
struct Timing {
  double best = 0, median = 0, worst = 0;
};

std::vector<Timing> time_interleaved(const std::vector<Pass> &passes, int steps, int rounds,
                                     double target_s)
{
  using clock = std::chrono::steady_clock;
  std::vector<int> reps;
  for (const Pass &p : passes) {
    const auto t0 = clock::now();
    p();
    const double t = std::chrono::duration<double>(clock::now() - t0).count();
    reps.push_back(std::max(1, static_cast<int>(target_s / std::max(t, 1e-9))));
  }
  std::vector<std::vector<double>> ns(passes.size());
  for (int r = 0; r < rounds; ++r)
    for (size_t i = 0; i < passes.size(); ++i) {
      const auto t0 = clock::now();
      for (int q = 0; q < reps[i]; ++q) passes[i]();
      const double t = std::chrono::duration<double>(clock::now() - t0).count();
      ns[i].push_back(t / (double(steps) * reps[i]) * 1e9);
    }
  std::vector<Timing> out;
  for (auto &v : ns) {
    std::sort(v.begin(), v.end());
    out.push_back({v.front(), v[v.size() / 2], v.back()});
  }
  return out;
}

struct Errors {
  double end[3], max[3];
};

Errors errors(const Trace &ex, const Trace &q)
{
  double scale = 0.0;
  for (size_t k = 0; k < ex.Fn.size(); ++k)
    scale = std::max(scale, std::fabs(ex.Fn[k]) + std::fabs(ex.Fs[k]));
  const double scale_m = scale * ex.L;
  Errors e{{0, 0, 0}, {0, 0, 0}};
  const size_t last = ex.Fn.size() - 1;
  for (size_t k = 0; k < ex.Fn.size(); ++k) {
    const double d[3] = {std::fabs(q.Fn[k] - ex.Fn[k]) / scale,
                         std::fabs(q.Fs[k] - ex.Fs[k]) / scale,
                         std::fabs(q.M[k] - ex.M[k]) / scale_m};
    for (int m = 0; m < 3; ++m) {
      e.max[m] = std::max(e.max[m], d[m]);
      if (k == last) e.end[m] = d[m];
    }
  }
  return e;
}

}    // namespace

int main(int argc, char **argv)
{
  int runs = 21;
  bool quick = false;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--repeats") && a + 1 < argc)
      runs = std::max(1, std::atoi(argv[++a]));
    else if (!std::strcmp(argv[a], "--quick"))
      quick = true;
    else {
      std::fprintf(stderr, "usage: %s [--repeats R] [--quick]\n", argv[0]);
      return 2;
    }
  }
  const int Ns[] = {2, 4, 8, 16, 32, 64, 256, 1024, 4096};
  const int timed_max = 64;    // the N that are timed (the larger ones give the error floor)
  const double target_s = quick ? 0.001 : 0.01;    // seconds per timing of one round
  std::printf("# quadrature_bench: midpoint elements against the exact kernel; ns per step "
              "(advance + evaluate) best/median/worst of %d interleaved rounds\n",
              runs);
  std::printf("# row scenario N ns_best ns_median ns_worst eFn_end eFs_end eM_end eFn_max "
              "eFs_max eM_max sliding_steps steps (ns 0: not timed; `projected`: the elements "
              "with the kernel's quadratic slip)\n");
  for (const Scenario &sc : scenarios()) {
    const bool bond = sc.p.tension > 0.0;
    const Trace ex = bond ? run_exact<Bonded>(sc, quick ? 50 : 10, quick ? 4096 : 65536)
                          : run_exact<Unbonded>(sc, quick ? 50 : 10, quick ? 4096 : 65536);
    const int steps = static_cast<int>(sc.path.size());
    std::printf("%s: %d steps, L = %.6g m, region width %.6g m at the first step and %.6g m at "
                "the last; at the end F_n %.6g N/m, F_s %.6g N/m, M %.6g N; %d steps in gross "
                "sliding\n",
                sc.name, steps, ex.L, ex.width_first, ex.width_last, ex.Fn.back(), ex.Fs.back(),
                ex.M.back(), ex.sliding_steps);
    std::vector<Pass> passes = {bond ? exact_pass<Bonded>(sc) : exact_pass<Unbonded>(sc)};
    for (int project = 0; project < 2; ++project)
      for (int N : Ns)
        if (N <= timed_max) {
          auto law =
              std::make_shared<quadrature::Law>(quadrature::params_of(sc.p), sc.r, sc.r, ex.L, N);
          law->project_slip = project;
          passes.push_back(element_pass(sc, law));
        }
    const std::vector<Timing> t = time_interleaved(passes, steps, runs, target_s);
    std::printf("row %s exact %.2f %.2f %.2f %.3g %.3g %.3g %.3g %.3g %.3g %d %d\n", sc.name,
                t[0].best, t[0].median, t[0].worst, ex.ref_fn, ex.ref_fs, ex.ref_m, ex.ref_fn,
                ex.ref_fs, ex.ref_m, ex.sliding_steps, steps);
    size_t next = 1;
    // the flat joint's elements, then the same with the slip stored as the core stores it (a
    // quadratic over the region)
    for (int project = 0; project < 2; ++project)
      for (int N : Ns) {
        const Trace q = run_elements(sc, N, ex.L, project);
        const Errors e = errors(ex, q);
        const Timing tq = N <= timed_max ? t[next++] : Timing{};
        std::printf("%s %s %d %.2f %.2f %.2f %.3g %.3g %.3g %.3g %.3g %.3g %d %d\n",
                    project ? "projected" : "row", sc.name, N, tq.best, tq.median, tq.worst,
                    e.end[0], e.end[1], e.end[2], e.max[0], e.max[1], e.max[2], q.sliding_steps,
                    steps);
      }
  }
  return 0;
}
