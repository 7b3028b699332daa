#pragma once
// Eye–head dynamics (human-data.md): the gaze shift in progress, smooth
// pursuit, and the eye-in-head that VOR leaves. Part of GazeNet (gaze_net.h).
//
// A shift starts after a latency, never sooner than min_fixation_s after the
// last landing. The eyes make a saccade of main-sequence duration
// D = saccade_intercept_s + saccade_slope_s_per_deg·A, with a minimum-jerk
// profile flattened so the peak velocity saturates at η(1 − e^(−A/c)). The head
// joins beyond head_threshold_deg with share head_gain·(A − threshold)/A, keeps
// the eye within eye_range_deg of straight ahead, starts head_lag_s after the
// eyes and moves with a minimum-jerk profile; the eyes counter-rotate (VOR), so
// the gaze stays where the saccade put it. Limits: eye in head ±45°, head yaw
// ±75°, pitch ±40°, gaze pitch ±60°. The gaze is always eye plus head: in a
// shift too large for the eye alone the eye waits at its mechanical limit and
// the head carries the gaze the rest of the way, so such a gaze shift lasts
// longer than the eye's main-sequence duration (Freedman and Sparks 1997).
// A fixation is held in the world: when the body turns, eyes and head
// counter-rotate (VOR) within their limits (body_turned).
// Smooth pursuit is driven by the target's angular velocity as seen
// pursuit_latency_s earlier (onset latency 100–150 ms, Bahill and McDonald
// 1983) at pursuit_gain, plus a pull toward the target of
// pursuit_position_gain × the error; the eye in the head moves at most
// pursuit_max_dps, and above pursuit_head_onset_dps the head takes a share of
// the target's motion, growing to pursuit_head_share at pursuit_head_full_dps,
// so the gaze follows faster targets than the eye alone. An error beyond
// pursuit_window_deg brings a catch-up saccade after correction_latency_s,
// aimed where the target will be when it lands; pursuit goes on while it is
// programmed and after it (no freeze), and the head keeps its pursuit
// velocity through it.
// Angles are radians in the body frame (yaw positive to the left, pitch up).
#include <array>
#include <cstddef>
#include <optional>

#include <glm/vec3.hpp>

#include "vh/attention/gaze_params.h"
#include "vh/attention/gaze_types.h"

namespace vh::attention {

// Where the gaze should go for a point: body-frame yaw and pitch, clamped to
// what eyes and head reach; `reachable` is false when the clamp bit.
struct Aim {
  float yaw, pitch;
  bool reachable;
};

// One gaze shift: the eyes' saccade and the head's share of it.
struct Shift {
  double start;            // s, when the eyes start moving
  double posted;           // s, when it was asked for (latency)
  float from_yaw, from_pitch, to_yaw, to_pitch;
  float duration;          // eye saccade duration (main sequence), s
  float gaze_duration;     // until eye plus head reach the target, s (≥ duration)
  float head_from_yaw, head_from_pitch, head_to_yaw, head_to_pitch;
  float head_duration;     // s
  bool reachable = true;   // the clamps to eye and head range did not bite
  bool reported = false;   // launched: the eyes are moving
  bool catch_up = false;   // a catch-up saccade during pursuit of the same target
  float head_drift_yaw = 0.0f, head_drift_pitch = 0.0f;  // the head's pursuit velocity kept through it, rad/s
};

class EyeHeadDynamics {
 public:
  // The gaze direction for a world point seen from `body` (nullopt: the point is
  // within 0.1 mm of the eye).
  static std::optional<Aim> aim_at(const glm::vec3& point, const BodyFrame& body);

  // Asks for a shift to (yaw, pitch), starting `delay` s from now; `posted` is
  // when it was asked for. Replaces any shift not yet finished; the gaze is off
  // target until it lands. A shift to a new target (not a catch-up) forgets
  // the old target's motion.
  void begin(double now, double posted, float yaw, float pitch, float delay, const GazeParams& p,
             bool catch_up = false);
  // A shift is pending or under way (eyes or head still moving).
  bool shifting() const { return shift_.has_value(); }
  // Pursuit goes on: no shift, or a catch-up saccade still being programmed.
  bool pursuing() const { return !shift_ || (shift_->catch_up && !shift_->reported); }
  // Samples the followed target's direction (`aim`, with the body facing
  // `heading`, radians) at `now`: its world-frame angular velocity and its
  // error from the gaze in `s` feed pursuit after pursuit_latency_s.
  void observe(double now, const Aim& aim, float heading, const GazeState& s);
  // The pending shift's latency is over: launch() it now.
  bool due(double now) const { return shift_ && now >= shift_->start && !shift_->reported; }
  // Starts the due shift from where the gaze is, re-aimed at `aim` when given
  // (the target may have moved during the latency), and reports it: t,
  // amplitude, duration, peak velocity, latency, head amplitude, and the point
  // `distance` m along the final gaze direction. Sets the state's saccade flag.
  GazeShift launch(double now, const std::optional<Aim>& aim, float distance, const BodyFrame& body,
                   GazeState& s, const GazeParams& p);
  // Smooth pursuit of `aim` over dt s (eyes, and the head for fast targets),
  // and a catch-up saccade (correction_latency_s) when the error exceeds
  // pursuit_window_deg.
  void pursue(double now, float dt, const Aim& aim, GazeState& s, const GazeParams& p);
  // Moves eyes and head along the shift to `now`. `serving`: a bid holds the
  // gaze, so landing on a reachable point starts a fixation.
  void advance(double now, bool serving, GazeState& s, const GazeParams& p);
  // The body turned by `dyaw` radians (left positive) since the angles were
  // last set: eyes and head counter-rotate so the gaze keeps its world
  // direction, the head within ±kHeadYawLimitDeg and the eye within its
  // mechanical range of it (beyond that the body carries the gaze along). A
  // shift in progress keeps its world-frame start and goal.
  void body_turned(float dyaw, GazeState& s);
  // Eye in head (gaze minus head, within the eye's mechanical range), the
  // gaze as eye plus head, and the world-frame gaze direction.
  static void settle(GazeState& s, const BodyFrame& body);

  // When the gaze landed on the current target, s; negative: not on target.
  double on_target_since() const { return on_target_since_; }
  void lose_target() { on_target_since_ = -1.0; }

 private:
  // The followed target's world-frame angular velocity at time t (rad/s),
  // and its direction less the gaze's then (rad).
  struct Motion {
    double t = 0.0;
    float yaw = 0.0f, pitch = 0.0f;
    float error_yaw = 0.0f, error_pitch = 0.0f;
  };
  // The latest sample at or before `t` (none: no motion known).
  Motion motion_at(double t) const;

  std::optional<Shift> shift_;  // the movement in progress or pending
  // Delay line of the target's motion: a ring of the latest samples, enough
  // for pursuit_latency_s ≤ 0.5 s at 120 updates a second.
  std::array<Motion, 64> motion_{};
  std::size_t motion_next_ = 0, motion_count_ = 0;
  std::optional<Motion> last_aim_;  // the last sample's world direction (yaw, pitch) and time
  double landed_at_ = -1.0;     // when the last saccade ended
  double on_target_since_ = -1.0;
};

}  // namespace vh::attention
