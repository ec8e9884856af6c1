// The coefficients and the feature sets of the kernels (contact_params.h): each kernel compiled
// without a feature against the full kernel with that feature's coefficients at zero, on random
// trajectories (what the adaptor runs when no coefficient uses a feature).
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
