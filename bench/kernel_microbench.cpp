// The contact-law kernel alone, without LAMMPS: 120,000 contacts in a flat history array, each
// stepped through unpack, advance, evaluate and pack, as the adaptor does. Prints ns per
// contact-step for normal springs only, the full unbonded kernel, and without dashpots.
//   g++ -O3 -DNDEBUG -std=c++17 -Isrc/core bench/kernel_microbench.cpp -o /tmp/kernel &&
//   /tmp/kernel
// (argument n or f: one kernel only, for a profile with perf)
#include "plane_contact.h"
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>
using namespace planedem;
template <class F, bool T, bool C> double run(const ContactParams &p, int n, int steps)
{
  std::vector<double> hist(n * full_state_size);
  PairGeometry g;
  g.ri = g.rj = 0.01;
  g.dt = 2e-6;
  g.mean_mass = 0.8;
  g.energy = false;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<double> ph(n);
  for (auto &x : ph) x = 6.28 * U(rng);
  for (int c = 0; c < n; ++c) {
    ContactState s = first_touch(1, 0, 1e-4);
    g.delta = 1e-4;
    evaluate<F>(p, g, s);
    pack<T, C>(s, &hist[c * full_state_size]);
  }
  double acc = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int k = 1; k <= steps; ++k)
    for (int c = 0; c < n; ++c) {
      double *h = &hist[c * full_state_size];
      ContactState s = unpack<T, C>(h);
      const double q = ph[c] + 1e-3 * k, w = 1e-5 * (q - 3.0) * 0.3;
      advance<F>(p, g.ri, g.rj, s, 1e-6 * (q - 3.1), -1e-6 * (q - 2.9), 1.0, 0.0);
      g.delta = 1e-4 + w;
      ContactResult r = evaluate<F>(p, g, s);
      acc += r.Fn + r.Fs;
      pack<T, C>(s, h);
    }
  auto t1 = std::chrono::steady_clock::now();
  std::fprintf(stderr, "%g\n", acc);
  return std::chrono::duration<double>(t1 - t0).count() / (double(n) * steps) * 1e9;
}
int main(int argc, char **argv)
{
  if (argc > 1 && argv[1][0] == 'f') {
    ContactParams p;
    p.kn = 1e10;
    p.ks = 5e9;
    p.mu = 0.5;
    p.zeta_n = p.zeta_s = 0.1;
    std::printf("full: %.1f ns\n",
                run<Features<true, false, true, true>, true, false>(p, 120000, 100));
    return 0;
  }
  if (argc > 1) {
    ContactParams p;
    p.kn = 1e10;
    std::printf("normal only: %.1f ns\n",
                run<Features<false, false, false, true>, false, false>(p, 120000, 200));
    return 0;
  }
  ContactParams p;
  p.kn = 1e10;
  std::printf("normal only: %.1f ns\n",
              run<Features<false, false, false, true>, false, false>(p, 120000, 50));
  p.ks = 5e9;
  p.mu = 0.5;
  p.zeta_n = p.zeta_s = 0.1;
  std::printf("full unbonded: %.1f ns\n",
              run<Features<true, false, true, true>, true, false>(p, 120000, 30));
  p.zeta_n = p.zeta_s = 0;
  std::printf("damping no: %.1f ns\n",
              run<Features<false, false, true, true>, true, false>(p, 120000, 30));
}
