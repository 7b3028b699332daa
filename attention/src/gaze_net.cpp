#include "vh/attention/gaze_net.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vh::attention {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDeg = kPi / 180.0f;

// Saccade peak velocity Vp = eta (1 - exp(-A / c)) (Bahill et al. 1975).
constexpr float kPeakEtaDps = 650.0f;
constexpr float kPeakCDeg = 10.0f;
// Mechanical limits: eye in head, and head on the body (yaw, pitch).
constexpr float kEyeMechanicalDeg = 45.0f;
constexpr float kHeadYawLimitDeg = 75.0f;
constexpr float kHeadPitchLimitDeg = 40.0f;
constexpr float kGazePitchLimitDeg = 60.0f;
// Gaze counts as on a target within this angle (fovea plus a margin).
constexpr float kOnTargetDeg = 3.0f;
// Farthest gaze yaw eye and head reach together; beyond it the body must turn.
constexpr float kGazeYawReachDeg = kHeadYawLimitDeg + kEyeMechanicalDeg;

float wrap(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

glm::vec3 direction_of(float heading, float yaw, float pitch) {
  float y = heading + yaw;
  return {std::cos(pitch) * std::sin(y), std::sin(pitch), std::cos(pitch) * std::cos(y)};
}

// Angle between two gaze directions given as body-frame yaw/pitch, degrees.
float angle_between(float y0, float p0, float y1, float p1) {
  glm::vec3 a = direction_of(0, y0, p0), b = direction_of(0, y1, p1);
  return std::acos(std::clamp(glm::dot(a, b), -1.0f, 1.0f)) / kDeg;
}

float minimum_jerk(float tau) {
  tau = std::clamp(tau, 0.0f, 1.0f);
  return tau * tau * tau * (10.0f + tau * (-15.0f + 6.0f * tau));
}

// Eye profile for a saccade of amplitude a_deg and duration d: minimum jerk,
// flattened towards constant velocity where the main sequence's saturating peak
// velocity is below minimum jerk's 1.875·A/D. Returns the mix weight of minimum jerk.
float saccade_mix(float a_deg, float d) {
  if (a_deg <= 0.0f || d <= 0.0f) return 1.0f;
  float vp = kPeakEtaDps * (1.0f - std::exp(-a_deg / kPeakCDeg));
  float ratio = vp * d / a_deg;  // 1 = constant velocity, 1.875 = minimum jerk
  return std::clamp((ratio - 1.0f) / 0.875f, 0.0f, 1.0f);
}

float saccade_progress(float tau, float mix) {
  tau = std::clamp(tau, 0.0f, 1.0f);
  return mix * minimum_jerk(tau) + (1.0f - mix) * tau;
}

}  // namespace

const char* to_string(Level l) {
  switch (l) {
    case Level::Deliberate: return "deliberate";
    case Level::Exogenous: return "exogenous";
    case Level::Idle: return "idle";
  }
  return "deliberate";
}

GazeNet::GazeNet(GazeParams params) : params_(params) {}

int GazeNet::post(const AttentionRequest& request, double now) {
  int id = next_id_++;
  intentions_.push_back(Entry{id, request, now});
  return id;
}

void GazeNet::withdraw(int request_id) {
  std::erase_if(intentions_, [&](const Entry& e) { return e.id == request_id; });
}

bool GazeNet::fixating(int request_id) const {
  return request_id == current_id_ && on_target_since_ >= 0.0;
}

double GazeNet::fixated_for(int request_id, double now) const {
  return fixating(request_id) ? now - on_target_since_ : 0.0;
}

std::vector<GazeShift> GazeNet::take_shifts() {
  std::vector<GazeShift> out;
  out.swap(shifts_);
  return out;
}

const GazeNet::Entry* GazeNet::winner() const {
  const Entry* best = nullptr;
  for (const Entry& e : intentions_)
    if (!best || e.request.priority >= best->request.priority) best = &e;
  return best;
}

std::optional<glm::vec3> GazeNet::target_point(const GazeTarget& t, const world::World& w) const {
  switch (t.kind) {
    case GazeTarget::Kind::Point: return t.point;
    case GazeTarget::Kind::Object: {
      if (!w.get(t.object)) return std::nullopt;
      return w.bounds(t.object).center();
    }
    case GazeTarget::Kind::Body: {
      const auto& bodies = w.bodies();
      if (t.body < 0 || t.body >= static_cast<int>(bodies.size())) return std::nullopt;
      const auto& caps = bodies[static_cast<std::size_t>(t.body)].capsules;
      if (caps.empty()) return std::nullopt;
      // The highest capsule end is the head.
      glm::vec3 top = caps.front().a;
      for (const auto& c : caps) {
        if (c.a.y > top.y) top = c.a;
        if (c.b.y > top.y) top = c.b;
      }
      return top;
    }
  }
  return std::nullopt;
}

void GazeNet::begin_shift(double now, double posted, float yaw, float pitch, float delay) {
  double start = now + delay;
  if (landed_at_ >= 0.0) start = std::max(start, landed_at_ + params_.min_fixation_s);
  Shift s{};
  s.start = start;
  s.posted = posted;
  s.to_yaw = yaw;
  s.to_pitch = pitch;
  shift_ = s;
  on_target_since_ = -1.0;
}

void GazeNet::update(double now, float dt, const BodyFrame& body, const world::World& world) {
  // Where the gaze should go for a target: body-frame yaw and pitch, clamped to
  // what eyes and head reach; `reachable` is false when the clamp bit.
  struct Aim {
    float yaw, pitch;
    bool reachable;
  };
  auto desired = [&](const GazeTarget& t) -> std::optional<Aim> {
    auto p = target_point(t, world);
    if (!p) return std::nullopt;
    glm::vec3 d = *p - body.eye;
    float horizontal = std::sqrt(d.x * d.x + d.z * d.z);
    if (horizontal < 1e-4f && std::abs(d.y) < 1e-4f) return std::nullopt;
    float yaw = wrap(std::atan2(d.x, d.z) - body.heading);
    float pitch = std::atan2(d.y, horizontal);
    Aim a{std::clamp(yaw, -kGazeYawReachDeg * kDeg, kGazeYawReachDeg * kDeg),
          std::clamp(pitch, -kGazePitchLimitDeg * kDeg, kGazePitchLimitDeg * kDeg), true};
    a.reachable = a.yaw == yaw && a.pitch == pitch;
    return a;
  };

  const Entry* w = winner();
  if (w && w->id != current_id_) {
    current_id_ = w->id;
    pending_level_ = Level::Deliberate;
    pending_behavior_ = w->request.behavior;
    pending_target_ = w->request.target;
    if (auto a = desired(pending_target_)) begin_shift(now, w->posted, a->yaw, a->pitch,
                                                        params_.latency_s);
  } else if (!w && current_id_ != 0) {
    current_id_ = 0;
    idle_since_ = now;
    on_target_since_ = -1.0;
  }

  if (!w && !shift_ && now - idle_since_ >= params_.rest_after_s &&
      angle_between(state_.gaze_yaw, state_.gaze_pitch, 0.0f, 0.0f) > kOnTargetDeg) {
    pending_level_ = Level::Idle;
    pending_behavior_ = "rest";
    pending_target_ = GazeTarget{};
    pending_target_.point = body.eye + direction_of(body.heading, 0.0f, 0.0f) * 10.0f;
    begin_shift(now, now, 0.0f, 0.0f, params_.latency_s);
  }

  // Following a target: pursuit absorbs small errors, larger ones need a saccade.
  if (w && !shift_) {
    if (auto a = desired(w->request.target)) {
      float err = angle_between(state_.gaze_yaw, state_.gaze_pitch, a->yaw, a->pitch);
      if (err > params_.pursuit_window_deg + params_.pursuit_max_dps * dt) {
        begin_shift(now, now, a->yaw, a->pitch, params_.correction_latency_s);
      } else {
        float step = std::min(1.0f, params_.pursuit_max_dps * dt / std::max(err, 1e-6f));
        state_.gaze_yaw += wrap(a->yaw - state_.gaze_yaw) * step;
        state_.gaze_pitch += (a->pitch - state_.gaze_pitch) * step;
        err = angle_between(state_.gaze_yaw, state_.gaze_pitch, a->yaw, a->pitch);
        bool on = a->reachable && err <= kOnTargetDeg;
        if (on && on_target_since_ < 0.0) on_target_since_ = now;
        if (!on) on_target_since_ = -1.0;
      }
    }
  }

  if (shift_ && now >= shift_->start && !shift_->reported) {
    // The target may have moved during the latency: aim at where it is now.
    Shift& s = *shift_;
    if (pending_level_ == Level::Deliberate) {
      if (auto a = desired(pending_target_)) {
        s.to_yaw = a->yaw;
        s.to_pitch = a->pitch;
      }
    }
    s.from_yaw = state_.gaze_yaw;
    s.from_pitch = state_.gaze_pitch;
    s.to_yaw = state_.gaze_yaw + wrap(s.to_yaw - state_.gaze_yaw);
    float amp = angle_between(s.from_yaw, s.from_pitch, s.to_yaw, s.to_pitch);
    s.duration = params_.saccade_intercept_s + params_.saccade_slope_s_per_deg * amp;

    // The head's share grows with amplitude beyond the threshold, and at least
    // keeps the final eye-in-head position within the used range.
    float share = amp > params_.head_threshold_deg
                      ? std::min(1.0f, params_.head_gain * (amp - params_.head_threshold_deg) / amp)
                      : 0.0f;
    s.head_from_yaw = state_.head_yaw;
    s.head_from_pitch = state_.head_pitch;
    float hy = state_.head_yaw + share * (s.to_yaw - s.from_yaw);
    float hp = state_.head_pitch + share * (s.to_pitch - s.from_pitch);
    float range = params_.eye_range_deg * kDeg;
    hy = std::clamp(hy, s.to_yaw - range, s.to_yaw + range);
    hp = std::clamp(hp, s.to_pitch - range, s.to_pitch + range);
    s.head_to_yaw = std::clamp(hy, -kHeadYawLimitDeg * kDeg, kHeadYawLimitDeg * kDeg);
    s.head_to_pitch = std::clamp(hp, -kHeadPitchLimitDeg * kDeg, kHeadPitchLimitDeg * kDeg);
    // The gaze cannot go beyond what eye and head together reach.
    s.to_yaw = std::clamp(s.to_yaw, s.head_to_yaw - kEyeMechanicalDeg * kDeg,
                          s.head_to_yaw + kEyeMechanicalDeg * kDeg);
    amp = angle_between(s.from_yaw, s.from_pitch, s.to_yaw, s.to_pitch);
    s.duration = params_.saccade_intercept_s + params_.saccade_slope_s_per_deg * amp;
    float head_amp = angle_between(s.head_from_yaw, s.head_from_pitch, s.head_to_yaw, s.head_to_pitch);
    float head_peak = params_.head_peak_velocity_dps * (1.0f - std::exp(-head_amp / 25.0f));
    s.head_duration = head_amp > 0.0f ? 1.875f * head_amp / std::max(head_peak, 1.0f) : 0.0f;
    s.reported = true;

    float mix = saccade_mix(amp, s.duration);
    GazeShift g;
    g.t = now;
    g.level = pending_level_;
    g.behavior = pending_behavior_;
    g.target = pending_target_.name;
    g.point = body.eye + direction_of(body.heading, s.to_yaw, s.to_pitch) *
                             (target_point(pending_target_, world)
                                  ? glm::length(*target_point(pending_target_, world) - body.eye)
                                  : 10.0f);
    g.amplitude_deg = amp;
    g.duration_s = s.duration;
    g.peak_velocity_dps = amp / s.duration * (mix * 1.875f + (1.0f - mix));
    g.latency_s = static_cast<float>(now - s.posted);
    g.head_amplitude_deg = head_amp;
    shifts_.push_back(g);
    state_.target = pending_target_.name;
    state_.saccade = true;
  }

  advance(now);

  state_.eye_yaw = std::clamp(state_.gaze_yaw - state_.head_yaw, -kEyeMechanicalDeg * kDeg,
                              kEyeMechanicalDeg * kDeg);
  state_.eye_pitch = std::clamp(state_.gaze_pitch - state_.head_pitch, -kEyeMechanicalDeg * kDeg,
                                kEyeMechanicalDeg * kDeg);
  state_.direction = direction_of(body.heading, state_.gaze_yaw, state_.gaze_pitch);
  if (!w && pending_level_ == Level::Deliberate && !shift_) state_.target.clear();
}

void GazeNet::advance(double now) {
  if (!shift_ || !shift_->reported) return;
  Shift& s = *shift_;
  float t = static_cast<float>(now - s.start);
  float amp = angle_between(s.from_yaw, s.from_pitch, s.to_yaw, s.to_pitch);
  float eye = saccade_progress(t / s.duration, saccade_mix(amp, s.duration));
  state_.gaze_yaw = s.from_yaw + (s.to_yaw - s.from_yaw) * eye;
  state_.gaze_pitch = s.from_pitch + (s.to_pitch - s.from_pitch) * eye;
  float head_t = t - params_.head_lag_s;
  float head = s.head_duration > 0.0f ? minimum_jerk(head_t / s.head_duration) : 1.0f;
  state_.head_yaw = s.head_from_yaw + (s.head_to_yaw - s.head_from_yaw) * head;
  state_.head_pitch = s.head_from_pitch + (s.head_to_pitch - s.head_from_pitch) * head;
  if (t >= s.duration && state_.saccade) {
    state_.saccade = false;
    landed_at_ = now;
  }
  state_.gaze_yaw = wrap(state_.gaze_yaw);
  if (t >= s.duration && head_t >= s.head_duration) shift_.reset();
}

}  // namespace vh::attention
