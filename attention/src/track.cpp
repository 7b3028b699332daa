// Visual tracking (AVA): the target is followed while seen, with glances when
// outranked as its uncertainty grows at track_rate_per_s; once hidden, the
// gaze goes ahead of it, to where it should reappear.
#include <algorithm>

#include <glm/geometric.hpp>

#include "behaviours.h"

namespace vh::attention {
namespace {

// Where a hidden target should come out: from its last perceived position,
// heading and speed, stepped ahead by track_predict_step_s up to
// track_predict_horizon_s, the first predicted centre whose line of sight,
// having been blocked, is clear again; the last seen position when none is
// (or without rays, or when it was not moving).
glm::vec3 predicted_exit(const Intention& e, const Tick& k) {
  const Percept& pc = e.seen;
  const GazeParams& params = k.params;
  glm::vec3 v = pc.velocity;
  float radius = 0.05f;
  if (e.request.target.kind == GazeTarget::Kind::Object) {
    world::Aabb bb = k.p.world.bounds(e.request.target.object);
    radius = 0.5f * std::min({bb.max.x - bb.min.x, bb.max.y - bb.min.y, bb.max.z - bb.min.z});
  }
  glm::vec3 exit = pc.seen_position;
  if (k.p.rays && glm::length(v) >= params.motion_threshold_mps) {
    bool occluded_seen = false;
    double since = k.now - pc.seen_at;
    for (float tau = 0.0f; tau <= params.track_predict_horizon_s; tau += params.track_predict_step_s) {
      glm::vec3 q = pc.seen_position + v * static_cast<float>(since + tau);
      glm::vec3 d = q - k.body.eye;
      float len = glm::length(d);
      world::RayHit h = k.p.rays->intersect(k.body.eye, d, len, k.p.self_body);
      bool clear = h.kind == world::RayHit::Kind::None || h.distance >= len - radius ||
                   (h.kind == world::RayHit::Kind::Object && h.object == e.request.target.object);
      if (!clear) occluded_seen = true;
      if (clear && occluded_seen) {
        exit = q;
        break;
      }
    }
  }
  return exit;
}

}  // namespace

void bid_track(Intention& e, const Tick& k, std::vector<Bid>& bids) {
  const GazeParams& params = k.params;
  Percept& pc = e.seen;
  Bid b;
  b.behavior = Behavior::Track;
  b.priority = e.request.priority;
  // Glances when outranked: uncertainty grows at track_rate_per_s.
  float u = params.track_rate_per_s * static_cast<float>(k.now - e.last_fixated);
  b.priority += params.overdue_priority_gain * std::max(0.0f, u / params.monitor_threshold - 1.0f);
  if (pc.visible || !pc.ever_seen) {
    if (e.exit_point) {
      e.exit_point.reset();
      e.sub += 2;
      e.exit_asked = k.now;
    }
    e.status = RequestStatus::Pending;
    b.key = {Level::Deliberate, e.id, e.sub};
    b.target = e.request.target;
    b.is_target = true;
    b.posted = e.sub == 0 ? e.posted : e.exit_asked;
    bids.push_back(b);
    return;
  }
  // Hidden: look where it should come out, ahead of it.
  if (!e.exit_point) {
    e.exit_asked = k.now;
    e.exit_point = predicted_exit(e, k);
    e.sub += 1;
  }
  e.status = RequestStatus::Hidden;
  b.key = {Level::Deliberate, e.id, e.sub};
  b.target.point = *e.exit_point;
  b.target.name = e.request.target.name;
  b.posted = e.exit_asked;
  bids.push_back(b);
}

}  // namespace vh::attention
