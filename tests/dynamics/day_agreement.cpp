// Fast-path RKF45 against the ARKODE reference over one day (86400 s, 1 382 400 steps at 16 Hz) for
// one spacecraft under the representative loop: agreement ≤ 1e-12 relative per state block.
// Runs as its own ctest with the integration label (~10 s in Release).
#include <gtest/gtest.h>

#include <cstdio>

#include "representative_loop.hpp"

TEST(DayAgreement, FastPathMatchesArkodeOverOneDay) {
  const auto d = ttlsim::testing::worst_block_disagreement(16L * 86400L);
  EXPECT_LE(d.worst, 1e-12);
  EXPECT_GT(d.min_scale, 0.0);
  EXPECT_LT(d.max_angle, 1e-4);
  std::printf("fast path vs ARKODE over 86400 s: worst block relative difference %.3e (max angle %.2e rad)\n",
              d.worst, d.max_angle);
}
