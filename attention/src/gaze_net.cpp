#include "vh/attention/gaze_net.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include <glm/geometric.hpp>

#include "gaze_geometry.h"
#include "perception.h"
#include "vh/attention/spontaneous_looking.h"

namespace vh::attention {
namespace {

// A sweep fixation or prediction point is placed this far along its direction, m.
constexpr float kSweepDistanceM = 4.0f;
// Minimum summed RGB distance (sRGB units) for a pixel to be conspicuous: below
// it a view is blank (Lambert-shaded flat walls differ by 0 between neighbours).
constexpr float kMinConspicuity = 24.0f;
// Sub-key of a search or track bid that is the request's own target.
constexpr int kTargetSub = 1 << 20;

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

}  // namespace

GazeNet::GazeNet(GazeParams params) : params_(params), own_rng_(params.seed) {}

void GazeNet::set_params(const GazeParams& params) {
  if (params.seed != params_.seed) own_rng_.seed(params.seed);
  params_ = params;
}

int GazeNet::post(const AttentionRequest& request, double now) {
  Entry e;
  e.id = next_id_++;
  e.request = request;
  e.posted = now;
  // Only the task behaviours run a request; GazeNet's own (rest, idle,
  // capture) asked for by a task mean "look".
  e.mode = request.behavior <= Behavior::Reach ? request.behavior : Behavior::Look;
  if (e.mode == Behavior::Search) e.status = RequestStatus::Searching;
  // What a task asks to monitor is looked at first: it starts due.
  e.due = true;
  e.due_since = now;
  e.last_fixated = now;
  e.ground_last = now;
  intentions_.push_back(std::move(e));
  return intentions_.back().id;
}

void GazeNet::withdraw(int request_id) {
  std::erase_if(intentions_, [&](const Entry& e) { return e.id == request_id; });
}

bool GazeNet::fixating(int request_id) const {
  return served_.key && served_.key->level == Level::Deliberate && served_.key->entry == request_id &&
         served_.is_target && eyes_.on_target_since() >= 0.0;
}

double GazeNet::fixated_for(int request_id, double now) const {
  return fixating(request_id) ? now - eyes_.on_target_since() : 0.0;
}

RequestStatus GazeNet::status(int request_id) const {
  for (const Entry& e : intentions_) {
    if (e.id != request_id) continue;
    if (e.mode == Behavior::Search) return e.status;
    if (e.status == RequestStatus::Hidden) return e.status;
    return fixating(request_id) ? RequestStatus::Fixating : RequestStatus::Pending;
  }
  return RequestStatus::Unknown;
}

std::optional<glm::vec3> GazeNet::known_position(int request_id) const {
  for (const Entry& e : intentions_) {
    if (e.id != request_id) continue;
    if (e.mode == Behavior::Search) return e.known;
    if (e.seen.ever_seen) return e.seen.seen_position;
    return std::nullopt;
  }
  return std::nullopt;
}

std::vector<GazeShift> GazeNet::take_shifts() {
  std::vector<GazeShift> out;
  out.swap(shifts_);
  return out;
}

std::vector<CaptureEvent> GazeNet::take_captures() {
  return plist_.take_events();
}

std::optional<glm::vec3> GazeNet::aim_point(const Entry& e, const world::World& w) const {
  if (e.mode == Behavior::Reach)
    if (auto s = site_point(w, e.request.target, "grasp")) return s;
  return target_point(e.request.target, w);
}

bool GazeNet::on_entry_target(const Entry& e) const {
  return served_.key && served_.key->level == Level::Deliberate && served_.key->entry == e.id &&
         served_.is_target && eyes_.on_target_since() >= 0.0;
}

float GazeNet::load() const {
  // Distinct items: two requests on the same thing count once, at the larger weight.
  struct Item {
    GazeTarget::Kind kind;
    std::uint32_t index;
    int body;
    glm::vec3 point;
    float weight;
  };
  std::vector<Item> items;
  for (const Entry& e : intentions_) {
    bool monitor = e.mode == Behavior::Monitor || e.mode == Behavior::Limit || e.mode == Behavior::Locomotion;
    float w = monitor ? params_.load_weight_monitor : params_.load_weight_task;
    const GazeTarget& t = e.request.target;
    auto same = std::find_if(items.begin(), items.end(), [&](const Item& i) {
      if (i.kind != t.kind) return false;
      switch (t.kind) {
        case GazeTarget::Kind::Object: return i.index == t.object.index;
        case GazeTarget::Kind::Body: return i.body == t.body;
        case GazeTarget::Kind::Point: return glm::length(i.point - t.point) < 0.05f;
      }
      return false;
    });
    if (same != items.end()) same->weight = std::max(same->weight, w);
    else items.push_back({t.kind, t.object.index, t.body, t.point, w});
  }
  float total = 0.0f;
  for (const Item& i : items) total += i.weight;
  return total + params_.load_weight_distractor * static_cast<float>(plist_.distractors());
}

float GazeNet::latency() const {
  float l = params_.latency_s + params_.load_latency_s * std::max(0.0f, load() - 1.0f);
  return std::min(l, std::max(params_.latency_max_s, params_.latency_s));
}

float GazeNet::diffuseness() const {
  if (!served_.key || served_.key->level == Level::Idle) return 1.0f;
  if (served_.key->level == Level::Exogenous) return 1.0f;
  for (const Entry& e : intentions_) {
    if (e.id != served_.key->entry) continue;
    switch (e.mode) {
      case Behavior::Search: return params_.diffuse_search;
      case Behavior::Monitor:
      case Behavior::Limit: return params_.diffuse_monitor;
      case Behavior::Locomotion: return params_.diffuse_locomotion;
      case Behavior::Track: return params_.diffuse_track;
      case Behavior::Reach: return params_.diffuse_reach;
      // A request's mode is one of the task behaviours (post() makes the rest Look).
      case Behavior::Look:
      case Behavior::Rest:
      case Behavior::Spontaneous:
      case Behavior::Collision:
      case Behavior::Peripheral: return params_.diffuse_look;
    }
  }
  // A collision threat is being tracked: attention is focused.
  return params_.diffuse_track;
}

void GazeNet::perceive(Entry& e, const Tick& k) {
  auto pos = target_point(e.request.target, k.p.world);
  Percept& pc = e.seen;
  if (!pos) {
    pc.visible = false;
    return;
  }
  if (k.now - pc.checked >= params_.visibility_refresh_s - 1e-9) {
    bool field = in_field(yaw_pitch_of(*pos, k.body), state_, params_);
    // Walking, the destination is only glanced at for whether it is in sight.
    pc.visible = field && target_visible(e.request.target, k.p, k.body.eye, params_.min_visible_fraction,
                                         e.mode == Behavior::Locomotion);
    pc.checked = k.now;
  }
  // Position and velocity are what the agent saw, not what is.
  if (pc.visible) {
    sample(k.now, *pos, params_.track_velocity_smoothing, pc);
    pc.seen_position = *pos;
    pc.seen_at = k.now;
    pc.ever_seen = true;
  }
}

void GazeNet::step_search(Entry& e, const Tick& k, std::vector<Bid>& bids) {
  using Phase = Entry::Phase;
  auto dwell_done = [&](int sub, float dwell) {
    return served_.key && served_.key->level == Level::Deliberate && served_.key->entry == e.id &&
           served_.key->sub == sub && eyes_.on_target_since() >= 0.0 && k.now - eyes_.on_target_since() >= dwell;
  };
  if (e.phase == Phase::Start) {
    if (e.seen.visible) {
      e.phase = Phase::Approach;
    } else {
      // Serpentine sweep of the field, starting from the side the gaze is on.
      e.phase = Phase::Sweep;
      float span = params_.search_sweep_yaw_deg;
      int n = std::max(1, static_cast<int>(std::ceil(2.0f * span / params_.search_sweep_step_deg)) + 1);
      bool from_left = state_.gaze_yaw > 0.0f;
      std::array<float, 2> rows = {params_.search_sweep_upper_pitch_deg, params_.search_sweep_lower_pitch_deg};
      for (std::size_t r = 0; r < rows.size(); ++r) {
        for (int i = 0; i < n; ++i) {
          float f = n == 1 ? 0.5f : static_cast<float>(i) / static_cast<float>(n - 1);
          bool left_to_right = from_left == (r % 2 == 0);
          float yaw = left_to_right ? span - 2.0f * span * f : -span + 2.0f * span * f;
          e.sweep.push_back(k.body.eye +
                            direction_of(k.body.heading, yaw * kDeg, rows[r] * kDeg) * kSweepDistanceM);
        }
      }
      e.sweep_next = 0;
      e.step_asked = k.now;
    }
  }
  if (e.phase == Phase::Sweep) {
    if (e.seen.visible) {
      e.phase = Phase::Approach;
      e.step_point.reset();
    } else {
      if (e.sweep_next < e.sweep.size() && dwell_done(100 + static_cast<int>(e.sweep_next),
                                                      params_.search_fixation_s)) {
        ++e.sweep_next;
        e.step_asked = k.now;
      }
      if (e.sweep_next >= e.sweep.size()) {
        e.phase = Phase::Done;
        e.status = RequestStatus::NotFound;
        return;
      }
      Bid b;
      b.key = {Level::Deliberate, e.id, 100 + static_cast<int>(e.sweep_next)};
      b.behavior = Behavior::Search;
      b.target.point = e.sweep[e.sweep_next];
      b.priority = e.request.priority;
      b.posted = e.step_asked;
      bids.push_back(b);
      return;
    }
  }
  if (e.phase == Phase::Approach || e.phase == Phase::Done) {
    auto pos = aim_point(e, k.p.world);
    if (!pos) {
      if (e.status == RequestStatus::Found) e.phase = Phase::Done;
      return;
    }
    if (e.phase == Phase::Done && e.status == RequestStatus::NotFound) return;
    YawPitch want = yaw_pitch_of(*pos, k.body);
    // Seen but beyond what eyes and head reach: localised in the periphery,
    // found; the gaze goes as far as it can and the task may turn the body.
    if (e.status != RequestStatus::Found && e.seen.visible &&
        (std::abs(want.yaw) > kGazeYawReachDeg * kDeg || std::abs(want.pitch) > kGazePitchLimitDeg * kDeg)) {
      e.status = RequestStatus::Found;
      e.phase = Phase::Done;
      e.known = *pos;
      e.sub = kTargetSub;
      e.step_asked = k.now;
    }
    // The next intermediate point is chosen where the last one was fixated.
    bool need_step = !e.step_point || dwell_done(e.sub, params_.search_fixation_s);
    if (need_step && e.status != RequestStatus::Found) {
      float remaining = angle_between(state_.gaze_yaw, state_.gaze_pitch, want.yaw, want.pitch);
      ++e.sub;
      e.step_asked = k.now;
      if (remaining <= params_.search_step_deg) {
        e.step_point = *pos;
        e.sub = kTargetSub;
      } else {
        glm::vec3 from = direction_of(0.0f, state_.gaze_yaw, state_.gaze_pitch);
        glm::vec3 to = direction_of(0.0f, want.yaw, want.pitch);
        float f = params_.search_step_deg / remaining;
        float omega = remaining * kDeg;
        glm::vec3 d = (std::sin((1 - f) * omega) * from + std::sin(f * omega) * to) / std::sin(omega);
        float yaw = heading_of(d);
        float pitch = std::asin(std::clamp(d.y, -1.0f, 1.0f));
        e.step_point = k.body.eye + direction_of(k.body.heading, yaw, pitch) * glm::length(*pos - k.body.eye);
      }
    }
    if (e.sub == kTargetSub && dwell_done(kTargetSub, params_.search_fixation_s) &&
        e.status != RequestStatus::Found) {
      e.status = RequestStatus::Found;
      e.phase = Phase::Done;
      e.known = *pos;
    }
    if (e.status == RequestStatus::Found) e.known = e.seen.visible ? *pos : e.known;
    Bid b;
    b.key = {Level::Deliberate, e.id, e.sub};
    b.behavior = Behavior::Search;
    b.priority = e.request.priority;
    b.posted = e.step_asked;
    if (e.sub == kTargetSub) {
      b.target = e.request.target;
      b.is_target = true;
    } else {
      b.target.point = *e.step_point;
    }
    bids.push_back(b);
  }
}

void GazeNet::step_track(Entry& e, const Tick& k, std::vector<Bid>& bids) {
  Percept& pc = e.seen;
  Bid b;
  b.behavior = Behavior::Track;
  b.priority = e.request.priority;
  // Glances when outranked: uncertainty grows at track_rate_per_s.
  float u = params_.track_rate_per_s * static_cast<float>(k.now - e.last_fixated);
  b.priority += params_.overdue_priority_gain * std::max(0.0f, u / params_.monitor_threshold - 1.0f);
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
  // Hidden: predict where it comes out from its last perceived heading and
  // speed, and look there ahead of it.
  if (!e.exit_point) {
    e.exit_asked = k.now;
    glm::vec3 v = pc.velocity;
    float radius = 0.05f;
    if (e.request.target.kind == GazeTarget::Kind::Object) {
      world::Aabb bb = k.p.world.bounds(e.request.target.object);
      radius = 0.5f * std::min({bb.max.x - bb.min.x, bb.max.y - bb.min.y, bb.max.z - bb.min.z});
    }
    glm::vec3 exit = pc.seen_position;
    if (k.p.rays && glm::length(v) >= params_.motion_threshold_mps) {
      bool occluded_seen = false;
      double since = k.now - pc.seen_at;
      for (float tau = 0.0f; tau <= params_.track_predict_horizon_s; tau += params_.track_predict_step_s) {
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
    e.exit_point = exit;
    e.sub += 1;
  }
  e.status = RequestStatus::Hidden;
  b.key = {Level::Deliberate, e.id, e.sub};
  b.target.point = *e.exit_point;
  b.target.name = e.request.target.name;
  b.posted = e.exit_asked;
  bids.push_back(b);
}

void GazeNet::step_entry(Entry& e, const Tick& k, std::vector<Bid>& bids) {
  auto dwell_on = [&](int sub) {
    if (!served_.key || served_.key->level != Level::Deliberate || served_.key->entry != e.id ||
        served_.key->sub != sub || eyes_.on_target_since() < 0.0)
      return -1.0;
    return k.now - eyes_.on_target_since();
  };
  float overdue_gain = params_.overdue_priority_gain;
  float thr = params_.monitor_threshold;
  switch (e.mode) {
    case Behavior::Search: step_search(e, k, bids); return;
    case Behavior::Track: step_track(e, k, bids); return;
    case Behavior::Monitor:
    case Behavior::Limit: {
      float rate = params_.monitor_rate_per_s *
                   (1.0f + params_.monitor_speed_gain * glm::length(e.seen.velocity));
      bool limit = e.mode == Behavior::Limit;
      if (e.request.target.kind == GazeTarget::Kind::Object) {
        if (const world::Object* o = k.p.world.get(e.request.target.object); o && o->desc.state) {
          const std::string& v = o->desc.state->value;
          if (e.mode == Behavior::Monitor && is_signal(*o->desc.state)) limit = true;
          if (limit && one_of(v, kCaution)) rate *= params_.limit_caution_gain;
          else if (limit && one_of(v, kCritical)) rate *= params_.limit_critical_gain;
        }
      }
      float u = rate * static_cast<float>(k.now - e.last_fixated);
      if (!e.due && u >= thr) {
        e.due = true;
        e.due_since = k.now;
        ++e.sub;
      }
      if (e.due && dwell_on(e.sub) >= params_.monitor_dwell_s) {
        e.due = false;
        e.last_fixated = k.now;
      }
      if (!e.due) return;
      Bid b;
      b.key = {Level::Deliberate, e.id, e.sub};
      b.behavior = limit ? Behavior::Limit : Behavior::Monitor;
      b.target = e.request.target;
      b.priority = e.request.priority + overdue_gain * std::max(0.0f, u / thr - 1.0f);
      b.posted = e.due_since;
      b.is_target = true;
      bids.push_back(b);
      return;
    }
    case Behavior::Locomotion: {
      float ug = params_.ground_rate_per_s * static_cast<float>(k.now - e.ground_last);
      if (!e.ground_due && ug >= thr) {
        e.ground_due = true;
        e.ground_since = k.now;
        ++e.sub;
      }
      if (e.ground_due) {
        // The ground ground_ahead_m ahead, moving with the walker so the eyes
        // hold a constant angle; where something stands there, its surface.
        glm::vec3 fwd = direction_of(k.body.heading, 0.0f, 0.0f);
        glm::vec3 p = glm::vec3(k.body.eye.x, 0.0f, k.body.eye.z) + fwd * params_.ground_ahead_m;
        if (k.p.rays) {
          world::RayHit h = k.p.rays->intersect(k.body.eye, p - k.body.eye,
                                                glm::length(p - k.body.eye) + 0.5f, k.p.self_body);
          if (h.kind != world::RayHit::Kind::None) p = h.point;
        }
        e.ground_point = p;
      }
      if (e.ground_due && dwell_on(e.sub) >= params_.ground_dwell_s) {
        e.ground_due = false;
        e.ground_last = k.now;
      }
      float ud = params_.destination_rate_per_s * static_cast<float>(k.now - e.last_fixated);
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
      return;
    }
    case Behavior::Look:
    case Behavior::Reach:
    case Behavior::Rest:
    case Behavior::Spontaneous:
    case Behavior::Collision:
    case Behavior::Peripheral: {
      Bid b;
      b.key = {Level::Deliberate, e.id, 0};
      b.behavior = e.mode;
      b.target = e.request.target;
      if (e.mode == Behavior::Reach) b.site = "grasp";
      b.priority = e.request.priority;
      b.posted = e.posted;
      b.is_target = true;
      bids.push_back(b);
      return;
    }
  }
}

void GazeNet::idle_bid(const Tick& k, std::vector<Bid>& bids) {
  auto rest = [&] {
    if (k.now - idle_since_ < params_.rest_after_s ||
        angle_between(state_.gaze_yaw, state_.gaze_pitch, 0.0f, 0.0f) <= kOnTargetDeg)
      return;
    Bid b;
    b.key = {Level::Idle, 0, 0};
    b.behavior = Behavior::Rest;
    b.target.point = k.body.eye + direction_of(k.body.heading, 0.0f, 0.0f) * 10.0f;
    b.priority = -1e9;
    b.posted = k.now;
    bids.push_back(b);
  };
  if (!k.p.rays) {
    rest();
    return;
  }
  // A fresh view when the old one no longer shows what the agent faces.
  // Something moved in the field: the view is refreshed once it is
  // idle_refresh_s old. A still scene seen from a still place is never re-rendered.
  bool stale = views_rendered_ == 0 || (view_dirty_ && k.now - view_time_ >= params_.idle_refresh_s) ||
               glm::length(k.body.eye - view_eye_) > params_.idle_moved_m ||
               std::abs(wrap_angle(k.body.heading - view_heading_)) > params_.idle_turned_deg * kDeg ||
               k.p.world.layout_version() != view_layout_;
  if (stale) {
    world::Camera cam;
    cam.position = k.body.eye;
    cam.target = k.body.eye + direction_of(k.body.heading, 0.0f, -10.0f * kDeg);
    cam.vfov = params_.idle_view_vfov_deg * kDeg;
    // The view (≈ 7.6 MB at 1000 × 400) is scratch shared by every agent on
    // the thread: each render overwrites all of it, and only the points are kept.
    thread_local world::ViewBuffers view;
    thread_local std::vector<float> scores;
    k.p.rays->render(cam, params_.idle_view_width, params_.idle_view_height, view, k.p.self_body);
    auto pts = conspicuous_points(view, k.body.eye, params_.idle_points, params_.idle_separation_px,
                                  kMinConspicuity, scores);
    idle_points_.clear();
    for (const ConspicuousPoint& c : pts) idle_points_.push_back({c.point, c.score});
    view_time_ = k.now;
    view_eye_ = k.body.eye;
    view_heading_ = k.body.heading;
    view_layout_ = k.p.world.layout_version();
    ++views_rendered_;
    view_dirty_ = false;
  }
  bool serving = served_.key && served_.key->level == Level::Idle && served_.key->entry == 1 && idle_point_;
  bool done = serving && eyes_.on_target_since() >= 0.0 && k.now - eyes_.on_target_since() >= idle_dwell_;
  if (!serving || done) {
    // The most conspicuous points not looked at lately; pick among the best
    // three, weighted by conspicuity.
    // When every point is inhibited, the oldest inhibition lapses first.
    std::vector<const IdlePoint*> options;
    for (;;) {
      for (const IdlePoint& p : idle_points_) {
        bool inhibited = std::any_of(ior_.begin(), ior_.end(), [&](const glm::vec3& q) {
          return angle_between(p.point - k.body.eye, q - k.body.eye) < params_.ior_radius_deg;
        });
        YawPitch yp = yaw_pitch_of(p.point, k.body);
        if (!inhibited && std::abs(yp.yaw) < kGazeYawReachDeg * kDeg) options.push_back(&p);
        if (options.size() == 3) break;
      }
      if (!options.empty() || ior_.size() <= 1) break;
      ior_.erase(ior_.begin());
    }
    if (options.empty()) {
      idle_point_.reset();
      rest();
      return;
    }
    float total = 0.0f;
    for (const IdlePoint* p : options) total += p->score;
    float pick = k.rng.uniform(0.0f, total);
    const IdlePoint* chosen = options.back();
    for (const IdlePoint* p : options) {
      if (pick < p->score) {
        chosen = p;
        break;
      }
      pick -= p->score;
    }
    idle_point_ = chosen->point;
    ior_.push_back(chosen->point);
    while (static_cast<int>(ior_.size()) > std::max(1, params_.ior_memory)) ior_.erase(ior_.begin());
    float lo = params_.idle_fixation_min_s, hi = std::max(lo, params_.idle_fixation_max_s);
    idle_dwell_ = k.rng.uniform(lo, hi);
    ++idle_sub_;
  }
  Bid b;
  b.key = {Level::Idle, 1, idle_sub_};
  b.behavior = Behavior::Spontaneous;
  b.target.point = *idle_point_;
  b.priority = -1e9;
  b.posted = k.now;
  bids.push_back(b);
}

void GazeNet::update(double now, float dt, const BodyFrame& body, const world::World& world) {
  run(now, dt, body, Perception{world});
}

void GazeNet::update(double now, float dt, const BodyFrame& body, const Perception& perception) {
  run(now, dt, body, perception);
}

void GazeNet::run(double now, float dt, const BodyFrame& body, const Perception& perception) {
  const world::World& world = perception.world;
  glm::vec3 own_velocity(0.0f);
  if (have_last_eye_ && now > last_now_)
    own_velocity = (body.eye - last_eye_) / static_cast<float>(now - last_now_);
  Tick k{now,    body,    perception, perception.rng ? *perception.rng : own_rng_, own_velocity,
         params_, state_, served_,   eyes_.on_target_since()};

  auto aim_at = [&](const glm::vec3& p) { return EyeHeadDynamics::aim_at(p, body); };
  auto point_of = [&](const GazeTarget& t, const std::string& site) {
    if (auto s = site_point(world, t, site)) return s;
    return target_point(t, world);
  };
  auto desired = [&](const GazeTarget& t, const std::string& site) -> std::optional<Aim> {
    auto p = point_of(t, site);
    if (!p) return std::nullopt;
    return aim_at(*p);
  };

  // 1. Perception: the requests' targets, then the periphery.
  for (Entry& e : intentions_) perceive(e, k);
  if (plist_.sense(k, diffuseness(), last_now_, last_tick_)) view_dirty_ = true;

  // 2. Bids from every level.
  std::vector<Bid>& bids = bids_;
  bids.clear();
  for (Entry& e : intentions_) step_entry(e, k, bids);
  plist_.bid(k, bids);
  if (bids.empty()) {
    if (served_.key && served_.key->level != Level::Idle) idle_since_ = now;
    idle_bid(k, bids);
  } else {
    idle_point_.reset();
  }

  // 3. Arbitration: the highest bid wins; ties go to the most recent.
  const Bid* win = nullptr;
  for (const Bid& b : bids)
    if (!win || b.priority > win->priority || (b.priority == win->priority && b.posted >= win->posted))
      win = &b;
  state_.load = load();
  if (win && (!served_.key || !(*served_.key == win->key))) {
    auto a = desired(win->target, win->site);
    if (a) {
      served_.key = win->key;
      served_.target = win->target;
      served_.is_target = win->is_target;
      served_.level = win->key.level;
      served_.behavior = win->behavior;
      served_.target = win->target;
      float delay = win->key.level == Level::Exogenous ? params_.exogenous_latency_s : latency();
      // Latency runs from when the bid was asked for, not from now.
      delay = std::max(0.0f, delay - static_cast<float>(now - win->posted));
      eyes_.begin(now, win->posted, a->yaw, a->pitch, delay, params_);
      if (win->site.empty()) served_.site.clear();
      else served_.site = win->site;
    }
  } else if (win && served_.key) {
    // Same bid: a point that moves with the body (the ground ahead) is re-aimed.
    served_.target = win->target;
  } else if (!win && served_.key) {
    served_.key.reset();
    eyes_.lose_target();
  }

  // 4. Following the current target: pursuit absorbs small errors, larger ones
  // need a catch-up saccade.
  if (served_.key && !eyes_.shifting())
    if (auto a = desired(served_.target, served_.site)) eyes_.pursue(now, dt, *a, state_, params_);

  // 5. A pending shift whose latency is over starts now.
  if (eyes_.due(now)) {
    // The target may have moved during the latency: aim at where it is now.
    std::optional<glm::vec3> where = point_of(served_.target, served_.site);
    std::optional<Aim> aim;
    if (where) aim = aim_at(*where);
    GazeShift g = eyes_.launch(now, aim, where ? glm::length(*where - body.eye) : 10.0f, body, state_, params_);
    g.level = served_.level;
    g.behavior = served_.behavior;
    g.target = served_.target.name;
    shifts_.push_back(g);
    state_.target = served_.target.name;
  }

  eyes_.advance(now, served_.key.has_value(), state_, params_);

  EyeHeadDynamics::settle(state_, body);
  if (!served_.key && !eyes_.shifting()) state_.target.clear();

  // 6. Uncertainty resets while an item is fixated.
  for (Entry& e : intentions_)
    if (on_entry_target(e)) e.last_fixated = now;

  last_tick_ = perception.tick;
  last_now_ = now;
  last_eye_ = body.eye;
  have_last_eye_ = true;
}

}  // namespace vh::attention
