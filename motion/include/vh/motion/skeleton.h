#pragma once
// The humanoid skeleton: joints named as in BVH/Mixamo exports, proportions
// scaled from the agent's height, rest pose, joint limits, forward kinematics.
// Frames: Y up, the body faces +Z at heading 0; metres and radians.
//
// Rest pose: a T-pose. The body stands on the floor (y = 0) facing +Z, the arms
// horizontal with the LEFT arm along +X and the right along -X, palms down
// (thumbs toward +Z), legs straight down. Every joint's rest frame has the
// world's axes, so a rest offset is also the bone's direction in world space.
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
  // The face, children of Head: the jaw hinge (temporomandibular joint), and
  // each upper eyelid, pivoting about its eye's centre.
  Jaw, LeftEyelid, RightEyelid,
  Count
};
constexpr std::size_t kJointCount = static_cast<std::size_t>(Joint::Count);
constexpr std::size_t index(Joint j) { return static_cast<std::size_t>(j); }
// The BVH/Mixamo name ("LeftForeArm"); "" for Joint::Count.
const char* joint_name(Joint j);

// Per-joint rotation limits as Euler angles (radians) about the joint's local
// X, Y, Z axes in the rest frame. The angles are those of joint_angles() below:
// q = Ry(y) · Rz(z) · Rx(x). For the arms (bones along ±X) x is the twist about
// the bone, z raises/lowers and y swings forward/back; for the legs and spine
// (bones along ±Y) y is the twist, x flexes forward/back, z bends sideways.
struct JointLimits {
  glm::vec3 min{-3.1416f};
  glm::vec3 max{3.1416f};
};

struct Skeleton {
  float height = 1.75f;                      // metres, floor to top of head
  std::array<int, kJointCount> parent{};     // -1 for Hips
  std::array<glm::vec3, kJointCount> offset{};  // rest offset from the parent, metres;
                                                // offset[Hips] is the rest root position
  std::array<JointLimits, kJointCount> limits{};
  // Ends of the terminal segments, which have no child joint (metres).
  float head_length = 0.0f;  // Head joint (chin level) to the top of the head
  float hand_length = 0.0f;  // wrist to fingertip
  float toe_length = 0.0f;   // ToeBase (ball of the foot) to the toe tip
  float eye_radius = 0.0f;   // eyeball radius, metres (≈ 12 mm)

  // Anthropometric proportions scaled to height_m (> 0.5, < 2.5; anything else
  // is a programmer error and throws std::invalid_argument: loaders validate
  // user-given heights first).
  static Skeleton humanoid(float height_m);
};

// Local joint rotations relative to the rest pose, and the root (Hips) position
// in the world frame.
struct Pose {
  glm::vec3 root{0.0f};
  std::array<glm::quat, kJointCount> rotation;
  Pose() { rotation.fill(glm::quat(1.0f, 0.0f, 0.0f, 0.0f)); }
};

// The rest (T-) pose standing at the origin: root = skeleton.offset[Hips].
Pose rest_pose(const Skeleton& skeleton);

// World-frame joint positions and orientations.
struct WorldPose {
  std::array<glm::vec3, kJointCount> position{};
  std::array<glm::quat, kJointCount> orientation{};
};

// position[Hips] = pose.root, orientation[Hips] = rotation[Hips]; each child is
// placed at parent position + parent orientation · offset, oriented parent ·
// rotation. Joints are ordered so every parent precedes its children.
void forward_kinematics(const Skeleton& skeleton, const Pose& pose, WorldPose& out);

// Euler angles (x, y, z) in radians with q = Ry(y) · Rz(z) · Rx(x); |z| <= π/2.
// At |z| = π/2 (gimbal lock) x is reported as 0.
glm::vec3 joint_angles(const glm::quat& q);
glm::quat from_joint_angles(const glm::vec3& angles);
// The rotation with its joint angles clamped into the limits.
glm::quat clamp_to_limits(const glm::quat& q, const JointLimits& limits);
// True when q's joint angles lie within the limits widened by tolerance (radians).
bool within_limits(const glm::quat& q, const JointLimits& limits, float tolerance = 1e-3f);

// The body as capsules per bone, for visibility and rendering (a person can hide
// a ball): pelvis, three torso segments, clavicles, neck, head (a short capsule
// between chin and crown), upper arms, forearms, hands, thighs, shanks, feet, toes.
std::vector<world::Capsule> body_capsules(const Skeleton& skeleton, const WorldPose& pose);
// The same capsules written into out (its contents replaced), so a caller
// posing many bodies a tick can keep one buffer instead of allocating for each.
void body_capsules(const Skeleton& skeleton, const WorldPose& pose, std::vector<world::Capsule>& out);

}  // namespace vh::motion
