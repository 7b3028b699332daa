#include "vh/motion/locomotion.h"

#include <algorithm>
#include <cmath>

namespace vh::motion {
namespace {

constexpr float kPi = 3.14159265358979f;

float wrap(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

float horizontal_distance(const glm::vec3& a, const glm::vec3& b) {
  return std::hypot(b.x - a.x, b.z - a.z);
}

}  // namespace

void Locomotion::follow(std::vector<glm::vec3> path, float speed_factor) {
  path_ = std::move(path);
  target_speed_ = params_.speed * std::clamp(speed_factor, 0.1f, 4.0f);
  stopped_early_ = false;
}

void Locomotion::stop() {
  if (!path_.empty()) stopped_early_ = true;
  path_.clear();
}

void Locomotion::update(float dt, glm::vec3& root, float& heading) {
  // Drop waypoints already reached.
  while (!path_.empty() && horizontal_distance(root, path_.front()) <= params_.arrive_radius &&
         path_.size() > 1)
    path_.erase(path_.begin());

  if (path_.empty()) {
    // Decelerate along the current heading.
    speed_ = std::max(0.0f, speed_ - params_.acceleration * dt);
    float step = speed_ * dt;
    root.x += std::sin(heading) * step;
    root.z += std::cos(heading) * step;
    walked_ += step;
    return;
  }

  const glm::vec3& next = path_.front();
  float remaining = horizontal_distance(root, next);
  for (std::size_t i = 1; i < path_.size(); ++i)
    remaining += horizontal_distance(path_[i - 1], path_[i]);

  float want = std::atan2(next.x - root.x, next.z - root.z);
  float error = wrap(want - heading);
  bool spot_turn = std::abs(error) > params_.spot_turn_angle && speed_ < 0.2f;
  float rate = spot_turn ? params_.spot_turn_rate : params_.turn_rate;
  heading = wrap(heading + std::clamp(error, -rate * dt, rate * dt));

  // Speed: accelerate, slow for sharp turns, and brake to stop on the goal.
  float brake = std::sqrt(2.0f * params_.acceleration * remaining);
  float turn_limit = target_speed_ * std::max(0.0f, std::cos(std::min(std::abs(error), kPi / 2)));
  float goal = spot_turn ? 0.0f : std::min({target_speed_, brake, turn_limit + 0.1f});
  if (speed_ < goal)
    speed_ = std::min(goal, speed_ + params_.acceleration * dt);
  else
    speed_ = std::max(goal, speed_ - params_.acceleration * 2.0f * dt);

  float step = speed_ * dt;
  float to_next = horizontal_distance(root, next);
  if (path_.size() == 1 && to_next <= std::max(step, 1e-3f) && !spot_turn) {
    // The goal is within this tick's step: stand on it.
    walked_ += to_next;
    root.x = next.x;
    root.z = next.z;
    path_.clear();
    speed_ = 0.0f;
    return;
  }
  root.x += std::sin(heading) * step;
  root.z += std::cos(heading) * step;
  walked_ += step;
}

}  // namespace vh::motion
