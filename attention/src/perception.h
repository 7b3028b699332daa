#pragma once
// What GazeNet's parts share within one update: its inputs (Tick) and how a
// target is located and seen from the eye. Private to attention/.
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "gaze_geometry.h"
#include "vh/attention/bid.h"
#include "vh/attention/gaze_params.h"
#include "vh/attention/gaze_types.h"
#include "vh/attention/percept.h"
#include "vh/base/random.h"

namespace vh::attention {

// One update's inputs, as they stand before arbitration (perception and bids
// read them; arbitration and the dynamics come after).
struct Tick {
  double now;               // s
  BodyFrame body;
  const Perception& p;
  Random& rng;              // the perception's stream, or the GazeNet's own
  glm::vec3 own_velocity;   // the eye's, m/s, since the last update
  const GazeParams& params;
  const GazeState& state;
  const ServedBid& served;  // what the gaze served until now
  double on_target_since;   // s, when the gaze landed on the served bid; negative: not on it
};

// Where a target is now: a point, an object's bounds centre, or a body's head
// (nullopt: the object or body is gone).
std::optional<glm::vec3> target_point(const GazeTarget& t, const world::World& w);
// A named site of an object target ("grasp"); nullopt for no site, a non-object or a missing site.
std::optional<glm::vec3> site_point(const world::World& w, const GazeTarget& t, const std::string& site);
// True when a body-frame direction lies in the visual field around the head.
bool in_field(const YawPitch& d, const GazeState& s, const GazeParams& p);
// Whether at least `enough` of the target's sample points can be seen (the
// ray count stops once that is known). glance: a coarse look (the
// periphery's, or a walker's at its destination), one ray packet at an object
// or a body. Without rays everything is visible.
bool target_visible(const GazeTarget& t, const Perception& p, const glm::vec3& eye, float enough,
                    bool glance = false);
// Updates a percept's sampled position and its velocity, smoothed by
// `smoothing` (1: the last sample's velocity).
void sample(double now, const glm::vec3& pos, float smoothing, Percept& pc);

}  // namespace vh::attention
