#pragma once
// Root motion along a path of floor points: accelerates to the walking speed,
// turns towards the next waypoint (on the spot when it lies far to the side),
// and decelerates to stop at the last one. The path comes from the caller:
// the planner's walk asks world::NavMesh for it (a straight line without one).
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
  explicit Locomotion(LocomotionParams params = {}) : params_(params) {}

  // Starts following points (y ignored) at speed_factor × the preferred speed.
  void follow(std::vector<glm::vec3> path, float speed_factor);
  // Decelerates to a stop where it is.
  void stop();
  // Advances by dt seconds (> 0), moving root (floor point) and heading (radians).
  void update(float dt, glm::vec3& root, float& heading);

  bool active() const { return !path_.empty() || speed_ > 0.0f; }
  bool arrived() const { return path_.empty() && speed_ == 0.0f && !stopped_early_; }
  float speed() const { return speed_; }  // m/s now
  float distance_walked() const { return walked_; }  // m, total (gait phase)
  const LocomotionParams& params() const { return params_; }

 private:
  LocomotionParams params_;
  std::vector<glm::vec3> path_;
  float target_speed_ = 0.0f;
  float speed_ = 0.0f;
  float walked_ = 0.0f;
  bool stopped_early_ = false;
};

}  // namespace vh::motion
