// The coefficients and the feature sets of the kernels (contact_params.h): which coefficients
// switch on which feature, what makes a bond, the modulus form resolved per contact, the
// coefficients of a kernel without a feature, the dispatch to the compile-time feature set; and
// each kernel compiled without a feature against the full kernel with that feature's coefficients
// at zero, on random trajectories (what the adaptor runs when no coefficient uses a feature).
#include "contact_params.h"
#include "plane_contact.h"
#include "trajectory.h"

#include <gtest/gtest.h>

using namespace planedem;
using test_support::params;
using test_support::Trajectory;
using test_support::worst_over;

namespace {

using AllOn = Features<true, true, true, true>;

}    // namespace

TEST(FastPath, NoDampingKernelEqualsDampingWithZeroZeta)
{
  EXPECT_LT((worst_over<AllOn, Features<false, true, true, true>>(21, 200, 2,
                                                                  [](const Trajectory &t) {
                                                                    ContactParams z = t.p;
                                                                    z.zeta_n = z.zeta_s = 0.0;
                                                                    return z;
                                                                  })),
            1e-12);
}

TEST(FastPath, NoCohesionKernelEqualsCohesionWithZeroStrength)
{
  auto same = [](const Trajectory &t) { return t.p; };
  EXPECT_LT((worst_over<AllOn, Features<true, false, true, true>>(22, 200, 0, same)), 1e-12);
  EXPECT_LT((worst_over<Features<true, true, true, false>, Features<true, false, true, false>>(
                22, 200, 0, same)),
            1e-12);
}

TEST(FastPath, NoTangentialKernelEqualsTangentialWithZeroStiffness)
{
  EXPECT_LT((worst_over<AllOn, Features<true, true, false, true>>(23, 200, 2,
                                                                  [](const Trajectory &t) {
                                                                    ContactParams z = t.p;
                                                                    z.ks = 0.0;
                                                                    return z;
                                                                  })),
            1e-12);
}

TEST(FastPath, NormalSpringsOnlyEqualsTheFullKernelWithOnlyKn)
{
  EXPECT_LT((worst_over<AllOn, Features<false, false, false, true>>(
                24, 200, 0, [](const Trajectory &t) { return params(t.p.kn); })),
            1e-12);
}

// Which coefficients switch on which feature: a damping ratio the dashpots, c or T cohesion, ks
// (or the modulus form's kn / ks) the tangential part; kn, mu and the rolling setting none
// (friction needs the tangential springs); plastic slip is a setting, not a coefficient.
TEST(ContactParams, FeaturesUsedFollowTheCoefficients)
{
  struct Case {
    const char *what;
    void (*set)(ContactParams &);
    bool damping, cohesion, tangential;
  };
  const Case cases[] = {
      {"kn only", [](ContactParams &) {}, false, false, false},
      {"zeta_n", [](ContactParams &p) { p.zeta_n = 0.1; }, true, false, false},
      {"zeta_s", [](ContactParams &p) { p.zeta_s = 0.1; }, true, false, false},
      {"c", [](ContactParams &p) { p.cohesion = 1e3; }, false, true, false},
      {"T", [](ContactParams &p) { p.tension = 1e3; }, false, true, false},
      {"ks", [](ContactParams &p) { p.ks = 4e9; }, false, false, true},
      {"mu", [](ContactParams &p) { p.mu = 0.5; }, false, false, false},
      {"rolling off", [](ContactParams &p) { p.rolling = false; }, false, false, false},
      {"modulus, kratio", [](ContactParams &p) { p.modulus = 1e8, p.kratio = 2.5; }, false, false,
       true},
      {"modulus, no kratio", [](ContactParams &p) { p.modulus = 1e8; }, false, false, false},
      {"everything",
       [](ContactParams &p) {
         p.zeta_n = p.zeta_s = 0.1, p.cohesion = p.tension = 1e3, p.ks = 4e9, p.mu = 0.5;
       },
       true, true, true},
  };
  for (const Case &c : cases) {
    ContactParams p;
    p.kn = 1e10;
    c.set(p);
    const FeatureSet f = features_used(p);
    EXPECT_EQ(f.damping, c.damping) << c.what;
    EXPECT_EQ(f.cohesion, c.cohesion) << c.what;
    EXPECT_EQ(f.tangential, c.tangential) << c.what;
    EXPECT_TRUE(f.plastic) << c.what;
  }
}

// A pair bonds only where it can hold tension: T > 0; shear cohesion alone does not.
TEST(ContactParams, OnlyATensileStrengthMakesABond)
{
  ContactParams p;
  p.kn = 1e10;
  EXPECT_FALSE(can_bond(p));
  p.cohesion = 1e5;
  EXPECT_FALSE(can_bond(p));
  p.tension = 1e-3;
  EXPECT_TRUE(can_bond(p));
  p.cohesion = 0.0;
  EXPECT_TRUE(can_bond(p));
}

// The modulus form per contact: kn = E* / (r_i + r_j), ks = kn / kratio (0 without a ratio);
// the stiffness form is left as it is (and not copied by the overload with scratch).
TEST(ContactParams, AtRadiiResolvesTheModulusForm)
{
  ContactParams p;
  p.kn = 3.0, p.ks = 4.0, p.mu = 0.5, p.tension = 7.0;
  ContactParams scratch;
  EXPECT_EQ(&at_radii(p, 0.01, 0.02, scratch), &p);
  EXPECT_EQ(at_radii(p, 0.01, 0.02).kn, 3.0);
  EXPECT_EQ(at_radii(p, 0.01, 0.02).ks, 4.0);
  p.modulus = 6e8;
  p.kratio = 2.5;
  const ContactParams &q = at_radii(p, 0.01, 0.02, scratch);
  EXPECT_EQ(&q, &scratch);
  EXPECT_DOUBLE_EQ(q.kn, 6e8 / 0.03);
  EXPECT_DOUBLE_EQ(q.ks, 6e8 / 0.03 / 2.5);
  EXPECT_EQ(q.mu, 0.5);
  EXPECT_EQ(q.tension, 7.0);
  p.kratio = 0.0;
  EXPECT_EQ(at_radii(p, 0.01, 0.02).ks, 0.0);
}

// A kernel without a feature takes its coefficients at zero, and only those.
TEST(ContactParams, KernelCoefficientsZeroWhatTheKernelLeavesOut)
{
  ContactParams p;
  p.kn = 1.0, p.ks = 2.0, p.zeta_n = 3.0, p.zeta_s = 4.0, p.mu = 5.0, p.cohesion = 6.0;
  p.tension = 7.0, p.modulus = 8.0, p.kratio = 9.0;
  for (int bits = 0; bits < 16; ++bits) {
    FeatureSet run;
    run.damping = bits & 1, run.cohesion = bits & 2, run.tangential = bits & 4;
    run.plastic = bits & 8;
    const ContactParams q = kernel_coefficients(p, run);
    EXPECT_EQ(q.kn, 1.0);
    EXPECT_EQ(q.ks, run.tangential ? 2.0 : 0.0);
    EXPECT_EQ(q.kratio, run.tangential ? 9.0 : 0.0);
    EXPECT_EQ(q.zeta_n, run.damping ? 3.0 : 0.0);
    EXPECT_EQ(q.zeta_s, run.damping ? 4.0 : 0.0);
    EXPECT_EQ(q.cohesion, run.cohesion ? 6.0 : 0.0);
    EXPECT_EQ(q.tension, run.cohesion ? 7.0 : 0.0);
    EXPECT_EQ(q.mu, 5.0);
    EXPECT_EQ(q.modulus, 8.0);
  }
}

// with_features calls its function once, with the compile-time set of the run-time one.
TEST(ContactParams, WithFeaturesCallsTheKernelOfTheFeatureSet)
{
  for (int bits = 0; bits < 16; ++bits) {
    FeatureSet f;
    f.damping = bits & 1, f.cohesion = bits & 2, f.tangential = bits & 4, f.plastic = bits & 8;
    int calls = 0, seen = -1;
    with_features(f, [&](auto F) {
      using K = decltype(F);
      ++calls;
      seen = (K::damping ? 1 : 0) | (K::cohesion ? 2 : 0) | (K::tangential ? 4 : 0) |
             (K::plastic ? 8 : 0);
    });
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(seen, bits);
  }
}
