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
  return posture_to_reach(h, target, root, heading, kMaxLean);
}

motion::WorldPose AgentBody::stance(const glm::vec3& at, float facing, Posture posture) const {
  motion::Gait standing(skeleton);
  standing.reset(at, facing);
  motion::Pose p;
  motion::WorldPose w;
  motion::PoseJob job;
  job.skeleton = &skeleton;
  job.root = at;
  job.heading = facing;
  job.gait = &standing;
  job.lean = std::max(posture.lean, 0.0f);
  job.crouch = std::max(posture.crouch, 0.0f);
  job.pose = &p;
  job.world_pose = &w;
  job.Run();
  return w;
}

std::optional<AgentBody::Posture> AgentBody::posture_to_reach(Hand h, const glm::vec3& target, const glm::vec3& at,
                                                              float facing, float max_lean,
                                                              float max_crouch) const {
  using motion::Joint;
  const Joint shoulder = h == Hand::Left ? Joint::LeftArm : Joint::RightArm;
  const Joint fore = h == Hand::Left ? Joint::LeftForeArm : Joint::RightForeArm;
  const Joint wrist = h == Hand::Left ? Joint::LeftHand : Joint::RightHand;
  // Comfortable reach: nearly the straight arm, so the elbow keeps a bend.
  const float reach = 0.95f * (glm::length(skeleton.offset[motion::index(fore)]) +
                               glm::length(skeleton.offset[motion::index(wrist)]));
  constexpr float kLeanStep = 0.05f;    // radians between tried leans
  constexpr float kCrouchStep = 0.05f;  // metres between tried crouches
  std::optional<Posture> best;
  float best_cost = 0.0f;
  for (float c = 0.0f; c <= max_crouch + 1e-4f; c += kCrouchStep) {
    if (best && kCrouchCost * c >= best_cost) break;
    // The least lean that reaches at this crouch.
    for (float l = 0.0f; l <= max_lean + 1e-4f; l += kLeanStep) {
      const float cost = l + kCrouchCost * c;
      if (best && cost >= best_cost) break;
      const motion::WorldPose w = stance(at, facing, {l, c});
      if (glm::length(target - w.position[motion::index(shoulder)]) <= reach) {
        best = Posture{l, c};
        best_cost = cost;
        break;
      }
    }
  }
  return best;
}

void AgentBody::follow_posture(float dt, Posture want, float seconds) {
  bend.update(dt, want.lean, want.crouch, seconds);
  lean = bend.lean();
  crouch = bend.crouch();
}

}  // namespace vh::planner
