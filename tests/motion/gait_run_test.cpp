// Running: the gait switches to a run by itself above the walk-to-run speed
// and back below a lower one, and the run has the human signature — a flight
// phase, a quick cadence, the pelvis lowest at mid-stance, a bent stance knee,
// a folded swing knee, bent elbows — with planted feet that do not slide and
// joints that move continuously through a start, the transitions, a turn and
// a stop. The root is driven directly (speed and turn-rate profiles), so the
// figures do not depend on Locomotion's tuning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <glm/geometric.hpp>

#include "gait_probe.h"
#include "vh/base/angles.h"
#include "vh/motion/gait.h"

namespace vh::motion {
namespace {

using test::max_stance_speed;
using test::effort;
using test::kArmsDown;
using test::kHeight;
using test::toe_of;

constexpr float kDeg = kDegToRad;

struct Frame {
  float t = 0.0f;
  Pose pose;
  WorldPose world;
  bool planted[2] = {true, true};
  bool running = false;
  float weight = 0.0f;  // run_weight()
  float speed = 0.0f;   // the root's speed this tick, m/s
  float ik_error = 0.0f;
};

// The root follows speed(t) (m/s) and turns at turn(t) (rad/s) along its heading.
struct Runner {
  Skeleton skeleton = Skeleton::humanoid(kHeight);
  Gait gait{skeleton};
  glm::vec3 root{0.0f};
  float heading = 0.0f;
  par::Effort style;
  float dt;
  std::vector<Frame> frames;

  explicit Runner(par::Effort e = {}, float fps = 60.0f) : style(e), dt(1.0f / fps) { gait.reset(root, heading, e); }

  float now() const { return frames.empty() ? 0.0f : frames.back().t; }

  void tick(float speed, float turn = 0.0f) {
    heading += turn * dt;
    root += glm::vec3(std::sin(heading), 0.0f, std::cos(heading)) * (speed * dt);
    gait.update(dt, root, heading, style);
    Frame f;
    f.t = now() + dt;
    f.pose = rest_pose(skeleton);
    f.pose.rotation[index(Joint::LeftArm)] = glm::angleAxis(-kArmsDown, glm::vec3(0, 0, 1));
    f.pose.rotation[index(Joint::RightArm)] = glm::angleAxis(kArmsDown, glm::vec3(0, 0, 1));
    gait.apply(f.pose);
    forward_kinematics(skeleton, f.pose, f.world);
    f.planted[0] = gait.foot(Side::Left).planted;
    f.planted[1] = gait.foot(Side::Right).planted;
    f.running = gait.running();
    f.weight = gait.run_weight();
    f.speed = speed;
    f.ik_error = gait.ik_error();
    frames.push_back(std::move(f));
  }
  // Runs for `seconds` with speed and turn rate as functions of the time since this call.
  void drive(float seconds, const std::function<float(float)>& speed,
             const std::function<float(float)>& turn = [](float) { return 0.0f; }) {
    const int n = static_cast<int>(std::lround(seconds / dt));
    for (int i = 0; i < n; ++i) {
      const float t = static_cast<float>(i) * dt;
      tick(speed(t), turn(t));
    }
  }
  // The frames from time `from` on.
  std::vector<const Frame*> after(float from) const {
    std::vector<const Frame*> out;
    for (const Frame& f : frames)
      if (f.t >= from) out.push_back(&f);
    return out;
  }
};

// A speed ramp from v0 at `rate` (m/s², signed) that holds at v1.
std::function<float(float)> ramp(float v0, float v1, float rate) {
  return [=](float t) { return rate > 0.0f ? std::min(v1, v0 + rate * t) : std::max(v1, v0 + rate * t); };
}
std::function<float(float)> constant(float v) {
  return [=](float) { return v; };
}

// Steady-state measurements over the frames from `from` on.
struct Signature {
  float flight = 0.0f;        // fraction of ticks with both feet off the ground
  float duty = 0.0f;          // fraction of foot-ticks planted
  float cadence = 0.0f;       // steps/min between footfalls
  float step = 0.0f;          // m between consecutive footfalls' balls
  float oscillation = 0.0f;   // m, pelvis height peak to peak
  float stance_knee = 0.0f;   // rad, largest knee flexion of a planted leg
  float swing_knee = 0.0f;    // rad, largest knee flexion of a swinging leg
  float elbow_min = 10.0f;    // rad, elbow flexion (angle between upper arm and forearm)
  float elbow_max = 0.0f;
  float arm_swing = 0.0f;     // rad, fore-aft range of the left upper arm's angle
  float lean = 0.0f;          // rad, mean forward tilt of the thorax (Spine2)
  float landing_ahead = 0.0f; // mean ankle distance ahead of the hips at footfall, / step
  int steps = 0;
};

float knee_flexion(const Frame& f, int side) {
  return joint_angles(f.pose.rotation[index(side == 0 ? Joint::LeftLeg : Joint::RightLeg)]).x;
}

Signature signature(const Runner& r, float from) {
  const std::vector<const Frame*> fs = r.after(from);
  Signature s;
  int flight = 0, planted = 0;
  float lo = INFINITY, hi = -INFINITY, arm_lo = INFINITY, arm_hi = -INFINITY;
  double lean = 0.0, ahead = 0.0;
  std::vector<std::pair<float, glm::vec3>> falls;
  for (std::size_t i = 1; i < fs.size(); ++i) {
    const Frame& f = *fs[i];
    const Frame& prev = *fs[i - 1];
    flight += !f.planted[0] && !f.planted[1];
    planted += f.planted[0] + f.planted[1];
    lo = std::min(lo, f.pose.root.y);
    hi = std::max(hi, f.pose.root.y);
    for (int side = 0; side < 2; ++side) {
      const float k = knee_flexion(f, side);
      (f.planted[side] ? s.stance_knee : s.swing_knee) = std::max(f.planted[side] ? s.stance_knee : s.swing_knee, k);
      if (f.planted[side] && !prev.planted[side]) {
        falls.push_back({f.t, f.world.position[index(toe_of(side))]});
        const Joint ankle = side == 0 ? Joint::LeftFoot : Joint::RightFoot;
        const glm::vec3 fwd = f.world.orientation[index(Joint::Hips)] * glm::vec3(0, 0, 1);
        const glm::vec3 d = f.world.position[index(ankle)] - f.world.position[index(Joint::Hips)];
        ahead += glm::dot(glm::vec3(d.x, 0.0f, d.z), glm::normalize(glm::vec3(fwd.x, 0.0f, fwd.z)));
      }
    }
    const glm::vec3 shoulder = f.world.position[index(Joint::LeftArm)];
    const glm::vec3 elbow = f.world.position[index(Joint::LeftForeArm)];
    const glm::vec3 wrist = f.world.position[index(Joint::LeftHand)];
    const float e = std::acos(std::clamp(glm::dot(glm::normalize(elbow - shoulder), glm::normalize(wrist - elbow)), -1.0f, 1.0f));
    s.elbow_min = std::min(s.elbow_min, e);
    s.elbow_max = std::max(s.elbow_max, e);
    // The runs here head along +Z.
    const float arm = std::atan2(elbow.z - shoulder.z, shoulder.y - elbow.y);
    arm_lo = std::min(arm_lo, arm);
    arm_hi = std::max(arm_hi, arm);
    const glm::vec3 up = f.world.orientation[index(Joint::Spine2)] * glm::vec3(0, 1, 0);
    lean += std::atan2(up.z, up.y);
  }
  const float n = static_cast<float>(fs.size() - 1);
  s.flight = static_cast<float>(flight) / n;
  s.duty = static_cast<float>(planted) / (2.0f * n);
  s.oscillation = hi - lo;
  s.arm_swing = arm_hi - arm_lo;
  s.lean = static_cast<float>(lean / n);
  s.steps = static_cast<int>(falls.size());
  if (falls.size() >= 3) {
    s.cadence = 60.0f * static_cast<float>(falls.size() - 1) / (falls.back().first - falls.front().first);
    float path = 0.0f;
    for (std::size_t i = 1; i < falls.size(); ++i)
      path += std::hypot(falls[i].second.x - falls[i - 1].second.x, falls[i].second.z - falls[i - 1].second.z);
    s.step = path / static_cast<float>(falls.size() - 1);
    s.landing_ahead = static_cast<float>(ahead / static_cast<double>(falls.size())) / s.step;
  }
  return s;
}

// Largest per-tick change of any joint's local rotation (or of any joint
// above the legs), radians.
float max_joint_step(const Runner& r, bool legs = true) {
  const std::size_t end = legs ? kJointCount : index(Joint::LeftUpLeg);
  float worst = 0.0f;
  for (std::size_t i = 1; i < r.frames.size(); ++i)
    for (std::size_t j = 0; j < end; ++j) {
      const float d = std::abs(glm::dot(r.frames[i].pose.rotation[j], r.frames[i - 1].pose.rotation[j]));
      worst = std::max(worst, 2.0f * std::acos(std::min(1.0f, d)));
    }
  return worst;
}

float max_ik_error(const Runner& r) {
  float worst = 0.0f;
  for (const Frame& f : r.frames) worst = std::max(worst, f.ik_error);
  return worst;
}

// Number of times running() changes.
int toggles(const Runner& r, float from) {
  int n = 0;
  const std::vector<const Frame*> fs = r.after(from);
  for (std::size_t i = 1; i < fs.size(); ++i) n += fs[i]->running != fs[i - 1]->running;
  return n;
}

TEST(GaitRun, ThreeMetresPerSecondIsARunWithAFlightPhase) {
  Runner r;
  r.drive(10.0f, constant(3.0f));
  EXPECT_TRUE(r.gait.running());
  EXPECT_FLOAT_EQ(r.gait.run_weight(), 1.0f);
  const Signature s = signature(r, 3.0f);
  ASSERT_GE(s.steps, 15);
  // Both feet off the ground for ≈ 20–35 % of the stride, stance under half
  // of it (Novacheck 1998; Dicharry 2010).
  EXPECT_GE(s.flight, 0.20f);
  EXPECT_LE(s.flight, 0.36f);
  EXPECT_LT(s.duty, 0.45f);
  EXPECT_GT(s.duty, 0.30f);
  EXPECT_LT(r.gait.duty_factor(), 0.5f);
  // ≈ 150–180 steps/min at 3 m/s (Cavanagh and Kram 1989), so steps of
  // v · 60 / cadence ≈ 1.0–1.2 m.
  EXPECT_GE(s.cadence, 150.0f);
  EXPECT_LE(s.cadence, 180.0f);
  EXPECT_GE(s.step, 1.0f);
  EXPECT_LE(s.step, 1.2f);
  EXPECT_NEAR(s.step * s.cadence / 60.0f, 3.0f, 0.06f);
  EXPECT_NEAR(r.gait.cadence(), s.cadence, 3.0f) << "the gait's report agrees with the footfalls";
  // Planted feet stay put; every ankle is reached.
  EXPECT_LT(max_stance_speed(r), 0.02f);
  EXPECT_LT(max_ik_error(r), 1e-3f);
}

TEST(GaitRun, PelvisIsLowestAtMidStanceAndHighestInFlight) {
  Runner r;
  r.drive(10.0f, constant(3.0f));
  const std::vector<const Frame*> fs = r.after(3.0f);
  // Contacts: [landing, toe-off) tick ranges of either foot.
  int checked = 0;
  for (int side = 0; side < 2; ++side) {
    std::size_t land = 0;
    bool in_contact = false;
    for (std::size_t i = 1; i < fs.size(); ++i) {
      if (fs[i]->planted[side] && !fs[i - 1]->planted[side]) {
        land = i;
        in_contact = true;
      } else if (!fs[i]->planted[side] && fs[i - 1]->planted[side] && in_contact) {
        // The lowest pelvis of this contact lies in its middle third.
        std::size_t low = land;
        for (std::size_t k = land; k < i; ++k)
          if (fs[k]->pose.root.y < fs[low]->pose.root.y) low = k;
        const float at = static_cast<float>(low - land) / static_cast<float>(i - land);
        EXPECT_GT(at, 0.33f);
        EXPECT_LT(at, 0.67f);
        // The following flight holds the step's highest pelvis.
        float flight_top = -INFINITY, contact_top = -INFINITY;
        for (std::size_t k = land; k < i; ++k) contact_top = std::max(contact_top, fs[k]->pose.root.y);
        for (std::size_t k = i; k < fs.size() && !fs[k]->planted[0] && !fs[k]->planted[1]; ++k)
          flight_top = std::max(flight_top, fs[k]->pose.root.y);
        EXPECT_GT(flight_top, contact_top);
        ++checked;
        in_contact = false;
      }
    }
  }
  EXPECT_GE(checked, 15);
  // Vertical oscillation ≈ 6–10 cm at 3 m/s (walking here: ≈ 5 cm).
  const Signature s = signature(r, 3.0f);
  EXPECT_GE(s.oscillation, 0.06f);
  EXPECT_LE(s.oscillation, 0.10f);
}

TEST(GaitRun, KneesFoldAndElbowsStayBent) {
  Runner run, walk;
  run.drive(10.0f, constant(3.0f));
  walk.drive(10.0f, constant(1.35f));
  const Signature s = signature(run, 3.0f);
  const Signature w = signature(walk, 3.0f);
  // Knee flexion: more than walking's in stance (human ≈ 40°; here the
  // skeleton's 20° dorsiflexion limit costs more, docs/gait.md) and ≈ 90–110°
  // in swing (Novacheck 1998).
  EXPECT_GT(s.stance_knee, w.stance_knee + 5.0f * kDeg);
  EXPECT_GE(s.stance_knee, 35.0f * kDeg);
  EXPECT_LE(s.stance_knee, 60.0f * kDeg);
  EXPECT_GE(s.swing_knee, 90.0f * kDeg);
  EXPECT_LE(s.swing_knee, 115.0f * kDeg);
  // Elbows held at ≈ 80–100° throughout.
  EXPECT_GE(s.elbow_min, 78.0f * kDeg);
  EXPECT_LE(s.elbow_max, 102.0f * kDeg);
  EXPECT_LT(w.elbow_max, 40.0f * kDeg);
  // A larger arm swing and forward lean; feet land closer under the body.
  EXPECT_GT(s.arm_swing, 1.2f * w.arm_swing);
  EXPECT_GT(s.lean, w.lean + 0.05f);
  EXPECT_LT(s.landing_ahead, 0.75f * w.landing_ahead);
  // Held within the skeleton's joint limits (the runtime's soak tolerance).
  for (const Frame* f : run.after(3.0f))
    for (std::size_t j = 1; j < kJointCount; ++j)
      ASSERT_TRUE(within_limits(f->pose.rotation[j], run.skeleton.limits[j], 0.02f))
          << joint_name(static_cast<Joint>(j)) << " at t = " << f->t;
}

TEST(GaitRun, WalkingSpeedsStayAWalk) {
  // The preferred walk and a quick one just under the transition.
  for (float v : {1.35f, 1.95f}) {
    Runner r;
    r.drive(10.0f, ramp(0.0f, v, 1.2f));
    for (const Frame& f : r.frames) {
      ASSERT_FALSE(f.running) << v << " m/s at t = " << f.t;
      ASSERT_EQ(f.weight, 0.0f);
      ASSERT_TRUE(f.planted[0] || f.planted[1]) << "no flight at " << v << " m/s, t = " << f.t;
    }
    EXPECT_GT(signature(r, 4.0f).duty, 0.5f);
  }
}

TEST(GaitRun, SwitchesWithHysteresis) {
  // 1 m/s, up to 3 m/s at 0.5 m/s², hold, back down to 1 m/s.
  Runner r;
  r.drive(2.0f, constant(1.0f));
  r.drive(6.0f, ramp(1.0f, 3.0f, 0.5f));
  r.drive(6.0f, ramp(3.0f, 1.0f, -0.5f));
  r.drive(3.0f, constant(1.0f));
  float up = -1.0f, down = -1.0f;
  for (std::size_t i = 1; i < r.frames.size(); ++i) {
    if (r.frames[i].running && !r.frames[i - 1].running) up = r.frames[i].speed;
    if (!r.frames[i].running && r.frames[i - 1].running) down = r.frames[i].speed;
  }
  EXPECT_EQ(toggles(r, 0.0f), 2) << "one switch each way";
  // The gait judges its speed smoothed over 0.1 s, so at 0.5 m/s² it
  // switches ≈ 0.05 m/s past each threshold (measured: up at 2.05, down at
  // 1.80 m/s).
  EXPECT_GE(up, 2.0f) << "runs above the walk-to-run speed";
  EXPECT_LE(up, 2.1f);
  EXPECT_LE(down, 1.9f) << "walks again a little lower";
  EXPECT_GE(down, 1.75f);
  EXPECT_FALSE(r.gait.running());
  EXPECT_EQ(r.gait.run_weight(), 0.0f);
  // Flight only while running or blending out of it: the step after the
  // blend ends may still float for a few ticks (its foot landed while the
  // run's closer landing was blended in).
  float blended = 0.0f;  // last time the run weight was above zero
  for (const Frame& f : r.frames) {
    if (f.weight > 0.0f) blended = f.t;
    if (!f.planted[0] && !f.planted[1]) {
      ASSERT_LT(f.t - blended, 0.25f) << "flight while walking, t = " << f.t;
    }
  }
  EXPECT_LT(max_stance_speed(r), 0.02f);

  // Between the two speeds each gait holds: 1.95 m/s reached from below stays
  // a walk, from above stays a run.
  Runner from_below, from_above;
  from_below.drive(2.0f, ramp(1.0f, 1.95f, 0.5f));
  from_below.drive(10.0f, constant(1.95f));
  EXPECT_FALSE(from_below.gait.running());
  EXPECT_EQ(toggles(from_below, 0.0f), 0);
  from_above.drive(4.0f, ramp(0.0f, 3.0f, 1.2f));
  from_above.drive(4.0f, ramp(3.0f, 1.95f, -0.5f));
  from_above.drive(10.0f, constant(1.95f));
  EXPECT_TRUE(from_above.gait.running());
  EXPECT_EQ(toggles(from_above, 0.0f), 1);
  EXPECT_GT(signature(from_above, 9.0f).flight, 0.1f) << "still running at 1.95 m/s";
}

// Standing start at 1.2 m/s² (Locomotion's) to 3 m/s, a 90° turn while
// running, and a stop back through a walk.
void start_turn_stop(Runner& r) {
  r.drive(5.0f, ramp(0.0f, 3.0f, 1.2f));
  r.drive(1.5f, constant(3.0f), [](float t) { return t < 1.0f ? 1.5708f : 0.0f; });
  r.drive(4.0f, ramp(3.0f, 0.0f, -1.2f));
  r.drive(1.5f, constant(0.0f));
}

TEST(GaitRun, StartTurnAndStopAreContinuous) {
  float worst[2];
  const float fps[2] = {120.0f, 240.0f};
  for (int k = 0; k < 2; ++k) {
    Runner r({}, fps[k]);
    start_turn_stop(r);
    worst[k] = max_joint_step(r);
    EXPECT_LT(max_stance_speed(r), 0.02f);
    EXPECT_LT(max_ik_error(r), 1e-3f);
    float root_step = 0.0f;
    for (std::size_t i = 1; i < r.frames.size(); ++i)
      root_step = std::max(root_step, glm::distance(r.frames[i].pose.root, r.frames[i - 1].pose.root));
    EXPECT_LT(root_step, 4.0f * r.dt) << "the pelvis moves no faster than 4 m/s";
    EXPECT_EQ(toggles(r, 0.0f), 2) << "ran, then walked again before stopping";
    EXPECT_TRUE(r.gait.standing()) << "stopped square";
  }
  // At 240 Hz no joint turns more than 0.1 rad (6°) in a tick, and halving
  // the tick roughly halves the largest step: a bounded speed, not a jump.
  EXPECT_LT(worst[1], 0.1f);
  EXPECT_LT(worst[1], 0.65f * worst[0]);
  // At the runtime's 60 Hz the pelvis, spine and arms (the run's bent
  // elbows blending in and out) move less than 0.08 rad (4.6°) a tick; the
  // legs swing faster, like a runner's (about 19 rad/s at the knee).
  Runner r;
  start_turn_stop(r);
  EXPECT_LT(max_joint_step(r, false), 0.08f);
  EXPECT_LT(max_joint_step(r), 0.4f);
}

TEST(GaitRun, EffortShapesTheRun) {
  // At one speed: Sudden quicker steps than Sustained; Strong longer stance
  // and a lower pelvis than Light; Bound less arm travel than Free.
  const auto run = [](par::Effort e) {
    Runner r(e);
    r.drive(8.0f, constant(3.0f));
    return r;
  };
  const Runner sudden = run(effort(1, 0, 0)), sustained = run(effort(-1, 0, 0));
  EXPECT_GT(signature(sudden, 3.0f).cadence, signature(sustained, 3.0f).cadence + 10.0f);
  const Runner strong = run(effort(0, 1, 0)), light = run(effort(0, -1, 0));
  EXPECT_GT(signature(strong, 3.0f).duty, signature(light, 3.0f).duty + 0.01f);
  const auto mean_height = [](const Runner& r) {
    double sum = 0.0;
    const std::vector<const Frame*> fs = r.after(3.0f);
    for (const Frame* f : fs) sum += f->pose.root.y;
    return static_cast<float>(sum / static_cast<double>(fs.size()));
  };
  EXPECT_LT(mean_height(strong), mean_height(light) - 0.01f);
  const Runner bound = run(effort(0, 0, 1)), free = run(effort(0, 0, -1));
  EXPECT_LT(signature(bound, 3.0f).arm_swing, 0.8f * signature(free, 3.0f).arm_swing);
  for (const Runner* r : {&sudden, &sustained, &strong, &light, &bound, &free}) {
    EXPECT_TRUE(r->gait.running());
    EXPECT_LT(max_stance_speed(*r), 0.02f);
    EXPECT_GT(signature(*r, 3.0f).flight, 0.15f);
  }
}

}  // namespace
}  // namespace vh::motion
