#pragma once
// GazeNet (AVA): every tick, picks where an agent looks and moves the eyes and
// head there with human dynamics (../shared/reference/ava.md, human-data.md,
// docs/attention.md).
//
// Three levels compete for the line of sight:
//  1. deliberate — the IntentionList: requests posted by tasks, each run by a
//     small behaviour (look, search, track, monitor/limit, locomotion, reach);
//     a behaviour bids for the gaze with a priority that grows when an item is
//     overdue (its uncertainty crossed the threshold);
//  2. exogenous — the PList: things that move in the periphery or people
//     arriving, capturing attention at a hazard per update (distractibility
//     × how diffuse the task is, lower under load), and objects on a
//     collision course;
//  3. idle — spontaneous looking at the most conspicuous points of the
//     agent's rendered view, with inhibition of return.
// The highest bid wins (ties: the most recent). Only what the scene shows is
// found or captured: visibility comes from world::RayScene.
//
// Dynamics: a gaze shift starts after a latency that grows with cognitive load;
// the eyes make a saccade whose duration follows the main sequence
// (D = intercept + slope·A) with a minimum-jerk profile flattened so the peak
// velocity saturates (Vp = eta (1 − e^(−A/c))); the head joins shifts beyond
// head_threshold_deg, head_lag_s after the eyes, and the eyes counter-rotate
// (VOR) so gaze stays on target; pursuit follows the target's motion after
// its onset latency, the head joining fast targets, with catch-up saccades
// for what it leaves (eye_head_dynamics.h).
// Angles are in the body frame: yaw positive to the agent's left, pitch positive up.
//
// GazeNet is the façade over the parts, each its own class: IntentionList
// (intention_list.h; its behaviours in attention/src/behaviours.h, search.cpp,
// track.cpp), PeripheralList (peripheral_list.h), IdleLooking (idle_looking.h)
// and EyeHeadDynamics (eye_head_dynamics.h); bids and their arbitration in bid.h.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/attention/bid.h"
#include "vh/attention/eye_head_dynamics.h"
#include "vh/attention/gaze_params.h"
#include "vh/attention/gaze_types.h"
#include "vh/attention/idle_looking.h"
#include "vh/attention/intention_list.h"
#include "vh/attention/peripheral_list.h"
#include "vh/base/random.h"
#include "vh/world/ray_scene.h"
#include "vh/world/world.h"

namespace vh::attention {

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
  RequestStatus status(int request_id) const;
  // Where the agent last perceived the request's target (search: once found).
  std::optional<glm::vec3> known_position(int request_id) const;

  // Arbitrates and advances eye/head dynamics by dt seconds (dt > 0).
  void update(double now, float dt, const BodyFrame& body, const Perception& perception);
  // Without scene sensing (Perception with rays null).
  void update(double now, float dt, const BodyFrame& body, const world::World& world);
  // The body now faces `heading` (radians), turned since the last update: eyes
  // and head counter-rotate (VOR) so what is fixated stays fixated in the
  // world. update() does this itself; call it when the body turns between
  // updates, before the pose is composed from state().
  void follow_body(float heading);

  const GazeState& state() const { return state_; }
  const GazeParams& params() const { return params_; }
  void set_params(const GazeParams& params);
  // Gaze shifts begun since the last call.
  std::vector<GazeShift> take_shifts();
  // Peripheral exposures captured or missed since the last call.
  std::vector<CaptureEvent> take_captures();
  // Blinks begun since the last call (state().eyelid follows them).
  std::vector<Blink> take_blinks();
  // What is on a collision course now.
  const std::vector<CollisionThreat>& collision_threats() const { return plist_.threats(); }
  // Views rendered for spontaneous looking so far (its cost signature).
  std::uint64_t views_rendered() const { return idle_.views_rendered(); }


 private:
  float load() const;
  float latency() const;
  float diffuseness() const;
  void run(double now, float dt, const BodyFrame& body, const Perception& p);
  // Serves the winning bid (null: none): a new winner starts a gaze shift.
  void serve(const Bid* win, double now, const BodyFrame& body, const world::World& world);
  // Blinks: spontaneous ones at blink_rate_per_min (fewer during a demanding
  // visual task), others with the large gaze shifts launched this update
  // (from shifts_[first_shift]); moves the eyelid.
  void blink(double now, float dt, Random& rng, std::size_t first_shift);

  GazeParams params_;
  GazeState state_;
  Random own_rng_;  // drawn from when the Perception brings no stream
  IntentionList intentions_;
  PeripheralList plist_;
  IdleLooking idle_;
  EyeHeadDynamics eyes_;
  ServedBid served_;
  std::vector<Bid> bids_;  // run()'s scratch, kept so its room is reused
  std::vector<GazeShift> shifts_;
  std::optional<Blink> blink_;  // the blink under way
  double blink_ended_ = -1e9;   // s
  double blink_progress_ = 0.0; // mean intervals since the last blink, at the rates that held
  double blink_due_ = 0.0;      // the next spontaneous blink at this progress (0: not drawn)
  std::vector<Blink> blinks_;
  // The last update's world tick, time (s; negative before the first) and eye.
  std::uint64_t last_tick_ = 0;
  double last_now_ = -1.0;
  glm::vec3 last_eye_{0.0f};
  bool have_last_eye_ = false;
  // The body heading the state's angles are relative to (radians); unset
  // before the first update.
  std::optional<float> heading_;
};

}  // namespace vh::attention
