#pragma once
// Root motion along a path of floor points: accelerates to the walking speed,
// turns towards the next waypoint (on the spot when it lies far to the side),
// and decelerates to stop at the last one. The path comes from the caller:
// the planner's walk asks world::NavMesh for it (a straight line without one).
//
// A tick is two halves so that a crowd can come in between: steer() turns the
// heading and says what velocity the root wants; the caller moves the root
// (straight by that velocity, or wherever crowd avoidance lets it go) and
// tells moved() the velocity it really moved at. update() does both with no
// one in the way. Held back by others, the walk slows (its speed never runs
// more than 0.5 m/s ahead of the real one); pushed
// sideways by more than kCrabAngle, the body turns to face where it goes.
//
// Laban Space shapes the path: Direct (space > 0) aims at each waypoint and
// turns up to 50 % faster, following the path tightly; Indirect (space < 0)
// follows a point kLookAhead ahead on the path shifted sideways by a sine of
// the distance walked — up to kMeanderAmplitude at space = -1, one wave every
// kMeanderWavelength — fading out within a metre of each waypoint, so the
// walk meanders about the path and still passes its corners. Staying inside
// the walkable corridor is the caller's part (the crowd keeps the root on the
// navigation mesh).
#include <vector>

#include <glm/vec3.hpp>

namespace vh::motion {

struct LocomotionParams {
  float speed = 1.35f;          // m/s, preferred walking speed (human data: 1.3–1.4)
  float acceleration = 1.2f;    // m/s², starting and stopping
  float turn_rate = 3.0f;       // rad/s while walking
  float spot_turn_rate = 2.0f;  // rad/s turning on the spot
  float spot_turn_angle = 1.2f; // rad: waypoints further to the side are faced first
  float arrive_radius = 0.03f;  // m: an intermediate waypoint this close counts as passed
};

class Locomotion {
 public:
  static constexpr float kMeanderAmplitude = 0.25f;  // m, sideways at space = -1
  static constexpr float kMeanderWavelength = 4.0f;  // m walked per wave
  static constexpr float kLookAhead = 1.2f;          // m, Indirect's carrot along the path
  static constexpr float kCrabAngle = 0.35f;         // rad, sideways travel taken without turning

  explicit Locomotion(LocomotionParams params = {}) : params_(params) {}

  // Starts following points (y ignored) at speed_factor × the preferred
  // speed, the path shaped by Laban Space in [-1, 1] (see above).
  void follow(std::vector<glm::vec3> path, float speed_factor, float space = 0.0f);
  // Decelerates to a stop where it is.
  void stop();

  // First half of a tick of dt seconds (> 0) at root: turns heading
  // (radians) and returns the velocity the root wants, m/s, horizontal.
  glm::vec3 steer(float dt, const glm::vec3& root, float& heading);
  // Second half: the root moved at velocity (m/s, horizontal) this tick.
  void moved(float dt, const glm::vec3& velocity, float& heading);
  // Both halves, moving root by the wanted velocity.
  void update(float dt, glm::vec3& root, float& heading);

  bool active() const { return !path_.empty() || speed_ > 0.0f; }
  bool arrived() const { return path_.empty() && speed_ == 0.0f && !stopped_early_; }
  float speed() const { return speed_; }  // m/s now
  float target_speed() const { return target_speed_; }  // m/s, the pace of the last follow()
  float distance_walked() const { return walked_; }  // m, total
  // Where the path goes next, in order (empty when it is done).
  const std::vector<glm::vec3>& path() const { return path_; }
  // Metres of path left from root (0 when it is done).
  float remaining(const glm::vec3& root) const;
  const LocomotionParams& params() const { return params_; }

 private:
  glm::vec3 aim(const glm::vec3& root, float remaining) const;

  LocomotionParams params_;
  std::vector<glm::vec3> path_;
  glm::vec3 leg_start_{0.0f};  // where the leg to path_.front() began
  bool leg_started_ = false;
  float space_ = 0.0f;
  float target_speed_ = 0.0f;
  float speed_ = 0.0f;
  float walked_ = 0.0f;
  bool stopped_early_ = false;
};

}  // namespace vh::motion
