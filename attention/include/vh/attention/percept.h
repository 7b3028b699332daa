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
  double captured_at = -1e9;      // when it last captured attention, s
  bool in_view = false;           // bodies: in the field and visible at the last check
  // Capture in continuous time: an exposure (moving in the periphery, or a
  // person's arrival) accumulates hazard each update and captures attention
  // when that reaches an Exp(1) draw.
  double exposed = -1.0;          // when the exposure began, s; negative: none under way
  bool onset = false;             // the exposure is a person's arrival
  float hazard = 0.0f;            // accumulated since then
  float threshold = 0.0f;         // captured when hazard reaches this
};

}  // namespace vh::attention
