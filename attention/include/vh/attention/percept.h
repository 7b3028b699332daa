#pragma once
// What one agent perceived of one thing (a request's target, an object or a
// body in the periphery): what it saw, not where the thing is.
#include <cstdint>

#include <glm/vec3.hpp>

namespace vh::attention {

// Visibility is checked at most every visibility_refresh_s; position and a
// smoothed velocity are sampled while the thing is seen. Times in s, positions
// in the world frame (m).
struct Percept {
  std::uint32_t generation = 0;   // the object slot's generation (a new object starts afresh)
  bool valid = false;             // position/velocity have been sampled
  bool visible = false;
  double checked = -1e9;          // when visibility was last computed
  glm::vec3 position{0.0f};       // last sampled (actual) position
  double sampled = -1e9;
  glm::vec3 velocity{0.0f};       // m/s
  glm::vec3 seen_position{0.0f};  // last position while visible
  double seen_at = -1e9;
  bool ever_seen = false;
  double rolled = -1e9;           // last capture roll
  bool in_view = false;           // bodies: in the field and visible at the last check
};

}  // namespace vh::attention
