#include "vh/planner/agent_body.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "vh/motion/pose_job.h"

namespace vh::planner {

AgentBody::AgentBody(std::string name_, float height_)
    : name(std::move(name_)),
      height(height_),
      skeleton(motion::Skeleton::humanoid(height_)),
      gait(skeleton),
      arms{motion::ArmController(skeleton, motion::Side::Left),
           motion::ArmController(skeleton, motion::Side::Right)} {}

glm::vec3 AgentBody::eye() const {
  using motion::Joint;
  return (world_pose.position[motion::index(Joint::LeftEye)] +
          world_pose.position[motion::index(Joint::RightEye)]) * 0.5f;
}

glm::vec3 AgentBody::hand(Hand h) const {
  return world_pose.position[motion::index(h == Hand::Left ? motion::Joint::LeftHand
                                                           : motion::Joint::RightHand)];
}

float AgentBody::reach_distance(const world::World& world, world::ObjectId object) const {
  world::Aabb b = world.bounds(object);
  float dx = std::max({b.min.x - root.x, 0.0f, root.x - b.max.x});
  float dz = std::max({b.min.z - root.z, 0.0f, root.z - b.max.z});
  return std::hypot(dx, dz);
}

std::optional<Hand> AgentBody::free_hand(const world::World& world, const glm::vec3& toward) const {
  // Left is +X in the body frame at heading 0; rotate the target into it.
  glm::vec3 d = toward - root;
  float local_x = d.x * std::cos(heading) - d.z * std::sin(heading);
  Hand first = local_x >= 0.0f ? Hand::Left : Hand::Right;
  Hand second = first == Hand::Left ? Hand::Right : Hand::Left;
  for (Hand h : {first, second}) {
    std::size_t i = static_cast<std::size_t>(h);
    if (!world.get(held[i]) && !arms[i].active()) return h;
  }
  return std::nullopt;
}

std::optional<Hand> AgentBody::holding(world::ObjectId object) const {
  for (Hand h : {Hand::Left, Hand::Right})
    if (held[static_cast<std::size_t>(h)] == object && object.valid()) return h;
  return std::nullopt;
}

std::optional<AgentBody::Posture> AgentBody::posture_to_reach(Hand h, const glm::vec3& target) const {
  using motion::Joint;
  Joint shoulder = h == Hand::Left ? Joint::LeftArm : Joint::RightArm;
  Joint fore = h == Hand::Left ? Joint::LeftForeArm : Joint::RightForeArm;
  Joint wrist = h == Hand::Left ? Joint::LeftHand : Joint::RightHand;
  // Comfortable reach: nearly the straight arm, so the elbow keeps a bend.
  float reach = 0.95f * (glm::length(skeleton.offset[motion::index(fore)]) +
                         glm::length(skeleton.offset[motion::index(wrist)]));
  constexpr float kLeanStep = 0.05f;    // radians between tried leans
  constexpr float kCrouchStep = 0.05f;  // metres between tried crouches
  motion::WorldPose wp;
  for (float c = 0.0f; c <= kMaxCrouch + 1e-4f; c += kCrouchStep) {
    for (float l = 0.0f; l <= kMaxLean + 1e-4f; l += kLeanStep) {
      motion::Pose trial = pose;
      trial.root.y += crouch - c;
      motion::apply_lean(trial, l - lean);
      motion::forward_kinematics(skeleton, trial, wp);
      if (glm::length(target - wp.position[motion::index(shoulder)]) <= reach) return Posture{l, c};
    }
  }
  return std::nullopt;
}

}  // namespace vh::planner
