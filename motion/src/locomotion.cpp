#include "vh/motion/locomotion.h"

#include <algorithm>
#include <cmath>

#include "vh/base/angles.h"

namespace vh::motion {
namespace {

// Indirect's sideways shift fades in and out over this far from each end of a leg, m.
constexpr float kMeanderFade = 1.0f;
// A right-angle (or sharper) corner is taken at this fraction of the speed.
constexpr float kCornerSpeed = 0.3f;
// How far the walk's speed may stay above the speed it really moves at, m/s.
constexpr float kHeldBackMargin = 0.5f;
// Turning toward where the crowd pushes needs at least this speed, m/s.
constexpr float kCrabMinSpeed = 0.3f;


float horizontal_distance(const glm::vec3& a, const glm::vec3& b) {
  return std::hypot(b.x - a.x, b.z - a.z);
}


}  // namespace

void Locomotion::follow(std::vector<glm::vec3> path, float speed_factor, float space) {
  path_ = std::move(path);
  leg_started_ = false;
  space_ = std::clamp(space, -1.0f, 1.0f);
  target_speed_ = params_.speed * std::clamp(speed_factor, 0.1f, 4.0f);
  stopped_early_ = false;
}

void Locomotion::stop() {
  if (!path_.empty()) stopped_early_ = true;
  path_.clear();
}

float Locomotion::remaining(const glm::vec3& root) const {
  if (path_.empty()) return 0.0f;
  float m = horizontal_distance(root, path_.front());
  for (std::size_t i = 1; i < path_.size(); ++i) m += horizontal_distance(path_[i - 1], path_[i]);
  return m;
}

glm::vec3 Locomotion::aim(const glm::vec3& root, float remaining) const {
  const glm::vec3& next = path_.front();
  if (space_ >= 0.0f) return next;
  glm::vec3 leg{next.x - leg_start_.x, 0.0f, next.z - leg_start_.z};
  const float len = std::hypot(leg.x, leg.z);
  if (len < 1e-3f) return next;
  leg /= len;
  const float along = (root.x - leg_start_.x) * leg.x + (root.z - leg_start_.z) * leg.z;
  const float carrot = std::clamp(along + kLookAhead, 0.0f, len);
  const float fade = std::clamp(std::min({carrot, len - carrot, remaining}) / kMeanderFade, 0.0f, 1.0f);
  const float side = -space_ * kMeanderAmplitude * fade * std::sin(2.0f * kPi * walked_ / kMeanderWavelength);
  const glm::vec3 normal{leg.z, 0.0f, -leg.x};
  return leg_start_ + leg * carrot + normal * side;
}

glm::vec3 Locomotion::steer(float dt, const glm::vec3& root, float& heading) {
  if (!leg_started_) {
    leg_start_ = root;
    leg_started_ = true;
  }
  // Drop waypoints reached or passed (beyond the line across the leg's end).
  while (path_.size() > 1) {
    const glm::vec3& next = path_.front();
    const float past = (root.x - next.x) * (next.x - leg_start_.x) + (root.z - next.z) * (next.z - leg_start_.z);
    if (horizontal_distance(root, next) > params_.arrive_radius && past <= 0.0f) break;
    leg_start_ = next;
    path_.erase(path_.begin());
  }

  if (path_.empty()) {
    // Decelerate along the current heading.
    speed_ = std::max(0.0f, speed_ - params_.acceleration * dt);
    return forward(heading) * speed_;
  }

  const glm::vec3 next = path_.front();
  const float remaining = this->remaining(root);

  const glm::vec3 target = aim(root, remaining);
  const float want = std::atan2(target.x - root.x, target.z - root.z);
  const float error = wrap_angle(want - heading);
  const bool spot_turn = std::abs(error) > params_.spot_turn_angle && speed_ < 0.2f;
  const float rate = spot_turn ? params_.spot_turn_rate : params_.turn_rate * (1.0f + 0.5f * std::max(0.0f, space_));
  heading = wrap_angle(heading + std::clamp(error, -rate * dt, rate * dt));

  // Speed: accelerate, slow for sharp turns, brake to stop on the goal and
  // to take the next corner at a speed its angle allows.
  float brake = std::sqrt(2.0f * params_.acceleration * remaining);
  if (path_.size() > 1) {
    const glm::vec3 in = glm::vec3(next.x - leg_start_.x, 0.0f, next.z - leg_start_.z);
    const glm::vec3 out = glm::vec3(path_[1].x - next.x, 0.0f, path_[1].z - next.z);
    const float lengths = std::hypot(in.x, in.z) * std::hypot(out.x, out.z);
    const float cos_turn = lengths > 1e-6f ? (in.x * out.x + in.z * out.z) / lengths : 1.0f;
    const float corner = target_speed_ * std::max(kCornerSpeed, cos_turn);
    brake = std::min(brake, std::sqrt(corner * corner + 2.0f * params_.acceleration * horizontal_distance(root, next)));
  }
  const float turn_limit = target_speed_ * std::max(0.0f, std::cos(std::min(std::abs(error), kPi / 2)));
  const float goal = spot_turn ? 0.0f : std::min({target_speed_, brake, turn_limit + 0.1f});
  if (speed_ < goal)
    speed_ = std::min(goal, speed_ + params_.acceleration * dt);
  else
    speed_ = std::max(goal, speed_ - params_.acceleration * 2.0f * dt);

  const float to_next = horizontal_distance(root, next);
  if (path_.size() == 1 && to_next <= std::max(speed_ * dt, 1e-3f) && !spot_turn) {
    // The goal is within this tick's step: stand on it.
    path_.clear();
    speed_ = 0.0f;
    return glm::vec3(next.x - root.x, 0.0f, next.z - root.z) / dt;
  }
  return forward(heading) * speed_;
}

void Locomotion::moved(float dt, const glm::vec3& velocity, float& heading) {
  const float actual = std::hypot(velocity.x, velocity.z);
  walked_ += actual * dt;
  // Held back by someone in the way: the walk's own speed follows, keeping a
  // margin so that avoidance's small slow-downs do not compound tick on tick.
  speed_ = std::min(speed_, actual + kHeldBackMargin);
  if (actual < kCrabMinSpeed || path_.empty()) return;
  // Pushed aside: turn toward where the body really goes, beyond a little crabbing.
  const float error = wrap_angle(heading_of(velocity) - heading);
  const float excess = std::abs(error) - kCrabAngle;
  if (excess <= 0.0f) return;
  const float turn = std::min(excess, params_.turn_rate * dt);
  heading = wrap_angle(heading + std::copysign(turn, error));
}

void Locomotion::update(float dt, glm::vec3& root, float& heading) {
  const glm::vec3 v = steer(dt, root, heading);
  root.x += v.x * dt;
  root.z += v.z * dt;
  moved(dt, v, heading);
}

}  // namespace vh::motion
