// GazeNet's eye/head dynamics, checked by their signature against human data
// (../shared/reference/human-data.md): main sequence, head share, latency, VOR.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "vh/base/angles.h"
#include "vh/attention/gaze_net.h"

namespace vh::attention {
namespace {

constexpr double kDt = 1.0 / 240.0;  // fine steps so durations are measured closely

// Runs a GazeNet looking from the origin at a point `deg` degrees to the left,
// 10 m away, and returns the recorded shifts and the states over time.
struct GazeRun {
  std::vector<GazeShift> shifts;
  std::vector<GazeState> states;
};

GazeRun look_at_angle(float deg, double seconds, GazeParams params = {}) {
  world::World w;
  GazeNet net(params);
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  AttentionRequest r;
  r.target.kind = GazeTarget::Kind::Point;
  float a = deg * kPi / 180.0f;
  r.target.point = body.eye + glm::vec3(std::sin(a), 0.0f, std::cos(a)) * 10.0f;
  r.target.name = "spot";
  net.post(r, 0.0);
  GazeRun run;
  for (int i = 0; i * kDt <= seconds; ++i) {
    double t = i * kDt;
    net.update(t, static_cast<float>(kDt), body, w);
    for (auto& s : net.take_shifts()) run.shifts.push_back(s);
    run.states.push_back(net.state());
  }
  return run;
}

TEST(GazeNet, NoRequestMeansNoShift) {
  world::World w;
  GazeNet net;
  for (int i = 1; i < 240; ++i) net.update(i * kDt, static_cast<float>(kDt), {}, w);
  EXPECT_TRUE(net.take_shifts().empty());
  EXPECT_TRUE(net.state().target.empty());
}

TEST(GazeNet, ShiftStartsAfterLatency) {
  GazeRun run = look_at_angle(15.0f, 1.0);
  ASSERT_EQ(run.shifts.size(), 1u);
  EXPECT_NEAR(run.shifts[0].latency_s, 0.2f, kDt + 1e-6);
  EXPECT_NEAR(run.shifts[0].t, 0.2, kDt + 1e-6);
  EXPECT_EQ(run.shifts[0].target, "spot");
}

TEST(GazeNet, MainSequenceDurationAndSaturatingPeakVelocity) {
  // The main sequence is the eye's: fitted over shifts the eye makes alone
  // within its range. Larger ones (60°, 80° from the centre) last longer, as
  // the eye waits at its limit for the head to carry the gaze on.
  std::vector<float> amps = {5, 10, 20, 30, 45, 60, 80};
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  float last_peak = 0.0f;
  int fitted = 0;
  for (float a : amps) {
    GazeRun run = look_at_angle(a, 1.5);
    ASSERT_EQ(run.shifts.size(), 1u) << a;
    const GazeShift& s = run.shifts[0];
    EXPECT_NEAR(s.amplitude_deg, a, 0.5f);
    EXPECT_LT(s.peak_velocity_dps, 800.0f);
    EXPECT_GE(s.peak_velocity_dps, last_peak);  // grows with amplitude...
    last_peak = s.peak_velocity_dps;
    if (a > 45.0f) {
      EXPECT_GE(s.duration_s, 0.021f + 0.0022f * a - 1e-4f) << a;
      EXPECT_LE(s.duration_s, 0.5f) << a;
      continue;
    }
    ++fitted;
    sx += s.amplitude_deg;
    sy += s.duration_s;
    sxx += s.amplitude_deg * s.amplitude_deg;
    sxy += s.amplitude_deg * s.duration_s;
  }
  double n = static_cast<double>(fitted);
  double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  double intercept = (sy - slope * sx) / n;
  EXPECT_NEAR(slope, 0.0022, 0.0022 * 0.2);
  EXPECT_NEAR(intercept, 0.021, 0.021 * 0.2);
  // ...but saturates: from 45° to 80° the peak rises far less than amplitude.
  GazeRun a45 = look_at_angle(45, 1.5), a80 = look_at_angle(80, 1.5);
  EXPECT_LT(a80.shifts[0].peak_velocity_dps / a45.shifts[0].peak_velocity_dps, 1.2f);
}

TEST(GazeNet, MeasuredEyeVelocityMatchesReportedPeak) {
  GazeRun run = look_at_angle(30.0f, 1.0);
  float peak = 0.0f;
  for (std::size_t i = 1; i < run.states.size(); ++i) {
    float d = std::abs(run.states[i].gaze_yaw - run.states[i - 1].gaze_yaw) * 180.0f / kPi;
    peak = std::max(peak, static_cast<float>(d / kDt));
  }
  EXPECT_NEAR(peak, run.shifts[0].peak_velocity_dps, 0.1f * run.shifts[0].peak_velocity_dps);
}

TEST(GazeNet, HeadShareNearZeroForSmallAndSubstantialForLargeShifts) {
  GazeRun small = look_at_angle(10.0f, 1.5), large = look_at_angle(60.0f, 1.5);
  EXPECT_LT(small.shifts[0].head_amplitude_deg, 1.0f);
  EXPECT_GT(large.shifts[0].head_amplitude_deg, 20.0f);
  // Eye in head stays within the used range once the head has arrived.
  EXPECT_LE(std::abs(large.states.back().eye_yaw) * 180.0f / kPi, 35.5f);
}

TEST(GazeNet, GazeStaysOnTargetWhileTheHeadMoves) {
  // VOR: after the eyes land, head motion is compensated by the eyes.
  GazeRun run = look_at_angle(60.0f, 1.5);
  const GazeShift& s = run.shifts[0];
  std::size_t landed = static_cast<std::size_t>((s.t + s.duration_s) / kDt) + 2;
  ASSERT_LT(landed, run.states.size());
  bool head_moved_after = false;
  for (std::size_t i = landed; i < run.states.size(); ++i) {
    EXPECT_NEAR(run.states[i].gaze_yaw * 180.0f / kPi, 60.0f, 0.5f);
    if (std::abs(run.states[i].head_yaw - run.states[landed].head_yaw) > 0.05f) head_moved_after = true;
  }
  EXPECT_TRUE(head_moved_after);
}

TEST(GazeNet, FixationReportedAfterLanding) {
  world::World w;
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  AttentionRequest r;
  r.target.point = {3.0f, 1.6f, 3.0f};
  int id = net.post(r, 0.0);
  EXPECT_FALSE(net.fixating(id));
  double t = 0.0;
  for (int i = 0; i < 240; ++i) net.update(t += kDt, static_cast<float>(kDt), body, w);
  EXPECT_TRUE(net.fixating(id));
  EXPECT_GT(net.fixated_for(id, t), 0.4);
  net.withdraw(id);
  net.update(t += kDt, static_cast<float>(kDt), body, w);
  EXPECT_FALSE(net.fixating(id));
}

TEST(GazeNet, HigherPriorityRequestWins) {
  world::World w;
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  AttentionRequest low, high;
  low.target.point = {-3.0f, 1.6f, 3.0f};
  low.target.name = "low";
  high.target.point = {3.0f, 1.6f, 3.0f};
  high.target.name = "high";
  high.priority = 5;
  net.post(low, 0.0);
  net.post(high, 0.0);
  double t = 0.0;
  for (int i = 0; i < 240; ++i) net.update(t += kDt, static_cast<float>(kDt), body, w);
  EXPECT_EQ(net.state().target, "high");
}

TEST(GazeNet, PursuitFollowsASlowTargetWithoutSaccades) {
  world::World w;
  world::ObjectDesc ball;
  ball.name = "ball";
  ball.shape.kind = world::ShapeKind::Sphere;
  ball.shape.size = glm::vec3(0.2f);
  ball.position = {0.0f, 1.5f, 5.0f};
  world::ObjectId id = w.add(ball);
  GazeNet net;
  BodyFrame body{{0.0f, 1.6f, 0.0f}, 0.0f};
  AttentionRequest r;
  r.target.kind = GazeTarget::Kind::Object;
  r.target.object = id;
  r.target.name = "ball";
  net.post(r, 0.0);
  double t = 0.0;
  for (int i = 0; i < 240; ++i) net.update(t += kDt, static_cast<float>(kDt), body, w);
  net.take_shifts();
  // 0.5 m/s sideways at 5 m is about 6°/s: pursuit, no further saccades.
  for (int i = 0; i < 480; ++i) {
    glm::vec3 p = w.get(id)->desc.position + glm::vec3(0.5f * static_cast<float>(kDt), 0, 0);
    w.set_transform(id, p, 0.0f, static_cast<std::uint64_t>(i));
    net.update(t += kDt, static_cast<float>(kDt), body, w);
  }
  EXPECT_TRUE(net.take_shifts().empty());
  glm::vec3 c = w.bounds(id).center() - body.eye;
  float want = std::atan2(c.x, c.z);
  EXPECT_NEAR(net.state().gaze_yaw, want, 2.0f * kPi / 180.0f);
}

}  // namespace
}  // namespace vh::attention
