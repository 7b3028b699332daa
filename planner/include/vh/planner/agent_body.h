#pragma once
// What an agent's tasks act on: its body, locomotion, gait, arms, gaze and
// hands. The runtime owns one per agent; tasks change it only through the task
// manager's step (and say what they want of the posture and gait in the tick's
// planner::Intent), and the runtime's pose stage turns it into a pose.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/attention/gaze_net.h"
#include "vh/motion/arm_controller.h"
#include "vh/motion/gait.h"
#include "vh/motion/locomotion.h"
#include "vh/motion/posture.h"
#include "vh/motion/skeleton.h"
#include "vh/par/effort.h"
#include "vh/world/world.h"

namespace vh::planner {

enum class Hand : std::uint8_t { Left = 0, Right = 1 };
inline motion::Side side_of(Hand h) { return h == Hand::Left ? motion::Side::Left : motion::Side::Right; }

// Deepest forward lean a task asks for, radians (about 69°: bending low).
inline constexpr float kMaxLean = 1.2f;
// Deepest crouch, metres of pelvis drop (a squat to reach the floor).
inline constexpr float kMaxCrouch = 0.65f;
// A metre of crouch costs as much as this many radians of lean when a
// posture is chosen: a person leans over a table but bends the knees for the
// floor.
inline constexpr float kCrouchCost = 2.5f;

struct AgentBody {
  // Builds the skeleton, arms and gait for a body of this height (metres).
  AgentBody(std::string name, float height);

  std::string name;
  int body = -1;  // index into World::bodies()
  float height = 1.75f;
  glm::vec3 root{0.0f};  // floor point under the pelvis, world frame
  float heading = 0.0f;  // radians, 0 faces +Z
  par::Effort effort;    // default Effort (personality)
  motion::Skeleton skeleton;
  motion::Pose pose;
  motion::WorldPose world_pose;
  motion::Locomotion locomotion;
  motion::Gait gait;
  std::array<motion::ArmController, 2> arms;  // by Hand
  // How far each arm's task layer has faded in, [0, 1]: a new arm motion
  // blends in over a moment instead of taking the arm at once.
  std::array<float, 2> arm_blend{};
  std::optional<motion::HeadGesture> head_gesture;
  // Forward bend of the trunk, radians: a task's Intent names the posture
  // (leaning over a table to reach), follow_posture moves `lean` towards it.
  float lean = 0.0f;
  // How far the pelvis is lowered by bending the knees, metres (picking
  // something up from the floor); the feet stay where they stand.
  float crouch = 0.0f;
  // The minimum-jerk courses lean and crouch follow.
  motion::PostureFollower bend;
  // Sitting: the seat the body is on or going down onto (none: standing), the
  // height of its top above the floor (m), and how far down onto it the body
  // is, [0, 1] (0 standing, 1 seated). The sit and stand tasks move `sit`; it
  // stays where they leave it, so a body stays seated after its task ends.
  world::ObjectId seat;
  float seat_height = 0.0f;
  float sit = 0.0f;
  bool seated() const { return sit > 0.0f; }
  attention::GazeNet gaze;
  std::array<world::ObjectId, 2> held{};  // by Hand

  // Midpoint between the eyes, from the current world pose.
  glm::vec3 eye() const;
  // World position of a hand's wrist.
  glm::vec3 hand(Hand h) const;
  // Horizontal distance in metres from the root to the nearest point of an object's bounds.
  float reach_distance(const world::World& world, world::ObjectId object) const;
  // A hand holding nothing and not busy with a motion, preferring the one on
  // the side of `toward` (world point); nullopt when both are in use.
  std::optional<Hand> free_hand(const world::World& world, const glm::vec3& toward) const;
  // The hand holding this object, if any.
  std::optional<Hand> holding(world::ObjectId object) const;
  // The posture that brings a hand's shoulder within comfortable reach of a
  // world point (0.95 of the arm's length) for the body standing at root
  // facing heading (default: where it stands, as it faces): of the lean
  // (radians, up to max_lean) and crouch (metres, up to max_crouch) that do,
  // the least lean + kCrouchCost × crouch; nullopt if none does.
  struct Posture {
    float lean = 0.0f;
    float crouch = 0.0f;
  };
  std::optional<Posture> posture_to_reach(Hand h, const glm::vec3& target) const;
  std::optional<Posture> posture_to_reach(Hand h, const glm::vec3& target, const glm::vec3& root, float heading,
                                          float max_lean, float max_crouch = kMaxCrouch) const;
  // The world pose of this body standing square at root facing heading, bent
  // by posture, arms relaxed (the shoulders are where a reach from there
  // will have them).
  motion::WorldPose stance(const glm::vec3& root, float heading, Posture posture) const;
  // Moves lean and crouch toward want on minimum-jerk courses (motion/posture.h)
  // taking `seconds` (0: their own pace).
  void follow_posture(float dt, Posture want, float seconds);
};

}  // namespace vh::planner
