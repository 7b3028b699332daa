#include "vh/attention/peripheral_list.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "gaze_geometry.h"
#include "perception.h"

namespace vh::attention {
namespace {

// A captured event is dropped if the gaze has not reached it within this, s.
constexpr double kCaptureTimeoutS = 1.5;
// A person seen again within this distance (m) of where it was last seen is
// someone already known, back in view because the observer moved: not a new
// arrival (people remember who is around).
constexpr float kSamePlaceM = 1.0f;
// Bodies are re-checked for visibility (entering the field) at most this often, s.
constexpr double kBodyRecheckS = 0.2;

// Whether something at `pos` moving at `vel` comes within collision_radius_m
// of the eye, horizontally and relative to the agent, inside collision_horizon_s;
// sets when (s from now) and how close (m) that is.
bool collision_course(const Tick& k, const glm::vec3& pos, const glm::vec3& vel, float& t_closest,
                      float& closest) {
  glm::vec3 r = pos - k.body.eye, v = vel - k.own_velocity;
  r.y = 0.0f;
  v.y = 0.0f;
  float vv = glm::dot(v, v);
  if (vv < 1e-6f) return false;
  t_closest = -glm::dot(r, v) / vv;
  closest = glm::length(r + v * t_closest);
  return t_closest > 0.0f && t_closest < k.params.collision_horizon_s && closest < k.params.collision_radius_m;
}

}  // namespace

struct PeripheralList::Pass {
  const Tick& k;
  int budget;          // ray queries left this update
  glm::vec3 gaze_dir;  // world frame
  float diffuse;
  float blindness;     // the hazards' factor for load: 1 at load ≤ 1, falling beyond
  float dt;            // s since the last update (0 at the first)
  bool first;          // the first update: what is in view is taken as known
  double last_now;
  std::uint64_t last_tick;
  std::vector<CollisionThreat> previous;  // the last update's threats
  bool view_changed = false;
};

bool PeripheralList::sense(const Tick& k, float diffuse, float load, double last_now, std::uint64_t last_tick) {
  Pass pass{k,
            k.params.max_visibility_checks,
            direction_of(k.body.heading, k.state.gaze_yaw, k.state.gaze_pitch),
            diffuse,
            std::exp(-k.params.capture_load_blindness * std::max(0.0f, load - 1.0f)),
            last_now < 0.0 ? 0.0f : static_cast<float>(k.now - last_now),
            last_now < 0.0,
            last_now,
            last_tick,
            {}};
  pass.previous.swap(threats_);
  if (!k.p.rays) return false;
  sense_objects(pass);
  sense_people(pass);
  return pass.view_changed;
}

bool PeripheralList::attended(const Tick& k, const GazeTarget& t) const {
  for (const Capture& c : captures_held_)
    if (c.target.kind == t.kind && c.target.object == t.object && c.target.body == t.body) return true;
  const GazeTarget& served = k.served.target;
  return k.served.key && served.kind == t.kind &&
         ((t.kind == GazeTarget::Kind::Object && served.object == t.object) ||
          (t.kind == GazeTarget::Kind::Body && served.body == t.body));
}

// One update of an exposure: it begins (visible, and not just captured), or
// gathers rate × dt of hazard; it captures attention once the hazard reaches
// its threshold and is reported missed after `window` s without.
void PeripheralList::expose(Pass& pass, const GazeTarget& t, Percept& pc, float rate, float window, bool person) {
  const Tick& k = pass.k;
  if (pc.exposed < 0.0) {
    if (!pc.onset && k.now - pc.captured_at < k.params.capture_refractory_s) return;
    if (!visible_now(pass, t, pc)) return;
    pc.exposed = k.now;
    pc.hazard = 0.0f;
    pc.threshold = -std::log(std::max(1e-6f, 1.0f - k.rng.uniform(0.0f, 1.0f)));
    return;
  }
  pc.hazard += rate * pass.dt;
  if (pc.hazard >= pc.threshold) end_exposure(pass, t, pc, rate, window, person, true);
  else if (k.now - pc.exposed >= window - 1e-9) end_exposure(pass, t, pc, rate, window, person, false);
}

void PeripheralList::end_exposure(Pass& pass, const GazeTarget& t, Percept& pc, float rate, float window,
                                  bool person, bool noticed) {
  const Tick& k = pass.k;
  CaptureEvent ev;
  ev.t = k.now;
  ev.object = t.name;
  ev.person = person;
  ev.collision = false;
  ev.probability = 1.0f - std::exp(-rate * window);
  ev.exposure_s = static_cast<float>(k.now - pc.exposed);
  ev.noticed = noticed;
  events_.push_back(ev);
  if (noticed) {
    captures_held_.push_back({next_capture_++, t, k.now});
    pc.captured_at = k.now;
  }
  pc.exposed = -1.0;
  pc.onset = false;
}

void PeripheralList::lapse(Pass& pass, const GazeTarget& t, Percept& pc, bool person) {
  if (pc.exposed >= 0.0) end_exposure(pass, t, pc, 0.0f, 1.0f, person, false);
}

bool PeripheralList::visible_now(Pass& pass, const GazeTarget& t, Percept& pc) const {
  const Tick& k = pass.k;
  if (k.now - pc.checked < k.params.visibility_refresh_s) return pc.visible;
  if (pass.budget <= 0) return false;
  --pass.budget;
  pc.visible = target_visible(t, k.p, k.body.eye, k.params.min_visible_fraction, true);
  pc.checked = k.now;
  if (pc.visible) {
    pc.seen_position = pc.position;
    pc.seen_at = k.now;
    pc.ever_seen = true;
  }
  return pc.visible;
}

// A new threat is reported once, as a capture that is always noticed.
void PeripheralList::add_threat(Pass& pass, const CollisionThreat& t) {
  bool known = std::any_of(pass.previous.begin(), pass.previous.end(), [&](const CollisionThreat& p) {
    return p.body == t.body && p.id == t.id;
  });
  if (!known) {
    CaptureEvent ev;
    ev.t = pass.k.now;
    ev.object = t.object;
    ev.person = t.body >= 0;
    ev.noticed = true;
    ev.collision = true;
    ev.probability = 1.0f;
    events_.push_back(ev);
  }
  threats_.push_back(t);
}

void PeripheralList::sense_objects(Pass& pass) {
  const Tick& k = pass.k;
  const world::World& w = k.p.world;
  const GazeParams& params = k.params;
  const bool first = pass.first;
  // Objects that moved since the last update. When none did and no percept
  // still holds a motion sample, the scan would only clear what is clear.
  const bool any_moved = !first && k.p.tick > pass.last_tick && w.last_moved_tick() > pass.last_tick;
  if (!any_moved && !object_motion_) return;
  object_motion_ = false;
  const float rate = params.capture_rate_per_s * params.distractibility * pass.diffuse * pass.blindness;
  w.for_each([&](const world::Object& o) {
    if (o.id.index >= object_percepts_.size()) object_percepts_.resize(o.id.index + 1);
    Percept& pc = object_percepts_[o.id.index];
    if (pc.generation != o.id.generation) pc = Percept{o.id.generation};
    GazeTarget t;
    t.kind = GazeTarget::Kind::Object;
    t.object = o.id;
    t.name = o.desc.name;
    bool moved = !first && o.moved_tick > pass.last_tick && k.p.tick > pass.last_tick;
    if (!moved) {
      pc.valid = false;
      pc.velocity = glm::vec3(0.0f);
      lapse(pass, t, pc, false);
      return;
    }
    glm::vec3 c = w.bounds(o.id).center();
    sample(k.now, c, 1.0f, pc);
    object_motion_ = true;
    // What stops being an exposure (out of range or the field, too slow, near
    // the line of sight, attended) lapses.
    bool exposed = [&] {
      if (glm::length(c - k.body.eye) > params.sense_range_m) return false;
      // Any move nearby may change the idle view (it may have left the field).
      pass.view_changed = true;
      if (glm::length(pc.velocity) < params.motion_threshold_mps) return false;
      YawPitch yp = yaw_pitch_of(c, k.body);
      if (!in_field(yp, k.state, params)) return false;
      float tc = 0, closest = 0;
      bool threat = collision_course(k, c, pc.velocity, tc, closest);
      if (threat && visible_now(pass, t, pc)) {
        add_threat(pass, {o.desc.name, o.id, -1, c, pc.velocity, tc, closest});
        return false;
      }
      if (attended(k, t)) return false;
      return angle_between(c - k.body.eye, pass.gaze_dir) > params.parafovea_deg;
    }();
    if (exposed) expose(pass, t, pc, rate, params.capture_window_s, false);
    else lapse(pass, t, pc, false);
  });
}

// Who is sensed: the nearest max_sensed_people within range (squared
// distances and body index, so ties resolve the same way every run). The
// rest are not sensed, and their motion is sampled afresh when they are.
// Only the bodies' centres are read for everyone (the world's, shared by
// every observer); the percepts of those not sensed are left alone, and one
// not sensed on the last update starts afresh when it is: no motion from an
// old sample, and not in view until seen again.
void PeripheralList::rank_people(const Tick& k) {
  const auto& bodies = k.p.world.bodies();
  const GazeParams& params = k.params;
  const float range2 = params.sense_range_m * params.sense_range_m;
  const auto most = static_cast<std::size_t>(std::max(1, params.max_sensed_people));
  // With few people everyone in range is sensed on every update. In a crowd
  // the ranking is an O(people) scan, so it is redone only every
  // sensed_people_refresh_s; in between, who is sensed stays the same (a
  // walker covers well under a metre), and the range is still checked.
  // Observers' rankings are spread over the period by body index, so a crowd
  // does not re-rank all on one tick.
  const bool crowd = bodies.size() > most + 1;
  if (crowd && sensed_bodies_ == bodies.size() && k.now - sensed_at_ < params.sensed_people_refresh_s - 1e-9)
    return;
  const double phase = std::fmod(0.6180339887 * std::max(0, k.p.self_body), 1.0);
  sensed_at_ = sensed_bodies_ == bodies.size() ? k.now : k.now - params.sensed_people_refresh_s * phase;
  sensed_bodies_ = bodies.size();
  ranking_.clear();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (static_cast<int>(i) == k.p.self_body || bodies[i].capsules.empty()) continue;
    const glm::vec3 r = bodies[i].centre - k.body.eye;
    const float d2 = glm::dot(r, r);
    if (d2 <= range2) ranking_.emplace_back(d2, i);
  }
  if (ranking_.size() > most) {
    std::nth_element(ranking_.begin(), ranking_.begin() + static_cast<std::ptrdiff_t>(most), ranking_.end());
    ranking_.resize(most);
  }
  std::sort(ranking_.begin(), ranking_.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  // Both lists are in body order: who stays keeps its percept, who drops
  // out files it back, who comes in takes its own out.
  resensed_.clear();
  std::size_t j = 0;
  for (const auto& ranked : ranking_) {
    const std::size_t i = ranked.second;
    for (; j < sensed_.size() && sensed_[j].body < i; ++j) body_percepts_[sensed_[j].body] = sensed_[j].pc;
    if (j < sensed_.size() && sensed_[j].body == i) resensed_.push_back(sensed_[j++]);
    else resensed_.push_back({i, body_percepts_[i]});
  }
  for (; j < sensed_.size(); ++j) body_percepts_[sensed_[j].body] = sensed_[j].pc;
  sensed_.swap(resensed_);
}

// Other agents' bodies: moving in the periphery, or entering the field.
void PeripheralList::sense_people(Pass& pass) {
  const Tick& k = pass.k;
  const GazeParams& params = k.params;
  const auto& bodies = k.p.world.bodies();
  if (body_percepts_.size() < bodies.size()) body_percepts_.resize(bodies.size());
  const float range2 = params.sense_range_m * params.sense_range_m;
  const float moving_rate = params.capture_rate_per_s * params.distractibility * pass.diffuse * pass.blindness;
  rank_people(k);
  for (Sensed& sensed : sensed_) {
    const std::size_t i = sensed.body;
    if (bodies[i].capsules.empty()) continue;
    const glm::vec3 c = bodies[i].centre;
    if (glm::dot(c - k.body.eye, c - k.body.eye) > range2) continue;
    Percept& pc = sensed.pc;
    if (pc.sampled != pass.last_now) {
      pc.valid = false;
      pc.in_view = false;
    }
    sample(k.now, c, 1.0f, pc);
    GazeTarget t;
    t.kind = GazeTarget::Kind::Body;
    t.body = static_cast<int>(i);
    t.name = bodies[i].agent;
    if (!in_field(yaw_pitch_of(c, k.body), k.state, params)) {
      pc.in_view = false;
      lapse(pass, t, pc, true);
      continue;
    }
    bool moving = glm::length(pc.velocity) >= params.motion_threshold_mps;
    if (moving) pass.view_changed = true;
    float tc = 0, closest = 0;
    if (moving && collision_course(k, c, pc.velocity, tc, closest) && visible_now(pass, t, pc)) {
      add_threat(pass, {bodies[i].agent, {}, static_cast<int>(i), c, pc.velocity, tc, closest});
      pc.in_view = true;
      continue;
    }
    if (pass.first) {
      pc.in_view = visible_now(pass, t, pc);
      continue;
    }
    // Where it was last seen, before this check: someone met again there has
    // not arrived, the observer's own motion brought it back into view.
    const bool known = pc.ever_seen && glm::length(c - pc.seen_position) < kSamePlaceM;
    if (attended(k, t)) {
      // Already looked at: nothing to capture, nothing missed.
      pc.in_view = true;
      pc.exposed = -1.0;
      pc.onset = false;
      continue;
    }
    if (!pc.in_view) {
      // Entering: re-check now and then until it is seen; someone new is an
      // arrival, exposed at person_notice_rate_per_s for person_onset_s.
      if (k.now - pc.checked < kBodyRecheckS) continue;
      if (!visible_now(pass, t, pc)) continue;
      pc.in_view = true;
      if (known) continue;
      lapse(pass, t, pc, true);
      pc.onset = true;
      expose(pass, t, pc, 0.0f, params.person_onset_s, true);
      continue;
    }
    if (pc.onset) {
      expose(pass, t, pc, params.person_notice_rate_per_s * pass.blindness, params.person_onset_s, true);
      continue;
    }
    bool peripheral = angle_between(c - k.body.eye, pass.gaze_dir) > params.parafovea_deg;
    if (moving && peripheral) expose(pass, t, pc, moving_rate, params.capture_window_s, true);
    else lapse(pass, t, pc, true);
  }
}

void PeripheralList::bid(const Tick& k, std::vector<Bid>& bids) {
  for (const CollisionThreat& t : threats_) {
    Bid b;
    b.key = {Level::Deliberate, -1 - (t.body >= 0 ? 100000 + t.body : static_cast<int>(t.id.index)), 0};
    b.behavior = Behavior::Collision;
    b.target.kind = t.body >= 0 ? GazeTarget::Kind::Body : GazeTarget::Kind::Object;
    b.target.object = t.id;
    b.target.body = t.body;
    b.target.name = t.object;
    b.priority = k.params.collision_priority;
    b.posted = k.now;
    bids.push_back(b);
  }
  const double on_since = k.on_target_since;
  std::erase_if(captures_held_, [&](const Capture& c) {
    bool serving = k.served.key && k.served.key->level == Level::Exogenous && k.served.key->entry == c.key;
    bool dwelt = serving && on_since >= 0.0 && k.now - on_since >= k.params.capture_dwell_s;
    bool gone = !target_point(c.target, k.p.world);
    // Not reached in time, even while being served (beyond what eyes and head
    // reach): the capture lapses instead of holding the gaze for ever.
    bool reached = serving && on_since >= 0.0;
    bool stale = !reached && k.now - c.since > kCaptureTimeoutS;
    return dwelt || gone || stale;
  });
  for (const Capture& c : captures_held_) {
    Bid b;
    b.key = {Level::Exogenous, c.key, 0};
    b.behavior = Behavior::Peripheral;
    b.target = c.target;
    b.priority = k.params.capture_priority;
    b.posted = c.since;
    bids.push_back(b);
  }
}

std::vector<CaptureEvent> PeripheralList::take_events() {
  std::vector<CaptureEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace vh::attention
