#pragma once
// Analytic inverse kinematics for the two-segment limbs (Tolani, Goswami and
// Badler, "Real-time inverse kinematics techniques for anthropomorphic limbs",
// Graphical Models 62, 2000): the elbow (knee) angle follows from the
// shoulder–wrist distance by the law of cosines; the elbow then lies on a circle
// about the shoulder–wrist axis, and the swivel angle picks the point on it.
// Joint limits are respected: when the asked-for swivel puts the shoulder out
// of its range, the nearest feasible swivel is used (found by 10° steps each
// way, then bisection to 0.04° of the range's edge, rather than Tolani's
// closed-form interval intersection) and the result says so. A target
// that cannot be reached is reported, with the nearest pose, not clamped away.
#include <cstdint>
#include <optional>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "vh/motion/skeleton.h"

namespace vh::motion {

enum class Side : std::uint8_t { Left, Right };

// The joints of one limb.
struct ArmJoints {
  Joint clavicle, shoulder, elbow, wrist;
};
struct LegJoints {
  Joint hip, knee, ankle, toe;
};
ArmJoints arm_joints(Side side);
LegJoints leg_joints(Side side);

enum class IkStatus : std::uint8_t {
  Reached,        // the wrist/ankle is on the target, all joints within limits
  OutOfReach,     // too far (limb straightened toward it) or too close (fully bent)
  LimitReached,   // no swivel keeps every joint in range; the clamped pose misses
};
const char* ik_status_name(IkStatus s);

struct IkResult {
  IkStatus status = IkStatus::Reached;
  float error = 0.0f;             // metres from the target to the posed wrist/ankle
  float swivel = 0.0f;            // radians, the swivel actually used
  bool swivel_adjusted = false;   // the asked-for swivel broke a limit; a nearer one was used
  glm::vec3 elbow{0.0f};          // elbow/knee position, same frame as the target
  glm::vec3 end{0.0f};            // wrist/ankle position as posed, same frame as the target
  bool reached() const { return status == IkStatus::Reached; }
};

// The limb's rotations, local to each joint's parent (as in Pose).
struct LimbRotations {
  glm::quat upper{1.0f, 0.0f, 0.0f, 0.0f};  // shoulder / hip joint
  glm::quat lower{1.0f, 0.0f, 0.0f, 0.0f};  // elbow / knee joint
};

// Arm IK in the clavicle's frame with the shoulder joint at the origin (the
// "shoulder frame" EMOTE keypoints use; at rest its axes are the body's: +X
// left, +Y up, +Z forward).
//   target  — wrist position, metres, relative to the shoulder joint.
//   swivel  — radians: 0 puts the elbow as low as it can go (for a wrist
//             near the vertical through the shoulder, behind when below and in
//             front when above); positive swings it outward (away from the
//             body), for either arm.
//   forearm_twist — pronation (+) / supination (-) about the forearm, radians;
//             it does not move the wrist and is clamped to the elbow's limits.
IkResult solve_arm_local(const Skeleton& skeleton, Side side, const glm::vec3& target,
                         float swivel, float forearm_twist, LimbRotations& out);

// Where the wrist and elbow are for given arm rotations, in the shoulder frame.
void arm_positions(const Skeleton& skeleton, Side side, const LimbRotations& rot,
                   glm::vec3& elbow, glm::vec3& wrist);

// The swivel angle (as in solve_arm_local) of an elbow position for a wrist at
// `wrist`, both relative to the shoulder joint.
float swivel_of(Side side, const glm::vec3& wrist, const glm::vec3& elbow);

// Arm IK in the world: `world` must be forward_kinematics of `pose` (at least
// down to the clavicle). Writes the shoulder and elbow rotations into pose and,
// if hand_orientation is given (world frame), the wrist rotation clamped to its
// limits. Positions in the result are world-frame.
IkResult solve_arm(const Skeleton& skeleton, Side side, const WorldPose& world,
                   const glm::vec3& target, float swivel, Pose& pose,
                   std::optional<glm::quat> hand_orientation = std::nullopt);

// Leg IK for foot placement: `target` is the ankle position (world), `swivel`
// 0 points the knee straight ahead of the pelvis, positive turns it outward.
// The foot is set to foot_orientation (world; by default level with the
// pelvis's heading), clamped to the ankle's limits. Of `world` it reads only
// the Hips' orientation and the hip joint's (UpLeg's) position.
IkResult solve_leg(const Skeleton& skeleton, Side side, const WorldPose& world,
                   const glm::vec3& target, float swivel, Pose& pose,
                   std::optional<glm::quat> foot_orientation = std::nullopt);

}  // namespace vh::motion
