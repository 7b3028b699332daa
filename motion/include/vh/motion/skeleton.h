#pragma once
// The humanoid skeleton: joints named as in BVH/Mixamo exports, proportions
// scaled from the agent's height, rest pose, joint limits, forward kinematics.
// Frames: Y up, the body faces +Z at heading 0; metres and radians.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "vh/world/world.h"

namespace vh::motion {

enum class Joint : std::uint8_t {
  Hips, Spine, Spine1, Spine2, Neck, Head, LeftEye, RightEye,
  LeftShoulder, LeftArm, LeftForeArm, LeftHand,
  RightShoulder, RightArm, RightForeArm, RightHand,
  LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase,
  RightUpLeg, RightLeg, RightFoot, RightToeBase,
  Count
};
constexpr std::size_t kJointCount = static_cast<std::size_t>(Joint::Count);
constexpr std::size_t index(Joint j) { return static_cast<std::size_t>(j); }
const char* joint_name(Joint j);

// Per-joint rotation limits as Euler angles (radians) about the joint's local
// X, Y, Z axes in the rest frame.
struct JointLimits {
  glm::vec3 min{-3.1416f};
  glm::vec3 max{3.1416f};
};

struct Skeleton {
  float height = 1.75f;                      // metres, floor to top of head
  std::array<int, kJointCount> parent{};     // -1 for Hips
  std::array<glm::vec3, kJointCount> offset{};  // rest offset from the parent, metres
  std::array<JointLimits, kJointCount> limits{};

  // Anthropometric proportions scaled to height_m (> 0.5, < 2.5).
  static Skeleton humanoid(float height_m);
};

// Local joint rotations relative to the rest pose, and the root (Hips) position
// in the world frame.
struct Pose {
  glm::vec3 root{0.0f};
  std::array<glm::quat, kJointCount> rotation;
  Pose() { rotation.fill(glm::quat(1.0f, 0.0f, 0.0f, 0.0f)); }
};

// World-frame joint positions and orientations.
struct WorldPose {
  std::array<glm::vec3, kJointCount> position{};
  std::array<glm::quat, kJointCount> orientation{};
};

void forward_kinematics(const Skeleton& skeleton, const Pose& pose, WorldPose& out);

// The body as capsules per bone, for visibility and rendering (a person can hide
// a ball).
std::vector<world::Capsule> body_capsules(const Skeleton& skeleton, const WorldPose& pose);

}  // namespace vh::motion
