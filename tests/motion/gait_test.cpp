// Procedural gait: cadence and step length in the human ranges at neutral
// Effort, planted feet that do not slide, Effort modulation measured on the
// produced motion, continuity of every joint, and standing square after a stop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "gait_probe.h"
#include "vh/motion/gait.h"
#include "vh/motion/locomotion.h"

namespace vh::motion {
namespace {

using test::max_stance_speed;
using test::effort;
using test::kArmsDown;
using test::kHeight;
using test::toe_of;

// One tick's measurements.
struct Frame {
  float t = 0.0f;
  Pose pose;
  WorldPose world;
  bool planted[2] = {true, true};
  float speed = 0.0f;
};

// Locomotion drives the root, the gait follows it; every tick is recorded.
struct Walk {
  Skeleton skeleton = Skeleton::humanoid(kHeight);
  Locomotion locomotion;
  Gait gait{skeleton};
  glm::vec3 root{0.0f};
  float heading = 0.0f;
  par::Effort style;
  float dt = 1.0f / 60.0f;
  std::vector<Frame> frames;
  float max_ik_error = 0.0f;

  explicit Walk(par::Effort e = {}, float fps = 60.0f) : style(e), dt(1.0f / fps) { gait.reset(root, heading, e); }

  void tick() {
    locomotion.update(dt, root, heading);
    gait.update(dt, root, heading, style);
    Frame f;
    f.t = frames.empty() ? dt : frames.back().t + dt;
    f.pose = rest_pose(skeleton);
    f.pose.rotation[index(Joint::LeftArm)] = glm::angleAxis(-kArmsDown, glm::vec3(0, 0, 1));
    f.pose.rotation[index(Joint::RightArm)] = glm::angleAxis(kArmsDown, glm::vec3(0, 0, 1));
    gait.apply(f.pose);
    forward_kinematics(skeleton, f.pose, f.world);
    f.planted[0] = gait.foot(Side::Left).planted;
    f.planted[1] = gait.foot(Side::Right).planted;
    f.speed = locomotion.speed();
    max_ik_error = std::max(max_ik_error, gait.ik_error());
    frames.push_back(std::move(f));
  }
  // Follows the path (speed factor as the planner gives it) until arrival plus `linger` seconds.
  void walk(std::vector<glm::vec3> path, float speed_factor, float linger = 2.0f) {
    locomotion.follow(std::move(path), speed_factor);
    for (int i = 0; i < 100000 && locomotion.active(); ++i) tick();
    for (int i = 0; i < static_cast<int>(linger / dt); ++i) tick();
  }
};

// Footfalls: (time, ball position) when a foot becomes planted.
struct Footfall {
  float t;
  int side;
  glm::vec3 ball;
};
std::vector<Footfall> footfalls(const Walk& w, float from, float to) {
  std::vector<Footfall> out;
  for (std::size_t i = 1; i < w.frames.size(); ++i) {
    const Frame& f = w.frames[i];
    if (f.t < from || f.t > to) continue;
    for (int s = 0; s < 2; ++s)
      if (f.planted[s] && !w.frames[i - 1].planted[s])
        out.push_back({f.t, s, f.world.position[index(toe_of(s))]});
  }
  return out;
}

// The steady part of a walk: frames at least 95 % of the peak speed.
std::pair<float, float> steady_window(const Walk& w) {
  float peak = 0.0f;
  for (const Frame& f : w.frames) peak = std::max(peak, f.speed);
  float from = -1.0f, to = -1.0f;
  for (const Frame& f : w.frames)
    if (f.speed >= 0.95f * peak) {
      if (from < 0.0f) from = f.t;
      to = f.t;
    }
  return {from + 1.0f, to};  // a second for the style and speed estimates to settle
}

// Steps per minute and mean step length (m, along +Z) over the steady window.
struct Cadence {
  float steps_per_min = 0.0f;
  float step_length = 0.0f;
  int steps = 0;
};
Cadence cadence_of(const Walk& w) {
  const auto [from, to] = steady_window(w);
  const std::vector<Footfall> ff = footfalls(w, from, to);
  Cadence c;
  c.steps = static_cast<int>(ff.size());
  if (ff.size() < 3) return c;
  c.steps_per_min = 60.0f * static_cast<float>(ff.size() - 1) / (ff.back().t - ff.front().t);
  float sum = 0.0f;
  for (std::size_t i = 1; i < ff.size(); ++i) {
    EXPECT_NE(ff[i].side, ff[i - 1].side) << "feet alternate";
    sum += ff[i].ball.z - ff[i - 1].ball.z;
  }
  c.step_length = sum / static_cast<float>(ff.size() - 1);
  return c;
}

// Largest per-tick change of any joint's local rotation, radians.
float max_joint_step(const Walk& w) {
  float worst = 0.0f;
  for (std::size_t i = 1; i < w.frames.size(); ++i)
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const float d = std::abs(glm::dot(w.frames[i].pose.rotation[j], w.frames[i - 1].pose.rotation[j]));
      worst = std::max(worst, 2.0f * std::acos(std::min(1.0f, d)));
    }
  return worst;
}

// Fraction of steady-walk foot-ticks spent planted.
float duty_of(const Walk& w) {
  const auto [from, to] = steady_window(w);
  int planted = 0, all = 0;
  for (const Frame& f : w.frames)
    if (f.t >= from && f.t <= to) {
      planted += f.planted[0] + f.planted[1];
      all += 2;
    }
  return all ? static_cast<float>(planted) / static_cast<float>(all) : 0.0f;
}

// Peak-to-peak of a quantity over the steady window.
template <class Fn>
float range_of(const Walk& w, Fn fn) {
  const auto [from, to] = steady_window(w);
  float lo = INFINITY, hi = -INFINITY;
  for (const Frame& f : w.frames)
    if (f.t >= from && f.t <= to) {
      const float v = fn(f);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  return hi - lo;
}

TEST(Gait, NeutralCadenceAndStepLengthAreHuman) {
  Walk w;
  w.walk({{0.0f, 0.0f, 15.0f}}, 1.0f);
  const Cadence c = cadence_of(w);
  ASSERT_GE(c.steps, 8);
  // Tudor-Locke et al. 2011: ≈ 100–120 steps/min at normal speed.
  EXPECT_GE(c.steps_per_min, 100.0f);
  EXPECT_LE(c.steps_per_min, 120.0f);
  // Step length ≈ 0.4 × height at the preferred speed.
  EXPECT_GE(c.step_length, 0.37f * kHeight);
  EXPECT_LE(c.step_length, 0.45f * kHeight);
  // speed = step length × cadence, and the walk ratio (Sekiya and Nagasaki
  // 1998, ≈ 0.0065 m·min/step) scaled to this height.
  EXPECT_NEAR(c.step_length * c.steps_per_min / 60.0f, 1.35f, 0.05f);
  EXPECT_NEAR(c.step_length / c.steps_per_min, 0.0065f * kHeight / 1.70f, 0.0007f);
  // The gait's own report agrees with what was measured.
  EXPECT_NEAR(w.gait.params().preferred_speed, 1.35f, 1e-6f);
  // Stance is the larger part of the stride, as in human walking (≈ 0.6).
  EXPECT_GT(duty_of(w), 0.52f);
  EXPECT_LT(duty_of(w), 0.65f);
}

TEST(Gait, StanceFootDoesNotSlide) {
  // Start, a 90° corner, a slower leg and a stop.
  Walk w;
  w.walk({{0.0f, 0.0f, 4.0f}, {4.0f, 0.0f, 4.0f}}, 1.0f);
  w.walk({{4.0f, 0.0f, 1.0f}}, 0.6f);
  EXPECT_GT(w.gait.steps(), 12u);
  EXPECT_LT(max_stance_speed(w), 0.02f);
  EXPECT_LT(w.max_ik_error, 1e-3f) << "every ankle target reached";
}

TEST(Gait, PlantedFootIsOnTheFloor) {
  Walk w;
  w.walk({{0.0f, 0.0f, 6.0f}}, 1.0f);
  const float ball_height = 0.019f * kHeight;  // the skeleton's ball of the foot, standing
  // The foot stands on its ball or, as it rolls flat after heel strike, its heel.
  for (const Frame& f : w.frames)
    for (int s = 0; s < 2; ++s)
      if (f.planted[s]) {
        const float ball = f.world.position[index(toe_of(s))].y - ball_height;
        const float heel = test::leg_angles(w.skeleton, f.world, s).heel_point.y;
        EXPECT_NEAR(std::min(ball, heel), 0.0f, 0.005f);
      }
  // And a swinging foot clears it.
  float lift = 0.0f;
  for (const Frame& f : w.frames)
    for (int s = 0; s < 2; ++s)
      if (!f.planted[s]) lift = std::max(lift, f.world.position[index(toe_of(s))].y - ball_height);
  EXPECT_GT(lift, 0.04f);
}

TEST(Gait, SuddenIsFasterThanSustained) {
  // Speeds as the planner sets them (× (1 + 0.25 time)), and at one speed.
  for (bool same_speed : {false, true}) {
    float cadence[3];
    float step[3];
    const float times[3] = {-1.0f, 0.0f, 1.0f};
    for (int i = 0; i < 3; ++i) {
      Walk w(effort(times[i], 0.0f, 0.0f));
      w.walk({{0.0f, 0.0f, 20.0f}}, same_speed ? 1.0f : 1.0f + 0.25f * times[i]);
      const Cadence c = cadence_of(w);
      ASSERT_GE(c.steps, 6);
      cadence[i] = c.steps_per_min;
      step[i] = c.step_length;
      EXPECT_LT(max_stance_speed(w), 0.02f);
    }
    EXPECT_GT(cadence[2], cadence[1] + 5.0f) << "Sudden quicker than neutral";
    EXPECT_GT(cadence[1], cadence[0] + 5.0f) << "neutral quicker than Sustained";
    if (same_speed) {
      EXPECT_LT(step[2], step[0]) << "at one speed Sudden steps are shorter";
    }
  }
}

TEST(Gait, StrongHasLongerStanceAndMorePelvisDropThanLight) {
  Walk strong(effort(0.0f, 1.0f, 0.0f)), light(effort(0.0f, -1.0f, 0.0f));
  strong.walk({{0.0f, 0.0f, 15.0f}}, 1.0f);
  light.walk({{0.0f, 0.0f, 15.0f}}, 1.0f);
  EXPECT_GT(duty_of(strong), duty_of(light) + 0.01f);
  // Pelvic obliquity: the swing side drops further.
  const auto list = [](const Frame& f) {
    const glm::vec3 left = f.world.orientation[index(Joint::Hips)] * glm::vec3(1, 0, 0);
    return std::asin(std::clamp(left.y, -1.0f, 1.0f));
  };
  EXPECT_GT(range_of(strong, list), 1.3f * range_of(light, list));
  // And the pelvis rides lower on average.
  const auto mean_height = [](const Walk& w) {
    const auto [from, to] = steady_window(w);
    double sum = 0.0;
    int n = 0;
    for (const Frame& f : w.frames)
      if (f.t >= from && f.t <= to) sum += f.pose.root.y, ++n;
    return static_cast<float>(sum / n);
  };
  EXPECT_LT(mean_height(strong), mean_height(light) - 0.01f);
  EXPECT_LT(max_stance_speed(strong), 0.02f);
  EXPECT_LT(max_stance_speed(light), 0.02f);
}

TEST(Gait, BoundSwingsTheArmsLessThanFree) {
  Walk bound(effort(0.0f, 0.0f, 1.0f)), free(effort(0.0f, 0.0f, -1.0f)), neutral;
  for (Walk* w : {&bound, &free, &neutral}) w->walk({{0.0f, 0.0f, 12.0f}}, 1.0f);
  // Fore-aft travel of the left wrist relative to the pelvis.
  const auto wrist = [](const Frame& f) {
    return f.world.position[index(Joint::LeftHand)].z - f.world.position[index(Joint::Hips)].z;
  };
  const float b = range_of(bound, wrist), n = range_of(neutral, wrist), fr = range_of(free, wrist);
  EXPECT_LT(b, 0.75f * n);
  EXPECT_GT(fr, 1.25f * n);
  // A stiffer torso: less thorax counter-rotation (Spine2's world yaw).
  const auto thorax = [](const Frame& f) {
    const glm::vec3 fwd = f.world.orientation[index(Joint::Spine2)] * glm::vec3(0, 0, 1);
    return std::atan2(fwd.x, fwd.z);
  };
  EXPECT_LT(range_of(bound, thorax), range_of(free, thorax));
}

TEST(Gait, ArmsSwingOppositeTheLegs) {
  Walk w;
  w.walk({{0.0f, 0.0f, 12.0f}}, 1.0f);
  const auto [from, to] = steady_window(w);
  int checked = 0;
  for (const Footfall& ff : footfalls(w, from, to)) {
    const Frame* f = nullptr;
    for (const Frame& fr : w.frames)
      if (fr.t == ff.t) f = &fr;
    ASSERT_NE(f, nullptr);
    // The foot that just landed is in front; the opposite hand is too.
    const float left_hand = f->world.position[index(Joint::LeftHand)].z;
    const float right_hand = f->world.position[index(Joint::RightHand)].z;
    if (ff.side == 1) {
      EXPECT_GT(left_hand, right_hand + 0.1f);
    } else {
      EXPECT_GT(right_hand, left_hand + 0.1f);
    }
    ++checked;
  }
  EXPECT_GE(checked, 6);
}

TEST(Gait, JointAnglesAreContinuous) {
  // Start, corner, Effort change mid-walk, stop: at 60 Hz no joint turns more
  // than 0.25 rad in a tick, and at 120 Hz the largest step roughly halves
  // (bounded speed, not a jump).
  float worst[2];
  const float fps[2] = {60.0f, 120.0f};
  for (int k = 0; k < 2; ++k) {
    Walk w({}, fps[k]);
    w.walk({{0.0f, 0.0f, 3.0f}, {3.0f, 0.0f, 5.0f}}, 1.0f, 0.5f);
    w.style = effort(1.0f, 1.0f, 1.0f);
    w.walk({{3.0f, 0.0f, 0.0f}}, 1.2f);
    worst[k] = max_joint_step(w);
    float root_step = 0.0f;
    for (std::size_t i = 1; i < w.frames.size(); ++i)
      root_step = std::max(root_step, glm::distance(w.frames[i].pose.root, w.frames[i - 1].pose.root));
    EXPECT_LT(root_step, 2.5f * w.dt) << "the pelvis moves no faster than 2.5 m/s";
    EXPECT_LT(max_stance_speed(w), 0.02f);
  }
  EXPECT_LT(worst[0], 0.25f);
  EXPECT_LT(worst[1], 0.65f * worst[0]);
}

TEST(Gait, StopsStandingSquare) {
  Walk w;
  w.walk({{0.0f, 0.0f, 5.0f}}, 1.0f, 0.0f);
  EXPECT_FALSE(w.gait.standing()) << "feet apart as the root stops";
  for (int i = 0; i < 90; ++i) w.tick();  // 1.5 s
  ASSERT_TRUE(w.gait.standing());
  const Frame& f = w.frames.back();
  for (int s = 0; s < 2; ++s) {
    EXPECT_TRUE(f.planted[s]);
    const Joint hip = s == 0 ? Joint::LeftUpLeg : Joint::RightUpLeg;
    const Joint ankle = s == 0 ? Joint::LeftFoot : Joint::RightFoot;
    // Ankle under the hip joint.
    EXPECT_NEAR(f.world.position[index(ankle)].x, f.world.position[index(hip)].x, 0.03f);
    EXPECT_NEAR(f.world.position[index(ankle)].z, f.world.position[index(hip)].z, 0.03f);
  }
  EXPECT_NEAR(f.pose.root.y, w.skeleton.offset[index(Joint::Hips)].y, 0.01f) << "legs straight";
  EXPECT_EQ(w.gait.cadence(), 0.0f);
  // Standing still stays still.
  const std::uint64_t steps = w.gait.steps();
  for (int i = 0; i < 60; ++i) w.tick();
  EXPECT_EQ(w.gait.steps(), steps);
}

TEST(Gait, TurningOnTheSpotSteps) {
  // The root stays put and turns 90° at 2 rad/s (Locomotion's spot-turn
  // rate), then holds still.
  Walk w;
  const std::uint64_t before = w.gait.steps();
  const float rate = 2.0f, target = 1.5708f;
  for (int i = 0; i < 240; ++i) {
    w.heading = std::min(target, w.heading + rate * w.dt);
    w.gait.update(w.dt, w.root, w.heading, {});
    Frame f;
    f.pose = rest_pose(w.skeleton);
    w.gait.apply(f.pose);
    forward_kinematics(w.skeleton, f.pose, f.world);
    f.planted[0] = w.gait.foot(Side::Left).planted;
    f.planted[1] = w.gait.foot(Side::Right).planted;
    w.frames.push_back(std::move(f));
  }
  EXPECT_GE(w.gait.steps(), before + 2) << "stepped round while turning";
  EXPECT_TRUE(w.gait.standing());
  for (Side s : {Side::Left, Side::Right}) EXPECT_NEAR(w.gait.foot(s).yaw, target, 0.15f);
  EXPECT_LT(max_stance_speed(w), 0.02f);
  EXPECT_LT(max_joint_step(w), 0.25f);
}

TEST(Gait, TeleportResetsTheStance) {
  Walk w;
  w.walk({{0.0f, 0.0f, 2.0f}}, 1.0f, 0.0f);
  w.root = {5.0f, 0.0f, 5.0f};
  w.gait.update(w.dt, w.root, 1.0f, {});
  EXPECT_TRUE(w.gait.standing());
  for (Side s : {Side::Left, Side::Right}) EXPECT_LT(glm::distance(w.gait.foot(s).ball, w.root), 0.3f);
  // No time passing moves nothing.
  const glm::vec3 left = w.gait.foot(Side::Left).ball;
  w.gait.update(0.0f, {9.0f, 0.0f, 9.0f}, 0.0f, {});
  w.gait.update(-1.0f, {9.0f, 0.0f, 9.0f}, 0.0f, {});
  EXPECT_EQ(w.gait.foot(Side::Left).ball, left);
}

TEST(Gait, Deterministic) {
  Walk a, b;
  a.walk({{0.0f, 0.0f, 3.0f}, {2.0f, 0.0f, 4.0f}}, 1.0f);
  b.walk({{0.0f, 0.0f, 3.0f}, {2.0f, 0.0f, 4.0f}}, 1.0f);
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < a.frames.size(); ++i)
    for (std::size_t j = 0; j < kJointCount; ++j)
      ASSERT_EQ(a.frames[i].pose.rotation[j], b.frames[i].pose.rotation[j]);
}

TEST(GaitStyle, MapsEffortFactors) {
  const GaitStyle n = gait_style({});
  EXPECT_FLOAT_EQ(n.walk_ratio, 1.0f);
  EXPECT_FLOAT_EQ(n.arms, 1.0f);
  EXPECT_LT(gait_style(effort(1, 0, 0)).walk_ratio, gait_style(effort(-1, 0, 0)).walk_ratio);
  EXPECT_GT(gait_style(effort(0, 1, 0)).duty_shift, gait_style(effort(0, -1, 0)).duty_shift);
  EXPECT_LT(gait_style(effort(0, 0, 1)).arms, gait_style(effort(0, 0, -1)).arms);
  // Out-of-range Effort is clamped, NaN is neutral.
  EXPECT_EQ(gait_style(effort(5, 0, 0)).walk_ratio, gait_style(effort(1, 0, 0)).walk_ratio);
  EXPECT_EQ(gait_style(effort(NAN, 0, 0)).walk_ratio, 1.0f);
}

}  // namespace
}  // namespace vh::motion
