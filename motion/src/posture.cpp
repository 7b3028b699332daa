#include "vh/motion/posture.h"

#include <algorithm>
#include <cmath>

namespace vh::motion {

namespace {
// Goals closer than these count as the same (radians or metres).
constexpr float kSameGoal = 1e-4f;
}  // namespace

void MinJerkTrack::retarget(float goal, float seconds) {
  if (std::abs(goal - x1_) < kSameGoal) return;
  const float T = std::max(seconds, 1e-3f);
  x0_ = x_;
  v0_ = v_;
  a0_ = a_;
  x1_ = goal;
  duration_ = T;
  t_ = 0.0f;
  // In normalised time τ = t / T the known part is x0 + v0 T τ + a0 T² τ² / 2;
  // the quintic terms bring position, velocity and acceleration at τ = 1 to
  // (goal, 0, 0).
  const float h = goal - (x0_ + v0_ * T + 0.5f * a0_ * T * T);
  const float dv = -(v0_ * T + a0_ * T * T);
  const float da = -a0_ * T * T;
  c3_ = 10.0f * h - 4.0f * dv + 0.5f * da;
  c4_ = -15.0f * h + 7.0f * dv - da;
  c5_ = 6.0f * h - 3.0f * dv + 0.5f * da;
}

void MinJerkTrack::evaluate() {
  if (t_ >= duration_) {
    x_ = x1_;
    v_ = a_ = 0.0f;
    return;
  }
  const float T = duration_, u = t_ / T;
  x_ = x0_ + v0_ * t_ + 0.5f * a0_ * t_ * t_ + u * u * u * (c3_ + u * (c4_ + u * c5_));
  v_ = v0_ + a0_ * t_ + u * u * (3.0f * c3_ + u * (4.0f * c4_ + u * 5.0f * c5_)) / T;
  a_ = a0_ + u * (6.0f * c3_ + u * (12.0f * c4_ + u * 20.0f * c5_)) / (T * T);
}

void MinJerkTrack::update(float dt) {
  if (!(dt > 0.0f)) return;
  t_ = std::min(t_ + dt, std::max(duration_, 0.0f));
  evaluate();
}

float default_bend_seconds(float lean_change, float crouch_change) {
  return std::min(1.2f, 0.5f + 0.5f * std::abs(lean_change) + 1.0f * std::abs(crouch_change));
}

void PostureFollower::update(float dt, float lean_goal, float crouch_goal, float seconds) {
  const float lean_s = seconds > 0.0f ? seconds : default_bend_seconds(lean_goal - lean_.value(), 0.0f);
  const float crouch_s = seconds > 0.0f ? seconds : default_bend_seconds(0.0f, crouch_goal - crouch_.value());
  lean_.retarget(lean_goal, lean_s);
  crouch_.retarget(crouch_goal, crouch_s);
  lean_.update(dt);
  crouch_.update(dt);
}

}  // namespace vh::motion
