#pragma once
// Motor primitives for one arm, as the planner's tasks start them: reach,
// grasp, place, give and gestures (point, wave, ...), each an EMOTE motion
// from where the hand is now, under the task's Effort. A primitive reports up
// front whether its goal is within reach (so a task can walk closer first),
// flags the tick the hand arrives at its contact point (so a task can attach
// or release the object), and fades its layer out after returning to rest.
// Targets are world points. Reaches, grasps, places and gives use the
// Reaching stroke (emote.h: the human envelope), gestures the Expressive one.
// The motion starts from the hand where it is, in the shoulder frame of now,
// and its goal is laid out in the shoulder frame the body will have at
// contact (`at_contact`, default now): the trunk may still turn and bend while
// the arm moves (as people's does), as long as it has its contact posture by
// the contact.
//
// Nod and head shake are head gestures (HeadGesture below), additive on the
// Neck and Head.
#include <algorithm>
#include <cstdint>
#include <optional>

#include <glm/vec3.hpp>

#include "vh/motion/emote.h"
#include "vh/motion/gesture.h"
#include "vh/motion/ik.h"
#include "vh/motion/skeleton.h"

namespace vh::motion {

enum class ArmAction : std::uint8_t { None, Reach, Grasp, Place, Give, Gesture, Knock };
const char* arm_action_name(ArmAction a);

// Where the hand goes after the contact point.
enum class ReachEnd : std::uint8_t {
  Hold,     // stays on the target until the next primitive
  Retract,  // returns to rest and the layer fades out
  Carry,    // comes back to the carry pose in front of the body and stays
};

struct ArmPlan {
  IkStatus status = IkStatus::Reached;  // of the contact/goal point; OutOfReach: walk closer
  float distance = 0.0f;  // metres, shoulder to target
  float reach = 0.0f;     // metres, the arm's full reach
  bool started = false;   // false when out of reach: nothing moves
};

class ArmController {
 public:
  ArmController(const Skeleton& skeleton, Side side);

  // `now` is the agent's current world pose (forward_kinematics of the pose
  // the controller's layer was last written into, or of the base pose).
  ArmPlan reach(const WorldPose& now, const glm::vec3& target, const par::Effort& effort,
                ReachEnd end = ReachEnd::Hold, const WorldPose* at_contact = nullptr);
  // Reach to the object, contact (close the hand), bring it to the carry pose.
  ArmPlan grasp(const WorldPose& now, const glm::vec3& object, const par::Effort& effort,
                const WorldPose* at_contact = nullptr);
  // From wherever the hand is (usually carrying) to 3 cm above the spot,
  // contact (release), then back to rest.
  ArmPlan place(const WorldPose& now, const glm::vec3& spot, const par::Effort& effort,
                const WorldPose* at_contact = nullptr);
  // Hold the object out toward the recipient's hand (at most 85% of reach),
  // contact (hand over) after 0.4 s there, then back to rest.
  ArmPlan give(const WorldPose& now, const glm::vec3& recipient, const par::Effort& effort,
               const WorldPose* at_contact = nullptr);
  // Knocks `raps` times (1–8) on a surface: the wrist goes to `ready`
  // (world, a hand's breadth off the surface), then strikes to `contact`
  // (world: where the wrist is with the knuckles on the surface) and back to
  // ready, each strike 0.11 s in and 0.11 s out neutral (raps at ≈ 4.5 Hz),
  // then returns to rest. The Expressive stroke: strikes keep EMOTE's
  // Sudden/Strong profile. The contact is the first strike's.
  ArmPlan knock(const WorldPose& now, const glm::vec3& ready, const glm::vec3& contact, const par::Effort& effort,
                int raps = 3, const WorldPose* at_contact = nullptr);
  // Seconds from the start of the primitive under way to its contact (0 if
  // none), and to when the hand leaves the contact point after resting there
  // (the contact time if it does not rest).
  float contact_time() const { return std::max(contact_t_, 0.0f); }
  float leave_time() const { return std::max(leave_t_, contact_time()); }
  // Seconds since the primitive under way started.
  float time() const { return t_; }
  // A data gesture (point_at, wave, ...); target is a world point for those that need one.
  ArmPlan gesture(const WorldPose& now, const Gesture& g, const par::Effort& effort,
                  std::optional<glm::vec3> target = std::nullopt);
  // Fades the layer out from wherever the arm is (an interrupted task).
  // The fade is linear in weight(); the pose job eases it (pose_job.h).
  void release(float fade_s = 0.3f);

  // Advances the primitive by dt seconds (> 0).
  void update(float dt);

  ArmAction action() const { return action_; }
  bool active() const { return weight() > 0.0f; }
  // The motion has run to its end (a Hold or Carry primitive then stays put).
  bool finished() const;
  // True on the update in which the hand reached the contact point.
  bool contact() const { return contact_now_; }
  // The layer weight for composition, [0, 1].
  float weight() const;
  // The arm's shoulder, elbow and wrist rotations (the clavicle is left as is).
  void write(Pose& pose) const;
  const std::optional<ArmMotion>& motion() const { return motion_; }

 private:
  ArmPlan begin(const WorldPose& now, ArmAction action, ArmMotionDef def, std::optional<int> contact_key,
                const glm::vec3& goal_local, bool fade_at_end);
  glm::vec3 to_shoulder(const WorldPose& now, const glm::vec3& world_point) const;

  Skeleton skeleton_;
  Side side_;
  ArmAction action_ = ArmAction::None;
  std::optional<ArmMotion> motion_;
  float t_ = 0.0f;
  float contact_t_ = -1.0f;
  float leave_t_ = -1.0f;
  bool contact_now_ = false;
  bool fade_at_end_ = false;
  float fade_s_ = 0.3f;
  float fade_from_ = -1.0f;  // time the fade started, or -1
  ArmSample last_;
};

// The hand's carry pose: in front of the belly, shoulder frame, metres.
glm::vec3 carry_wrist(const Skeleton& skeleton, Side side);

// Nod (pitch) or shake (yaw) of the head: two cycles of a sine, additive on
// Neck (40%) and Head (60%). amplitude in radians; duration in neutral
// seconds, scaled by 2 / speed of the Effort as arm motions are.
class HeadGesture {
 public:
  enum class Kind : std::uint8_t { Nod, Shake };
  HeadGesture(Kind kind, const par::Effort& effort, float amplitude = 0.2f, float duration = 0.9f);
  void update(float dt);
  bool done() const { return t_ >= duration_; }
  float duration() const { return duration_; }
  // The Neck and Head rotations to add (identity elsewhere).
  Pose delta() const;

 private:
  Kind kind_;
  float amplitude_;
  float duration_;
  float t_ = 0.0f;
};

}  // namespace vh::motion
