#pragma once
// A scene of nothing but floor, for runtime tests that only need room to walk.
#include <glm/vec3.hpp>

#include "vh/world/scene.h"

namespace vh::runtime::testing {

// A square floor `side` metres across, centred on the origin with its top at
// y = 0, and one agent, ava, standing at `ava_at` (metres) facing +Z.
inline world::SceneDesc bare_floor(float side, const glm::vec3& ava_at) {
  world::SceneDesc s;
  s.name = "floor";
  s.file = "<test>";
  world::ObjectDesc floor;
  floor.name = "floor";
  floor.category = "floor";
  floor.shape.size = {side, 0.1f, side};
  floor.position = {0.0f, -0.1f, 0.0f};
  s.objects.push_back(floor);
  world::AgentDesc ava;
  ava.name = "ava";
  ava.position = ava_at;
  s.agents.push_back(ava);
  return s;
}

}  // namespace vh::runtime::testing
