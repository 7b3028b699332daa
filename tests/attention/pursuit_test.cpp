// Smooth pursuit measured from the produced gaze and head angles against
// human-data.md (Bahill and McDonald 1983): onset latency 100–150 ms, gain
// near 1 up to ≈ 30 °/s and falling beyond, catch-up saccades that do not
// stop the pursuit, the head joining faster targets, and the gaze waiting
// where a hidden target comes out at any speed up to 90 °/s.
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "scene_rig.h"

namespace vh::attention {
namespace {

// One run: a ball 4 m away on a circle round the eye, fixated still for 1 s,
// then moving at `dps` (°/s, to the left) for `seconds`.
struct PursuitRun {
  float latency_s = -1.0f;  // target motion onset to the gaze's smooth movement
  float gain = 0.0f;        // smooth gaze velocity / target velocity, after the first 0.5 s
  float head_share = 0.0f;  // head velocity / gaze velocity over the same ticks
  float slowest = 0.0f;     // the slowest smooth gaze velocity then, °/s (a freeze would be 0)
  int catch_ups = 0;        // saccades while moving
};

PursuitRun pursue(float dps, float seconds = 1.4f) {
  constexpr float kRadius = 4.0f;
  const glm::vec3 eye{0.0f, 1.6f, 0.0f};
  const float start = -0.5f * dps * seconds * kDeg;  // the swept arc is centred ahead
  auto at = [&](float yaw) { return eye + glm::vec3(std::sin(yaw), 0.0f, std::cos(yaw)) * kRadius; };
  world::World w;
  world::ObjectId ball = w.add(sphere("ball", 0.15f, at(start)));
  Rig rig{std::move(w)};
  rig.body = {eye, 0.0f};
  rig.build();
  GazeTarget t = rig.object("ball");
  rig.post(Behavior::Track, t);
  rig.run(1.0);
  rig.shifts.clear();
  PursuitRun r;
  const double onset = rig.now;
  float prev_gaze = rig.net.state().gaze_yaw, prev_head = rig.net.state().head_yaw;
  bool prev_saccade = false;
  double gaze_sum = 0.0, head_sum = 0.0;
  int n = 0;
  r.slowest = 1e9f;
  const int ticks = static_cast<int>(seconds / kDt);
  for (int i = 1; i <= ticks; ++i) {
    glm::vec3 c = at(start + dps * kDeg * static_cast<float>(i * kDt));
    rig.world.set_transform(ball, c - glm::vec3(0.0f, 0.075f, 0.0f), 0.0f, rig.next_tick());
    rig.step();
    const GazeState& s = rig.net.state();
    const float gaze_v = wrap_angle(s.gaze_yaw - prev_gaze) / static_cast<float>(kDt) / kDeg;
    const float head_v = wrap_angle(s.head_yaw - prev_head) / static_cast<float>(kDt) / kDeg;
    prev_gaze = s.gaze_yaw;
    prev_head = s.head_yaw;
    const bool smooth = !s.saccade && !prev_saccade;
    prev_saccade = s.saccade;
    if (r.latency_s < 0.0f && smooth && gaze_v > 0.1f * dps) r.latency_s = static_cast<float>(rig.now - onset);
    if (rig.now - onset < 0.5 || !smooth) continue;
    gaze_sum += gaze_v;
    head_sum += head_v;
    r.slowest = std::min(r.slowest, gaze_v);
    ++n;
  }
  r.catch_ups = static_cast<int>(rig.shifts.size());
  if (n > 0) {
    r.gain = static_cast<float>(gaze_sum / n) / dps;
    r.head_share = static_cast<float>(head_sum / std::max(1e-9, gaze_sum));
  }
  std::printf("pursuit %5.1f deg/s: latency %.3f s, gain %.2f, head share %.2f, slowest %.1f deg/s, %d catch-ups\n",
              static_cast<double>(dps), static_cast<double>(r.latency_s), static_cast<double>(r.gain),
              static_cast<double>(r.head_share), static_cast<double>(r.slowest), r.catch_ups);
  return r;
}

TEST(Pursuit, OnsetLatencyIsAHundredToAHundredAndFiftyMilliseconds) {
  for (float dps : {5.0f, 15.0f}) {
    PursuitRun r = pursue(dps);
    EXPECT_GE(r.latency_s, 0.10f) << dps;
    EXPECT_LE(r.latency_s, 0.15f) << dps;
  }
}

TEST(Pursuit, GainNearOneUpToThirtyDegreesASecondAndFallingBeyond) {
  PursuitRun slow = pursue(10.0f), medium = pursue(25.0f), fast = pursue(60.0f), fastest = pursue(90.0f);
  EXPECT_GT(slow.gain, 0.9f);
  EXPECT_LT(slow.gain, 1.1f);
  EXPECT_GT(medium.gain, 0.85f);
  EXPECT_EQ(slow.catch_ups, 0);
  // Beyond what pursuit follows, the gain falls and catch-up saccades make up
  // the rest; pursuit goes on through them: no ≈ 130 ms freeze before each.
  EXPECT_LT(fast.gain, medium.gain);
  EXPECT_GT(fast.gain, 0.5f);
  EXPECT_GE(fast.catch_ups, 2);
  EXPECT_GT(fast.slowest, 0.3f * 60.0f);
  EXPECT_GT(fastest.slowest, 0.3f * 90.0f);
}

TEST(Pursuit, TheHeadJoinsFastTargets) {
  PursuitRun slow = pursue(10.0f), fast = pursue(60.0f), fastest = pursue(90.0f);
  EXPECT_LT(slow.head_share, 0.02f);
  EXPECT_GT(fast.head_share, 0.1f);
  EXPECT_GT(fastest.head_share, fast.head_share);
}

// A ball 4 m ahead crossing from right to left... behind a wide cabinet 3 m
// ahead, at `dps` °/s (its angular speed straight ahead): true when the gaze
// landed within 4° of where the ball came out, before it did.
bool waits_at_exit(float dps) {
  const glm::vec3 eye{0.0f, 1.6f, 0.0f};
  const float speed = dps * kDeg * 4.0f;  // m/s on the line z = 4
  world::World w;
  w.add(box("cabinet", {2.1f, 2.5f, 0.2f}, {0.75f, 0.0f, 3.0f}, {0.3f, 0.05f, 0.05f}));
  world::ObjectId ball = w.add(sphere("ball", 0.2f, {-2.6f, 1.5f, 4.0f}));
  Rig rig{std::move(w)};
  rig.body = {eye, 0.0f};
  rig.build();
  rig.post(Behavior::Track, rig.object("ball"));
  rig.run(0.6);
  rig.shifts.clear();
  double hidden_at = -1, back_at = -1;
  glm::vec3 reappear{0.0f};
  for (int i = 0; i < 600 && back_at < 0; ++i) {
    glm::vec3 p = rig.world.get(ball)->desc.position + glm::vec3(speed * static_cast<float>(kDt), 0, 0);
    rig.world.set_transform(ball, p, 0.0f, rig.next_tick());
    rig.step();
    float vis = rig.rays->visibility(rig.body.eye, ball);
    if (hidden_at < 0 && vis < rig.net.params().min_visible_fraction) hidden_at = rig.now;
    if (hidden_at >= 0 && back_at < 0 && vis >= rig.net.params().min_visible_fraction) {
      back_at = rig.now;
      reappear = rig.world.bounds(ball).center();
    }
  }
  if (hidden_at < 0 || back_at < 0) return false;
  const GazeShift* ahead = nullptr;
  for (const GazeShift& s : rig.shifts)
    if (s.t > hidden_at && s.t < back_at) ahead = &s;
  if (!ahead) return false;
  float off = std::acos(std::clamp(glm::dot(glm::normalize(ahead->point - eye), glm::normalize(reappear - eye)),
                                   -1.0f, 1.0f)) / kDeg;
  std::printf("occluded at %4.0f deg/s: hidden %.2f s, gaze there %.2f s before the ball, %.1f deg off\n",
              static_cast<double>(dps), back_at - hidden_at, back_at - (ahead->t + ahead->duration_s),
              static_cast<double>(off));
  return ahead->t + ahead->duration_s < back_at && off < 4.0f;
}

TEST(Pursuit, PredictsThroughOcclusionAtAnySpeedUpToNinetyDegreesASecond) {
  for (float dps : {15.0f, 30.0f, 46.0f, 60.0f, 90.0f}) EXPECT_TRUE(waits_at_exit(dps)) << dps;
}

}  // namespace
}  // namespace vh::attention
