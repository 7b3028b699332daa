// EyeHeadDynamics on its own, against human data (../shared/reference/human-data.md):
// the main sequence, the saturating peak velocity, the head's share, VOR,
// latency and minimum fixation, pursuit and catch-up saccades, the reach limits.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "vh/attention/eye_head_dynamics.h"
#include "vh/base/angles.h"

namespace vh::attention {
namespace {

const BodyFrame kBody{{0.0f, 1.6f, 0.0f}, 0.0f};

// A shift from straight ahead to `yaw_deg` left, launched at once.
GazeShift launch_to(EyeHeadDynamics& eyes, GazeState& s, float yaw_deg, const GazeParams& p = {}) {
  eyes.begin(0.0, 0.0, yaw_deg * kDegToRad, 0.0f, 0.0f, p);
  EXPECT_TRUE(eyes.due(0.0));
  return eyes.launch(0.0, std::nullopt, 10.0f, kBody, s, p);
}

TEST(EyeHeadDynamics, SaccadeDurationFollowsTheMainSequence) {
  for (float a : {2.0f, 5.0f, 10.0f, 20.0f, 30.0f, 40.0f}) {
    EyeHeadDynamics eyes;
    GazeState s;
    GazeShift g = launch_to(eyes, s, a);
    EXPECT_NEAR(g.amplitude_deg, a, 0.01f) << a;
    // D ≈ 21 ms + 2.2 ms/° × A (Becker 1989; Bahill et al. 1975).
    EXPECT_NEAR(g.duration_s, 0.021f + 0.0022f * a, 2e-4f) << a;
    EXPECT_TRUE(s.saccade);
  }
}

TEST(EyeHeadDynamics, PeakVelocitySaturates) {
  float last = 0.0f;
  for (float a : {5.0f, 10.0f, 20.0f, 40.0f}) {
    EyeHeadDynamics eyes;
    GazeState s;
    GazeShift g = launch_to(eyes, s, a);
    EXPECT_GT(g.peak_velocity_dps, last) << a;
    EXPECT_LT(g.peak_velocity_dps, 700.0f) << a;  // η ≈ 500–700 °/s
    if (a == 10.0f) {
      EXPECT_NEAR(g.peak_velocity_dps, 400.0f, 60.0f);  // ≈ 400 °/s for 10°
    }
    last = g.peak_velocity_dps;
  }
}

TEST(EyeHeadDynamics, HeadJoinsOnlyShiftsBeyondItsThreshold) {
  GazeParams p;
  EyeHeadDynamics small_eyes, large_eyes;
  GazeState small, large;
  EXPECT_EQ(launch_to(small_eyes, small, 0.5f * p.head_threshold_deg, p).head_amplitude_deg, 0.0f);
  GazeShift g = launch_to(large_eyes, large, 60.0f, p);
  EXPECT_GT(g.head_amplitude_deg, 60.0f - p.eye_range_deg - 0.5f);  // keeps the eye within its used range
  EXPECT_LT(g.head_amplitude_deg, 60.0f);
}

TEST(EyeHeadDynamics, EyesLandFirstAndCounterRotateWhileTheHeadMoves) {
  GazeParams p;
  EyeHeadDynamics eyes;
  GazeState s;
  GazeShift g = launch_to(eyes, s, 60.0f, p);
  double landed = g.duration_s + 1e-3;
  eyes.advance(landed, true, s, p);
  EXPECT_FALSE(s.saccade);
  EXPECT_EQ(eyes.on_target_since(), landed);
  EXPECT_NEAR(s.gaze_yaw, 60.0f * kDegToRad, 1e-4f);
  float head_at_landing = s.head_yaw;
  EXPECT_TRUE(eyes.shifting());  // the head is still on its way
  eyes.advance(landed + 0.1, true, s, p);
  EXPECT_GT(s.head_yaw, head_at_landing);
  EXPECT_NEAR(s.gaze_yaw, 60.0f * kDegToRad, 1e-4f);  // VOR: the gaze holds
  EyeHeadDynamics::settle(s, kBody);
  EXPECT_NEAR(s.eye_yaw, s.gaze_yaw - s.head_yaw, 1e-6f);
  eyes.advance(landed + 2.0, true, s, p);
  EXPECT_FALSE(eyes.shifting());
}

TEST(EyeHeadDynamics, AShiftWaitsForItsLatencyAndTheMinimumFixation) {
  GazeParams p;
  EyeHeadDynamics eyes;
  GazeState s;
  eyes.begin(0.0, 0.0, 10.0f * kDegToRad, 0.0f, 0.2f, p);
  EXPECT_FALSE(eyes.due(0.19));
  ASSERT_TRUE(eyes.due(0.2 + 1e-6));
  GazeShift g = eyes.launch(0.2 + 1e-6, std::nullopt, 10.0f, kBody, s, p);
  EXPECT_NEAR(g.latency_s, 0.2f, 1e-5f);
  double landed = 0.2 + g.duration_s + 1e-3;
  eyes.advance(landed, true, s, p);
  EXPECT_EQ(eyes.on_target_since(), landed);
  // The next shift, asked for at once, waits for the minimum fixation.
  eyes.begin(landed, landed, 0.0f, 0.0f, 0.0f, p);
  EXPECT_LT(eyes.on_target_since(), 0.0);
  EXPECT_FALSE(eyes.due(landed + 0.5 * p.min_fixation_s));
  EXPECT_TRUE(eyes.due(landed + p.min_fixation_s + 1e-6));
}

TEST(EyeHeadDynamics, PursuitFollowsSmallErrorsAndSaccadesToLargeOnes) {
  GazeParams p;
  const float dt = 1.0f / 60.0f;
  EyeHeadDynamics eyes;
  GazeState s;
  // A still target 0.3° off, seen for longer than the pursuit latency.
  for (double t = 0.8; t < 1.0; t += dt) eyes.observe(t, Aim{0.3f * kDegToRad, 0.0f, true}, 0.0f, s);
  eyes.pursue(1.0, dt, Aim{0.3f * kDegToRad, 0.0f, true}, s, p);
  EXPECT_FALSE(eyes.shifting());
  EXPECT_LE(s.gaze_yaw, p.pursuit_max_dps * dt * kDegToRad + 1e-6f);
  EXPECT_GT(s.gaze_yaw, 0.0f);
  EXPECT_EQ(eyes.on_target_since(), 1.0);
  eyes.pursue(1.0 + dt, dt, Aim{20.0f * kDegToRad, 0.0f, true}, s, p);
  EXPECT_TRUE(eyes.shifting());
  EXPECT_LT(eyes.on_target_since(), 0.0);
  EXPECT_FALSE(eyes.due(1.0 + dt + 0.5 * p.correction_latency_s));
  EXPECT_TRUE(eyes.due(1.0 + dt + p.correction_latency_s + 1e-6));
}

TEST(EyeHeadDynamics, AimStopsAtWhatEyesAndHeadReach) {
  auto ahead = EyeHeadDynamics::aim_at(kBody.eye + glm::vec3(0.0f, 0.0f, 2.0f), kBody);
  ASSERT_TRUE(ahead);
  EXPECT_TRUE(ahead->reachable);
  EXPECT_NEAR(ahead->yaw, 0.0f, 1e-6f);
  // Behind on the left: the gaze goes as far as eyes and head reach (75° + 45°).
  auto behind = EyeHeadDynamics::aim_at(kBody.eye + glm::vec3(1.0f, 0.0f, -2.0f), kBody);
  ASSERT_TRUE(behind);
  EXPECT_FALSE(behind->reachable);
  EXPECT_NEAR(behind->yaw, 120.0f * kDegToRad, 1e-5f);
  EXPECT_FALSE(EyeHeadDynamics::aim_at(kBody.eye, kBody));
}

}  // namespace
}  // namespace vh::attention
