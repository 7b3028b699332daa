#include "vh/motion/pose_job.h"

#include <algorithm>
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

TEST(PoseJob, RefusesABadSit) {
  Rig r;
  PoseJob j = r.job();
  j.sit = 1.5f;
  EXPECT_FALSE(j.Validate());
  j = r.job();
  j.sit = -0.1f;
  EXPECT_FALSE(j.Validate());
  j = r.job();
  j.seat_height = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(j.Validate());
}

// Seated on a 0.47 m seat behind the feet: the hip joints 0.05 × height above
// it and 0.95 of a thigh behind the ankles, the ankles where they stood, the
// knees bent near a right angle; halfway down, halfway there.
TEST(PoseJob, SitsOntoTheSeatBehindTheFeet) {
  Rig r;
  PoseJob j = r.job();
  ASSERT_TRUE(j.Run());
  const glm::vec3 ankle = r.at(Joint::LeftFoot), hips_standing = r.at(Joint::Hips);
  j.sit = 1.0f;
  j.seat_height = 0.47f;
  ASSERT_TRUE(j.Run());
  const glm::vec3 hips = r.at(Joint::Hips);
  EXPECT_NEAR(hips.y, 0.47f + 0.05f * 1.75f, 0.005f);
  EXPECT_NEAR(hips.z, -0.95f * 0.245f * 1.75f, 0.005f);  // facing +Z: behind is -Z
  EXPECT_LT(glm::length(r.at(Joint::LeftFoot) - ankle), 0.002f);
  const glm::vec3 thigh = r.at(Joint::LeftLeg) - r.at(Joint::LeftUpLeg);
  const glm::vec3 shank = r.at(Joint::LeftFoot) - r.at(Joint::LeftLeg);
  const float knee = std::acos(glm::dot(glm::normalize(thigh), glm::normalize(shank))) * kRadToDeg;
  EXPECT_GT(knee, 75.0f);
  EXPECT_LT(knee, 95.0f);
  // The knee comes forward of the ankle by less than a hand (shin near vertical).
  EXPECT_LT(std::abs(r.at(Joint::LeftLeg).z - ankle.z), 0.1f);
  j.sit = 0.5f;
  ASSERT_TRUE(j.Run());
  EXPECT_NEAR(r.at(Joint::Hips).y, 0.5f * (hips_standing.y + hips.y), 0.005f);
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

// A bend lowers and tips the trunk while the feet stay planted (leg IK) and
// brings the head forward; the pelvis moves back so that the centre of mass
// (whole body, arms included, Winter's segment masses, computed here from the
// joints) stays over the feet, and the knees bend (Stapley et al. 1999).
glm::vec3 whole_body_centre(const WorldPose& w) {
  struct Seg {
    Joint a, b;
    float mass, along;
  };
  const Seg segs[] = {
      {Joint::Hips, Joint::Neck, 0.497f, 0.5f},             {Joint::Neck, Joint::Head, 0.081f, 1.0f},
      {Joint::LeftArm, Joint::LeftForeArm, 0.028f, 0.436f}, {Joint::RightArm, Joint::RightForeArm, 0.028f, 0.436f},
      {Joint::LeftForeArm, Joint::LeftHand, 0.022f, 0.6f},  {Joint::RightForeArm, Joint::RightHand, 0.022f, 0.6f},
      {Joint::LeftUpLeg, Joint::LeftLeg, 0.1f, 0.433f},     {Joint::RightUpLeg, Joint::RightLeg, 0.1f, 0.433f},
      {Joint::LeftLeg, Joint::LeftFoot, 0.061f, 0.5f},      {Joint::RightLeg, Joint::RightFoot, 0.061f, 0.5f},
  };
  glm::vec3 sum{0.0f};
  float m = 0.0f;
  for (const Seg& s : segs) {
    sum += s.mass * (w.position[index(s.a)] + s.along * (w.position[index(s.b)] - w.position[index(s.a)]));
    m += s.mass;
  }
  return sum / m;
}

float knee_flexion(const WorldPose& w, Joint hip, Joint knee, Joint ankle) {
  const glm::vec3 thigh = glm::normalize(w.position[index(knee)] - w.position[index(hip)]);
  const glm::vec3 shank = glm::normalize(w.position[index(ankle)] - w.position[index(knee)]);
  return std::acos(std::clamp(glm::dot(thigh, shank), -1.0f, 1.0f));
}

TEST(PoseJob, BendKeepsTheFeetAndTheBalance) {
  Rig r;
  ASSERT_TRUE(r.job().Run());
  const glm::vec3 left = r.at(Joint::LeftFoot), right = r.at(Joint::RightFoot), head = r.at(Joint::Head);
  const glm::vec3 hips = r.at(Joint::Hips), centre = whole_body_centre(r.world);
  const float deg = kPi / 180.0f;
  for (float lean : {0.3f, 0.6f, 0.9f}) {
    PoseJob j = r.job();
    j.lean = lean;
    j.crouch = 0.15f;
    ASSERT_TRUE(j.Run());
    EXPECT_LT(glm::length(r.at(Joint::LeftFoot) - left), 0.01f);
    EXPECT_LT(glm::length(r.at(Joint::RightFoot) - right), 0.01f);
    EXPECT_GT(r.at(Joint::Head).z - head.z, 0.2f * lean);
    EXPECT_LT(r.at(Joint::Head).y, head.y - 0.15f);
    // The pelvis goes back and the centre of mass stays over the feet: behind
    // the balls of the feet, within 8 cm of where it stood.
    EXPECT_LT(r.at(Joint::Hips).z, hips.z - 0.1f * lean) << lean;
    const float com = whole_body_centre(r.world).z;
    EXPECT_NEAR(com, centre.z, 0.08f) << lean;
    EXPECT_LT(com, std::min(r.at(Joint::LeftToeBase).z, r.at(Joint::RightToeBase).z)) << lean;
    EXPECT_GT(knee_flexion(r.world, Joint::LeftUpLeg, Joint::LeftLeg, Joint::LeftFoot), 15.0f * deg);
  }
  // A lean alone softens the knees: bent, not locked.
  PoseJob j = r.job();
  j.lean = 0.7f;
  ASSERT_TRUE(j.Run());
  const float knee = knee_flexion(r.world, Joint::RightUpLeg, Joint::RightLeg, Joint::RightFoot);
  EXPECT_GT(knee, 10.0f * deg);
  EXPECT_LT(knee, 35.0f * deg);
}

// The free arm hangs through a bend; an arm with a task bends with the trunk.
TEST(PoseJob, TheFreeArmHangs) {
  Rig r;
  ASSERT_TRUE(r.job().Run());
  const auto arm_dir = [&](Joint sh, Joint wr) { return glm::normalize(r.at(wr) - r.at(sh)); };
  const glm::vec3 upright = arm_dir(Joint::LeftArm, Joint::LeftForeArm);
  PoseJob j = r.job();
  j.lean = 0.8f;
  ASSERT_TRUE(j.Run());
  EXPECT_GT(glm::dot(arm_dir(Joint::LeftArm, Joint::LeftForeArm), upright), std::cos(0.05f));
}

TEST(PoseJob, LayerWeightsAreEased) {
  EXPECT_FLOAT_EQ(eased_weight(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(eased_weight(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(eased_weight(0.5f), 0.5f);
  // Zero slope at both ends: a fade at a constant rate starts and ends at rest.
  EXPECT_LT(eased_weight(0.01f), 0.001f);
  EXPECT_GT(eased_weight(0.99f), 0.999f);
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
