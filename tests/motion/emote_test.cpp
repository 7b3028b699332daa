#include "vh/motion/emote.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/base/angles.h"

namespace vh::motion {
namespace {


par::Effort effort(float space, float weight, float time, float flow) { return {space, weight, time, flow}; }
const par::Effort kNeutral{};
const par::Effort kDirect = effort(1, 0, 0, 0), kIndirect = effort(-1, 0, 0, 0);
const par::Effort kStrong = effort(0, 1, 0, 0), kLight = effort(0, -1, 0, 0);
const par::Effort kSudden = effort(0, 0, 1, 0), kSustained = effort(0, 0, -1, 0);
const par::Effort kBound = effort(0, 0, 0, 1), kFree = effort(0, 0, 0, -1);

struct Frame {
  float t = 0;
  glm::vec3 wrist{0}, elbow{0};
  LimbRotations arm;
  glm::quat hand{1, 0, 0, 0};
  IkStatus ik = IkStatus::Reached;
};

std::vector<Frame> run(const ArmMotion& m, float fps = 60.0f) {
  std::vector<Frame> out;
  const int n = static_cast<int>(std::ceil(m.duration() * fps)) + 1;
  for (int i = 0; i <= n; ++i) {
    const float t = static_cast<float>(i) / fps;
    const ArmSample s = m.evaluate(t);
    out.push_back({t, s.wrist, s.elbow, s.arm, s.wrist_rotation, s.ik});
  }
  return out;
}

Keypoint key(glm::vec3 p) {
  Keypoint k;
  k.position = p;
  return k;
}

// The five goal keypoints of the demo (like the seed paper's Fig. 3), left
// shoulder frame, metres.
std::vector<Keypoint> demo_keys() {
  return {key({0.05f, -0.45f, 0.15f}), key({0.25f, -0.05f, 0.40f}), key({-0.15f, 0.15f, 0.40f}),
          key({0.30f, 0.30f, 0.20f}), key({0.10f, -0.20f, 0.35f})};
}

const glm::vec3 kReachFrom{0.10f, -0.40f, 0.15f};
const glm::vec3 kReachTo{0.15f, -0.05f, 0.45f};

ArmMotionDef reach(const par::Effort& e, Side side = Side::Left) {
  ArmMotionDef d;
  d.side = side;
  const float sx = side == Side::Left ? 1.0f : -1.0f;
  d.keypoints = {key({sx * kReachFrom.x, kReachFrom.y, kReachFrom.z}),
                 key({sx * kReachTo.x, kReachTo.y, kReachTo.z})};
  d.effort = e;
  return d;
}

ArmMotionDef demo(const par::Effort& e) {
  ArmMotionDef d;
  d.keypoints = demo_keys();
  d.effort = e;
  return d;
}

const Skeleton& skel() {
  static const Skeleton s = Skeleton::humanoid(1.75f);
  return s;
}

float angle_between(const glm::quat& a, const glm::quat& b) {
  return 2.0f * std::acos(std::min(1.0f, std::abs(glm::dot(a, b))));
}

// Time from the first millimetre of movement to settling within 1 mm of the goal.
float movement_time(const std::vector<Frame>& f, glm::vec3 start, glm::vec3 goal) {
  float onset = -1, settle = f.back().t;
  for (const Frame& x : f) {
    if (onset < 0 && glm::length(x.wrist - start) > 1e-3f) onset = x.t;
  }
  for (auto it = f.rbegin(); it != f.rend(); ++it) {
    if (glm::length(it->wrist - goal) > 1e-3f) {
      settle = it->t;
      break;
    }
  }
  return settle - onset;
}

std::vector<float> speeds(const std::vector<Frame>& f) {
  std::vector<float> v(f.size(), 0.0f);
  for (std::size_t i = 1; i < f.size(); ++i) v[i] = glm::length(f[i].wrist - f[i - 1].wrist) / (f[i].t - f[i - 1].t);
  return v;
}

// ---------------------------------------------------------------------------
// Invalid input first.

TEST(EmoteDef, RejectsBadDefinitions) {
  std::string why;
  ArmMotionDef d;
  EXPECT_FALSE(d.Validate(&why));
  EXPECT_NE(why.find("two keypoints"), std::string::npos);
  d = reach(kNeutral);
  EXPECT_TRUE(d.Validate());
  d.keypoints.back().goal = false;
  EXPECT_FALSE(d.Validate(&why));
  d = reach(kNeutral);
  d.keypoints[1].position.y = std::nanf("");
  EXPECT_FALSE(d.Validate(&why));
  EXPECT_NE(why.find("keypoint 1"), std::string::npos);
  d = reach(kNeutral);
  d.keypoints[1].duration = -1.0f;
  EXPECT_FALSE(d.Validate());
  d = reach(kNeutral);
  d.tempo = 0.0f;
  EXPECT_FALSE(d.Validate());
  EXPECT_THROW(ArmMotion(skel(), d), std::invalid_argument);
}

TEST(TimingCurve, ValidatesItsShape) {
  TimingCurve c;
  EXPECT_TRUE(c.Validate());
  c.ti = 1.2f;
  EXPECT_FALSE(c.Validate());
  c = TimingCurve{};
  c.texp = 0.0f;
  EXPECT_FALSE(c.Validate());
  c = TimingCurve{};
  c.v0 = std::nanf("");
  EXPECT_FALSE(c.Validate());
}

// ---------------------------------------------------------------------------
// Effort → parameters.

TEST(EmoteParams, NeutralAndExtremes) {
  const EmoteParams n = emote_params(kNeutral);
  EXPECT_FLOAT_EQ(n.tension, 0.0f);
  EXPECT_FLOAT_EQ(n.ti, 0.5f);
  EXPECT_FLOAT_EQ(n.texp, 1.0f);
  EXPECT_FLOAT_EQ(n.v0, 0.0f);
  EXPECT_FLOAT_EQ(n.v1, 0.0f);
  EXPECT_FLOAT_EQ(n.speed, 2.0f);
  EXPECT_EQ(n.space, InterpolationSpace::EndEffector);
  EXPECT_FLOAT_EQ(emote_params(kDirect).tension, 1.0f);
  EXPECT_FLOAT_EQ(emote_params(kIndirect).tension, -1.0f);
  EXPECT_EQ(emote_params(kIndirect).space, InterpolationSpace::ElbowPosition);
  EXPECT_EQ(emote_params(kFree).space, InterpolationSpace::JointAngles);
  EXPECT_FLOAT_EQ(emote_params(kSudden).texp, 3.0f);
  EXPECT_FLOAT_EQ(emote_params(kSudden).speed, 3.0f);
  EXPECT_FLOAT_EQ(emote_params(kSustained).speed, 1.0f);
  EXPECT_FLOAT_EQ(emote_params(kStrong).t0, 0.21f);
  EXPECT_FLOAT_EQ(emote_params(kStrong).v0, 0.1f);
  EXPECT_FLOAT_EQ(emote_params(kFree).v1, 0.2f);
  EXPECT_FLOAT_EQ(emote_params(kIndirect).wb, 0.6f);
  // Out-of-range and NaN factors are clamped / neutral.
  const EmoteParams big = emote_params(effort(0, 0, 7.0f, std::nanf("")));
  EXPECT_FLOAT_EQ(big.texp, 3.0f);
  EXPECT_EQ(big.space, InterpolationSpace::EndEffector);
  // Mixed elements keep the timing curve well formed.
  for (float s : {-1.0f, 0.0f, 1.0f}) {
    for (float w : {-1.0f, 0.0f, 1.0f}) {
      for (float t : {-1.0f, 0.0f, 1.0f}) {
        for (float f : {-1.0f, 0.0f, 1.0f}) {
          EXPECT_TRUE(TimingCurve::from(emote_params(effort(s, w, t, f))).Validate()) << s << w << t << f;
        }
      }
    }
  }
}

TEST(TimingCurve, ClosedFormIntegratesToOne) {
  for (const par::Effort& e : {kNeutral, kStrong, kLight, kSudden, kSustained, kFree, kBound, effort(-1, 1, 1, -1)}) {
    const TimingCurve c = TimingCurve::from(emote_params(e));
    EXPECT_NEAR(c.s(0.0f), 0.0f, 1e-6f);
    EXPECT_NEAR(c.s(1.0f), 1.0f, 1e-5f);
    // Compare with a numerical integral of the velocity in warped time.
    for (float tp : {0.1f, 0.3f, 0.5f, 0.8f, 0.95f}) {
      const float w = std::pow(tp, c.texp);
      const int n = 20000;
      double acc = 0.0;
      for (int i = 0; i < n; ++i) acc += c.velocity((static_cast<float>(i) + 0.5f) * w / n) * w / n;
      EXPECT_NEAR(c.s(tp), static_cast<float>(acc), 1e-4f);
    }
  }
  // Neutral defaults of the reference (t0 = 0, t1 = 1): a symmetric triangle.
  const TimingCurve tri;
  EXPECT_NEAR(tri.s(0.5f), 0.5f, 1e-6f);
  EXPECT_NEAR(tri.peak_velocity(), 2.0f, 1e-6f);
  EXPECT_NEAR(tri.s(0.25f), 1.0f - tri.s(0.75f), 1e-6f);
}

// ---------------------------------------------------------------------------
// Path.

TEST(KbSpline, TensionStraightensAndSpacingKeepsVelocity) {
  const std::vector<glm::vec3> keys{{0, 0, 0}, {1, 1, 0}, {3, 0, 0}, {4, 2, 0}};
  const std::vector<float> spacing{1.4f, 2.2f, 2.2f};
  const KbSpline<glm::vec3> tight(keys, spacing, {Tcb{1.0f}});
  // T = 1: every point of interval 1 lies on the chord.
  for (float u = 0.0f; u <= 1.0f; u += 0.1f) {
    const glm::vec3 p = tight.eval(1, u);
    const glm::vec3 ab = keys[2] - keys[1];
    const float off = glm::length(glm::cross(ab, p - keys[1])) / glm::length(ab);
    EXPECT_NEAR(off, 0.0f, 1e-5f);
  }
  // T = 0 with uneven spacing: velocity per unit spacing matches on both
  // sides of key 1 (the tangent correction).
  const KbSpline<glm::vec3> loose(keys, spacing, {Tcb{0.0f}});
  const float h = 1e-3f;
  const glm::vec3 left = (loose.eval(0, 1.0f) - loose.eval(0, 1.0f - h)) / (h * spacing[0]);
  const glm::vec3 right = (loose.eval(1, h) - loose.eval(1, 0.0f)) / (h * spacing[1]);
  EXPECT_LT(glm::length(left - right), 0.02f * glm::length(left));
  EXPECT_LT(glm::length(loose.eval(1, 0.0f) - keys[1]), 1e-6f);
  EXPECT_LT(glm::length(loose.eval(2, 1.0f) - keys[3]), 1e-6f);
  EXPECT_THROW(KbSpline<glm::vec3>(keys, {1.0f}, {Tcb{}}), std::invalid_argument);
}

TEST(Emote, DirectIsStraighterThanIndirect) {
  auto max_deviation = [](const ArmMotion& m) {
    float worst = 0.0f;
    for (const Frame& f : run(m)) {
      const ArmSample s = m.evaluate(f.t);
      const glm::vec3 a = m.keypoints()[static_cast<std::size_t>(s.segment)].position;
      const glm::vec3 b = m.keypoints()[static_cast<std::size_t>(s.segment) + 1].position;
      const glm::vec3 ab = glm::normalize(b - a);
      const glm::vec3 rel = f.wrist - a;
      worst = std::max(worst, glm::length(rel - glm::dot(rel, ab) * ab));
    }
    return worst;
  };
  const float direct = max_deviation(ArmMotion(skel(), demo(kDirect)));
  const float indirect = max_deviation(ArmMotion(skel(), demo(kIndirect)));
  const float neutral = max_deviation(ArmMotion(skel(), demo(kNeutral)));
  EXPECT_LE(direct, indirect / 1.5f);
  EXPECT_LT(direct, neutral);
  EXPECT_GT(indirect, 0.03f);  // a visibly curved path: centimetres
}

// ---------------------------------------------------------------------------
// Timing.

TEST(Emote, SuddenIsShorterThanSustained) {
  auto mt = [](const par::Effort& e) {
    const ArmMotion m(skel(), reach(e));
    return movement_time(run(m), kReachFrom, kReachTo);
  };
  const float sudden = mt(kSudden), neutral = mt(kNeutral), sustained = mt(kSustained);
  EXPECT_GE(sustained, 1.5f * sudden);
  EXPECT_GT(neutral, sudden);
  EXPECT_LT(neutral, sustained);
  // Bound lengthens too.
  EXPECT_GT(mt(kBound), neutral);
}

TEST(Emote, StrongAnticipatesNeutralDoesNot) {
  auto backswing = [](const par::Effort& e) {
    const ArmMotion m(skel(), reach(e));
    const glm::vec3 dir = glm::normalize(kReachTo - kReachFrom);
    float worst = 0.0f;
    for (const Frame& f : run(m)) worst = std::max(worst, glm::dot(kReachFrom - f.wrist, dir));
    return worst;
  };
  EXPECT_GT(backswing(kStrong), 1e-3f);  // backs away from the goal by more than a millimetre
  EXPECT_LT(backswing(kNeutral), 1e-5f);
  EXPECT_LT(backswing(kLight), 1e-5f);
  // The hand's first movement is away from the goal.
  const ArmMotion m(skel(), reach(kStrong));
  const auto f = run(m);
  std::size_t first = 1;
  while (first < f.size() && glm::length(f[first].wrist - kReachFrom) < 1e-4f) ++first;
  ASSERT_LT(first, f.size());
  EXPECT_GT(glm::length(f[first].wrist - kReachTo), glm::length(kReachFrom - kReachTo));
}

TEST(Emote, LightAndFreeOvershootBoundDoesNot) {
  auto overshoot = [](const par::Effort& e) {
    const ArmMotion m(skel(), reach(e));
    const glm::vec3 dir = glm::normalize(kReachTo - kReachFrom);
    float worst = -1.0f;
    for (const Frame& f : run(m, 240.0f)) worst = std::max(worst, glm::dot(f.wrist - kReachTo, dir));
    return worst;
  };
  EXPECT_GT(overshoot(kLight), 2e-5f);
  EXPECT_GT(overshoot(kFree), 5e-4f);
  EXPECT_LT(overshoot(kBound), 2e-6f);
  EXPECT_LT(overshoot(kNeutral), 2e-6f);
}

TEST(Emote, StrongAndSuddenPeakLaterThanLightAndSustained) {
  auto peak_fraction = [](const par::Effort& e) {
    const ArmMotion m(skel(), reach(e));
    const auto f = run(m, 240.0f);
    const auto v = speeds(f);
    const auto it = std::max_element(v.begin(), v.end());
    return f[static_cast<std::size_t>(it - v.begin())].t / m.duration();
  };
  const float strong = peak_fraction(kStrong), sudden = peak_fraction(kSudden);
  const float light = peak_fraction(kLight), sustained = peak_fraction(kSustained);
  EXPECT_GT(std::min(strong, sudden), std::max(light, sustained) + 0.3f);
  EXPECT_GT(std::min(strong, sudden), 0.6f);
  EXPECT_LT(std::max(light, sustained), 0.4f);
}

TEST(Emote, NeutralReachIsBellShapedNearMinimumJerk) {
  const ArmMotion m(skel(), reach(kNeutral));
  const auto f = run(m, 240.0f);
  const auto v = speeds(f);
  const float peak = *std::max_element(v.begin(), v.end());
  // One peak: the speed rises, then falls (no second hump above 5% of peak).
  int maxima = 0;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    if (v[i] > 0.05f * peak && v[i] >= v[i - 1] && v[i] > v[i + 1]) ++maxima;
  }
  EXPECT_EQ(maxima, 1);
  // Roughly symmetric about the middle.
  const float d = m.duration();
  const std::size_t ip = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
  EXPECT_NEAR(f[ip].t / d, 0.5f, 0.05f);
  for (float x : {0.1f, 0.2f, 0.3f}) {
    const auto at = [&](float t) { return v[static_cast<std::size_t>(std::lround(t * 240.0f))]; };
    EXPECT_NEAR(at((0.5f - x) * d), at((0.5f + x) * d), 0.1f * peak);
  }
  // Flash & Hogan: peak speed ≈ 1.875 A / D.
  const float a = glm::length(kReachTo - kReachFrom);
  EXPECT_NEAR(peak, 1.875f * a / d, 0.25f * 1.875f * a / d);
}

// ---------------------------------------------------------------------------
// Flourishes.

float wrist_range(const ArmMotion& m) {
  float lo = 1e9f, hi = -1e9f;
  for (const Frame& f : run(m)) {
    const float z = joint_angles(f.hand).z;
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  return hi - lo;
}

TEST(Emote, BoundAndStrongKeepTheWristStiff) {
  const float bound = wrist_range(ArmMotion(skel(), demo(kBound)));
  const float strong = wrist_range(ArmMotion(skel(), demo(kStrong)));
  for (const par::Effort& e : {kLight, kFree, kIndirect}) {
    const float loose = wrist_range(ArmMotion(skel(), demo(e)));
    EXPECT_GT(loose, 0.5f);  // tens of degrees
    EXPECT_LT(std::max(bound, strong), loose);
  }
}

TEST(Emote, IndirectTwistsElbowAndWrist) {
  auto twist_ranges = [](const par::Effort& e) {
    float flo = 1e9f, fhi = -1e9f, wlo = 1e9f, whi = -1e9f;
    for (const Frame& f : run(ArmMotion(skel(), demo(e)))) {
      const float fx = joint_angles(f.arm.lower).x, wx = joint_angles(f.hand).x;
      flo = std::min(flo, fx);
      fhi = std::max(fhi, fx);
      wlo = std::min(wlo, wx);
      whi = std::max(whi, wx);
    }
    return std::pair{fhi - flo, whi - wlo};
  };
  const auto [fi, wi] = twist_ranges(kIndirect);
  const auto [fd, wd] = twist_ranges(kDirect);
  EXPECT_GT(fi, 0.6f);  // forearm pronation/supination, radians
  EXPECT_GT(wi, 0.3f);  // hand roll
  EXPECT_LT(fd, 1e-3f);
  EXPECT_LT(wd, 1e-3f);
}

TEST(Emote, TorsoBreathesWithLightAndFree) {
  const ArmMotion light(skel(), reach(kLight));
  const ArmMotion bound(skel(), reach(kBound));
  EXPECT_GT(light.evaluate(0.5f * light.duration()).torso_squash, 1.05f);
  EXPECT_FLOAT_EQ(bound.evaluate(0.5f * bound.duration()).torso_squash, 1.0f);
  Pose p;
  light.apply(light.evaluate(0.5f * light.duration()), p, true);
  EXPECT_LT(joint_angles(p.rotation[index(Joint::Spine2)]).x, -0.01f);  // chest lifts
}

// ---------------------------------------------------------------------------
// Accuracy, limits, continuity, for every Effort element.

std::vector<par::Effort> all_efforts() {
  return {kNeutral, kDirect, kIndirect, kStrong, kLight, kSudden, kSustained, kBound, kFree,
          effort(1, 1, 1, 1), effort(-1, -1, -1, -1), effort(-1, 1, 1, -1)};
}

TEST(Emote, ReachesEveryGoalWithinACentimetre) {
  for (const par::Effort& e : all_efforts()) {
    for (Side side : {Side::Left, Side::Right}) {
      ArmMotionDef d = demo(e);
      d.side = side;
      if (side == Side::Right) {
        for (Keypoint& k : d.keypoints) k.position.x = -k.position.x;
      }
      const ArmMotion m(skel(), d);
      for (int i = 0; i <= m.segment_count(); ++i) {
        const ArmSample s = m.evaluate(m.segment_start(i));
        EXPECT_LT(glm::length(s.wrist - m.keypoints()[static_cast<std::size_t>(i)].position), 0.01f)
            << par::describe(e) << " goal " << i;
      }
      EXPECT_TRUE(m.evaluate(m.duration() + 1.0f).done);
    }
  }
}

TEST(Emote, JointLimitsAreNeverExceeded) {
  for (const par::Effort& e : all_efforts()) {
    const ArmMotion m(skel(), demo(e));
    const ArmJoints j = arm_joints(Side::Left);
    for (const Frame& f : run(m)) {
      ASSERT_TRUE(within_limits(f.arm.upper, skel().limits[index(j.shoulder)])) << f.t;
      ASSERT_TRUE(within_limits(f.arm.lower, skel().limits[index(j.elbow)])) << f.t;
      ASSERT_TRUE(within_limits(f.hand, skel().limits[index(j.wrist)])) << f.t;
    }
  }
}

// Largest per-frame change of any arm joint, radians.
float max_step(const std::vector<Frame>& f) {
  float worst = 0.0f;
  for (std::size_t i = 1; i < f.size(); ++i) {
    worst = std::max({worst, angle_between(f[i].arm.upper, f[i - 1].arm.upper),
                      angle_between(f[i].arm.lower, f[i - 1].arm.lower),
                      angle_between(f[i].hand, f[i - 1].hand)});
  }
  return worst;
}

TEST(Emote, NoJointJumpsBetweenFrames) {
  const float deg = kPi / 180.0f;
  for (const par::Effort& e : all_efforts()) {
    const ArmMotion m(skel(), demo(e));
    const float at60 = max_step(run(m, 60.0f));
    const float at240 = max_step(run(m, 240.0f));
    // Motion, not jumps: quartering the frame time (about) quarters the step,
    // which a discontinuity would not.
    EXPECT_LT(at240, 0.4f * at60) << par::describe(e);
    EXPECT_LT(at240, 8.0f * deg) << par::describe(e);
    // A few degrees per 60 Hz frame for each single Effort element, except
    // Sudden: EMOTE's texp = 3 ends the stroke near 5 m/s at the hand (a
    // punch), and the combinations with texp far from 1 start or end as fast.
    const bool single = std::abs(e.space) + std::abs(e.weight) + std::abs(e.time) + std::abs(e.flow) <= 1.0f;
    if (single && e.time <= 0.0f) {
      EXPECT_LT(at60, 8.0f * deg) << par::describe(e);
    }
  }
}

// ---------------------------------------------------------------------------
// Shape and interpolation spaces.

TEST(Shape, MovesKeypointsInItsPlanes) {
  const glm::vec3 p(0.1f, -0.2f, 0.35f);
  EXPECT_LT(glm::length(apply_shape(Shape{}, Side::Left, p) - p), 1e-7f);
  EXPECT_GT(apply_shape(Shape{1, 0, 0}, Side::Left, p).x, p.x + 0.02f);   // spreading: outward
  EXPECT_LT(apply_shape(Shape{-1, 0, 0}, Side::Left, p).x, p.x - 0.02f);  // enclosing
  EXPECT_LT(apply_shape(Shape{1, 0, 0}, Side::Right, glm::vec3(-p.x, p.y, p.z)).x, -p.x - 0.02f);
  EXPECT_GT(apply_shape(Shape{0, 1, 0}, Side::Left, p).y, p.y + 0.01f);   // rising
  EXPECT_GT(apply_shape(Shape{0, 0, 1}, Side::Left, p).z, p.z + 0.01f);   // advancing
  ArmMotionDef d = reach(kNeutral);
  d.shape = Shape{0, 1, 0};
  const ArmMotion m(skel(), d);
  EXPECT_GT(m.keypoints()[1].position.y, kReachTo.y);
}

TEST(Shape, TorsoShapeMovesSpineNeckAndClavicles) {
  const Skeleton& s = skel();
  auto world_for = [&](const Shape& sh) {
    WorldPose w;
    forward_kinematics(s, torso_shape(sh), w);
    return w;
  };
  const Pose zero = torso_shape(Shape{});
  for (const glm::quat& q : zero.rotation) EXPECT_NEAR(std::abs(q.w), 1.0f, 1e-6f);
  const WorldPose rest = world_for(Shape{});
  const WorldPose rising = world_for(Shape{0, 1, 0});
  const WorldPose sinking = world_for(Shape{0, -1, 0});
  const auto head = index(Joint::Head);
  // Rising lifts and draws back the head; sinking curls it forward and down.
  EXPECT_LT(rising.position[head].z, rest.position[head].z);
  EXPECT_GT(sinking.position[head].z, rest.position[head].z + 0.02f);
  EXPECT_LT(sinking.position[head].y, rest.position[head].y);
  // Spreading draws both shoulders back and apart; enclosing brings them forward.
  const WorldPose spread = world_for(Shape{1, 0, 0});
  const WorldPose enclose = world_for(Shape{-1, 0, 0});
  for (Joint j : {Joint::LeftArm, Joint::RightArm}) {
    EXPECT_LT(spread.position[index(j)].z, rest.position[index(j)].z - 0.005f);
    EXPECT_GT(enclose.position[index(j)].z, rest.position[index(j)].z + 0.005f);
  }
  // Advancing leans the trunk forward.
  const WorldPose adv = world_for(Shape{0, 0, 1});
  EXPECT_GT(adv.position[index(Joint::Neck)].z, rest.position[index(Joint::Neck)].z + 0.02f);
  // Everything stays within the joint limits, even for out-of-range input.
  const Pose big = torso_shape(Shape{3, -3, 3});
  for (std::size_t j = 0; j < kJointCount; ++j) EXPECT_TRUE(within_limits(big.rotation[j], s.limits[j]));
}

TEST(Emote, InterpolationSpaceCanBeChosen) {
  for (InterpolationSpace sp :
       {InterpolationSpace::EndEffector, InterpolationSpace::JointAngles, InterpolationSpace::ElbowPosition}) {
    ArmMotionDef d = demo(kNeutral);
    d.space = sp;
    const ArmMotion m(skel(), d);
    EXPECT_EQ(m.space(), sp);
    const ArmSample end = m.evaluate(m.duration());
    EXPECT_LT(glm::length(end.wrist - d.keypoints.back().position), 0.01f) << interpolation_space_name(sp);
  }
  // Joint-angle interpolation bends the hand path away from the straight
  // line even at neutral tension.
  ArmMotionDef d = reach(kNeutral);
  d.space = InterpolationSpace::JointAngles;
  const ArmMotion m(skel(), d);
  const ArmSample mid = m.evaluate(0.5f * m.duration());
  const glm::vec3 ab = glm::normalize(kReachTo - kReachFrom);
  const glm::vec3 rel = mid.wrist - kReachFrom;
  EXPECT_GT(glm::length(rel - glm::dot(rel, ab) * ab), 0.005f);
}

TEST(Emote, ViaPointsShapeThePathWithoutStoppingTheClock) {
  ArmMotionDef d = reach(kNeutral);
  Keypoint via = key({0.30f, -0.20f, 0.30f});
  via.goal = false;
  d.keypoints.insert(d.keypoints.begin() + 1, via);
  const ArmMotion m(skel(), d);
  EXPECT_EQ(m.segment_count(), 1);
  float closest = 1e9f;
  for (const Frame& f : run(m)) closest = std::min(closest, glm::length(f.wrist - via.position));
  EXPECT_LT(closest, 0.005f);
}

}  // namespace
}  // namespace vh::motion
