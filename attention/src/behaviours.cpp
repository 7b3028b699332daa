#include "behaviours.h"

#include <algorithm>
#include <array>
#include <span>
#include <string>
#include <string_view>

#include <glm/geometric.hpp>

#include "gaze_geometry.h"

namespace vh::attention {
namespace {

// Signal states, by how close to critical they are (limit monitoring).
constexpr std::array<std::string_view, 5> kCaution = {"yellow", "amber", "caution", "warning", "orange"};
constexpr std::array<std::string_view, 5> kCritical = {"red", "critical", "danger", "alarm", "stop"};

bool one_of(std::string_view v, std::span<const std::string_view> words) {
  return std::find(words.begin(), words.end(), v) != words.end();
}

bool is_signal(const world::ObjectState& s) {
  return std::any_of(s.values.begin(), s.values.end(), [](const std::string& v) {
    return one_of(v, kCaution) || one_of(v, kCritical);
  });
}

// Seconds the gaze has dwelt on request e's bid `sub`; -1 when it is not on it.
double dwell_on(const Intention& e, const Tick& k, int sub) {
  const std::optional<BidKey>& served = k.served.key;
  if (!served || served->level != Level::Deliberate || served->entry != e.id || served->sub != sub ||
      k.on_target_since < 0.0)
    return -1.0;
  return k.now - k.on_target_since;
}

}  // namespace

std::optional<glm::vec3> aim_point(const Intention& e, const world::World& w) {
  if (e.mode == Behavior::Reach)
    if (auto s = site_point(w, e.request.target, "grasp")) return s;
  return target_point(e.request.target, w);
}

void bid_monitor(Intention& e, const Tick& k, std::vector<Bid>& bids) {
  const GazeParams& params = k.params;
  float overdue_gain = params.overdue_priority_gain;
  float thr = params.monitor_threshold;
  float rate = params.monitor_rate_per_s * (1.0f + params.monitor_speed_gain * glm::length(e.seen.velocity));
  bool limit = e.mode == Behavior::Limit;
  if (e.request.target.kind == GazeTarget::Kind::Object) {
    if (const world::Object* o = k.p.world.get(e.request.target.object); o && o->desc.state) {
      const std::string& v = o->desc.state->value;
      if (e.mode == Behavior::Monitor && is_signal(*o->desc.state)) limit = true;
      if (limit && one_of(v, kCaution)) rate *= params.limit_caution_gain;
      else if (limit && one_of(v, kCritical)) rate *= params.limit_critical_gain;
    }
  }
  // Beyond what eyes and head reach the item cannot be checked: its
  // uncertainty stops growing at the threshold (it stays due, without the
  // overdue boost that would starve every other request) and it does not bid
  // until the body's turn or walk brings it within reach.
  bool reachable = true;
  if (auto at = target_point(e.request.target, k.p.world))
    reachable = std::abs(yaw_pitch_of(*at, k.body).yaw) <= kGazeYawReachDeg * kDeg;
  if (!reachable && rate > 0.0f)
    e.last_fixated = std::max(e.last_fixated, k.now - static_cast<double>(thr / rate));
  float u = rate * static_cast<float>(k.now - e.last_fixated);
  if (!e.due && u >= thr) {
    e.due = true;
    e.due_since = k.now;
    e.dwell = 0.0;
    e.stretch = 0.0;
    ++e.sub;
  }
  // Each landing on the item counts: the time on it is summed across the
  // catch-up saccades a moving observer needs, until it makes a check.
  if (e.due) {
    double on = dwell_on(e, k, e.sub);
    if (on >= 0.0) {
      e.stretch = on;
    } else {
      e.dwell += e.stretch;
      e.stretch = 0.0;
    }
  }
  if (e.due && e.dwell + e.stretch >= params.monitor_dwell_s) {
    e.due = false;
    e.last_fixated = k.now;
  }
  if (!e.due || !reachable) return;
  Bid b;
  b.key = {Level::Deliberate, e.id, e.sub};
  b.behavior = limit ? Behavior::Limit : Behavior::Monitor;
  b.target = e.request.target;
  b.priority = e.request.priority + overdue_gain * std::max(0.0f, u / thr - 1.0f);
  b.posted = e.due_since;
  b.is_target = true;
  bids.push_back(b);
}

void bid_locomotion(Intention& e, const Tick& k, std::vector<Bid>& bids) {
  const GazeParams& params = k.params;
  float overdue_gain = params.overdue_priority_gain;
  float thr = params.monitor_threshold;
  float ug = params.ground_rate_per_s * static_cast<float>(k.now - e.ground_last);
  if (!e.ground_due && ug >= thr) {
    e.ground_due = true;
    e.ground_since = k.now;
    ++e.sub;
  }
  if (e.ground_due) {
    // The ground ground_ahead_m ahead, moving with the walker so the eyes
    // hold a constant angle; where something stands there, its surface.
    glm::vec3 fwd = direction_of(k.body.heading, 0.0f, 0.0f);
    glm::vec3 p = glm::vec3(k.body.eye.x, 0.0f, k.body.eye.z) + fwd * params.ground_ahead_m;
    if (k.p.rays) {
      world::RayHit h = k.p.rays->intersect(k.body.eye, p - k.body.eye,
                                            glm::length(p - k.body.eye) + 0.5f, k.p.self_body);
      if (h.kind != world::RayHit::Kind::None) p = h.point;
    }
    e.ground_point = p;
  }
  if (e.ground_due && dwell_on(e, k, e.sub) >= params.ground_dwell_s) {
    e.ground_due = false;
    e.ground_last = k.now;
  }
  float ud = params.destination_rate_per_s * static_cast<float>(k.now - e.last_fixated);
  Bid home;
  home.key = {Level::Deliberate, e.id, 0};
  home.behavior = Behavior::Locomotion;
  home.target = e.request.target;
  home.priority = e.request.priority + overdue_gain * std::max(0.0f, ud / thr - 1.0f);
  home.posted = e.posted;
  home.is_target = true;
  if (e.ground_due) {
    Bid g;
    g.key = {Level::Deliberate, e.id, e.sub};
    g.behavior = Behavior::Locomotion;
    g.target.point = e.ground_point;
    g.target.name = "ground";
    g.priority = home.priority + 1.0 + overdue_gain * std::max(0.0f, ug / thr - 1.0f);
    g.posted = e.ground_since;
    bids.push_back(g);
    home.posted = e.ground_since;  // coming back is a new shift
  }
  bids.push_back(home);
}

void bid_look(const Intention& e, std::vector<Bid>& bids) {
  Bid b;
  b.key = {Level::Deliberate, e.id, 0};
  b.behavior = e.mode;
  b.target = e.request.target;
  if (e.mode == Behavior::Reach) b.site = "grasp";
  b.priority = e.request.priority;
  b.posted = e.posted;
  b.is_target = true;
  bids.push_back(b);
}

}  // namespace vh::attention
