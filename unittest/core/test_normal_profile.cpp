// The normal force profile (normal_profile.h): a region that emptied re-forms only while the
// elements approach.
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

using namespace planedem;
using test_support::Driver;
using test_support::params;

namespace {

using Full = Features<true, true, true, true>;    // everything on, plastic slip

}    // namespace

TEST(Dormant, AnEmptiedRegionReformsOnlyWhileApproaching)
{
  // no cohesion, heavy damping: separating fast empties the region while still overlapping
  Driver<Full> d(params(1e8, 0, 0, 0, 0, 2.0, 0), 0.01, 0.01, 0.3, 1e-6);
  for (int k = 1; k <= 10; ++k) d.step(1e-6 * k);
  ContactResult r = d.step(5e-7);    // pulled back fast
  EXPECT_EQ(r.width, 0.0);
  EXPECT_TRUE(r.alive);    // still overlapping: the contact goes on without a region
  r = d.step(4.9e-7);      // separating slowly: stays empty
  EXPECT_EQ(r.width, 0.0);
  r = d.step(6e-7);    // approaching again: the region re-forms
  EXPECT_GT(r.width, 0.0);
}
