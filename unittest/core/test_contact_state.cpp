// The per-contact state (contact_state.h): the turn of the n axis and the frame it turns, and
// the local frame t = x - origin that keeps a narrow region far from the line of centres exact
// to round-off.
#include "driver.h"
#include "plane_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace planedem;
using test_support::Driver;
using test_support::params;

TEST(Symmetry, NAxisIncrementAndSwappedFrame)
{
  const double a = 0.3, da = 0.05;
  EXPECT_NEAR(n_axis_increment(std::cos(a), std::sin(a), std::cos(a + da), std::sin(a + da)), da,
              1e-15);
  // the reversed n axis turns by the same angle
  EXPECT_NEAR(n_axis_increment(-std::cos(a), -std::sin(a), -std::cos(a + da), -std::sin(a + da)),
              da, 1e-15);
  ContactState s = first_touch(std::cos(a), std::sin(a), 0.0);
  advance(s, Reanchor{}, 0.02, -0.01, std::cos(a + da), std::sin(a + da));
  EXPECT_NEAR(s.theta_i, 0.02 - da, 1e-15);
  EXPECT_NEAR(s.theta_j, -0.01 - da, 1e-15);
}
