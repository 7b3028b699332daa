#include "vh/motion/pose_layers.h"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>

namespace vh::motion {

JointMask::JointMask(std::initializer_list<Joint> joints) {
  for (Joint j : joints) bits.set(index(j));
}

JointMask JointMask::operator|(const JointMask& o) const {
  JointMask m;
  m.bits = bits | o.bits;
  return m;
}

JointMask JointMask::all() {
  JointMask m;
  m.bits.set();
  return m;
}

JointMask JointMask::arm(Side side) {
  const ArmJoints j = arm_joints(side);
  return {j.clavicle, j.shoulder, j.elbow, j.wrist};
}

JointMask JointMask::leg(Side side) {
  const LegJoints j = leg_joints(side);
  return {j.hip, j.knee, j.ankle, j.toe};
}

JointMask JointMask::legs() { return leg(Side::Left) | leg(Side::Right) | JointMask{Joint::Hips}; }
JointMask JointMask::spine() { return {Joint::Spine, Joint::Spine1, Joint::Spine2}; }
JointMask JointMask::head() { return {Joint::Neck, Joint::Head}; }
JointMask JointMask::eyes() { return {Joint::LeftEye, Joint::RightEye}; }

void blend_pose(Pose& dst, const Pose& src, const JointMask& mask, float weight) {
  const float w = std::clamp(weight, 0.0f, 1.0f);
  if (w == 0.0f) return;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (!mask.bits.test(j)) continue;
    dst.rotation[j] = w == 1.0f ? src.rotation[j] : glm::normalize(glm::slerp(dst.rotation[j], src.rotation[j], w));
  }
  if (mask.has(Joint::Hips)) dst.root += (src.root - dst.root) * w;
}

void add_pose(Pose& dst, const Pose& delta, const JointMask& mask, float weight) {
  const float w = std::clamp(weight, 0.0f, 1.0f);
  if (w == 0.0f) return;
  const glm::quat id(1.0f, 0.0f, 0.0f, 0.0f);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (!mask.bits.test(j)) continue;
    const glm::quat d = w == 1.0f ? delta.rotation[j] : glm::slerp(id, delta.rotation[j], w);
    dst.rotation[j] = glm::normalize(dst.rotation[j] * d);
  }
  if (mask.has(Joint::Hips)) dst.root += delta.root * w;
}

void PoseComposer::clamp_to_limits() {
  for (std::size_t j = 1; j < kJointCount; ++j) {
    pose_.rotation[j] = motion::clamp_to_limits(pose_.rotation[j], skeleton_->limits[j]);
  }
}

const WorldPose& PoseComposer::world() {
  forward_kinematics(*skeleton_, pose_, world_);
  return world_;
}

}  // namespace vh::motion
