#include "vh/attention/idle_looking.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "gaze_geometry.h"
#include "perception.h"
#include "vh/attention/spontaneous_looking.h"

namespace vh::attention {
namespace {

// Minimum summed RGB distance (sRGB units) for a pixel to be conspicuous: below
// it a view is blank (Lambert-shaded flat walls differ by 0 between neighbours).
constexpr float kMinConspicuity = 24.0f;

// An idle fixation's length: log-normal about the median (Box–Muller from two
// uniform draws), kept within [min, max].
double fixation_time(const GazeParams& p, Random& rng) {
  float u1 = std::max(1e-6f, rng.uniform(0.0f, 1.0f)), u2 = rng.uniform(0.0f, 1.0f);
  float z = std::sqrt(-2.0f * std::log(u1)) * std::cos(2.0f * kPi * u2);
  float t = p.idle_fixation_median_s * std::exp(p.idle_fixation_sigma * z);
  return std::clamp(t, p.idle_fixation_min_s, std::max(p.idle_fixation_min_s, p.idle_fixation_max_s));
}

}  // namespace

void IdleLooking::bid(const Tick& k, std::vector<Bid>& bids) {
  if (k.served.key && k.served.key->level != Level::Idle) idle_since_ = k.now;
  if (!k.p.rays) {
    rest(k, bids);
    return;
  }
  bool serving = k.served.key && k.served.key->level == Level::Idle && k.served.key->entry == 1 && point_;
  // As idling begins the eyes stay on what they were last sent to for about a
  // fixation before the first spontaneous saccade; a lull shorter than that
  // (between two glances of a walk, say) costs no view.
  if (!serving && k.now - idle_since_ < k.params.idle_onset_s) return;
  bool done = serving && k.on_target_since >= 0.0 && k.now - k.on_target_since >= dwell_;
  if (serving && !done) {
    bids.push_back(spontaneous(k));
    return;
  }
  // The view is needed only now, when the next point is chosen.
  if (view_stale(k)) render(k);
  // Between larger shifts, small saccades look about the point just reached.
  bool small = done && k.rng.uniform(0.0f, 1.0f) < k.params.idle_small_saccade_probability;
  if (small) refixate(k);
  else if ((!serving || done) && !pick(k)) {
    point_.reset();
    rest(k, bids);
    return;
  }
  bids.push_back(spontaneous(k));
}

Bid IdleLooking::spontaneous(const Tick& k) const {
  Bid b;
  b.key = {Level::Idle, 1, sub_};
  b.behavior = Behavior::Spontaneous;
  b.target.point = *point_;
  b.priority = -1e9;
  b.posted = k.now;
  return b;
}

// Straight ahead, once idle for rest_after_s and not already there.
void IdleLooking::rest(const Tick& k, std::vector<Bid>& bids) const {
  if (k.now - idle_since_ < k.params.rest_after_s ||
      angle_between(k.state.gaze_yaw, k.state.gaze_pitch, 0.0f, 0.0f) <= kOnTargetDeg)
    return;
  Bid b;
  b.key = {Level::Idle, 0, 0};
  b.behavior = Behavior::Rest;
  b.target.point = k.body.eye + direction_of(k.body.heading, 0.0f, 0.0f) * 10.0f;
  b.priority = -1e9;
  b.posted = k.now;
  bids.push_back(b);
}

// A fresh view when the old one no longer shows what the agent faces.
// Something moved in the field: the view is refreshed once it is
// idle_refresh_s old. A still scene seen from a still place is never re-rendered.
bool IdleLooking::view_stale(const Tick& k) const {
  const GazeParams& params = k.params;
  return views_rendered_ == 0 || (view_dirty_ && k.now - view_time_ >= params.idle_refresh_s) ||
         glm::length(k.body.eye - view_eye_) > params.idle_moved_m ||
         std::abs(wrap_angle(k.body.heading - view_heading_)) > params.idle_turned_deg * kDeg ||
         k.p.world.layout_version() != view_layout_;
}

void IdleLooking::render(const Tick& k) {
  const GazeParams& params = k.params;
  world::Camera cam;
  cam.position = k.body.eye;
  cam.target = k.body.eye + direction_of(k.body.heading, 0.0f, -10.0f * kDeg);
  cam.vfov = params.idle_view_vfov_deg * kDeg;
  // The view (≈ 7.6 MB at 1000 × 400) is scratch shared by every agent on
  // the thread: each render overwrites all of it, and only the points are kept.
  thread_local world::ViewBuffers view;
  thread_local std::vector<float> scores;
  k.p.rays->render(cam, params.idle_view_width, params.idle_view_height, view, k.p.self_body);
  auto pts = conspicuous_points(view, k.body.eye, params.idle_points, params.idle_separation_px,
                                kMinConspicuity, scores);
  points_.clear();
  for (const ConspicuousPoint& c : pts) points_.push_back({c.point, c.score});
  view_time_ = k.now;
  view_eye_ = k.body.eye;
  view_heading_ = k.body.heading;
  view_layout_ = k.p.world.layout_version();
  ++views_rendered_;
  view_dirty_ = false;
}

// A small saccade about the point looked at: to a conspicuous point within
// idle_small_saccade_deg of it when there is one, else to a spot a random
// 30–100 % of that angle away in a random direction, at the same distance.
void IdleLooking::refixate(const Tick& k) {
  const GazeParams& params = k.params;
  glm::vec3 from = *point_;
  std::vector<const Point*> near;
  for (const Point& p : points_) {
    float a = angle_between(p.point - k.body.eye, from - k.body.eye);
    if (a > 1.0f && a <= params.idle_small_saccade_deg) near.push_back(&p);
  }
  if (!near.empty()) {
    std::size_t i = std::min(near.size() - 1, static_cast<std::size_t>(k.rng.uniform(0.0f, 1.0f) * near.size()));
    point_ = near[i]->point;
  } else {
    YawPitch yp = yaw_pitch_of(from, k.body);
    float r = params.idle_small_saccade_deg * kDeg * k.rng.uniform(0.3f, 1.0f);
    float theta = k.rng.uniform(0.0f, 2.0f * kPi);
    float dist = glm::length(from - k.body.eye);
    point_ = k.body.eye + direction_of(k.body.heading, yp.yaw + r * std::cos(theta), yp.pitch + r * std::sin(theta)) * dist;
  }
  dwell_ = fixation_time(params, k.rng);
  ++sub_;
}

// A conspicuous point not looked at lately, drawn from all of them with
// probability proportional to conspicuity (drawing from a few best ones made
// the gaze cycle through the same places), and how long to hold it. When
// every point is inhibited, the oldest inhibition lapses first. False: no
// point to pick.
bool IdleLooking::pick(const Tick& k) {
  const GazeParams& params = k.params;
  std::vector<const Point*> options;
  for (;;) {
    for (const Point& p : points_) {
      bool inhibited = std::any_of(ior_.begin(), ior_.end(), [&](const glm::vec3& q) {
        return angle_between(p.point - k.body.eye, q - k.body.eye) < params.ior_radius_deg;
      });
      YawPitch yp = yaw_pitch_of(p.point, k.body);
      if (!inhibited && std::abs(yp.yaw) < kGazeYawReachDeg * kDeg) options.push_back(&p);
    }
    if (!options.empty() || ior_.size() <= 1) break;
    ior_.erase(ior_.begin());
  }
  if (options.empty()) return false;
  float total = 0.0f;
  for (const Point* p : options) total += p->score;
  float pick = k.rng.uniform(0.0f, total);
  const Point* chosen = options.back();
  for (const Point* p : options) {
    if (pick < p->score) {
      chosen = p;
      break;
    }
    pick -= p->score;
  }
  point_ = chosen->point;
  ior_.push_back(chosen->point);
  while (static_cast<int>(ior_.size()) > std::max(1, params.ior_memory)) ior_.erase(ior_.begin());
  dwell_ = fixation_time(params, k.rng);
  ++sub_;
  return true;
}

}  // namespace vh::attention
