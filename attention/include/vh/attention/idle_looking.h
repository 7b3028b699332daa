#pragma once
// Idle looking (AVA, after Kahneman 1973): when neither the IntentionList nor
// the PList bids, the gaze goes to the most conspicuous points of a rendered
// view of what the agent faces (spontaneous_looking.h), drawn from all of them
// by conspicuity, with inhibition of return (ior_radius_deg, the last
// ior_memory points), each held a log-normal time (idle_fixation_median_s);
// between these larger shifts, small saccades (≤ idle_small_saccade_deg) look
// about the point reached. Idling begins with idle_onset_s on the last
// fixation. The view is rendered when a point is to be chosen, and
// re-rendered only when it no longer shows what the agent faces (moved
// idle_moved_m, turned idle_turned_deg, the layout changed) or, once
// idle_refresh_s old, when something moved in the field. Without a scene, or
// with nothing conspicuous, the gaze rests straight ahead after rest_after_s.
// Part of GazeNet (gaze_net.h).
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/attention/bid.h"

namespace vh::attention {

struct Tick;  // one update's inputs (attention/src/perception.h)

class IdleLooking {
 public:
  // The idle bid, when nothing else bids (draws from k.rng when it picks a point).
  void bid(const Tick& k, std::vector<Bid>& bids);
  // Idling has begun less than idle_onset_s ago: the eyes are still on what
  // they were last sent to.
  bool holding(double now, float idle_onset_s) const { return now - idle_since_ < idle_onset_s; }
  // Something else bids: the point being looked at is dropped.
  void interrupt() { point_.reset(); }
  // Something moved in the field since the last render.
  void view_changed() { view_dirty_ = true; }
  // Views rendered so far (the cost signature of idle looking).
  std::uint64_t views_rendered() const { return views_rendered_; }

 private:
  struct Point {
    glm::vec3 point;  // world frame
    float score;      // conspicuity
  };
  void rest(const Tick& k, std::vector<Bid>& bids) const;
  Bid spontaneous(const Tick& k) const;  // the bid for point_ (set)
  bool view_stale(const Tick& k) const;
  void render(const Tick& k);
  bool pick(const Tick& k);
  void refixate(const Tick& k);

  double idle_since_ = 0.0;      // s, when the gaze last served something else
  std::vector<Point> points_;    // of the last view, best first
  std::vector<glm::vec3> ior_;   // recent idle fixations, newest last
  double view_time_ = -1e9;      // s
  glm::vec3 view_eye_{0.0f};
  float view_heading_ = 0.0f;    // radians
  std::uint64_t view_layout_ = 0;
  std::uint64_t views_rendered_ = 0;
  bool view_dirty_ = false;      // something moved in the field since the last render
  int sub_ = 0;                  // a new sub-key for each point picked
  double dwell_ = 0.0;           // s, how long the point is held
  std::optional<glm::vec3> point_;
};

}  // namespace vh::attention
