#include "vh/motion/posture.h"

#include <cmath>

#include <gtest/gtest.h>

namespace vh::motion {
namespace {

// A minimum-jerk course: starts and ends at rest, half-way at half time, and
// a goal changed on the way is taken up with no jump in velocity.
TEST(MinJerkTrack, StartsAndEndsAtRestAndRetargetsSmoothly) {
  MinJerkTrack x;
  x.retarget(1.0f, 1.0f);
  const float dt = 1.0f / 240.0f;
  float last_v = 0.0f, worst_dv = 0.0f;
  for (int i = 0; i < 120; ++i) {
    x.update(dt);
    worst_dv = std::max(worst_dv, std::abs(x.velocity() - last_v));
    last_v = x.velocity();
  }
  EXPECT_NEAR(x.value(), 0.5f, 1e-3f);
  EXPECT_NEAR(x.velocity(), 1.875f, 1e-2f);  // Flash and Hogan: 1.875 A / D
  x.retarget(0.0f, 0.8f);                    // back, half-way there
  for (int i = 0; i < 240; ++i) {
    x.update(dt);
    worst_dv = std::max(worst_dv, std::abs(x.velocity() - last_v));
    last_v = x.velocity();
  }
  EXPECT_LT(worst_dv, 0.1f);  // per 240 Hz tick: no jump
  EXPECT_NEAR(x.value(), 0.0f, 1e-6f);
  EXPECT_NEAR(x.velocity(), 0.0f, 1e-6f);
  EXPECT_TRUE(x.settled());
}

TEST(PostureFollower, DefaultDurationGrowsWithTheChange) {
  EXPECT_FLOAT_EQ(default_bend_seconds(0.0f, 0.0f), 0.5f);
  EXPECT_GT(default_bend_seconds(1.0f, 0.0f), default_bend_seconds(0.5f, 0.0f));
  EXPECT_LE(default_bend_seconds(3.0f, 1.0f), 1.2f);
  PostureFollower p;
  for (int i = 0; i < 60; ++i) p.update(1.0f / 60.0f, 0.6f, 0.1f, 0.5f);
  EXPECT_NEAR(p.lean(), 0.6f, 1e-5f);
  EXPECT_NEAR(p.crouch(), 0.1f, 1e-5f);
}

}  // namespace
}  // namespace vh::motion
