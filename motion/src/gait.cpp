#include "vh/motion/gait.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "normal_swing.h"
#include "vh/base/angles.h"

namespace vh::motion {
namespace {

const glm::vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

// Root travel below this in one tick counts as standing still, m.
constexpr float kStill = 1e-5f;
// Time constants: the speed estimate and the landing-target filter, s.
constexpr float kSpeedSmoothing = 0.1f;
constexpr float kTargetSmoothing = 0.06f;
// A foot further than this from its standing spot (m), or turned further
// (rad), gets a closing step once the root stops.
constexpr float kSquareDistance = 0.03f;
constexpr float kSquareYaw = 0.15f;
// A planted foot pivots about its ball to stay within this yaw of the pelvis
// (the ankle's twist range is ±20°).
constexpr float kPivot = 0.25f;
// Distance (m) either side of the hip passing over a planted ball across
// which the heel takes over the leg's reach from the pelvis, and how much
// reach (m) the pelvis may still owe as that starts: 1 / kReachSlack. A slack
// well above the few centimetres the pelvis owes would crowd the whole trade
// into the last of the passage (a turn's pivot then made the heel jump).
constexpr float kBallPass = 0.05f;
constexpr float kReachSlack = 50.0f;
// Rounds of placing the feet and setting the pelvis height.
constexpr int kPasses = 4;
// Re-solves of a planted leg whose foot the ankle's limits turned.
constexpr int kBallIterations = 3;
// Kept from the ankle's dorsiflexion and the hip's extension limits (rad), and
// from the leg's full length, so the IK never has to clamp a planted foot.
// The reach fraction sets the straightest knee (0.995: 11°); nearer 1 the
// re-solves of a planted foot turned by the ankle's limits miss and its ball slides.
constexpr float kDorsiMargin = 0.05f;
constexpr float kReachFraction = 0.995f;
// The stance progress at which the scheduled heel rise starts, walking and running.
constexpr float kHeelOffStart = 0.55f;
constexpr float kRunHeelOffStart = 0.4f;
// 1 / max of t^1.5 (1 - t)^2, reached at t = 3/7.
constexpr float kLiftNorm = 10.911f;
// A running foot's lift, t^1.5 (1 - t)^3.5, peaks sooner (at t = 0.3: the
// knee folds as the foot leaves the ground) and comes down as the leg reaches
// forward; 1 / its maximum.
constexpr float kRunLiftNorm = 21.22f;
// least() in solve_pose: the fraction of its range it narrows the answer to
// (as 16 bisections did), and at most this many tries (walking and running
// take at most 17).
constexpr float kLeastResolution = 1.0f / 65536.0f;
constexpr int kLeastTries = 32;
// The pelvis never drops more than this fraction of height to reach the feet.
constexpr float kMaxDrop = 0.15f;
// The heel's contact point, behind the ankle (× H) and on the floor under it:
// the bottom of the foot capsule's heel sphere (skeleton.cpp, body_capsules).
// A foot pitched toes-up (pitch < 0) turns about it, as at heel strike.
constexpr float kHeelBehind = 0.025f;
// m, the least gap under the toes mid-swing.
constexpr float kToeClearance = 0.015f;

float frac(float x) { return x - std::floor(x); }

float min_jerk(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t * t * t * (10.0f + t * (-15.0f + 6.0f * t));
}

float smooth(float lo, float hi, float x) {
  const float t = std::clamp((x - lo) / (hi - lo), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

glm::vec3 left_of(float heading) { return {std::cos(heading), 0.0f, -std::sin(heading)}; }

float horizontal(const glm::vec3& a, const glm::vec3& b) { return std::hypot(a.x - b.x, a.z - b.z); }

glm::quat foot_rotation(float yaw, float pitch) {
  return glm::angleAxis(yaw, kY) * glm::angleAxis(pitch, kX);
}

float side_sign(int side) { return side == 0 ? 1.0f : -1.0f; }

// Neutral step length at the preferred speed, m.
float preferred_step(const GaitParams& p, float height) {
  return std::sqrt(60.0f * p.walk_ratio * (height / p.reference_height) * p.preferred_speed);
}

GaitStyle mix(const GaitStyle& a, const GaitStyle& b, float k) {
  const auto m = [k](float x, float y) { return x + (y - x) * k; };
  GaitStyle r;
  r.walk_ratio = m(a.walk_ratio, b.walk_ratio);
  r.duty_shift = m(a.duty_shift, b.duty_shift);
  r.clearance = m(a.clearance, b.clearance);
  r.heel_rise = m(a.heel_rise, b.heel_rise);
  r.crouch = m(a.crouch, b.crouch);
  r.bob = m(a.bob, b.bob);
  r.list = m(a.list, b.list);
  r.pelvis = m(a.pelvis, b.pelvis);
  r.torso = m(a.torso, b.torso);
  r.arms = m(a.arms, b.arms);
  r.step_time = m(a.step_time, b.step_time);
  return r;
}

}  // namespace

GaitStyle gait_style(const par::Effort& effort) {
  const par::Effort e = par::clamped(effort);
  GaitStyle s;
  s.walk_ratio = 1.0f - 0.2f * e.time;
  s.step_time = 1.0f - 0.25f * e.time;
  s.duty_shift = 0.04f * e.weight;
  s.clearance = 1.0f - 0.3f * e.weight;
  s.heel_rise = 1.0f - 0.3f * e.weight;
  s.crouch = 1.0f + 0.8f * e.weight;
  s.bob = 1.0f + 0.3f * e.weight;
  s.list = 1.0f + 0.5f * e.weight;
  s.pelvis = 1.0f - 0.3f * e.flow;
  s.torso = 1.0f - 0.6f * e.flow;
  s.arms = 1.0f - 0.5f * e.flow;
  return s;
}

Gait::Gait(const Skeleton& skeleton, GaitParams params) : skeleton_(skeleton), params_(params) {
  legs_.fill(glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  reset(glm::vec3(0.0f), 0.0f);
  started_ = false;
}

float Gait::run_weight() const { return smooth(0.0f, 1.0f, run_blend_); }

float Gait::step_length() const {
  const GaitParams& p = params_;
  const float h = skeleton_.height;
  const float v = std::max(speed_, 0.0f);
  const float w = p.walk_ratio * (h / p.reference_height) * style_.walk_ratio;
  const float walk = std::min(std::sqrt(60.0f * w * v), 0.6f * h);
  const float r = run_weight();
  if (r <= 0.0f) return walk;
  // Running cadence rises slowly with speed (Cavanagh and Kram 1989), falls
  // with leg length, and follows the walk ratio's Effort change as the walk
  // does (steps × sqrt(style.walk_ratio) at one speed).
  const float cadence = p.run_cadence * std::sqrt(p.reference_height / h / style_.walk_ratio) *
                        std::max(0.5f, 1.0f + p.run_cadence_slope * (v - p.run_reference_speed));
  const float run = std::min(60.0f * v / cadence, 0.75f * h);
  return walk + (run - walk) * r;
}

float Gait::duty_factor() const {
  const GaitParams& p = params_;
  const float rel = std::min(speed_ / p.preferred_speed, 2.0f);
  const float walk = std::clamp(p.duty_factor + style_.duty_shift - 0.05f * (rel - 1.0f), 0.52f, 0.72f);
  const float r = run_weight();
  if (r <= 0.0f) return walk;
  const float run = std::clamp(
      p.run_duty_factor + style_.duty_shift - p.run_duty_slope * (speed_ - p.run_reference_speed), 0.25f, 0.45f);
  return walk + (run - walk) * r;
}

bool Gait::standing() const {
  if (moving_) return false;
  for (int s = 0; s < 2; ++s) {
    const FootState& f = feet_[static_cast<std::size_t>(s)].state;
    if (!f.planted) return false;
    if (horizontal(f.ball, standing_ball(s, root_, heading_)) > kSquareDistance) return false;
    if (std::abs(wrap_angle(f.yaw - heading_)) > kSquareYaw) return false;
  }
  return true;
}

glm::vec3 Gait::standing_ball(int side, const glm::vec3& root, float heading) const {
  const float h = skeleton_.height;
  const glm::vec3 toe = skeleton_.offset[index(Joint::LeftToeBase)];
  const float ball_height = skeleton_.offset[index(Joint::Hips)].y + skeleton_.offset[index(Joint::LeftLeg)].y +
                            skeleton_.offset[index(Joint::LeftFoot)].y + toe.y;
  return glm::vec3(root.x, root.y + ball_height, root.z) + forward(heading) * toe.z +
         left_of(heading) * (side_sign(side) * params_.stance_width * h);
}

glm::vec3 Gait::walking_ball(int side, float phase_of_foot) const {
  const GaitParams& p = params_;
  const float r = run_weight();
  const float step = std::max(step_length(), 0.05f);
  const float reach = p.landing_reach + (p.run_landing_reach - p.landing_reach) * r;
  const float width = p.step_width + (p.run_step_width - p.step_width) * r;
  const float ahead = (1.0f - phase_of_foot) * 2.0f * step + reach * step;
  glm::vec3 b = standing_ball(side, root_, heading_) + forward(heading_) * ahead;
  b += left_of(heading_) * (side_sign(side) * (width - p.stance_width) * skeleton_.height);
  return b;
}

void Gait::reset(const glm::vec3& root, float heading, const par::Effort& effort) {
  started_ = true;
  style_ = gait_style(effort);
  root_ = root;
  heading_ = heading;
  speed_ = 0.0f;
  phase_ = 0.0f;
  cadence_ = 0.0f;
  moving_ = false;
  running_ = false;
  run_blend_ = 0.0f;
  for (int s = 0; s < 2; ++s) {
    Foot& f = feet_[static_cast<std::size_t>(s)];
    f = Foot{};
    f.state.planted = true;
    f.state.ball = standing_ball(s, root, heading);
    f.state.yaw = heading;
    f.target = f.state.ball;
    f.target_yaw = heading;
  }
  solve_pose();
}

void Gait::lift_off(int side, const glm::vec3& target, float target_yaw) {
  Foot& f = feet_[static_cast<std::size_t>(side)];
  f.state.planted = false;
  f.state.swing = 0.0f;
  f.still = false;
  f.from = f.state.ball;
  f.from_yaw = f.state.yaw;
  f.from_pitch = f.state.pitch;
  f.toe = f.state.pitch;
  const glm::vec3 under = f.from - standing_ball(side, root_, heading_);
  f.from_ahead = glm::dot(under, forward(heading_));
  f.from_side = glm::dot(under, left_of(heading_));
  f.target = target;
  f.target_yaw = target_yaw;
  f.lift_duty = duty_factor();
  // A full swing carries the foot a stride; shorter ones lift less.
  // A running swing folds the knee: the ball rises higher and the toes point
  // down (taken at lift-off, so a swing never changes shape midway).
  const float r = run_weight();
  const float stride = 2.0f * preferred_step(params_, skeleton_.height);
  const float travel = horizontal(target, f.from) / stride;
  const float clearance = params_.foot_clearance + (params_.run_clearance - params_.foot_clearance) * r;
  f.lift = clearance * skeleton_.height * style_.clearance * std::clamp(travel, 0.35f, 1.0f);
  f.tuck = params_.run_tuck * r * std::clamp(travel, 0.0f, 1.0f);
  f.run = r;
  // The leg's sagittal angles as it leaves (from the last solved pose).
  const LegJoints legs = leg_joints(side == 0 ? Side::Left : Side::Right);
  const auto base = static_cast<std::size_t>(4 * side);
  const glm::quat thigh_q = hips_rotation_ * legs_[base + 0];
  const glm::quat shank_q = thigh_q * legs_[base + 1];
  const glm::vec3 knee = thigh_q * skeleton_.offset[index(legs.knee)];
  const glm::vec3 shin = shank_q * skeleton_.offset[index(legs.ankle)];
  const glm::vec3 fwd = forward(heading_);
  f.from_thigh = std::atan2(glm::dot(knee, fwd), -knee.y);
  f.from_shank = std::atan2(glm::dot(shin, fwd), -shin.y);
  f.full = moving_ ? smooth(0.2f, 0.6f, travel) : 0.0f;
  f.strike = r <= 0.0f ? params_.heel_strike * f.full : 0.0f;
  f.rate = 0.0f;
}

void Gait::land(int side, bool still) {
  Foot& f = feet_[static_cast<std::size_t>(side)];
  f.state.planted = true;
  f.still = still;
  f.state.swing = 0.0f;
  f.state.ball = f.target;
  f.state.yaw = f.target_yaw;
  // A walking foot lands on its heel, toes up; the stance rolls it flat (a
  // foot set down by a stop, as the strike decays: update()).
  f.state.pitch = -f.strike;
  f.toe = 0.0f;
  ++steps_;
}

void Gait::swing_pose(int side) {
  Foot& f = feet_[static_cast<std::size_t>(side)];
  const float t = f.state.swing;
  const float s = min_jerk(t);
  f.state.ball = f.from + (f.target - f.from) * s;
  if (f.run > 0.0f) {
    // Running, the body covers most of a stride while the foot swings: on
    // the ground's path the foot would trail far behind and then reach far
    // ahead of the hip. Mid-swing it travels with the body instead, from
    // where it left (relative to the hip) to its landing spot ahead; the
    // ends stay the ground's, so it leaves and lands at rest.
    const glm::vec3 fwd = forward(heading_);
    const glm::vec3 from = standing_ball(side, root_, heading_) + fwd * f.from_ahead + left_of(heading_) * f.from_side;
    const glm::vec3 body = from + (walking_ball(side, 1.0f) - from) * s;
    const float w = f.run * smooth(0.0f, 0.4f, t) * (1.0f - smooth(0.8f, 1.0f, t));
    f.state.ball.x += (body.x - f.state.ball.x) * w;
    f.state.ball.z += (body.z - f.state.ball.z) * w;
  }
  // Lift peaks early (at 3/7 of the swing) and sets the foot down softly;
  // a running foot's toes point down with it.
  const float walk_bump = kLiftNorm * t * std::sqrt(t) * (1.0f - t) * (1.0f - t);
  const float run_bump = f.run > 0.0f ? kRunLiftNorm * t * std::sqrt(t) * std::pow(1.0f - t, 3.5f) : 0.0f;
  const float bump = walk_bump + (run_bump - walk_bump) * f.run;
  f.state.ball.y += f.lift * bump;
  f.state.yaw = f.from_yaw + wrap_angle(f.target_yaw - f.from_yaw) * s;
  f.toe = f.from_pitch * (1.0f - smooth(0.0f, 0.7f, t));
  // A walking foot comes in toes up for the heel to strike first (a running
  // one lands flatter, under the body).
  f.state.pitch = f.toe + f.tuck * bump - f.strike * smooth(0.45f, 0.95f, t);
  // Mid-swing, a walking leg moves as people's do (normal_swing.h): the thigh comes
  // through while the knee folds to ≈ 65° and opens again for the heel to
  // land. The hip is last tick's, carried with the root.
  // It starts from the leg as it left the ground, the difference fading out
  // over the first third of the swing, so the knee never jumps.
  const float w = (1.0f - f.run) * f.full * smooth(0.0f, 0.3f, t) * (1.0f - smooth(0.65f, 1.0f, t));
  if (w <= 0.0f) return;
  const LegJoints legs = leg_joints(side == 0 ? Side::Left : Side::Right);
  const glm::vec3 hip = hips_position_ + travel_ + hips_rotation_ * skeleton_.offset[index(legs.hip)];
  const float l1 = glm::length(skeleton_.offset[index(legs.knee)]);
  const float l2 = glm::length(skeleton_.offset[index(legs.ankle)]);
  const SwingAngles leg = normal_swing(t, f.from_thigh, f.from_shank);
  const float thigh = leg.thigh, shank = leg.shank;
  const glm::vec3 fwd = forward(heading_), left = left_of(heading_);
  const glm::vec3 ankle =
      hip + fwd * (l1 * std::sin(thigh) + l2 * std::sin(shank)) - kY * (l1 * std::cos(thigh) + l2 * std::cos(shank));
  const float pitch = -(shank + leg.ankle);
  const glm::vec3 ball = ankle + foot_rotation(f.state.yaw, pitch) * skeleton_.offset[index(legs.toe)];
  glm::vec3 d = ball - f.state.ball;
  d -= left * glm::dot(d, left);  // the path keeps the step's width
  f.state.ball += d * w;
  f.state.pitch += (pitch - f.state.pitch) * w;
  // The toes clear the floor (people's ≈ 1–2 cm at their lowest in swing):
  // the ball's and the toe tip's undersides (skeleton.cpp's capsules).
  const float h = skeleton_.height;
  const float toes = f.state.pitch - f.toe;  // the toe segment's pitch (the toes bend up by f.toe)
  const float under = std::min(f.state.ball.y - 0.020f * h,
                               f.state.ball.y - std::sin(toes) * skeleton_.toe_length - 0.015f * h);
  f.state.ball.y += w * w * std::max(0.0f, root_.y + kToeClearance - under);
}

void Gait::update(float dt, const glm::vec3& root, float heading, const par::Effort& effort) {
  if (!(dt > 0.0f)) return;  // no time passed (or a caller's bug): nothing moves
  if (!started_ || horizontal(root, root_) > 1.0f) {
    reset(root, heading, effort);
    return;
  }
  style_ = mix(style_, gait_style(effort), 1.0f - std::exp(-dt / params_.effort_smoothing));
  const float ds = horizontal(root, root_);
  const bool moving = ds > kStill;
  speed_ += (ds / dt - speed_) * (1.0f - std::exp(-dt / kSpeedSmoothing));
  // Walk or run: the thresholds differ (hysteresis), so a speed between them
  // keeps whichever gait it has.
  if (!moving || speed_ < params_.walk_speed) {
    running_ = false;
  } else if (speed_ > params_.run_speed) {
    running_ = true;
  }
  travel_ = root - root_;
  root_ = root;
  heading_ = heading;
  const float target_k = 1.0f - std::exp(-dt / kTargetSmoothing);
  const float beta = duty_factor();

  if (moving) {
    if (!moving_) {
      // Resuming: put the stride phase where the feet are. A foot mid-step
      // carries on; otherwise the foot further behind steps first.
      int side = -1;
      for (int s = 0; s < 2; ++s)
        if (!feet_[static_cast<std::size_t>(s)].state.planted) side = s;
      float psi = beta;
      if (side >= 0) {
        Foot& f = feet_[static_cast<std::size_t>(side)];
        f.lift_duty = beta;
        psi = beta + f.state.swing * (1.0f - beta);
      } else {
        const glm::vec3 fwd = forward(heading_);
        const float l = glm::dot(feet_[0].state.ball - root_, fwd);
        const float r = glm::dot(feet_[1].state.ball - root_, fwd);
        side = l < r - 0.01f ? 0 : 1;
      }
      phase_ = frac(psi - (side == 0 ? 0.0f : 0.5f));
    }
    const float dphi = std::min(ds / (2.0f * std::max(step_length(), 0.05f)), 0.25f);
    cadence_ = 120.0f * dphi / dt;
    // The blend follows the gait over run_blend_steps steps of travel (a step
    // is half a stride of phase).
    const float blend_step = 2.0f * dphi / std::max(params_.run_blend_steps, 0.1f);
    run_blend_ = std::clamp(run_blend_ + (running_ ? blend_step : -blend_step), 0.0f, 1.0f);
    for (int s = 0; s < 2; ++s) {
      Foot& f = feet_[static_cast<std::size_t>(s)];
      const float psi_old = frac(phase_ + (s == 0 ? 0.0f : 0.5f));
      const float psi = psi_old + dphi;
      if (f.state.planted) {
        if (psi < beta || psi >= 1.0f) continue;
        lift_off(s, walking_ball(s, psi), heading_);
        // The duty factor falls as a run blends in: a foot passed by it
        // starts its swing from here rather than part-way through.
        f.lift_duty = std::max(f.lift_duty, psi_old);
      }
      if (psi >= 1.0f) {
        land(s, false);
        continue;
      }
      const float tau = std::clamp((psi - f.lift_duty) / (1.0f - f.lift_duty), 0.0f, 1.0f);
      f.rate = (tau - f.state.swing) / dt;
      f.state.swing = tau;
      f.target += (walking_ball(s, psi) - f.target) * target_k;
      f.target_yaw = heading_;
    }
    phase_ = frac(phase_ + dphi);
  } else {
    cadence_ = 0.0f;
    run_blend_ = std::max(0.0f, run_blend_ - dt / params_.settle_step_time);
    const float settle_rate = 1.0f / (params_.settle_step_time * style_.step_time);
    bool swinging = false;
    for (int s = 0; s < 2; ++s) {
      Foot& f = feet_[static_cast<std::size_t>(s)];
      // A foot caught on its heel by the stop rolls flat (and a step
      // finishing onto the standing spot lands flat).
      f.strike = std::max(0.0f, f.strike - params_.heel_strike * settle_rate * dt);
      if (f.state.planted) continue;
      f.target += (standing_ball(s, root_, heading_) - f.target) * target_k;
      f.target_yaw = heading_;
      f.rate = std::max(f.rate, settle_rate);
      f.state.swing = std::min(1.0f, f.state.swing + f.rate * dt);
      if (f.state.swing >= 1.0f) {
        land(s, true);
      } else {
        swinging = true;
      }
    }
    if (!swinging) {
      // Square up: the foot furthest from its standing spot steps first.
      int worst = -1;
      float worst_error = 0.0f;
      for (int s = 0; s < 2; ++s) {
        const FootState& f = feet_[static_cast<std::size_t>(s)].state;
        const float d = horizontal(f.ball, standing_ball(s, root_, heading_)) / kSquareDistance;
        const float y = std::abs(wrap_angle(f.yaw - heading_)) / kSquareYaw;
        const float e = std::max(d, y);
        if (e > 1.0f && e > worst_error) {
          worst = s;
          worst_error = e;
        }
      }
      if (worst >= 0) {
        lift_off(worst, standing_ball(worst, root_, heading_), heading_);
        feet_[static_cast<std::size_t>(worst)].rate = settle_rate;
      }
    }
  }
  moving_ = moving;
  for (int s = 0; s < 2; ++s)
    if (!feet_[static_cast<std::size_t>(s)].state.planted) swing_pose(s);
  solve_pose();
}

void Gait::solve_pose() {
  const Skeleton& sk = skeleton_;
  const float h = sk.height;
  const GaitParams& p = params_;
  const GaitStyle& st = style_;
  const float a = std::clamp(speed_ / p.preferred_speed, 0.0f, 1.3f);
  const float r = run_weight();
  const float phi = phase_;
  const float beta = duty_factor();
  const float mid = beta * 0.5f;  // left mid-stance

  const LegJoints legs[2] = {leg_joints(Side::Left), leg_joints(Side::Right)};
  const float l1 = glm::length(sk.offset[index(Joint::LeftLeg)]);
  const float l2 = glm::length(sk.offset[index(Joint::LeftFoot)]);
  const float reach = kReachFraction * (l1 + l2);
  const glm::vec3 toe = sk.offset[index(Joint::LeftToeBase)];
  const float ankle_height = sk.offset[index(Joint::Hips)].y + sk.offset[index(Joint::LeftLeg)].y +
                             sk.offset[index(Joint::LeftFoot)].y;
  const float dorsi_max = -sk.limits[index(Joint::LeftFoot)].min.x - kDorsiMargin;
  // A running pelvis tilts forward, which carries the thigh back by as much
  // before the hip joint itself extends.
  const float tilt = p.run_pelvis_tilt * r;
  const float extension_max = sk.limits[index(Joint::LeftUpLeg)].max.x - kDorsiMargin + tilt;
  const float pitch_max = -sk.limits[index(Joint::LeftToeBase)].min.x - kDorsiMargin;
  const float step_scale = std::min(1.0f, step_length() / preferred_step(p, h));
  // A running stance leg pushes off through the ankle rather than
  // straightening: past the ball the heel rises to keep the knee bent.
  const float bent = std::sqrt(l1 * l1 + l2 * l2 + 2.0f * l1 * l2 * std::cos(p.run_knee_push));
  const float stance_reach = reach + (std::min(reach, bent) - reach) * r;

  const float pelvis_yaw = -p.pelvis_rotation * st.pelvis * a * std::cos(kTwoPi * phi);
  const float list = p.pelvis_list * st.list * a * std::cos(kTwoPi * (phi - mid));
  const glm::quat qp =
      glm::angleAxis(heading_ + pelvis_yaw, kY) * glm::angleAxis(list, kZ) * glm::angleAxis(tilt, kX);
  const float sway =
      (p.lateral_sway + (p.run_lateral_sway - p.lateral_sway) * r) * h * a * std::cos(kTwoPi * (phi - mid));
  // Height: highest between footfalls, lowest as each foot lands, where it
  // must be low enough for the landing leg to reach its ankle.
  const float high = sk.offset[index(Joint::Hips)].y - p.crouch * h * st.crouch * a;
  const float land_ahead = p.landing_reach * step_length();
  const float land_side = (p.stance_width - p.step_width) * h;
  const float land =
      ankle_height + std::sqrt(std::max(0.0f, reach * reach - land_ahead * land_ahead - land_side * land_side));
  const float range = std::min(a, 1.0f) * st.bob * std::max(high - land, 2.0f * p.vertical_bob * h);
  float height = high - 0.5f * range * (1.0f + std::cos(2.0f * kTwoPi * phi));
  if (r > 0.0f) {
    // Running: lowest at mid-stance (phase beta / 2 for the left foot) and
    // highest in flight, the curve passing through the height from which the
    // landing leg, knee bent by run_knee_landing, reaches its ankle.
    const float knee = p.run_knee_landing * st.crouch;
    const float leg = std::min(reach, std::sqrt(l1 * l1 + l2 * l2 + 2.0f * l1 * l2 * std::cos(knee)));
    const float ahead = p.run_landing_reach * step_length();
    const float side = (p.stance_width - p.run_step_width) * h;
    const float run_land = ankle_height + std::sqrt(std::max(0.0f, leg * leg - ahead * ahead - side * side));
    const float run_range = p.run_bob * h * st.bob;
    const float run_high = run_land + 0.5f * run_range * (1.0f + std::cos(kTwoPi * beta));
    const float run_height = run_high - 0.5f * run_range * (1.0f + std::cos(2.0f * kTwoPi * (phi - mid)));
    height += (run_height - height) * r;
  }
  glm::vec3 pelvis = root_ + left_of(heading_) * sway + glm::vec3(0.0f, height, 0.0f);

  // The ankle of a foot with its ball where it is, turned by its yaw and
  // heel-raised by pitch: ball - Ry(yaw) Rx(pitch) toe, written out so a
  // search over the pitch pays one sincos per try (the yaw's is the caller's).
  // A foot pitched toes-up (pitch < 0) turns about its heel instead: `ball`
  // is then where the ball will be once the foot is flat, and the ankle is
  // heel - Ry Rx heel_offset, the heel where the flat foot puts it.
  const glm::vec3 heel{0.0f, -ankle_height, -kHeelBehind * h};
  const auto ankle_of = [&](const glm::vec3& ball, float cos_yaw, float sin_yaw, float pitch) {
    const float cp = std::cos(pitch), sp = std::sin(pitch);
    glm::vec3 u;
    if (pitch >= 0.0f) {
      u = glm::vec3(toe.x, toe.y * cp - toe.z * sp, toe.y * sp + toe.z * cp);
    } else {
      u = toe - heel + glm::vec3(heel.x, heel.y * cp - heel.z * sp, heel.y * sp + heel.z * cp);
    }
    return ball - glm::vec3(cos_yaw * u.x + sin_yaw * u.z, u.y, cos_yaw * u.z - sin_yaw * u.x);
  };
  // Sagittal-plane estimates of the leg the IK will pose (knee ahead) for a
  // hip joint and an ankle, in radians past a limit (positive: broken).
  // The hip's extension: the thigh's angle behind the vertical.
  // A leg longer than its reach is judged as it will be once the pelvis has
  // come down to reach it.
  // Both read the hip-to-ankle line once: its length (m) and its forward
  // tilt from the vertical in the knees' plane (rad).
  const glm::vec3 leg_forward = forward(heading_ + pelvis_yaw);  // the knees' plane
  struct LegLine {
    float length;
    float tilt;
  };
  const auto leg_line = [&](const glm::vec3& hip, const glm::vec3& ankle) {
    const glm::vec3 d = hip - ankle;
    return LegLine{glm::length(d), std::atan2(glm::dot(d, leg_forward), d.y)};
  };
  const auto extension = [&](const LegLine& g) {
    const float len = std::min(g.length, reach);
    const float at_hip = std::acos(std::clamp((l1 * l1 + len * len - l2 * l2) / (2.0f * l1 * len), -1.0f, 1.0f));
    return g.tilt - at_hip - extension_max;
  };
  // The ankle's dorsiflexion for a foot pitched by `pitch` (in the foot's
  // own heading; the planted foot is within kPivot of the knees' plane): the
  // shank's forward tilt less the heel rise.
  const auto dorsiflexion = [&](const LegLine& g, float pitch) {
    const float len = std::min(g.length, reach);
    const float at_ankle =
        std::acos(std::clamp((l2 * l2 + len * len - l1 * l1) / (2.0f * l2 * len), -1.0f, 1.0f));
    return g.tilt + at_ankle - pitch - dorsi_max;
  };
  // The smallest value in [lo, hi] where fn is not positive (fn falls as its
  // argument grows, continuously); hi when even that breaks it. Found to
  // within kLeastResolution of the range by regula falsi, Illinois-style (an
  // end kept twice running has its value halved, so both ends close in):
  // about 6 tries where bisecting to that resolution takes 16.
  const auto least = [](float lo, float hi, const auto& fn) {
    float f_lo = fn(lo);
    if (f_lo <= 0.0f) return lo;
    float f_hi = fn(hi);
    if (f_hi > 0.0f) return hi;
    const float resolution = (hi - lo) * kLeastResolution;
    int kept = 0;  // the end the last try kept: -1 lo, +1 hi
    for (int k = 0; k < kLeastTries && hi - lo > resolution; ++k) {
      const float guess = lo + (hi - lo) * (f_lo / (f_lo - f_hi));
      const float m = std::clamp(guess, lo + 0.5f * resolution, hi - 0.5f * resolution);
      const float f_m = fn(m);
      if (f_m > 0.0f) {
        lo = m;
        f_lo = f_m;
        if (kept > 0) f_hi *= 0.5f;
        kept = 1;
      } else {
        hi = m;
        f_hi = f_m;
        if (kept < 0) f_lo *= 0.5f;
        kept = -1;
      }
    }
    return hi;
  };

  // Place the feet and set the pelvis height in turn until they agree: the
  // pelvis as high as the desired height and every leg's reach allow.
  const float top = pelvis.y;
  // Once a moving stance foot's heel is off, it only rises: were it to drop
  // back as the pelvis comes up, the knee would snap straight.
  const float heel_held[2] = {feet_[0].state.planted && moving_ ? feet_[0].state.pitch : 0.0f,
                              feet_[1].state.planted && moving_ ? feet_[1].state.pitch : 0.0f};
  for (int pass = 0; pass < kPasses; ++pass) {
    const bool last = pass == kPasses - 1;
    float allowed = top;
    for (int s = 0; s < 2; ++s) {
      Foot& foot = feet_[static_cast<std::size_t>(s)];
      FootState& f = foot.state;
      const glm::vec3 hip = pelvis + qp * sk.offset[index(legs[s].hip)];
      const float past_ball = glm::dot(hip - f.ball, leg_forward);  // m the hip is ahead of the ball
      const bool behind = past_ball > 0.0f;
      if (f.planted) {
        const float pelvis_heading = heading_ + pelvis_yaw;
        const float yaw = pelvis_heading + std::clamp(wrap_angle(f.yaw - pelvis_heading), -kPivot, kPivot);
        // A foot still on its heel pivots about the heel.
        if (f.pitch < 0.0f && yaw != f.yaw)
          f.ball += foot_rotation(yaw, 0.0f) * (toe - heel) - foot_rotation(f.yaw, 0.0f) * (toe - heel);
        f.yaw = yaw;
      }
      const float cos_yaw = std::cos(f.yaw), sin_yaw = std::sin(f.yaw);
      if (f.planted) {
        const float psi = frac(phi + (s == 0 ? 0.0f : 0.5f));
        // A foot set down by a closing step lands flat wherever the phase
        // stands and keeps no scheduled heel rise until it steps again.
        const float progress = foot.still ? 0.0f : psi < beta ? psi / beta : 1.0f;
        // A running heel rises from mid-stance on, steadily (push-off).
        const float walk_lo = p.heel_rise * st.heel_rise * step_scale * smooth(kHeelOffStart, 1.0f, progress);
        const float run_lo = p.run_heel_rise * st.heel_rise * smooth(kRunHeelOffStart, 1.0f, progress);
        const float held = progress > kHeelOffStart ? heel_held[s] : 0.0f;
        // Just after heel strike the foot rolls down flat about the heel (the
        // heel rocker), from the pitch the swing landed with.
        const float rocker = -foot.strike * (1.0f - smooth(0.0f, p.heel_rocker, progress));
        const float lo = std::min(pitch_max, std::max(held, walk_lo + (run_lo - walk_lo) * r)) + rocker;
        // The heel rises as far as the hip's extension and the ankle's
        // dorsiflexion need, and, once the hip has passed over the ball, the
        // leg's reach (blended in over kBallPass, so the pitch and the
        // pelvis height trade smoothly); before that the pelvis drops.
        const float passed = smooth(-kBallPass, kBallPass, past_ball);
        const auto broken = [&](float pitch) {
          const LegLine g = leg_line(hip, ankle_of(f.ball, cos_yaw, sin_yaw, pitch));
          const float long_by = kReachSlack * (g.length - stance_reach) - (1.0f - passed);
          return std::max({extension(g), dorsiflexion(g, pitch), long_by});
        };
        f.pitch = least(lo, pitch_max, broken);
        if (last && behind && moving_ && broken(f.pitch) > 0.0f) {
          // Even on tiptoe the leg cannot stay: toe off now.
          lift_off(s, walking_ball(s, psi), heading_);
          foot.lift_duty = psi;
        }
      }
      f.ankle = ankle_of(f.ball, cos_yaw, sin_yaw, f.pitch);
      // The highest pelvis from which this leg reaches its ankle; a swinging
      // foot's say fades out after lift-off and back in for landing. A
      // running body rises off its rear foot rather than sinking to it: that
      // foot toes off instead (and a running swing leaves with the body).
      const glm::vec3 d = hip - f.ankle;
      const float reachable = pelvis.y - d.y + std::sqrt(std::max(0.0f, reach * reach - d.x * d.x - d.z * d.z));
      const float pull = f.planted ? 1.0f - r * smooth(-kBallPass, kBallPass, past_ball)
                                   : std::max((1.0f - smooth(0.0f, 0.2f, f.swing)) * (1.0f - foot.run),
                                              smooth(0.8f, 1.0f, f.swing));
      allowed = std::min(allowed, top - pull * (top - std::min(top, reachable)));
      if (!last || f.planted) continue;
      if (behind) {
        // A trailing swing foot is drawn forward as far as the hip needs
        // (it has just toed off at the limit of the leg's reach; running, of
        // the bent knee's).
        const glm::vec3 a0 = f.ankle;
        const glm::vec3 fwd = leg_forward;
        const auto too_far = [&](float ahead) {
          const LegLine g = leg_line(hip, a0 + fwd * ahead);
          return std::max(10.0f * (g.length - stance_reach), extension(g));
        };
        const float ahead = least(0.0f, std::max(0.0f, glm::dot(hip - a0, fwd)), too_far);
        f.ankle += fwd * ahead;
        f.ball += fwd * ahead;
      } else {
        // A leading swing foot reaches as far as the leg goes.
        const glm::vec3 e = f.ankle - hip;
        const float len = glm::length(e);
        if (len > reach) {
          const glm::vec3 shift = e * (reach / len) - e;
          f.ankle += shift;
          f.ball += shift;
        }
      }
    }
    if (!last) {
      const float y = std::max(top - kMaxDrop * h, allowed);
      // A pass from the same height would only repeat this one: go on to the last.
      if (y == pelvis.y) pass = kPasses - 2;
      pelvis.y = y;
    }
  }

  // Legs by IK from the pelvis.
  Pose pose;
  pose.root = pelvis;
  pose.rotation[index(Joint::Hips)] = qp;
  // solve_leg reads only the pelvis's orientation and the hip joints'
  // positions of the world pose: those, as forward_kinematics would put them.
  WorldPose world;
  world.position[index(Joint::Hips)] = pelvis;
  world.orientation[index(Joint::Hips)] = qp;
  for (int s = 0; s < 2; ++s) {
    const std::size_t hip = index(legs[s].hip);
    world.position[hip] = pelvis + qp * sk.offset[hip];
    world.orientation[hip] = qp * pose.rotation[hip];
  }
  ik_error_ = 0.0f;
  for (int s = 0; s < 2; ++s) {
    FootState& f = feet_[static_cast<std::size_t>(s)].state;
    const Side side = s == 0 ? Side::Left : Side::Right;
    const glm::quat wanted = foot_rotation(f.yaw, f.pitch);
    IkResult r = solve_leg(sk, side, world, f.ankle, 0.0f, pose, wanted);
    // Where the ankle's limits turn a planted foot from the wanted
    // orientation, move the ankle so the foot turns about its ball instead.
    for (int k = 0; k < kBallIterations && f.planted; ++k) {
      const glm::quat actual =
          qp * pose.rotation[index(legs[s].hip)] * pose.rotation[index(legs[s].knee)] * pose.rotation[index(legs[s].ankle)];
      if (std::abs(glm::dot(actual, wanted)) > 1.0f - 1e-7f) break;
      f.ankle = f.pitch >= 0.0f ? f.ball - actual * toe
                                : f.ball - foot_rotation(f.yaw, 0.0f) * (toe - heel) - actual * heel;
      r = solve_leg(sk, side, world, f.ankle, 0.0f, pose, wanted);
    }
    ik_error_ = std::max(ik_error_, r.error);
    const auto base = static_cast<std::size_t>(4 * s);
    legs_[base + 0] = pose.rotation[index(legs[s].hip)];
    legs_[base + 1] = pose.rotation[index(legs[s].knee)];
    legs_[base + 2] = pose.rotation[index(legs[s].ankle)];
    // Toes stay flat on the floor while the heel rises (toes up, the foot is rigid).
    const float toe_bend = f.planted ? std::max(f.pitch, 0.0f) : feet_[static_cast<std::size_t>(s)].toe;
    legs_[base + 3] = glm::angleAxis(-toe_bend, kX);
  }
  hips_position_ = pelvis;
  hips_rotation_ = qp;

  // Torso: counter-rotate the thorax, level the shoulders, lean with speed.
  const float yaw_total = -pelvis_yaw * (1.0f + p.thorax_counter * st.torso);
  const float roll_total = -0.9f * list;
  // The spine takes back the running pelvis's tilt, less the trunk's lean.
  const float walk_lean = p.trunk_lean * st.torso * a;
  const float lean = walk_lean + (p.run_trunk_lean * st.torso - walk_lean) * r - tilt;
  spine_ = glm::angleAxis(yaw_total / 3.0f, kY) * glm::angleAxis(roll_total / 3.0f, kZ) *
           glm::angleAxis(lean / 3.0f, kX);

  // Arms swing opposite the legs: the left arm is forward when the right foot
  // lands. Running, the elbows stay bent and bend further at the front.
  const float swing = p.arm_swing * st.arms * a;
  const float run_swing = p.run_arm_swing * st.arms * std::clamp(speed_ / p.run_reference_speed, 0.6f, 1.0f);
  for (int s = 0; s < 2; ++s) {
    const auto i = static_cast<std::size_t>(s);
    const float c = std::cos(kTwoPi * (phi - (s == 0 ? 0.5f : 0.0f)));
    const float front = 0.5f * (1.0f + c);
    const float walk_arm = swing * c;
    const float walk_elbow =
        p.elbow_flexion * std::min(a, 1.0f) + (swing > 0.0f ? p.elbow_swing * st.arms * a * front : 0.0f);
    const float run_arm = p.run_arm_bias + run_swing * c;
    const float run_elbow = p.run_elbow_flexion + p.run_elbow_swing * st.arms * front;
    arm_swing_[i] = walk_arm + (run_arm - walk_arm) * r;
    elbow_bend_[i] = walk_elbow + (run_elbow - walk_elbow) * r;
  }
}

void Gait::apply(Pose& pose, float arm_weight) const {
  pose.root = hips_position_;
  pose.rotation[index(Joint::Hips)] = hips_rotation_;
  const LegJoints legs[2] = {leg_joints(Side::Left), leg_joints(Side::Right)};
  for (int s = 0; s < 2; ++s) {
    const auto base = static_cast<std::size_t>(4 * s);
    pose.rotation[index(legs[s].hip)] = legs_[base + 0];
    pose.rotation[index(legs[s].knee)] = legs_[base + 1];
    pose.rotation[index(legs[s].ankle)] = legs_[base + 2];
    pose.rotation[index(legs[s].toe)] = legs_[base + 3];
  }
  for (Joint j : {Joint::Spine, Joint::Spine1, Joint::Spine2})
    pose.rotation[index(j)] = glm::normalize(spine_ * pose.rotation[index(j)]);

  const float w = std::clamp(arm_weight, 0.0f, 1.0f);
  if (w == 0.0f) return;
  const ArmJoints arms[2] = {arm_joints(Side::Left), arm_joints(Side::Right)};
  for (int s = 0; s < 2; ++s) {
    const auto i = static_cast<std::size_t>(s);
    // Forward flexion of a hanging arm is a negative turn about the lateral
    // axis; elbow flexion is about -Y for the left forearm, +Y for the right.
    pose.rotation[index(arms[s].shoulder)] =
        glm::normalize(glm::angleAxis(-w * arm_swing_[i], kX) * pose.rotation[index(arms[s].shoulder)]);
    pose.rotation[index(arms[s].elbow)] = glm::normalize(
        glm::angleAxis(-side_sign(s) * w * elbow_bend_[i], kY) * pose.rotation[index(arms[s].elbow)]);
  }
}

}  // namespace vh::motion
