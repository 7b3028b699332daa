#include "vh/motion/arm_controller.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace vh::motion {
namespace {

constexpr float kDt = 1.0f / 60.0f;

// An agent standing at (1, 0, 2) facing +X, arms hanging.
struct Agent {
  Skeleton s = Skeleton::humanoid(1.75f);
  Pose pose;
  WorldPose world;
  Agent() {
    pose = rest_pose(s);
    pose.root += glm::vec3(1.0f, 0.0f, 2.0f);
    pose.rotation[0] = glm::angleAxis(1.5707963f, glm::vec3(0, 1, 0));
    pose.rotation[index(Joint::LeftArm)] = glm::angleAxis(-1.35f, glm::vec3(0, 0, 1));
    pose.rotation[index(Joint::RightArm)] = glm::angleAxis(1.35f, glm::vec3(0, 0, 1));
    forward_kinematics(s, pose, world);
  }
  // Runs the controller past its end (or until it fades out), writing its
  // layer into the pose each tick. Returns the world wrist at the contact tick
  // (or the last one).
  glm::vec3 run(ArmController& c, Side side, int* contacts = nullptr) {
    glm::vec3 at_contact(0.0f);
    bool have = false;
    const float end = c.motion()->duration() + 0.5f;
    for (float t = 0.0f; t < end && c.active(); t += kDt) {
      c.update(kDt);
      Pose p = pose;
      c.write(p);
      forward_kinematics(s, p, world);
      if (c.contact()) {
        if (contacts) ++*contacts;
        at_contact = world.position[index(arm_joints(side).wrist)];
        have = true;
      }
    }
    return have ? at_contact : world.position[index(arm_joints(side).wrist)];
  }
};

TEST(ArmController, ReportsUnreachableTargetsWithoutMoving) {
  Agent a;
  ArmController c(a.s, Side::Right);
  const ArmPlan plan = c.reach(a.world, glm::vec3(4.0f, 1.0f, 2.0f), {});
  EXPECT_FALSE(plan.started);
  EXPECT_EQ(plan.status, IkStatus::OutOfReach);
  EXPECT_GT(plan.distance, plan.reach);
  EXPECT_FALSE(c.active());
  EXPECT_EQ(c.action(), ArmAction::None);
}

TEST(ArmController, ReachStartsWhereTheHandIsAndArrivesOnTheTarget) {
  Agent a;
  ArmController c(a.s, Side::Right);
  // 45 cm ahead of the right shoulder (the agent faces +X), chest height.
  const glm::vec3 shoulder = a.world.position[index(Joint::RightArm)];
  const glm::vec3 target = shoulder + glm::vec3(0.45f, -0.15f, 0.05f);
  const glm::vec3 wrist0 = a.world.position[index(Joint::RightHand)];
  const ArmPlan plan = c.reach(a.world, target, {});
  ASSERT_TRUE(plan.started);
  EXPECT_EQ(plan.status, IkStatus::Reached);
  // No jump at the start.
  c.update(1e-4f);
  Pose p = a.pose;
  c.write(p);
  WorldPose w;
  forward_kinematics(a.s, p, w);
  EXPECT_LT(glm::length(w.position[index(Joint::RightHand)] - wrist0), 2e-3f);
  EXPECT_LT(glm::length(w.position[index(Joint::RightForeArm)] - a.world.position[index(Joint::RightForeArm)]), 0.02f);
  int contacts = 0;
  const glm::vec3 hit = a.run(c, Side::Right, &contacts);
  EXPECT_EQ(contacts, 1);
  EXPECT_LT(glm::length(hit - target), 0.01f);
  EXPECT_TRUE(c.finished());
  EXPECT_FLOAT_EQ(c.weight(), 1.0f);  // Hold: stays on the target
}

TEST(ArmController, GraspCarriesAndPlaceReleasesThenFades) {
  Agent a;
  ArmController c(a.s, Side::Left);
  const glm::vec3 shoulder = a.world.position[index(Joint::LeftArm)];
  const glm::vec3 cup = shoulder + glm::vec3(0.40f, -0.30f, -0.05f);
  ASSERT_TRUE(c.grasp(a.world, cup, {0, 0.5f, 0, 0}).started);
  EXPECT_EQ(c.action(), ArmAction::Grasp);
  int contacts = 0;
  const glm::vec3 hit = a.run(c, Side::Left, &contacts);
  EXPECT_EQ(contacts, 1);
  EXPECT_LT(glm::length(hit - cup), 0.01f);
  // Ends in the carry pose in front of the belly.
  const glm::vec3 carry = glm::conjugate(a.world.orientation[index(Joint::LeftShoulder)]) *
                          (a.world.position[index(Joint::LeftHand)] - a.world.position[index(Joint::LeftArm)]);
  EXPECT_LT(glm::length(carry - carry_wrist(a.s, Side::Left)), 0.01f);

  const glm::vec3 spot = shoulder + glm::vec3(0.35f, -0.45f, 0.15f);
  ASSERT_TRUE(c.place(a.world, spot, {}).started);
  contacts = 0;
  const glm::vec3 put = a.run(c, Side::Left, &contacts);
  EXPECT_EQ(contacts, 1);
  EXPECT_LT(glm::length(put - (spot + glm::vec3(0, 0.03f, 0))), 0.01f);
  EXPECT_FLOAT_EQ(c.weight(), 0.0f);  // returned to rest and faded out
}

TEST(ArmController, GiveHoldsOutAtMostMostOfTheReach) {
  Agent a;
  ArmController c(a.s, Side::Right);
  const glm::vec3 other = a.world.position[index(Joint::RightArm)] + glm::vec3(1.2f, -0.2f, 0.0f);
  const ArmPlan plan = c.give(a.world, other, {});
  ASSERT_TRUE(plan.started);
  int contacts = 0;
  const glm::vec3 held = a.run(c, Side::Right, &contacts);
  EXPECT_EQ(contacts, 1);
  const float ext = glm::length(held - a.world.position[index(Joint::RightArm)]);
  EXPECT_NEAR(ext, 0.85f * plan.reach, 0.01f);
  EXPECT_FALSE(c.active());
}

TEST(ArmController, GesturesRunAndFadeAndCanBeReleased) {
  Agent a;
  ArmController c(a.s, Side::Right);
  const GestureLibrary& lib = GestureLibrary::builtin();
  EXPECT_FALSE(c.gesture(a.world, *lib.find("point_at"), {}).started);  // needs a target
  ASSERT_TRUE(c.gesture(a.world, *lib.find("point_at"), {}, glm::vec3(6.0f, 1.0f, -1.0f)).started);
  ASSERT_TRUE(c.motion().has_value());
  const float d = c.motion()->duration();
  float t = 0.0f;
  while (c.active() && t < d + 2.0f) {
    c.update(kDt);
    t += kDt;
  }
  EXPECT_FALSE(c.active());
  EXPECT_NEAR(t, d + 0.3f, 0.05f);  // the fade-out after the end

  ASSERT_TRUE(c.gesture(a.world, *lib.find("wave"), {}).started);
  for (int i = 0; i < 30; ++i) c.update(kDt);
  c.release(0.2f);
  EXPECT_GT(c.weight(), 0.9f);
  for (int i = 0; i < 6; ++i) c.update(kDt);
  EXPECT_NEAR(c.weight(), 0.5f, 0.05f);
  for (int i = 0; i < 12; ++i) c.update(kDt);
  EXPECT_FALSE(c.active());
}

TEST(HeadGesture, NodsTwiceAndReturns) {
  HeadGesture nod(HeadGesture::Kind::Nod, {});
  HeadGesture quick(HeadGesture::Kind::Nod, {0, 0, 1, 0});
  EXPECT_LT(quick.duration(), nod.duration());
  int sign_changes = 0;
  float last = 0.0f, peak = 0.0f;
  while (!nod.done()) {
    nod.update(kDt);
    const glm::vec3 a = joint_angles(nod.delta().rotation[index(Joint::Head)]);
    EXPECT_NEAR(a.y, 0.0f, 1e-6f);  // pitch only
    if (std::abs(a.x) > 1e-3f) {
      if (last != 0.0f && (a.x > 0) != (last > 0)) ++sign_changes;
      last = a.x;
    }
    peak = std::max(peak, std::abs(a.x));
  }
  EXPECT_EQ(sign_changes, 3);
  EXPECT_NEAR(peak, 0.6f * 0.2f, 0.01f);
  EXPECT_NEAR(joint_angles(nod.delta().rotation[index(Joint::Head)]).x, 0.0f, 1e-4f);
  HeadGesture shake(HeadGesture::Kind::Shake, {});
  shake.update(0.2f);
  EXPECT_GT(std::abs(joint_angles(shake.delta().rotation[index(Joint::Neck)]).y), 0.01f);
}

}  // namespace
}  // namespace vh::motion
