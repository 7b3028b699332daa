#pragma once
// GazeNet (AVA): every tick, picks where an agent looks from the attention
// requests its tasks posted, and moves the eyes and head there with human
// dynamics (../shared/reference/ava.md, human-data.md).
//
// Arbitration: the deliberate request with the highest priority (ties: the most
// recent) wins; with none, gaze rests straight ahead. Involuntary capture and
// spontaneous looking come in with their own behaviours.
//
// Dynamics: a gaze shift starts after a latency; the eyes make a saccade whose
// duration follows the main sequence (D = intercept + slope·A) with a minimum-jerk
// profile, so peak velocity 1.875·A/D saturates near 700 °/s; the head joins
// shifts beyond head_threshold_deg, starting head_lag_s after the eyes, and the
// eyes counter-rotate while it moves (VOR) so gaze stays on target.
// Angles are in the body frame: yaw positive to the agent's left, pitch positive up.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/world/world.h"

namespace vh::attention {

enum class Level : std::uint8_t { Deliberate, Exogenous, Idle };
const char* to_string(Level l);

// What to look at: an object (followed as it moves), another agent's head, or a
// fixed world point.
struct GazeTarget {
  enum class Kind : std::uint8_t { Point, Object, Body };
  Kind kind = Kind::Point;
  world::ObjectId object;
  int body = -1;
  glm::vec3 point{0.0f};  // world frame, metres (for Kind::Point)
  std::string name;       // for the trace and narration; empty for a bare point
};

// A deliberate request from a task: the IntentionList's entries.
struct AttentionRequest {
  std::string behavior = "look";  // "look", "locomotion", "reach", "search", …
  GazeTarget target;
  int priority = 0;  // higher wins
};

// One gaze shift, as the trace reports it.
struct GazeShift {
  double t = 0.0;  // seconds, when the eyes started moving
  Level level = Level::Deliberate;
  std::string behavior;
  std::string target;  // empty: a point with no name
  glm::vec3 point{0.0f};
  float amplitude_deg = 0.0f;       // gaze amplitude
  float duration_s = 0.0f;          // eye saccade duration
  float peak_velocity_dps = 0.0f;   // eye peak velocity
  float latency_s = 0.0f;           // from request to movement
  float head_amplitude_deg = 0.0f;  // head's share of the shift
};

struct GazeParams {
  float latency_s = 0.2f;             // saccade latency, seconds [0.1, 0.3] in people
  float correction_latency_s = 0.12f; // for catch-up saccades on a moving target
  float min_fixation_s = 0.2f;        // fixation before another voluntary saccade
  float saccade_intercept_s = 0.021f; // main sequence: D = intercept + slope·A
  float saccade_slope_s_per_deg = 0.0022f;
  float head_threshold_deg = 20.0f;   // no head movement below this amplitude
  float head_gain = 0.75f;            // head share per degree above the threshold
  float eye_range_deg = 35.0f;        // eye-in-head used before the head must take over
  float head_lag_s = 0.03f;           // head starts this long after the eyes
  float head_peak_velocity_dps = 250.0f;  // for the largest shifts
  float pursuit_max_dps = 30.0f;      // smooth pursuit works below this target speed
  float pursuit_window_deg = 2.0f;    // error that pursuit absorbs without a saccade
  float rest_after_s = 2.0f;          // with nothing to look at, return to rest after this
};

// Where the eyes are and which way the body faces, for one tick.
struct BodyFrame {
  glm::vec3 eye{0.0f};  // midpoint between the eyes, world frame
  float heading = 0.0f; // body heading, radians (0 faces +Z)
};

struct GazeState {
  float gaze_yaw = 0.0f, gaze_pitch = 0.0f;  // radians, body frame
  float head_yaw = 0.0f, head_pitch = 0.0f;  // head relative to the body
  float eye_yaw = 0.0f, eye_pitch = 0.0f;    // eye in head
  glm::vec3 direction{0.0f, 0.0f, 1.0f};     // unit gaze direction, world frame
  std::string target;                        // name of what is fixated, or empty
  bool saccade = false;                      // eyes in flight
};

class GazeNet {
 public:
  explicit GazeNet(GazeParams params = {});

  // Adds a request to the IntentionList; returns its id for withdraw().
  int post(const AttentionRequest& request, double now);
  void withdraw(int request_id);
  // True when the gaze has landed on this request's target and stays there.
  bool fixating(int request_id) const;
  // Seconds the gaze has been on this request's target (0 if it is not).
  double fixated_for(int request_id, double now) const;

  // Arbitrates and advances eye/head dynamics by dt seconds (dt > 0).
  void update(double now, float dt, const BodyFrame& body, const world::World& world);

  const GazeState& state() const { return state_; }
  const GazeParams& params() const { return params_; }
  // Gaze shifts begun since the last call.
  std::vector<GazeShift> take_shifts();

 private:
  struct Entry {
    int id;
    AttentionRequest request;
    double posted;
  };
  struct Shift {
    double start;            // when the eyes start moving
    double posted;           // when it was asked for (latency)
    float from_yaw, from_pitch, to_yaw, to_pitch;
    float duration;          // eye saccade duration, s
    float head_from_yaw, head_from_pitch, head_to_yaw, head_to_pitch;
    float head_duration;     // s
    bool reported = false;
  };

  const Entry* winner() const;
  std::optional<glm::vec3> target_point(const GazeTarget& t, const world::World& w) const;
  void begin_shift(double now, double posted, float yaw, float pitch, float delay);
  void advance(double now);

  GazeParams params_;
  GazeState state_;
  std::vector<Entry> intentions_;
  int next_id_ = 1;
  int current_id_ = 0;          // request being served (0: none, resting)
  std::optional<Shift> shift_;  // the movement in progress or pending
  double landed_at_ = -1.0;     // when the last saccade ended
  double on_target_since_ = -1.0;
  double idle_since_ = 0.0;
  Level pending_level_ = Level::Deliberate;
  std::string pending_behavior_;
  GazeTarget pending_target_;
  glm::vec3 pending_point_{0.0f};
  std::vector<GazeShift> shifts_;
};

}  // namespace vh::attention
