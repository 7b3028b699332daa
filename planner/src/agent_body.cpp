#include "vh/planner/agent_body.h"

#include <algorithm>
#include <cmath>

namespace vh::planner {

glm::vec3 AgentBody::eye() const {
  using motion::Joint;
  return (world_pose.position[motion::index(Joint::LeftEye)] +
          world_pose.position[motion::index(Joint::RightEye)]) * 0.5f;
}

float AgentBody::reach_distance(const world::World& world, world::ObjectId object) const {
  world::Aabb b = world.bounds(object);
  float dx = std::max({b.min.x - root.x, 0.0f, root.x - b.max.x});
  float dz = std::max({b.min.z - root.z, 0.0f, root.z - b.max.z});
  return std::hypot(dx, dz);
}

}  // namespace vh::planner
