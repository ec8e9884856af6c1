// One contact against what is known of it without the simulation: the 3/2-power collision, the
// pull-off force, the friction cap, rolling resistance, the first step of a hit and the modulus
// form across sizes.
#include "decks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

// The numbers of each line of a text file, lines starting with # left out.
std::vector<std::vector<double>> read_columns(const std::string &path)
{
  std::vector<std::vector<double>> rows;
  FILE *fp = fopen(path.c_str(), "r");
  if (!fp) return rows;
  char line[512];
  while (fgets(line, sizeof(line), fp)) {
    if (line[0] == '#') continue;
    std::vector<double> row;
    char *p = line, *end;
    for (double v = strtod(p, &end); p != end; v = strtod(p, &end)) {
      row.push_back(v);
      p = end;
    }
    if (!row.empty()) rows.push_back(row);
  }
  fclose(fp);
  return rows;
}

// Quasi-static pull-off of a bonded pair of discs of diameter d, positions prescribed (the set-up
// of PullOff and of the modulus form at each size): disc 1 held, disc 2 pressed in from touching
// at speed u for nsteps, then pulled out at u for 2.3 nsteps. Each step's approach and the force
// on disc 1 along x go to `out`.
std::string pull_off(double d, double half, const std::string &coeff, double skin, double dt,
                     double u, double nsteps, const std::string &out)
{
  return two_discs(d, d, half) + fmt::format(R"(
group fixed id 1
group mover id 2
pair_style gran/plane/history damping no
{}
neighbor {} bin
timestep {}
fix f1 fixed move linear 0 0 0
fix f2 mover move linear {} 0 0
fix 2 all enforce2d
variable f1 equal fx[1]
variable ov equal {}-(x[2]-x[1])
fix p all print 1 "${{ov}} ${{f1}}" file {} screen no
run {}
unfix f2
fix f2 mover move linear {} 0 0
run {}
)",
                                             coeff, skin, dt, -u, d, out, (int)nsteps, u,
                                             (int)(2.3 * nsteps));
}

}    // namespace

// Head-on collision, no damping or cohesion: the 3/2-power law's closed forms (MODEL.md).
TEST(Collision, HeadOnMatchesThreeHalvesPowerClosedForm)
{
  const double r = 0.01, rho = 2600, kn = 1e11, v = 0.05;    // each disc at v: V = 2v
  const double m = rho * kPi * r * r, mred = m / 2, V = 2 * v, kappa = 2 / r;
  const double K = 4.0 / 3.0 * kn * std::sqrt(2 / kappa);
  const double dmax = std::pow(5 * mred * V * V / (4 * K), 0.4);
  const double tc = 2 * 1.4716 * dmax / V;
  const double dt = tc / 100;
  const std::string out = tmpdir() + "/collision.txt";
  {
    LammpsSession s;
    s.cmds(
        head_on(r + 2.5 * V * dt / 2, v,
                fmt::format("pair_style gran/plane/history damping no cohesion no tangential no\n"
                            "pair_coeff 1 1 {} 0 0 0 0 0",
                            kn)));
    s.cmds(fmt::format(R"(
timestep {}
variable ov equal 0.02-(x[2]-x[1])
fix p all print 1 "$(step) ${{ov}}" file {} screen no
run {}
)",
                       dt, out, 160));
  }
  const auto rows = read_columns(out);
  ASSERT_GT(rows.size(), 150u);
  double maxov = 0, t_in = -1, t_out = -1;
  for (size_t k = 1; k < rows.size(); ++k) {
    const double a = rows[k - 1][1], b = rows[k][1];
    maxov = std::max(maxov, b);
    const double tk = rows[k][0] * dt;
    if (a <= 0 && b > 0 && t_in < 0) t_in = tk - dt * b / (b - a);
    if (a > 0 && b <= 0 && t_out < 0) t_out = tk - dt * b / (b - a);
  }
  ASSERT_GT(t_in, 0);
  ASSERT_GT(t_out, t_in);
  EXPECT_NEAR(maxov / dmax, 1.0, 0.01);
  EXPECT_NEAR((t_out - t_in) / tc, 1.0, 0.01);
}

// Quasi-static pull-off of a bonded pair (positions prescribed): the largest tensile force.
TEST(PullOff, LargestTensileForceMatchesClosedForm)
{
  const double r = 0.01, kn = 1e11, T = 1e6, kappa = 2 / r;
  const double dmax = T / kn, nsteps = 2000, dt = 1e-6, u = dmax / (nsteps * dt);
  const std::string out = tmpdir() + "/pulloff.txt";
  {
    LammpsSession s;
    s.cmds(pull_off(0.02, 0.05, fmt::format("pair_coeff 1 1 {} {} 0 0 0.5 {}", kn, kn / 2, T),
                    0.001, dt, u, nsteps, out));
  }
  const auto rows = read_columns(out);
  ASSERT_GT(rows.size(), 6000u);
  double fmax = 0, at = 0;
  for (const auto &row : rows)
    if (row[1] > fmax) {    // force on disc 1 along +x: tension pulls it towards disc 2
      fmax = row[1];
      at = row[0];
    }
  const double closed = 4.0 / 3.0 * T * std::sqrt(T / (kn * kappa));
  EXPECT_NEAR(fmax / closed, 1.0, 0.01);
  EXPECT_NEAR(at, -T / (2 * kn), 0.01 * T / kn);
  // beyond pull-off (delta < -T/kn) the bond is gone: no force
  EXPECT_LT(rows.back()[0], -T / kn);
  EXPECT_EQ(rows.back()[1], 0.0);
}

// A disc pressed on a fixed disc slides round it at the friction cap (fix move rotate), then
// stops: static friction holds the spring at the cap, in the direction of sliding. Before the
// cap held the spring, the dashpot that acted while sliding was left out of the spring, and
// the force fell to 0.1 of the cap at 0.1 m/s and reversed to -1.0 of it at 1 m/s.
TEST(Friction, AfterSlidingStopsTheForceStaysAtTheCap)
{
  const double kn = 1e10, delta = 3e-6, mu = 0.5;
  for (double speed : {0.1, 1.0}) {
    LammpsSession s;
    s.cmds(two_discs_at_rest(delta, fmt::format("pair_coeff 1 1 {} 5e9 0 0.3 {} 0", kn, mu)));
    const double omega = speed / 0.01;    // the contact point of disc 2 slides at omega * r_1
    s.cmds(fmt::format(R"(
group mover id 2
fix turn mover move rotate 0 0 0 0 0 1 {}
timestep 1e-6
run 2000
)",
                       2 * kPi / omega));
    const double Fn = s.equal("c_pls[1]"), Fs_sliding = s.equal("c_pls[2]");
    ASSERT_GT(Fn, 0.0);
    EXPECT_NEAR(std::fabs(Fs_sliding) / (mu * Fn), 1.0, 1e-6) << speed;
    s.cmds(R"(
unfix turn
velocity all set 0 0 0
set atom 2 omega 0 0 0
run 20
)");
    // within the tilt that the turn of each sliding step gives u_n (sin(omega dt) x): the cap
    // itself moves by that much when the turn stops (2e-4 at 0.1 m/s, 2e-3 at 1 m/s)
    const double Fs_stopped = s.equal("c_pls[2]");
    EXPECT_NEAR(Fs_stopped / Fs_sliding, 1.0, 5e-3) << speed;
  }
}

// A disc pressed onto a fixed disc by a radial force (no gravity) and set rolling round it
// without slip, no cohesion. The paper's moment of the distributed normal force resists the
// rolling: the disc slows down and stops, and its kinetic energy never grows. With `rolling no`
// (as before this version) nothing resists pure rolling: it rolls on.
TEST(Rolling, ADiscRollingRoundAFixedDiscSlowsDownAndStops)
{
  const double kn = 1e10, r = 0.01, F = 20.0, v = 0.05;
  const double delta = std::cbrt(std::pow(3 * F / (4 * kn * std::sqrt(r)), 2));    // F_n = F
  for (const char *rolling : {"yes", "no"}) {
    LammpsSession s;
    s.cmds(two_discs_at_rest(delta, fmt::format("pair_coeff 1 1 {} 5e9 0.2 0.2 0.5 0", kn),
                             std::string("pair_style gran/plane/history rolling ") + rolling));
    s.cmds(fmt::format(R"(
group mover id 2
velocity mover set 0 {} 0 units box
set atom 2 omega 0 0 {}
variable fx atom -{}*x/sqrt(x*x+y*y)
variable fy atom -{}*y/sqrt(x*x+y*y)
fix press mover addforce v_fx v_fy 0
fix move mover nve/sphere disc
compute ke mover ke
compute erot mover erotate/sphere
variable kin equal c_ke+c_erot
timestep 1e-6
run 0
)",
                       v, v / r, F, F));
    const double kin0 = s.equal("v_kin");
    ASSERT_GT(kin0, 0.0);
    double most = kin0;
    for (int k = 0; k < 20; ++k) {
      s.cmd("run 5000");
      most = std::max(most, s.equal("v_kin"));
    }
    EXPECT_LT(most, 1.001 * kin0) << rolling;    // never gains energy
    if (std::string(rolling) == "yes")
      EXPECT_LT(s.equal("v_kin"), 0.2 * kin0);    // rolled to a stop (or nearly)
    else
      EXPECT_GT(s.equal("v_kin"), 0.9 * kin0);    // rolling no: nothing resists pure rolling
  }
}

// A weak contact (kn = 1e6) hit at 1 m/s with zeta = 1: the width consistent with the damping is
// the whole plane, and the first step's force must not spike above the next ones. (Falling back
// to the tiny elastic width gave 1625 N/m at first touch against 280 the step after.)
TEST(FirstTouch, AFastHitOnAWeakContactDoesNotSpike)
{
  LammpsSession s;
  s.cmds(head_on(0.0100025, 0.5,
                 "pair_style gran/plane/history cohesion no tangential no\n"
                 "pair_coeff 1 1 1e6 0 1.0 0 0 0") +
         R"(
timestep 1e-5
compute pl all pair/local p1 p4
compute pls all reduce sum c_pl[1] c_pl[2] inputs local
thermo_style custom step c_pls[1]
)");
  std::vector<double> fn;
  for (int k = 0; k < 6; ++k) {
    s.cmd("run 1");
    fn.push_back(s.equal("c_pls[1]"));
  }
  int first = 0;
  while (first < 6 && fn[first] == 0.0) ++first;
  ASSERT_LT(first, 4) << "no contact";
  std::printf("[ touch    ] F_n of the first steps: %.4g %.4g %.4g N/m\n", fn[first], fn[first + 1],
              fn[first + 2]);
  EXPECT_LT(fn[first], 1.5 * fn[first + 1]) << fn[first] << " then " << fn[first + 1];
  EXPECT_LT(fn[first + 1], 1.5 * fn[first + 2]);
}

// The modulus form (pair_coeff ... modulus E kratio ...) takes kn = E / (r_i + r_j) per contact:
// a bonded pair and the same pair scaled up 10 times (formed at an overlap scaled alike) have
// the same bond modulus (the slope of force against approach while the region stays fixed,
// kn b) and the same strength (pull-off peak over the diameter), within 2%; with a fixed kn
// (the stiffness form) they differ by the scale's square root. Closed form of the strength:
// F_max / d = 2/3 T sqrt(T / E) (the PullOff closed form with kn = E / d, kappa = 4 / d).
struct BondScale {
  double modulus, strength;
};

BondScale bond_at_scale(double scale, bool modulus_form)
{
  const double d = 0.02 * scale, E = 1e9, T = 1e6, kratio = 2.0;
  const double kn = modulus_form ? E / d : E / 0.02;    // the stiffness form: kn of scale 1
  const double D = T / kn, nsteps = 1000, dt = 1e-6, u = D / (nsteps * dt);
  const std::string out = tmpdir() + fmt::format("/bond_scale_{}_{}.txt", scale, modulus_form);
  const std::string coeff =
      modulus_form ? fmt::format("pair_coeff 1 1 modulus {} {} 0 0 0.5 {}", E, kratio, T)
                   : fmt::format("pair_coeff 1 1 {} {} 0 0 0.5 {}", kn, kn / kratio, T);
  {
    LammpsSession s;
    s.cmds(pull_off(d, 3 * d, coeff, 0.05 * d, dt, u, nsteps, out));
  }
  const auto rows = read_columns(out);
  double fmax = 0.0, f_top = NAN, f_low = NAN;
  for (size_t k = nsteps; k < rows.size(); ++k) {    // the pull
    fmax = std::max(fmax, rows[k][1]);
    if (std::isnan(f_top) && rows[k][0] < 0.9 * D) f_top = rows[k][1];
    if (std::isnan(f_low) && rows[k][0] < 0.3 * D) f_low = rows[k][1];
  }
  // force on disc 1 along +x: -F_n (compression pushes it to -x, tension pulls it to +x)
  return {(f_low - f_top) / (0.6 * D), fmax / d};
}

TEST(Materials, TheModulusFormGivesTheSameBondAtEverySize)
{
  const BondScale small = bond_at_scale(1.0, true), large = bond_at_scale(10.0, true);
  EXPECT_GT(small.modulus, 0.0);
  EXPECT_NEAR(large.modulus / small.modulus, 1.0, 0.02);
  EXPECT_NEAR(large.strength / small.strength, 1.0, 0.02);
  const double E = 1e9, T = 1e6;
  EXPECT_NEAR(small.strength / (2.0 / 3.0 * T * std::sqrt(T / E)), 1.0, 0.01);
  // the stiffness form of the same material at scale 1 is a different material at scale 10
  const BondScale fixed_small = bond_at_scale(1.0, false), fixed_large = bond_at_scale(10.0, false);
  EXPECT_NEAR(fixed_small.strength / small.strength, 1.0, 0.01);    // same kn at scale 1
  EXPECT_NEAR(fixed_large.strength / fixed_small.strength, 1.0 / std::sqrt(10.0), 0.02);
}
