#pragma once
// What an agent's tasks act on: its body, locomotion, gaze and hands. The runtime
// owns one per agent; tasks change it only through the task manager's step.
#include <array>
#include <string>

#include <glm/vec3.hpp>

#include "vh/attention/gaze_net.h"
#include "vh/motion/locomotion.h"
#include "vh/motion/skeleton.h"
#include "vh/par/effort.h"
#include "vh/world/world.h"

namespace vh::planner {

enum class Hand : std::uint8_t { Left = 0, Right = 1 };

struct AgentBody {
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
  attention::GazeNet gaze;
  std::array<world::ObjectId, 2> held{};  // by Hand

  // Midpoint between the eyes, from the current world pose.
  glm::vec3 eye() const;
  // Horizontal distance in metres from the root to the nearest point of an object's bounds.
  float reach_distance(const world::World& world, world::ObjectId object) const;
};

}  // namespace vh::planner
