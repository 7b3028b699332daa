#include "vh/motion/pose_layers.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace vh::motion {
namespace {

float angle_of(const glm::quat& q) { return 2.0f * std::acos(std::min(1.0f, std::abs(q.w))); }

TEST(PoseLayers, MasksNameTheRightJoints) {
  const JointMask arm = JointMask::arm(Side::Right);
  EXPECT_TRUE(arm.has(Joint::RightForeArm));
  EXPECT_TRUE(arm.has(Joint::RightShoulder));
  EXPECT_FALSE(arm.has(Joint::LeftForeArm));
  EXPECT_EQ(arm.bits.count(), 4u);
  EXPECT_EQ(JointMask::legs().bits.count(), 9u);
  EXPECT_EQ(JointMask::all().bits.count(), kJointCount);
  EXPECT_EQ((JointMask::head() | JointMask::eyes()).bits.count(), 4u);
}

TEST(PoseLayers, OverrideBlendsOnlyMaskedJoints) {
  Pose base;
  Pose layer;
  layer.root = {1.0f, 0.0f, 0.0f};
  for (auto& q : layer.rotation) q = glm::angleAxis(1.0f, glm::vec3(0, 0, 1));
  Pose p = base;
  blend_pose(p, layer, JointMask::arm(Side::Left), 0.5f);
  EXPECT_NEAR(angle_of(p.rotation[index(Joint::LeftForeArm)]), 0.5f, 1e-4f);
  EXPECT_NEAR(angle_of(p.rotation[index(Joint::RightForeArm)]), 0.0f, 1e-6f);
  EXPECT_EQ(p.root, glm::vec3(0.0f));  // Hips not in the mask
  blend_pose(p, layer, JointMask::legs(), 1.0f);
  EXPECT_NEAR(angle_of(p.rotation[index(Joint::LeftLeg)]), 1.0f, 1e-4f);
  EXPECT_NEAR(p.root.x, 1.0f, 1e-6f);
  Pose q = base;
  blend_pose(q, layer, JointMask::all(), 0.0f);
  EXPECT_NEAR(angle_of(q.rotation[index(Joint::Head)]), 0.0f, 1e-6f);
  blend_pose(q, layer, JointMask::all(), 5.0f);  // clamped to 1
  EXPECT_NEAR(angle_of(q.rotation[index(Joint::Head)]), 1.0f, 1e-4f);
}

TEST(PoseLayers, AdditiveComposesOnTop) {
  Pose p;
  p.rotation[index(Joint::Head)] = glm::angleAxis(0.3f, glm::vec3(0, 1, 0));
  Pose d;
  d.rotation[index(Joint::Head)] = glm::angleAxis(0.2f, glm::vec3(0, 1, 0));
  add_pose(p, d, JointMask::head(), 1.0f);
  EXPECT_NEAR(joint_angles(p.rotation[index(Joint::Head)]).y, 0.5f, 1e-4f);
  add_pose(p, d, JointMask::head(), 0.5f);
  EXPECT_NEAR(joint_angles(p.rotation[index(Joint::Head)]).y, 0.6f, 1e-4f);
}

TEST(PoseLayers, ComposerClampsAndRunsForwardKinematics) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  PoseComposer c(s);
  Pose bent = rest_pose(s);
  bent.rotation[index(Joint::LeftLeg)] = glm::angleAxis(-0.5f, glm::vec3(1, 0, 0));  // hyperextended knee
  c.reset(bent);
  Pose turn;
  turn.root = bent.root;
  turn.rotation[0] = glm::angleAxis(3.0f, glm::vec3(0, 1, 0));
  c.override_layer(turn, JointMask{Joint::Hips}, 1.0f);
  c.clamp_to_limits();
  EXPECT_TRUE(within_limits(c.pose().rotation[index(Joint::LeftLeg)], s.limits[index(Joint::LeftLeg)]));
  EXPECT_NEAR(joint_angles(c.pose().rotation[0]).y, 3.0f, 1e-4f);  // the heading is kept
  const WorldPose& w = c.world();
  EXPECT_NEAR(w.position[0].y, s.offset[0].y, 1e-6f);
  EXPECT_LT(w.position[index(Joint::LeftEye)].z, w.position[index(Joint::Head)].z);  // faces -Z now
}

}  // namespace
}  // namespace vh::motion
