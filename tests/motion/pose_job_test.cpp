#include "vh/motion/pose_job.h"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/base/angles.h"

namespace vh::motion {
namespace {

struct Rig {
  Skeleton skeleton = Skeleton::humanoid(1.75f);
  Gait gait{skeleton};
  Pose pose;
  WorldPose world;
  Rig() { gait.reset({0, 0, 0}, 0.0f); }
  PoseJob job() {
    PoseJob j;
    j.skeleton = &skeleton;
    j.gait = &gait;
    j.pose = &pose;
    j.world_pose = &world;
    return j;
  }
  glm::vec3 at(Joint j) const { return world.position[index(j)]; }
};

TEST(PoseJob, RefusesMissingOrBadInputsAndLeavesTheOutputs) {
  Rig r;
  EXPECT_FALSE(PoseJob{}.Validate());
  PoseJob j = r.job();
  ASSERT_TRUE(j.Validate());
  j.lean = -0.1f;
  EXPECT_FALSE(j.Validate());
  j = r.job();
  j.eye_yaw = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(j.Validate());
  j = r.job();
  j.arms[0].weight = 1.5f;
  EXPECT_FALSE(j.Validate());
  r.pose.root = {7, 7, 7};
  EXPECT_FALSE(j.Run());
  EXPECT_EQ(r.pose.root, glm::vec3(7, 7, 7));
}

// Standing, the pelvis sits over the root at the skeleton's hip height and the
// body faces the heading.
TEST(PoseJob, StandsOverTheRootFacingTheHeading) {
  Rig r;
  PoseJob j = r.job();
  j.root = {1.0f, 0.0f, 2.0f};
  j.heading = kHalfPi;  // facing +X
  r.gait.reset(j.root, j.heading);
  ASSERT_TRUE(j.Run());
  const glm::vec3 hips = r.at(Joint::Hips);
  EXPECT_NEAR(hips.x, 1.0f, 0.05f);
  EXPECT_NEAR(hips.z, 2.0f, 0.05f);
  const glm::vec3 toes = 0.5f * (r.at(Joint::LeftToeBase) + r.at(Joint::RightToeBase));
  const glm::vec3 ankles = 0.5f * (r.at(Joint::LeftFoot) + r.at(Joint::RightFoot));
  EXPECT_GT(toes.x - ankles.x, 0.05f);  // the feet point along +X
}

// A bend lowers and tips the trunk while the feet stay planted (leg IK), and
// brings the head forward of the feet.
TEST(PoseJob, BendKeepsTheFeetAndBringsTheHeadForward) {
  Rig r;
  ASSERT_TRUE(r.job().Run());
  const glm::vec3 left = r.at(Joint::LeftFoot), right = r.at(Joint::RightFoot), head = r.at(Joint::Head);
  PoseJob j = r.job();
  j.lean = 0.6f;
  j.crouch = 0.15f;
  ASSERT_TRUE(j.Run());
  EXPECT_LT(glm::length(r.at(Joint::LeftFoot) - left), 0.01f);
  EXPECT_LT(glm::length(r.at(Joint::RightFoot) - right), 0.01f);
  EXPECT_GT(r.at(Joint::Head).z - head.z, 0.2f);
  EXPECT_LT(r.at(Joint::Head).y, head.y - 0.15f);
}

// The gaze's head share turns the head (Neck and Head together) by its yaw,
// and the eyes turn by theirs on top.
TEST(PoseJob, HeadAndEyesTurnByTheGazeAngles) {
  Rig r;
  PoseJob j = r.job();
  j.head_yaw = 0.5f;
  j.eye_yaw = 0.3f;
  ASSERT_TRUE(j.Run());
  const glm::vec3 head_fwd = r.world.orientation[index(Joint::Head)] * glm::vec3(0, 0, 1);
  EXPECT_NEAR(heading_of(head_fwd), 0.5f, 0.02f);
  const glm::vec3 eye_fwd = r.world.orientation[index(Joint::LeftEye)] * glm::vec3(0, 0, 1);
  EXPECT_NEAR(heading_of(eye_fwd), 0.8f, 0.02f);
}

}  // namespace
}  // namespace vh::motion
