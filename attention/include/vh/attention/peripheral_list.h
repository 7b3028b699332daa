#pragma once
// The PList (AVA's peripheral list): exogenous capture, in continuous time.
// Things that move in the periphery of the visual field (beyond parafovea_deg
// from the line of sight, within sense_range_m, faster than
// motion_threshold_mps, and visible) are exposed to capture at a hazard
// capture_rate_per_s × distractibility × diffuseness × blindness(load); a
// person entering the field at person_notice_rate_per_s × blindness(load) for
// person_onset_s (gaze_params.h). Each update adds hazard × dt; attention is
// captured when the sum reaches an Exp(1) drawn when the exposure began, so
// capture comes at any tick, later and less often under load. An exposure
// not captured within its window is reported as missed. What is captured
// bids at capture_priority until fixated for capture_dwell_s, or dropped when
// not reached within 1.5 s. Objects and bodies whose motion relative to the
// agent brings them within collision_radius_m inside collision_horizon_s are
// collision threats: reported once as an always-noticed capture, and bid for
// at collision_priority while they last. At most max_visibility_checks ray
// queries a tick go to this; of a crowd, only the max_sensed_people nearest
// are sensed. Part of GazeNet (gaze_net.h).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/attention/bid.h"
#include "vh/attention/gaze_types.h"
#include "vh/attention/percept.h"

namespace vh::attention {

struct Tick;  // one update's inputs (attention/src/perception.h)

class PeripheralList {
 public:
  // Senses the periphery and accumulates capture hazard (drawing from k.rng);
  // `diffuse` is how diffuse the served task's attention is (0..1) and `load`
  // the cognitive load; last_now and last_tick are the previous update's time
  // (s, negative before the first) and world tick. Returns true when
  // something moved nearby, so the idle view may be stale.
  bool sense(const Tick& k, float diffuse, float load, double last_now, std::uint64_t last_tick);
  // The collision threats' bids, then the captures' (lapsed ones dropped first).
  void bid(const Tick& k, std::vector<Bid>& bids);

  const std::vector<CollisionThreat>& threats() const { return threats_; }
  // Captures and threats that hold attention now (they add to cognitive load).
  std::size_t distractors() const { return captures_held_.size() + threats_.size(); }
  // Exposures captured or missed since the last call.
  std::vector<CaptureEvent> take_events();

 private:
  // A captured thing, bidding for the gaze from `since` (s).
  struct Capture {
    int key;
    GazeTarget target;
    double since;
  };
  // A person sensed, with its percept.
  struct Sensed {
    std::size_t body;
    Percept pc;
  };
  struct Pass;  // one sense()'s shared state

  void sense_objects(Pass& pass);
  void rank_people(const Tick& k);
  void sense_people(Pass& pass);
  bool attended(const Tick& k, const GazeTarget& t) const;
  // An exposure of t over this update at `rate` (1/s), reported missed after `window` s.
  void expose(Pass& pass, const GazeTarget& t, Percept& pc, float rate, float window, bool person);
  void end_exposure(Pass& pass, const GazeTarget& t, Percept& pc, float rate, float window, bool person,
                    bool noticed);
  // Ends an exposure under way as missed (its thing stopped or left the periphery).
  void lapse(Pass& pass, const GazeTarget& t, Percept& pc, bool person);
  bool visible_now(Pass& pass, const GazeTarget& t, Percept& pc) const;
  void add_threat(Pass& pass, const CollisionThreat& t);

  std::vector<Capture> captures_held_;  // the PList proper
  int next_capture_ = 1;
  std::vector<CollisionThreat> threats_;
  std::vector<CaptureEvent> events_;
  // What was seen of each object slot / body.
  std::vector<Percept> object_percepts_;
  std::vector<Percept> body_percepts_;
  // Some object percept holds a motion sample (an object moved lately).
  bool object_motion_ = false;
  // The people sensed, in body order, ranked at sensed_at_ (s) among
  // sensed_bodies_ bodies, with their percepts: kept together so the update
  // reads a few contiguous records, not one scattered across every body's
  // slot in body_percepts_, which holds the percepts of those not sensed.
  std::vector<Sensed> sensed_, resensed_;
  std::vector<std::pair<float, std::size_t>> ranking_;  // scratch: (squared distance, body)
  double sensed_at_ = -1e9;
  std::size_t sensed_bodies_ = 0;
};

}  // namespace vh::attention
