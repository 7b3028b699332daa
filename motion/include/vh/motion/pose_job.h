#pragma once
// One agent's pose for one tick, composed from every motion layer: the job the
// runtime's pose stage runs (as ozz's SamplingJob: fill the inputs, Validate(),
// Run() into the caller's output). The order is fixed: standing with the arms
// relaxed and facing the heading; the gait's legs, pelvis and arm swing; each
// arm's task layer, blended by its eased weight; sitting (apply_sit); the
// bend (lean and crouch, the feet kept where the gait put them, the pelvis
// back over the feet, the free arms hanging: apply_bend); the hands on the
// thighs when seated (rest_hands_on_thighs); the gaze's head share over Neck and
// Head; the head gesture; the eyes; the upper lids (following the eyes'
// vertical turn, shut by lid_close) and the jaw (jaw_open); every joint but
// the Hips held to its limits; forward kinematics.
#include <array>

#include "vh/motion/arm_controller.h"
#include "vh/motion/gait.h"
#include "vh/motion/skeleton.h"

namespace vh::motion {

// Bends the upper body forward by `lean` radians, mostly at the hips (the legs
// keep their place), the rest spread over the spine.
void apply_lean(Pose& pose, float lean);

// The whole-body bend of a person reaching down or across (Kaminski et al.
// 1995; Stapley et al. 1999): the trunk pitches forward by `lean` radians
// (apply_lean), the pelvis drops by `crouch` metres and moves back along the
// facing by 60 % of how far the bend alone would carry the centre
// of mass of trunk, head and legs forward (Winter's segment masses; the arms
// left out, so the bend does not depend on what they do): the weight shifts
// a little toward the balls of the feet and stays well inside them; the
// knees bend as the lowered, shifted pelvis needs them to, softening by up to
// 1.5 % of the leg's length as the lean grows (≈ 20° at 0.5 rad); the feet stay where they were by leg IK. hang[side] in
// [0, 1] is how far each arm keeps its world orientation through the bend
// (1: it hangs as it did upright, 0: it bends with the trunk, as an arm
// doing a task does). Nothing changes when lean and crouch are both 0.
// `seated` in [0, 1] is how far a seat carries the weight: the pelvis's
// balance shift is scaled by 1 - seated (a seated trunk leans without the
// pelvis sliding back on the seat).
void apply_bend(const Skeleton& skeleton, Pose& pose, float lean, float crouch,
                std::array<float, 2> hang = {1.0f, 1.0f}, float seated = 0.0f);

// Lowers the body onto a seat behind it: `sit` in [0, 1] (0 standing, 1
// seated; the caller times the course) carries the pelvis back by 0.95 of the
// thigh's length and down until, seated, the hip joints are 0.05 × height
// above the seat's top (seat_height, metres above `floor`, the root's floor
// point); the feet stay where they stood by leg IK, so the knees bend (about
// 85° seated on a seat at 0.27 × height).
void apply_sit(const Skeleton& skeleton, Pose& pose, const glm::vec3& floor, float sit, float seat_height);
// How far apply_sit carries the pelvis back from over the feet, metres: where
// the feet stand in front of a seat to sit on it.
float seat_travel(const Skeleton& skeleton);

// Seated hands on the thighs: each arm whose free[side] is above 0 (1: no task
// layer) moves its wrist, by sit × free, from where it hangs onto the top of
// its thigh, 0.7 of the way to the knee, by arm IK.
void rest_hands_on_thighs(const Skeleton& skeleton, Pose& pose, float sit, std::array<float, 2> free);

// A layer's weight as it is blended: smoothstep w²(3 - 2w), so that a layer
// fading in or out at a constant rate starts and ends at rest.
float eased_weight(float w);

struct PoseJob {
  // One arm's task layer (by Side: Left, Right).
  struct ArmLayer {
    const ArmController* arm = nullptr;  // null or inactive: no layer
    float weight = 0.0f;                 // [0, 1]: the arm's own weight × how far it has faded in
                                         // (linear; blended through eased_weight)
  };

  // Inputs. The skeleton and gait must outlive Run().
  const Skeleton* skeleton = nullptr;
  glm::vec3 root{0.0f};   // floor point under the pelvis, world frame, metres
  float heading = 0.0f;   // radians, 0 faces +Z
  const Gait* gait = nullptr;
  std::array<ArmLayer, 2> arms{};
  float lean = 0.0f;      // forward bend, radians [0, kMaxLean of the planner]
  float crouch = 0.0f;    // pelvis drop by bending the knees, metres [>= 0]
  // Sitting (apply_sit): how far the body is down onto a seat behind it,
  // [0, 1], and the seat's top above the floor, metres [>= 0]; the free hands
  // rest on the thighs as it sits when hands_on_thighs is set.
  float sit = 0.0f;
  float seat_height = 0.0f;
  bool hands_on_thighs = true;
  // The gaze: the head's share (relative to the body) and the eyes' (relative
  // to the head), radians; yaw left positive, pitch up positive.
  float head_yaw = 0.0f, head_pitch = 0.0f;
  float eye_yaw = 0.0f, eye_pitch = 0.0f;
  const HeadGesture* head_gesture = nullptr;  // null: none
  // The face: how far the eyelids are shut (0 open, 1 shut; blinks) and the
  // jaw is open (0 closed, 1 fully open; speech visemes), both in [0, 1].
  float lid_close = 0.0f;
  float jaw_open = 0.0f;

  // Outputs, written by Run(): the local pose and its world pose.
  Pose* pose = nullptr;
  WorldPose* world_pose = nullptr;

  // The inputs are usable: skeleton, gait and both outputs set, finite angles,
  // weights, lid_close, jaw_open and sit in [0, 1], lean, crouch and
  // seat_height not negative.
  bool Validate() const;
  // Composes the pose; false (outputs untouched) if Validate() fails.
  bool Run() const;
};

}  // namespace vh::motion
