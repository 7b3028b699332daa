#include "vh/motion/skeleton.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "vh/base/angles.h"

namespace vh::motion {
namespace {


float point_segment_distance(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? glm::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

bool covered(const std::vector<world::Capsule>& caps, glm::vec3 p) {
  for (const auto& c : caps) {
    if (point_segment_distance(p, c.a, c.b) <= c.radius + 1e-4f) return true;
  }
  return false;
}

WorldPose rest_world(const Skeleton& s) {
  WorldPose w;
  forward_kinematics(s, rest_pose(s), w);
  return w;
}

TEST(Skeleton, RejectsImplausibleHeights) {
  EXPECT_THROW(Skeleton::humanoid(0.3f), std::invalid_argument);
  EXPECT_THROW(Skeleton::humanoid(3.0f), std::invalid_argument);
  EXPECT_THROW(Skeleton::humanoid(std::nanf("")), std::invalid_argument);
}

TEST(Skeleton, JointNamesAreUniqueBvhNames) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < kJointCount; ++i) names.insert(joint_name(static_cast<Joint>(i)));
  EXPECT_EQ(names.size(), kJointCount);
  EXPECT_STREQ(joint_name(Joint::LeftForeArm), "LeftForeArm");
  EXPECT_STREQ(joint_name(Joint::RightToeBase), "RightToeBase");
  EXPECT_STREQ(joint_name(Joint::Count), "");
}

TEST(Skeleton, ParentsPrecedeChildren) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  EXPECT_EQ(s.parent[0], -1);
  for (std::size_t i = 1; i < kJointCount; ++i) {
    EXPECT_GE(s.parent[i], 0);
    EXPECT_LT(static_cast<std::size_t>(s.parent[i]), i) << joint_name(static_cast<Joint>(i));
  }
}

TEST(Skeleton, VerticalSegmentsSumToHeight) {
  for (float h : {1.2f, 1.6f, 1.75f, 1.95f}) {
    const Skeleton s = Skeleton::humanoid(h);
    // Floor → ankle → knee → hip, hip → … → head joint, head joint → crown.
    const float ankle = s.offset[index(Joint::Hips)].y + s.offset[index(Joint::LeftUpLeg)].y +
                        s.offset[index(Joint::LeftLeg)].y + s.offset[index(Joint::LeftFoot)].y;
    float sum = ankle;
    sum += std::abs(s.offset[index(Joint::LeftFoot)].y) + std::abs(s.offset[index(Joint::LeftLeg)].y);
    for (Joint j : {Joint::Spine, Joint::Spine1, Joint::Spine2, Joint::Neck, Joint::Head}) {
      sum += s.offset[index(j)].y;
    }
    sum += s.head_length;
    EXPECT_NEAR(sum, h, 0.02f * h);
    // Segment lengths follow Drillis & Contini: upper arm 0.186 H, thigh 0.245 H.
    EXPECT_NEAR(glm::length(s.offset[index(Joint::LeftForeArm)]), 0.186f * h, 1e-4f);
    EXPECT_NEAR(glm::length(s.offset[index(Joint::LeftLeg)]), 0.245f * h, 1e-4f);
  }
}

TEST(Skeleton, RestPoseForwardKinematics) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  const WorldPose w = rest_world(s);
  const auto P = [&](Joint j) { return w.position[index(j)]; };
  // Feet on the floor: ankle at 0.039 H.
  EXPECT_NEAR(P(Joint::LeftFoot).y, 0.039f * 1.75f, 1e-4f);
  // Shoulder at acromion height 0.818 H, eyes at 0.936 H.
  EXPECT_NEAR(P(Joint::LeftArm).y, 0.818f * 1.75f, 1e-4f);
  EXPECT_NEAR(P(Joint::LeftEye).y, 0.936f * 1.75f, 1e-4f);
  // T-pose: the left arm points along +X, the right along -X, horizontally.
  const glm::vec3 left_arm = glm::normalize(P(Joint::LeftHand) - P(Joint::LeftArm));
  EXPECT_NEAR(left_arm.x, 1.0f, 1e-5f);
  const glm::vec3 right_arm = glm::normalize(P(Joint::RightHand) - P(Joint::RightArm));
  EXPECT_NEAR(right_arm.x, -1.0f, 1e-5f);
  // Eyes and toes ahead (+Z) of the head and ankle: the body faces +Z.
  EXPECT_GT(P(Joint::LeftEye).z, P(Joint::Head).z);
  EXPECT_GT(P(Joint::LeftToeBase).z, P(Joint::LeftFoot).z);
  // Left/right symmetry.
  EXPECT_NEAR(P(Joint::LeftHand).x, -P(Joint::RightHand).x, 1e-5f);
  EXPECT_NEAR(P(Joint::LeftFoot).x, -P(Joint::RightFoot).x, 1e-5f);
}

TEST(Skeleton, ForwardKinematicsAppliesRotations) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  Pose pose = rest_pose(s);
  pose.root = {1.0f, s.offset[0].y, 2.0f};
  // Lower the left arm to the side: -90° about Z.
  pose.rotation[index(Joint::LeftArm)] = glm::angleAxis(-kPi / 2, glm::vec3(0, 0, 1));
  // Bend the elbow 90° forward: -90° about the forearm's Y turns its +X bone to +Z.
  pose.rotation[index(Joint::LeftForeArm)] = glm::angleAxis(-kPi / 2, glm::vec3(0, 1, 0));
  WorldPose w;
  forward_kinematics(s, pose, w);
  const glm::vec3 sh = w.position[index(Joint::LeftArm)];
  const glm::vec3 el = w.position[index(Joint::LeftForeArm)];
  const glm::vec3 wr = w.position[index(Joint::LeftHand)];
  EXPECT_NEAR(w.position[0].x, 1.0f, 1e-6f);
  EXPECT_NEAR(sh.x - el.x, 0.0f, 1e-5f);
  EXPECT_NEAR(sh.y - el.y, 0.186f * 1.75f, 1e-4f);  // elbow straight below the shoulder
  EXPECT_NEAR(wr.z - el.z, 0.146f * 1.75f, 1e-4f);  // forearm points forward
  EXPECT_NEAR(wr.y, el.y, 1e-5f);
  // Turning the root turns the whole body.
  pose = rest_pose(s);
  pose.rotation[0] = glm::angleAxis(kPi / 2, glm::vec3(0, 1, 0));
  forward_kinematics(s, pose, w);
  EXPECT_GT(w.position[index(Joint::LeftEye)].x, w.position[index(Joint::Head)].x);  // faces +X
}

TEST(Skeleton, JointAnglesRoundTrip) {
  for (float x : {-1.2f, 0.0f, 0.7f}) {
    for (float y : {-2.0f, -0.3f, 0.9f}) {
      for (float z : {-1.3f, 0.0f, 1.1f}) {
        const glm::vec3 a = joint_angles(from_joint_angles({x, y, z}));
        EXPECT_NEAR(a.x, x, 1e-4f);
        EXPECT_NEAR(a.y, y, 1e-4f);
        EXPECT_NEAR(a.z, z, 1e-4f);
      }
    }
  }
}

TEST(Skeleton, LimitsAreSane) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto& l = s.limits[i];
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(l.min[k], 0.0f) << joint_name(static_cast<Joint>(i));  // rest pose allowed
      EXPECT_GE(l.max[k], 0.0f) << joint_name(static_cast<Joint>(i));
      EXPECT_LT(l.min[k], l.max[k] + 1e-6f);
      EXPECT_GE(l.min[k], -kPi - 1e-3f);
      EXPECT_LE(l.max[k], kPi + 1e-3f);
    }
    EXPECT_TRUE(within_limits(glm::quat(1, 0, 0, 0), l));
  }
  const auto& knee = s.limits[index(Joint::LeftLeg)];
  EXPECT_NEAR(knee.min.x, 0.0f, 1e-6f);  // knees do not hyperextend
  EXPECT_GT(knee.max.x, 2.0f);           // but flex past 115°
  // Elbow flexes forward only: left about -Y, right (mirrored) about +Y.
  EXPECT_LT(s.limits[index(Joint::LeftForeArm)].min.y, -2.0f);
  EXPECT_GT(s.limits[index(Joint::RightForeArm)].max.y, 2.0f);
  // Clamping brings an over-bent knee back into range.
  const glm::quat bent = glm::angleAxis(3.0f, glm::vec3(1, 0, 0));
  EXPECT_FALSE(within_limits(bent, knee));
  const glm::quat clamped = clamp_to_limits(bent, knee);
  EXPECT_TRUE(within_limits(clamped, knee));
  EXPECT_NEAR(joint_angles(clamped).x, knee.max.x, 1e-4f);
}

TEST(Skeleton, CapsulesCoverTheBody) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  const WorldPose w = rest_world(s);
  const auto caps = body_capsules(s, w);
  ASSERT_GE(caps.size(), 20u);
  float ymin = 1e9f, ymax = -1e9f, xmin = 1e9f, xmax = -1e9f;
  for (const auto& c : caps) {
    EXPECT_GT(c.radius, 0.01f);
    EXPECT_LT(c.radius, 0.2f);
    for (glm::vec3 p : {c.a, c.b}) {
      ymin = std::min(ymin, p.y - c.radius);
      ymax = std::max(ymax, p.y + c.radius);
      xmin = std::min(xmin, p.x - c.radius);
      xmax = std::max(xmax, p.x + c.radius);
    }
  }
  // Floor to crown, and fingertip to fingertip (arm span ≈ 1.0–1.1 H).
  EXPECT_NEAR(ymin, 0.0f, 0.01f);
  EXPECT_NEAR(ymax, 1.75f, 0.01f);
  EXPECT_NEAR(xmax - xmin, 1.05f * 1.75f, 0.1f * 1.75f);
  // Every joint and the midpoint of every bone is inside the body.
  for (std::size_t i = 0; i < kJointCount; ++i) {
    EXPECT_TRUE(covered(caps, w.position[i])) << joint_name(static_cast<Joint>(i));
    if (i > 0) {
      const glm::vec3 mid = 0.5f * (w.position[i] + w.position[static_cast<std::size_t>(s.parent[i])]);
      EXPECT_TRUE(covered(caps, mid)) << joint_name(static_cast<Joint>(i));
    }
  }
  // Belly, chest, nose and chin are inside; a point a metre in front is not.
  const glm::vec3 chest = w.position[index(Joint::Spine2)] + glm::vec3(0, 0, 0.1f);
  EXPECT_TRUE(covered(caps, chest));
  const glm::vec3 nose = w.position[index(Joint::Head)] + glm::vec3(0, 0.05f, 0.09f);
  EXPECT_TRUE(covered(caps, nose));
  EXPECT_FALSE(covered(caps, w.position[index(Joint::Spine2)] + glm::vec3(0, 0, 1.0f)));
}

TEST(Skeleton, CapsulesFollowThePose) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  Pose pose = rest_pose(s);
  pose.root += glm::vec3(3.0f, 0.0f, -2.0f);
  WorldPose w;
  forward_kinematics(s, pose, w);
  const auto moved = body_capsules(s, w);
  const auto rest = body_capsules(s, rest_world(s));
  ASSERT_EQ(moved.size(), rest.size());
  for (std::size_t i = 0; i < rest.size(); ++i) {
    EXPECT_NEAR(glm::length(moved[i].a - rest[i].a - glm::vec3(3, 0, -2)), 0.0f, 1e-4f);
  }
}

// The buffer-filling overload gives exactly the capsules of the returning
// one, and replaces whatever the buffer held (here another body's capsules).
TEST(Skeleton, CapsulesIntoABufferAreTheSame) {
  const Skeleton s = Skeleton::humanoid(1.75f);
  Pose pose = rest_pose(s);
  pose.root += glm::vec3(1.0f, 0.0f, 2.0f);
  pose.rotation[index(Joint::Hips)] = glm::angleAxis(0.7f, glm::vec3(0, 1, 0));
  pose.rotation[index(Joint::LeftArm)] = glm::angleAxis(-1.2f, glm::vec3(0, 0, 1));
  pose.rotation[index(Joint::RightUpLeg)] = glm::angleAxis(-0.5f, glm::vec3(1, 0, 0));
  WorldPose w;
  forward_kinematics(s, pose, w);
  const auto expected = body_capsules(s, w);
  std::vector<world::Capsule> buffer = body_capsules(Skeleton::humanoid(1.2f), rest_world(Skeleton::humanoid(1.2f)));
  buffer.push_back(world::Capsule{glm::vec3(9.0f), glm::vec3(9.0f), 1.0f});
  body_capsules(s, w, buffer);
  ASSERT_EQ(buffer.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(buffer[i].a, expected[i].a) << i;
    EXPECT_EQ(buffer[i].b, expected[i].b) << i;
    EXPECT_EQ(buffer[i].radius, expected[i].radius) << i;
  }
}

}  // namespace
}  // namespace vh::motion
