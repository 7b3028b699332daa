#include "vh/motion/pose_job.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "vh/motion/ik.h"
#include "vh/motion/pose_layers.h"

namespace vh::motion {
namespace {

// Relaxed arms: the T-pose's upper arms lowered this far (radians) toward the sides.
constexpr float kArmsDown = 1.3f;
// The head's gaze share is spread over neck and head in this proportion: at
// GazeNet's largest head turn (75°) the Head turns 45° and the Neck 30°, each
// within its limits.
constexpr float kNeckShare = 0.4f;

glm::quat yaw_pitch(float yaw, float pitch) {
  // Yaw about +Y (left positive), then pitch about the turned +X (up positive).
  return glm::angleAxis(yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(-pitch, glm::vec3(1, 0, 0));
}

bool finite(float v) { return std::isfinite(v); }

}  // namespace

void apply_lean(Pose& pose, float lean) {
  // People bend mostly at the hips: the pelvis tips forward over the legs,
  // which keep their place, and the spine curves the rest of the way.
  // Positive rotation about +X tips +Y (up) towards +Z (forward).
  constexpr float kHipShare = 0.7f;
  const glm::vec3 x{1.0f, 0.0f, 0.0f};
  glm::quat hip = glm::angleAxis(kHipShare * lean, x);
  pose.rotation[index(Joint::Hips)] = pose.rotation[index(Joint::Hips)] * hip;
  for (Joint leg : {Joint::LeftUpLeg, Joint::RightUpLeg})
    pose.rotation[index(leg)] = glm::inverse(hip) * pose.rotation[index(leg)];
  glm::quat spine = glm::angleAxis((1.0f - kHipShare) * lean / 3.0f, x);
  for (Joint j : {Joint::Spine, Joint::Spine1, Joint::Spine2})
    pose.rotation[index(j)] = pose.rotation[index(j)] * spine;
}

bool PoseJob::Validate() const {
  if (!skeleton || !gait || !pose || !world_pose) return false;
  for (float v : {root.x, root.y, root.z, heading, lean, crouch, head_yaw, head_pitch, eye_yaw, eye_pitch})
    if (!finite(v)) return false;
  if (lean < 0.0f || crouch < 0.0f) return false;
  return std::all_of(arms.begin(), arms.end(),
                     [](const ArmLayer& l) { return l.weight >= 0.0f && l.weight <= 1.0f; });
}

bool PoseJob::Run() const {
  if (!Validate()) return false;
  const Skeleton& s = *skeleton;
  Pose& p = *pose;
  p = Pose{};
  p.root = root + s.offset[index(Joint::Hips)];
  p.rotation[index(Joint::Hips)] = glm::angleAxis(heading, glm::vec3(0, 1, 0));
  p.rotation[index(Joint::LeftArm)] = glm::angleAxis(-kArmsDown, glm::vec3(0, 0, 1));
  p.rotation[index(Joint::RightArm)] = glm::angleAxis(kArmsDown, glm::vec3(0, 0, 1));
  auto layer_weight = [&](const ArmLayer& l) { return l.arm ? l.weight : 0.0f; };
  // An arm busy with a task takes over from the gait's arm swing.
  const float arm_busy = std::max(layer_weight(arms[0]), layer_weight(arms[1]));
  gait->apply(p, 1.0f - arm_busy);
  for (Side side : {Side::Left, Side::Right}) {
    const ArmLayer& l = arms[static_cast<std::size_t>(side)];
    if (!l.arm || !l.arm->active()) continue;
    Pose layer = p;
    l.arm->write(layer);
    blend_pose(p, layer, JointMask::arm(side), l.weight);
  }
  if (lean > 0.0f || crouch > 0.0f) {
    // Bend: lower the pelvis and tip it forward, with the feet kept where the
    // gait put them by leg IK.
    WorldPose feet;
    forward_kinematics(s, p, feet);
    p.root.y -= crouch;
    apply_lean(p, lean);
    WorldPose bent;
    forward_kinematics(s, p, bent);
    for (Side side : {Side::Left, Side::Right}) {
      Joint ankle = side == Side::Left ? Joint::LeftFoot : Joint::RightFoot;
      solve_leg(s, side, bent, feet.position[index(ankle)], 0.0f, p, feet.orientation[index(ankle)]);
    }
  }
  p.rotation[index(Joint::Neck)] = yaw_pitch(kNeckShare * head_yaw, kNeckShare * head_pitch);
  p.rotation[index(Joint::Head)] = yaw_pitch((1 - kNeckShare) * head_yaw, (1 - kNeckShare) * head_pitch);
  if (head_gesture) add_pose(p, head_gesture->delta(), JointMask::head(), 1.0f);
  p.rotation[index(Joint::LeftEye)] = yaw_pitch(eye_yaw, eye_pitch);
  p.rotation[index(Joint::RightEye)] = yaw_pitch(eye_yaw, eye_pitch);
  // The layers together may ask for more than a joint allows (a running arm
  // swing): every joint but the Hips, which carries the heading, is held to its
  // limits.
  for (std::size_t j = 1; j < kJointCount; ++j) p.rotation[j] = clamp_to_limits(p.rotation[j], s.limits[j]);
  forward_kinematics(s, p, *world_pose);
  return true;
}

}  // namespace vh::motion
