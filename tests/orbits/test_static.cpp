// The static equal-arm constellation: exact values the TDI tests rely on.
#include <gtest/gtest.h>

#include "orbit_checks.hpp"
#include "orbits/static_orbits.hpp"

using namespace ttlsim;
using namespace ttlsim::orbits;

TEST(StaticOrbits, ExactEqualArms) {
  const StaticOrbits o;
  for (Mosa m : all_mosas) {
    EXPECT_EQ(o.ltt(m, 123.0), constants::arm_length / constants::c);
    EXPECT_EQ(o.ltt_rate(m, 1e7), 0.0);
    EXPECT_NEAR((o.position(sc_of(m), 0) - o.position(remote_sc_of(m), 0)).norm(), constants::arm_length,
                1e-5);
  }
  for (int i = 1; i <= 3; ++i) {
    EXPECT_NEAR(o.breathing_angle(i, 0.0), constants::pi / 3, 1e-14);
    EXPECT_EQ(o.omega_OJ(i, 5.0).norm(), 0.0);
    EXPECT_EQ(o.omega_dot_OJ(i, 5.0).norm(), 0.0);
    // Frame O is orthonormal and right-handed.
    const Mat3 T = o.frame_O(i, 0.0);
    EXPECT_LT((T * T.transpose() - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(T.determinant(), 1.0, 1e-14);
  }
  checks::expect_pointing_along_arms(o, 0.0);
}

TEST(StaticOrbits, GridVersions) {
  const StaticOrbits o(2.0e9);
  const TimeGrid g{0.0, 0.25, 10};
  const LinkSeries s = o.link_series(g);
  for (Mosa m : all_mosas) {
    EXPECT_EQ(s.ltt[m].size(), 10u);
    EXPECT_EQ(s.ltt[m][9], 2.0e9 / constants::c);
    EXPECT_EQ(s.ltt_rate[m][3], 0.0);
  }
  EXPECT_NEAR(o.breathing_angles(g).sc(3)[4], constants::pi / 3, 1e-14);
}
