#include "vh/attention/eye_head_dynamics.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "gaze_geometry.h"

namespace vh::attention {
namespace {

// A head movement below this is none, degrees.
constexpr float kStillHeadDeg = 0.05f;

float minimum_jerk(float tau) {
  tau = std::clamp(tau, 0.0f, 1.0f);
  return tau * tau * tau * (10.0f + tau * (-15.0f + 6.0f * tau));
}

// Eye profile for a saccade of amplitude a_deg and duration d: minimum jerk,
// flattened towards constant velocity where the main sequence's saturating peak
// velocity is below minimum jerk's 1.875·A/D. Returns the mix weight of minimum jerk.
float saccade_mix(float a_deg, float d, const GazeParams& p) {
  if (a_deg <= 0.0f || d <= 0.0f) return 1.0f;
  float vp = p.peak_velocity_eta_dps * (1.0f - std::exp(-a_deg / p.peak_velocity_c_deg));
  float ratio = vp * d / a_deg;  // 1 = constant velocity, 1.875 = minimum jerk
  return std::clamp((ratio - 1.0f) / 0.875f, 0.0f, 1.0f);
}

float saccade_progress(float tau, float mix) {
  tau = std::clamp(tau, 0.0f, 1.0f);
  return mix * minimum_jerk(tau) + (1.0f - mix) * tau;
}

// The head's angle along shift s, t seconds after the eyes started (with
// the pursuit velocity a catch-up saccade keeps), within its limits.
float head_yaw_at(const Shift& s, float t, const GazeParams& p) {
  float head_t = t - p.head_lag_s;
  float f = s.head_duration > 0.0f ? minimum_jerk(head_t / s.head_duration) : 1.0f;
  return std::clamp(s.head_from_yaw + (s.head_to_yaw - s.head_from_yaw) * f + s.head_drift_yaw * t,
                    -kHeadYawLimitDeg * kDeg, kHeadYawLimitDeg * kDeg);
}
float head_pitch_at(const Shift& s, float t, const GazeParams& p) {
  float head_t = t - p.head_lag_s;
  float f = s.head_duration > 0.0f ? minimum_jerk(head_t / s.head_duration) : 1.0f;
  return std::clamp(s.head_from_pitch + (s.head_to_pitch - s.head_from_pitch) * f + s.head_drift_pitch * t,
                    -kHeadPitchLimitDeg * kDeg, kHeadPitchLimitDeg * kDeg);
}

// The head's share of pursuit for a target moving at speed_dps (°/s).
float head_share(float speed_dps, const GazeParams& p) {
  float span = std::max(1.0f, p.pursuit_head_full_dps - p.pursuit_head_onset_dps);
  return p.pursuit_head_share * std::clamp((speed_dps - p.pursuit_head_onset_dps) / span, 0.0f, 1.0f);
}

// Angular speed of a yaw/pitch velocity at `pitch`, °/s.
float speed_dps(float vyaw, float vpitch, float pitch) {
  return std::hypot(vyaw * std::cos(pitch), vpitch) / kDeg;
}

// The gaze along shift s at t: the eye's saccade, held within the eye's
// mechanical range of where the head is.
void gaze_at(const Shift& s, float t, float mix, const GazeParams& p, float& yaw, float& pitch) {
  float eye = saccade_progress(t / s.duration, mix);
  float lim = kEyeMechanicalDeg * kDeg;
  float hy = head_yaw_at(s, t, p), hp = head_pitch_at(s, t, p);
  yaw = std::clamp(s.from_yaw + (s.to_yaw - s.from_yaw) * eye, hy - lim, hy + lim);
  pitch = std::clamp(s.from_pitch + (s.to_pitch - s.from_pitch) * eye, hp - lim, hp + lim);
}

// When the gaze of shift s reaches its goal, s after the eyes started: the
// eye's duration, or later when the eye waits at its limit for the head.
// Sampled every millisecond up to the head's arrival.
float gaze_duration(const Shift& s, float mix, const GazeParams& p) {
  constexpr float kStep = 0.001f;
  float end = std::max(s.duration, p.head_lag_s + s.head_duration);
  for (float t = s.duration; t < end; t += kStep) {
    float y, pt;
    gaze_at(s, t, mix, p, y, pt);
    if (std::abs(y - s.to_yaw) < 1e-4f && std::abs(pt - s.to_pitch) < 1e-4f) return t;
  }
  return end;
}

}  // namespace

std::optional<Aim> EyeHeadDynamics::aim_at(const glm::vec3& p, const BodyFrame& body) {
  glm::vec3 d = p - body.eye;
  if (glm::length(d) < 1e-4f) return std::nullopt;
  YawPitch yp = yaw_pitch_of(p, body);
  Aim a{std::clamp(yp.yaw, -kGazeYawReachDeg * kDeg, kGazeYawReachDeg * kDeg),
        std::clamp(yp.pitch, -kGazePitchLimitDeg * kDeg, kGazePitchLimitDeg * kDeg), true};
  a.reachable = a.yaw == yp.yaw && a.pitch == yp.pitch;
  return a;
}

void EyeHeadDynamics::begin(double now, double posted, float yaw, float pitch, float delay,
                            const GazeParams& p, bool catch_up) {
  double start = now + delay;
  // A catch-up saccade is not held back by the fixation minimum: it corrects
  // the pursuit of the same target (Bahill and McDonald 1983).
  if (landed_at_ >= 0.0 && !catch_up) start = std::max(start, landed_at_ + p.min_fixation_s);
  Shift s{};
  s.start = start;
  s.posted = posted;
  s.to_yaw = yaw;
  s.to_pitch = pitch;
  s.catch_up = catch_up;
  shift_ = s;
  on_target_since_ = -1.0;
  if (!catch_up) {
    motion_count_ = 0;
    last_aim_.reset();
  }
}

void EyeHeadDynamics::observe(double now, const Aim& aim, float heading, const GazeState& s) {
  Motion here{now, wrap_angle(heading + aim.yaw), aim.pitch};
  if (last_aim_ && now > last_aim_->t) {
    float dt = static_cast<float>(now - last_aim_->t);
    // In flight the retina reports no error (saccadic suppression).
    float ey = s.saccade ? 0.0f : wrap_angle(aim.yaw - s.gaze_yaw);
    float ep = s.saccade ? 0.0f : aim.pitch - s.gaze_pitch;
    motion_[motion_next_] = {now, wrap_angle(here.yaw - last_aim_->yaw) / dt, (here.pitch - last_aim_->pitch) / dt,
                             ey, ep};
    motion_next_ = (motion_next_ + 1) % motion_.size();
    motion_count_ = std::min(motion_count_ + 1, motion_.size());
  }
  last_aim_ = here;
}

EyeHeadDynamics::Motion EyeHeadDynamics::motion_at(double t) const {
  for (std::size_t i = 0; i < motion_count_; ++i) {
    const Motion& m = motion_[(motion_next_ + motion_.size() - 1 - i) % motion_.size()];
    if (m.t <= t + 1e-9) return m;
  }
  return {t, 0.0f, 0.0f, 0.0f, 0.0f};
}

GazeShift EyeHeadDynamics::launch(double now, const std::optional<Aim>& aim, float distance,
                                  const BodyFrame& body, GazeState& state, const GazeParams& p) {
  Shift& s = *shift_;
  bool reachable = true;
  if (aim) {
    s.to_yaw = aim->yaw;
    s.to_pitch = aim->pitch;
    reachable = aim->reachable;
  }
  s.from_yaw = state.gaze_yaw;
  s.from_pitch = state.gaze_pitch;
  s.to_yaw = state.gaze_yaw + wrap_angle(s.to_yaw - state.gaze_yaw);
  float amp = angle_between(s.from_yaw, s.from_pitch, s.to_yaw, s.to_pitch);
  if (s.catch_up) {
    // Aimed where the target will be when the saccade lands (de Brouwer et
    // al. 2002); the head goes on at its pursuit velocity meanwhile.
    Motion m = motion_at(now);
    float d = p.saccade_intercept_s + p.saccade_slope_s_per_deg * amp;
    s.to_yaw += m.yaw * d;
    s.to_pitch = std::clamp(s.to_pitch + m.pitch * d, -kGazePitchLimitDeg * kDeg, kGazePitchLimitDeg * kDeg);
    float share = head_share(speed_dps(m.yaw, m.pitch, s.to_pitch), p) * p.pursuit_gain;
    s.head_drift_yaw = share * m.yaw;
    s.head_drift_pitch = share * m.pitch;
    amp = angle_between(s.from_yaw, s.from_pitch, s.to_yaw, s.to_pitch);
  }

  // The head's share grows with amplitude beyond the threshold, and at least
  // keeps the final eye-in-head position within the used range.
  // (A catch-up saccade leaves the head to pursuit.)
  float share = amp > p.head_threshold_deg && !s.catch_up
                    ? std::min(1.0f, p.head_gain * (amp - p.head_threshold_deg) / amp)
                    : 0.0f;
  s.head_from_yaw = state.head_yaw;
  s.head_from_pitch = state.head_pitch;
  float hy = state.head_yaw + share * (s.to_yaw - s.from_yaw);
  float hp = state.head_pitch + share * (s.to_pitch - s.from_pitch);
  float range = (s.catch_up ? kEyeMechanicalDeg : p.eye_range_deg) * kDeg;
  hy = std::clamp(hy, s.to_yaw - range, s.to_yaw + range);
  hp = std::clamp(hp, s.to_pitch - range, s.to_pitch + range);
  s.head_to_yaw = std::clamp(hy, -kHeadYawLimitDeg * kDeg, kHeadYawLimitDeg * kDeg);
  s.head_to_pitch = std::clamp(hp, -kHeadPitchLimitDeg * kDeg, kHeadPitchLimitDeg * kDeg);
  // The gaze cannot go beyond what eye and head together reach.
  float unclamped = s.to_yaw;
  s.to_yaw = std::clamp(s.to_yaw, s.head_to_yaw - kEyeMechanicalDeg * kDeg,
                        s.head_to_yaw + kEyeMechanicalDeg * kDeg);
  s.reachable = reachable && unclamped == s.to_yaw;
  amp = angle_between(s.from_yaw, s.from_pitch, s.to_yaw, s.to_pitch);
  s.duration = p.saccade_intercept_s + p.saccade_slope_s_per_deg * amp;
  float head_amp = angle_between(s.head_from_yaw, s.head_from_pitch, s.head_to_yaw, s.head_to_pitch);
  // The acos of nearly equal directions leaves rounding, not a movement (a
  // head movement that small would last ≈ 0.19 s at its low peak velocity).
  if (head_amp < kStillHeadDeg) {
    s.head_to_yaw = s.head_from_yaw;
    s.head_to_pitch = s.head_from_pitch;
    head_amp = 0.0f;
  }
  float head_peak = p.head_peak_velocity_dps * (1.0f - std::exp(-head_amp / 25.0f));
  s.head_duration = head_amp > 0.0f ? 1.875f * head_amp / std::max(head_peak, 1.0f) : 0.0f;
  s.reported = true;
  // The saccade takes out the error seen before it: pursuit does not pull
  // the gaze on by it after the landing.
  for (Motion& m : motion_) m.error_yaw = m.error_pitch = 0.0f;

  float mix = saccade_mix(amp, s.duration, p);
  s.gaze_duration = gaze_duration(s, mix, p);
  GazeShift g;
  g.t = now;
  g.point = body.eye + direction_of(body.heading, s.to_yaw, s.to_pitch) * distance;
  g.amplitude_deg = amp;
  g.duration_s = s.gaze_duration;
  g.peak_velocity_dps = amp / s.duration * (mix * 1.875f + (1.0f - mix));
  g.latency_s = static_cast<float>(now - s.posted);
  g.head_amplitude_deg = head_amp;
  g.load = state.load;
  state.saccade = true;
  return g;
}

void EyeHeadDynamics::pursue(double now, float dt, const Aim& a, GazeState& state, const GazeParams& p) {
  // The target's motion and its error from the gaze as they were
  // pursuit_latency_s ago drive the eyes (what the retina reported then).
  Motion m = motion_at(now - p.pursuit_latency_s);
  float vy = p.pursuit_gain * m.yaw, vp = p.pursuit_gain * m.pitch;
  float share = head_share(speed_dps(m.yaw, m.pitch, state.gaze_pitch), p);
  float hy = share * vy, hp = share * vp;
  float ey = vy - hy + p.pursuit_position_gain * m.error_yaw;
  float ep = vp - hp + p.pursuit_position_gain * m.error_pitch;
  // The eye in the head moves at most pursuit_max_dps.
  float eye_speed = speed_dps(ey, ep, state.gaze_pitch);
  if (eye_speed > p.pursuit_max_dps) {
    ey *= p.pursuit_max_dps / eye_speed;
    ep *= p.pursuit_max_dps / eye_speed;
  }
  float head_lim = kHeadYawLimitDeg * kDeg, pitch_lim = kHeadPitchLimitDeg * kDeg;
  float head_yaw = std::clamp(state.head_yaw + hy * dt, -head_lim, head_lim);
  float head_pitch = std::clamp(state.head_pitch + hp * dt, -pitch_lim, pitch_lim);
  state.gaze_yaw = wrap_angle(state.gaze_yaw + (head_yaw - state.head_yaw) + ey * dt);
  state.gaze_pitch = std::clamp(state.gaze_pitch + (head_pitch - state.head_pitch) + ep * dt,
                                -kGazePitchLimitDeg * kDeg, kGazePitchLimitDeg * kDeg);
  state.head_yaw = head_yaw;
  state.head_pitch = head_pitch;
  float err = angle_between(state.gaze_yaw, state.gaze_pitch, a.yaw, a.pitch);
  // A catch-up saccade already being programmed goes ahead; pursuit goes on.
  if (shift_) return;
  if (err > p.pursuit_window_deg) {
    begin(now, now, a.yaw, a.pitch, p.correction_latency_s, p, true);
    return;
  }
  bool on = a.reachable && err <= kOnTargetDeg;
  if (on && on_target_since_ < 0.0) on_target_since_ = now;
  if (!on) on_target_since_ = -1.0;
}

void EyeHeadDynamics::advance(double now, bool serving, GazeState& state, const GazeParams& p) {
  if (!shift_ || !shift_->reported) return;
  Shift& s = *shift_;
  float t = static_cast<float>(now - s.start);
  float amp = angle_between(s.from_yaw, s.from_pitch, s.to_yaw, s.to_pitch);
  gaze_at(s, t, saccade_mix(amp, s.duration, p), p, state.gaze_yaw, state.gaze_pitch);
  float head_t = t - p.head_lag_s;
  state.head_yaw = head_yaw_at(s, t, p);
  state.head_pitch = head_pitch_at(s, t, p);
  if (t >= s.gaze_duration && state.saccade) {
    state.saccade = false;
    landed_at_ = now;
    // Fixation begins when the eyes land; the head may still be moving (VOR).
    if (serving && s.reachable) on_target_since_ = now;
  }
  state.gaze_yaw = wrap_angle(state.gaze_yaw);
  if (t >= s.duration && head_t >= s.head_duration) shift_.reset();
}

void EyeHeadDynamics::body_turned(float dyaw, GazeState& state) {
  if (dyaw == 0.0f) return;
  float head_lim = kHeadYawLimitDeg * kDeg, eye_lim = kEyeMechanicalDeg * kDeg;
  state.head_yaw = std::clamp(state.head_yaw - dyaw, -head_lim, head_lim);
  state.gaze_yaw = std::clamp(wrap_angle(state.gaze_yaw - dyaw), state.head_yaw - eye_lim, state.head_yaw + eye_lim);
  if (!shift_) return;
  Shift& s = *shift_;
  s.from_yaw -= dyaw;
  s.to_yaw -= dyaw;
  s.head_from_yaw = std::clamp(s.head_from_yaw - dyaw, -head_lim, head_lim);
  s.head_to_yaw = std::clamp(s.head_to_yaw - dyaw, -head_lim, head_lim);
}

void EyeHeadDynamics::settle(GazeState& state, const BodyFrame& body) {
  state.eye_yaw = std::clamp(state.gaze_yaw - state.head_yaw, -kEyeMechanicalDeg * kDeg,
                             kEyeMechanicalDeg * kDeg);
  state.eye_pitch = std::clamp(state.gaze_pitch - state.head_pitch, -kEyeMechanicalDeg * kDeg,
                               kEyeMechanicalDeg * kDeg);
  state.gaze_yaw = state.head_yaw + state.eye_yaw;
  state.gaze_pitch = state.head_pitch + state.eye_pitch;
  state.direction = direction_of(body.heading, state.gaze_yaw, state.gaze_pitch);
}

}  // namespace vh::attention
