#pragma once
// Pose composition: the motion controllers (locomotion, arms, head/eyes,
// breath) each produce joint rotations for the joints they own; layers are
// applied in priority order onto a base pose. An override layer slerps the
// joints in its mask toward its rotations by its weight (0 keeps what is
// there, 1 replaces it: fading a reach in and out); an additive layer
// multiplies its rotation, scaled by the weight, on top (gaze offsets, breath).
#include <bitset>
#include <initializer_list>

#include "vh/motion/ik.h"
#include "vh/motion/skeleton.h"

namespace vh::motion {

struct JointMask {
  std::bitset<kJointCount> bits;

  JointMask() = default;
  JointMask(std::initializer_list<Joint> joints);
  bool has(Joint j) const { return bits.test(index(j)); }
  JointMask operator|(const JointMask& o) const;

  static JointMask all();
  static JointMask arm(Side side);   // clavicle, shoulder, elbow, wrist
  static JointMask leg(Side side);   // hip, knee, ankle, toes
  static JointMask legs();           // both legs and the Hips (root translation too)
  static JointMask spine();          // Spine, Spine1, Spine2
  static JointMask head();           // Neck, Head
  static JointMask eyes();           // LeftEye, RightEye
};

// Override: for every joint in mask, dst = slerp(dst, src, weight); the root
// position follows (lerp) when Hips is in the mask. weight is clamped to [0, 1].
void blend_pose(Pose& dst, const Pose& src, const JointMask& mask, float weight);

// Additive: for every joint in mask, dst = dst · slerp(identity, delta, weight);
// the root moves by weight · delta.root when Hips is in the mask.
void add_pose(Pose& dst, const Pose& delta, const JointMask& mask, float weight);

// Collects layers onto a base pose, then runs forward kinematics once.
class PoseComposer {
 public:
  explicit PoseComposer(const Skeleton& skeleton) : skeleton_(&skeleton), pose_(rest_pose(skeleton)) {}

  void reset(const Pose& base) { pose_ = base; }
  void override_layer(const Pose& layer, const JointMask& mask, float weight) { blend_pose(pose_, layer, mask, weight); }
  void additive_layer(const Pose& delta, const JointMask& mask, float weight) { add_pose(pose_, delta, mask, weight); }
  // Clamps every joint to the skeleton's limits (Hips excepted: it carries the heading).
  void clamp_to_limits();

  const Pose& pose() const { return pose_; }
  // forward_kinematics of the composed pose.
  const WorldPose& world();

 private:
  const Skeleton* skeleton_;
  Pose pose_;
  WorldPose world_;
};

}  // namespace vh::motion
