#include "vh/motion/ik.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/base/angles.h"

namespace vh::motion {
namespace {


struct Fixture {
  Skeleton s = Skeleton::humanoid(1.75f);
  Pose pose = rest_pose(s);
  WorldPose world;
  Fixture() { forward_kinematics(s, pose, world); }
  glm::vec3 at(Joint j) const { return world.position[index(j)]; }
  void update() { forward_kinematics(s, pose, world); }
  bool all_within_limits() const {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (!within_limits(pose.rotation[i], s.limits[i])) return false;
    }
    return true;
  }
};

TEST(ArmIk, ReachesTargetsInFrontWithinLimits) {
  for (Side side : {Side::Left, Side::Right}) {
    const float sx = side == Side::Left ? 1.0f : -1.0f;
    int reached = 0;
    // Everything in front of the shoulder within 0.55 m (the arm is 0.58 m).
    for (float x : {-0.15f, 0.0f, 0.15f, 0.25f}) {
      for (float y : {-0.35f, -0.2f, 0.0f, 0.2f}) {
        for (float z : {0.2f, 0.3f, 0.35f}) {
          Fixture f;
          const glm::vec3 shoulder = f.at(arm_joints(side).shoulder);
          const glm::vec3 target = shoulder + glm::vec3(sx * x, y, z);
          const IkResult r = solve_arm(f.s, side, f.world, target, 0.3f, f.pose);
          f.update();
          EXPECT_TRUE(f.all_within_limits());
          if (r.reached()) {
            ++reached;
            EXPECT_LT(r.error, 1e-4f);
            EXPECT_LT(glm::length(f.at(arm_joints(side).wrist) - target), 1e-4f);
            EXPECT_LT(glm::length(f.at(arm_joints(side).elbow) - r.elbow), 1e-4f);
          } else {
            EXPECT_GT(r.error, 0.0f);
          }
        }
      }
    }
    EXPECT_EQ(reached, 48);  // the whole front workspace is reachable
  }
}

TEST(ArmIk, ReportsTargetsOutOfReach) {
  Fixture f;
  const float reach = 0.186f * 1.75f + 0.146f * 1.75f;
  const glm::vec3 shoulder = f.at(Joint::LeftArm);
  const glm::vec3 far = shoulder + glm::vec3(0.0f, 0.0f, 1.5f);
  const IkResult r = solve_arm(f.s, Side::Left, f.world, far, 0.0f, f.pose);
  EXPECT_EQ(r.status, IkStatus::OutOfReach);
  EXPECT_NEAR(r.error, 1.5f - reach, 1e-3f);
  f.update();
  // The arm is straight and points at the target.
  const glm::vec3 dir = glm::normalize(f.at(Joint::LeftHand) - shoulder);
  EXPECT_GT(dir.z, 0.9999f);
  EXPECT_TRUE(f.all_within_limits());
  // A target inside the shoulder is too close for a 150° elbow.
  const IkResult close = solve_arm(f.s, Side::Left, f.world, shoulder + glm::vec3(0, 0, 0.02f), 0.0f, f.pose);
  EXPECT_EQ(close.status, IkStatus::OutOfReach);
  EXPECT_GT(close.error, 0.05f);
}

TEST(ArmIk, SwivelSwingsTheElbowOutwardAndKeepsTheWrist) {
  for (Side side : {Side::Left, Side::Right}) {
    const float sx = side == Side::Left ? 1.0f : -1.0f;
    const glm::vec3 target(sx * 0.1f, -0.15f, 0.35f);  // shoulder frame
    LimbRotations low, out;
    const IkResult a = solve_arm_local(Skeleton::humanoid(1.75f), side, target, 0.0f, 0.0f, low);
    const IkResult b = solve_arm_local(Skeleton::humanoid(1.75f), side, target, 0.8f, 0.0f, out);
    ASSERT_TRUE(a.reached());
    ASSERT_TRUE(b.reached());
    EXPECT_GT(sx * (b.elbow.x - a.elbow.x), 0.05f);  // outward
    EXPECT_GT(b.elbow.y, a.elbow.y);                // and up: swivel 0 is the lowest elbow
    EXPECT_LT(glm::length(a.end - target), 1e-5f);
    EXPECT_LT(glm::length(b.end - target), 1e-5f);
    EXPECT_NEAR(swivel_of(side, target, a.elbow), 0.0f, 1e-3f);
    EXPECT_NEAR(swivel_of(side, target, b.elbow), 0.8f, 1e-3f);
    glm::vec3 elbow, wrist;
    arm_positions(Skeleton::humanoid(1.75f), side, out, elbow, wrist);
    EXPECT_LT(glm::length(wrist - target), 1e-5f);
  }
}

TEST(ArmIk, ForearmTwistDoesNotMoveTheWrist) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  LimbRotations r0, r1;
  const glm::vec3 target(0.1f, -0.1f, 0.4f);
  solve_arm_local(s, Side::Left, target, 0.2f, 0.0f, r0);
  solve_arm_local(s, Side::Left, target, 0.2f, 0.7f, r1);
  EXPECT_NEAR(joint_angles(r1.lower).x, 0.7f, 1e-4f);
  glm::vec3 e, w;
  arm_positions(s, Side::Left, r1, e, w);
  EXPECT_LT(glm::length(w - target), 1e-5f);
  // Twist is clamped to the elbow's range.
  solve_arm_local(s, Side::Left, target, 0.2f, 3.0f, r1);
  EXPECT_TRUE(within_limits(r1.lower, s.limits[index(Joint::LeftForeArm)]));
}

TEST(ArmIk, InfeasibleSwivelIsAdjustedWithinLimits) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  LimbRotations r;
  // Reaching across the chest with the elbow swung up and inward needs more
  // humeral rotation than the shoulder has.
  const glm::vec3 target(-0.3f, -0.1f, 0.25f);
  const IkResult res = solve_arm_local(s, Side::Left, target, -2.0f, 0.0f, r);
  EXPECT_TRUE(within_limits(r.upper, s.limits[index(Joint::LeftArm)]));
  if (res.reached()) {
    EXPECT_TRUE(res.swivel_adjusted);
    EXPECT_LT(res.error, 1e-4f);
  } else {
    EXPECT_EQ(res.status, IkStatus::LimitReached);
  }
  // Behind the back at head height: no swivel fits; reported, not faked.
  const IkResult behind = solve_arm_local(s, Side::Left, glm::vec3(-0.2f, 0.2f, -0.3f), 0.0f, 0.0f, r);
  EXPECT_EQ(behind.status, IkStatus::LimitReached);
  EXPECT_GT(behind.error, 0.01f);
  EXPECT_TRUE(within_limits(r.upper, s.limits[index(Joint::LeftArm)]));
  EXPECT_STREQ(ik_status_name(behind.status), "joint limit");
}

TEST(ArmIk, AdjustedSwivelMovesContinuouslyWithTheTarget) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  glm::vec3 prev_elbow(0.0f);
  int adjusted = 0;
  for (int i = 0; i <= 200; ++i) {
    // Sweep 30 cm across the chest asking for an elbow swung up and inward.
    const glm::vec3 target(0.15f - 0.0015f * static_cast<float>(i), -0.1f, 0.3f);
    LimbRotations r;
    const IkResult res = solve_arm_local(s, Side::Left, target, -2.0f, 0.0f, r);
    ASSERT_TRUE(res.reached());
    if (res.swivel_adjusted) ++adjusted;
    if (i > 0) {
      EXPECT_LT(glm::length(res.elbow - prev_elbow), 0.005f) << i;  // 1.5 mm target steps
    }
    prev_elbow = res.elbow;
  }
  EXPECT_GT(adjusted, 100);
}

TEST(LegIk, PlacesTheFootWithTheKneeForward) {
  for (Side side : {Side::Left, Side::Right}) {
    Fixture f;
    const LegJoints j = leg_joints(side);
    const glm::vec3 ankle = f.at(j.ankle);
    // A step: foot 25 cm forward and 10 cm up (knee must bend).
    const glm::vec3 target = ankle + glm::vec3(0.0f, 0.10f, 0.25f);
    const IkResult r = solve_leg(f.s, side, f.world, target, 0.0f, f.pose);
    f.update();
    ASSERT_TRUE(r.reached()) << ik_status_name(r.status);
    EXPECT_LT(glm::length(f.at(j.ankle) - target), 1e-4f);
    EXPECT_TRUE(f.all_within_limits());
    // The knee is ahead of the hip–ankle line.
    const glm::vec3 hip = f.at(j.hip);
    const glm::vec3 mid = 0.5f * (hip + target);
    EXPECT_GT(f.at(j.knee).z, mid.z + 0.02f);
    // The foot stays level: the toe base at the ankle's height minus its rest drop.
    EXPECT_NEAR(f.at(j.toe).y - f.at(j.ankle).y, f.s.offset[index(j.toe)].y, 1e-3f);
  }
}

TEST(LegIk, FollowsTheRootAndReportsOverreach) {
  Fixture f;
  f.pose.root += glm::vec3(2.0f, -0.1f, 1.0f);  // crouch a little
  f.pose.rotation[0] = glm::angleAxis(kPi / 2, glm::vec3(0, 1, 0));
  f.update();
  const glm::vec3 floor_point(2.0f + 0.09f, 0.068f, 1.0f);
  const IkResult r = solve_leg(f.s, Side::Left, f.world, floor_point, 0.0f, f.pose);
  f.update();
  EXPECT_TRUE(r.reached());
  EXPECT_LT(glm::length(f.at(Joint::LeftFoot) - floor_point), 1e-4f);
  const IkResult far = solve_leg(f.s, Side::Left, f.world, floor_point + glm::vec3(0, -1.0f, 0), 0.0f, f.pose);
  EXPECT_EQ(far.status, IkStatus::OutOfReach);
  EXPECT_GT(far.error, 0.5f);
}

}  // namespace
}  // namespace vh::motion
