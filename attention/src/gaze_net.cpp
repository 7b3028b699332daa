#include "vh/attention/gaze_net.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "perception.h"

namespace vh::attention {
namespace {

// A log-normal draw of mean 1 and log spread sigma (Box–Muller from two
// uniform draws).
double interval_draw(Random& rng, float sigma) {
  double u1 = std::max(1e-9, static_cast<double>(rng.uniform(0.0f, 1.0f)));
  double u2 = rng.uniform(0.0f, 1.0f);
  double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  return std::exp(sigma * z - 0.5 * sigma * sigma);
}

// Where to look for a target: its site (when asked for and present), else its point.
std::optional<glm::vec3> point_of(const world::World& w, const GazeTarget& t, const std::string& site) {
  if (auto s = site_point(w, t, site)) return s;
  return target_point(t, w);
}

// The gaze direction for a target, within what eyes and head reach.
std::optional<Aim> desired(const world::World& w, const BodyFrame& body, const GazeTarget& t,
                           const std::string& site) {
  auto p = point_of(w, t, site);
  if (!p) return std::nullopt;
  return EyeHeadDynamics::aim_at(*p, body);
}

}  // namespace

GazeNet::GazeNet(GazeParams params) : params_(params), own_rng_(params.seed) {}

void GazeNet::set_params(const GazeParams& params) {
  if (params.seed != params_.seed) own_rng_.seed(params.seed);
  params_ = params;
}

int GazeNet::post(const AttentionRequest& request, double now) { return intentions_.post(request, now); }

void GazeNet::withdraw(int request_id) { intentions_.withdraw(request_id); }

bool GazeNet::fixating(int request_id) const {
  return served_.key && served_.key->level == Level::Deliberate && served_.key->entry == request_id &&
         served_.is_target && eyes_.on_target_since() >= 0.0;
}

double GazeNet::fixated_for(int request_id, double now) const {
  return fixating(request_id) ? now - eyes_.on_target_since() : 0.0;
}

RequestStatus GazeNet::status(int request_id) const {
  return intentions_.status(request_id, fixating(request_id));
}

std::optional<glm::vec3> GazeNet::known_position(int request_id) const {
  return intentions_.known_position(request_id);
}

std::vector<GazeShift> GazeNet::take_shifts() {
  std::vector<GazeShift> out;
  out.swap(shifts_);
  return out;
}

std::vector<CaptureEvent> GazeNet::take_captures() { return plist_.take_events(); }

std::vector<Blink> GazeNet::take_blinks() {
  std::vector<Blink> out;
  out.swap(blinks_);
  return out;
}

void GazeNet::blink(double now, float dt, Random& rng, std::size_t first_shift) {
  const GazeParams& p = params_;
  // Spontaneous blinks are a renewal process: progress runs at the current
  // rate (a demanding visual task, search, track or reach, suppresses them)
  // and a blink comes when it reaches a draw of mean 1 and log spread
  // blink_interval_sigma, so intervals are neither clockwork nor as
  // scattered as a Poisson process's.
  bool busy = served_.key && served_.key->level == Level::Deliberate &&
              (served_.behavior == Behavior::Search || served_.behavior == Behavior::Track ||
               served_.behavior == Behavior::Reach);
  float per_min = busy ? p.blink_rate_busy_per_min : p.blink_rate_per_min;
  if (blink_due_ <= 0.0) blink_due_ = interval_draw(rng, p.blink_interval_sigma);
  blink_progress_ += dt * per_min / 60.0;
  if (blink_ && now >= blink_->t + blink_->close_s + blink_->closed_s + blink_->open_s) {
    blink_ended_ = blink_->t + blink_->close_s + blink_->closed_s + blink_->open_s;
    blink_.reset();
  }
  if (!blink_ && now - blink_ended_ >= p.blink_refractory_s) {
    // A large gaze shift brings a blink more often the larger it is.
    bool evoked = false;
    for (std::size_t i = first_shift; i < shifts_.size() && !evoked; ++i) {
      float span = std::max(1.0f, p.blink_shift_full_deg - p.blink_shift_min_deg);
      float f = std::clamp((shifts_[i].amplitude_deg - p.blink_shift_min_deg) / span, 0.0f, 1.0f);
      if (shifts_[i].amplitude_deg >= p.blink_shift_min_deg && rng.uniform(0.0f, 1.0f) < f * p.blink_shift_probability)
        evoked = true;
    }
    bool spontaneous = !evoked && blink_progress_ >= blink_due_;
    if (evoked || spontaneous) {
      Blink b;
      b.t = now;
      b.close_s = rng.uniform(p.blink_close_min_s, std::max(p.blink_close_min_s, p.blink_close_max_s));
      b.closed_s = p.blink_closed_s;
      b.open_s = b.close_s * p.blink_open_ratio;
      b.gaze_evoked = evoked;
      blink_progress_ = 0.0;
      blink_due_ = interval_draw(rng, p.blink_interval_sigma);
      blink_ = b;
      blinks_.push_back(b);
    }
  }
  // The lid: closing and opening follow a smooth (cosine) course.
  state_.eyelid = 0.0f;
  if (blink_) {
    double t = now - blink_->t;
    auto ease = [](double x) { return static_cast<float>(0.5 - 0.5 * std::cos(kPi * std::clamp(x, 0.0, 1.0))); };
    if (t < blink_->close_s) state_.eyelid = ease(t / blink_->close_s);
    else if (t < blink_->close_s + blink_->closed_s) state_.eyelid = 1.0f;
    else state_.eyelid = 1.0f - ease((t - blink_->close_s - blink_->closed_s) / blink_->open_s);
  }
}

float GazeNet::load() const {
  return intentions_.item_load(params_) +
         params_.load_weight_distractor * static_cast<float>(plist_.distractors());
}

float GazeNet::latency() const {
  float l = params_.latency_s + params_.load_latency_s * std::max(0.0f, load() - 1.0f);
  return std::min(l, std::max(params_.latency_max_s, params_.latency_s));
}

float GazeNet::diffuseness() const {
  if (!served_.key || served_.key->level == Level::Idle) return 1.0f;
  if (served_.key->level == Level::Exogenous) return 1.0f;
  return intentions_.diffuseness(served_.key->entry, params_);
}

void GazeNet::update(double now, float dt, const BodyFrame& body, const world::World& world) {
  run(now, dt, body, Perception{world});
}

void GazeNet::update(double now, float dt, const BodyFrame& body, const Perception& perception) {
  run(now, dt, body, perception);
}

void GazeNet::follow_body(float heading) {
  if (heading_) eyes_.body_turned(wrap_angle(heading - *heading_), state_);
  heading_ = heading;
  EyeHeadDynamics::settle(state_, BodyFrame{last_eye_, heading});
}

void GazeNet::run(double now, float dt, const BodyFrame& body, const Perception& perception) {
  const world::World& world = perception.world;
  // The fixation is held in the world: a turn of the body since the last
  // update is taken up by eyes and head before anything is aimed.
  if (heading_) eyes_.body_turned(wrap_angle(body.heading - *heading_), state_);
  heading_ = body.heading;
  glm::vec3 own_velocity(0.0f);
  if (have_last_eye_ && now > last_now_)
    own_velocity = (body.eye - last_eye_) / static_cast<float>(now - last_now_);
  Tick k{now,    body,    perception, perception.rng ? *perception.rng : own_rng_, own_velocity,
         params_, state_, served_,   eyes_.on_target_since()};

  // 1. Perception: the requests' targets, then the periphery.
  intentions_.perceive(k);
  if (plist_.sense(k, diffuseness(), load(), last_now_, last_tick_)) idle_.view_changed();

  // 2. Bids from every level; idle looking only when no other level bids.
  std::vector<Bid>& bids = bids_;
  bids.clear();
  intentions_.bid(k, bids);
  plist_.bid(k, bids);
  if (bids.empty()) idle_.bid(k, bids);
  else idle_.interrupt();

  // 3. Arbitration.
  state_.load = load();
  serve(winning_bid(bids), now, body, world);

  // 4. Following the current target: its motion is sampled for pursuit, which
  // absorbs small errors (and goes on while a catch-up saccade is being
  // programmed); larger ones need a catch-up saccade.
  if (served_.key)
    if (auto a = desired(world, body, served_.target, served_.site)) {
      eyes_.observe(now, *a, body.heading, state_);
      if (eyes_.pursuing()) eyes_.pursue(now, dt, *a, state_, params_);
    }

  // 5. A pending shift whose latency is over starts now.
  std::size_t first_shift = shifts_.size();
  if (eyes_.due(now)) {
    // The target may have moved during the latency: aim at where it is now.
    std::optional<glm::vec3> where = point_of(world, served_.target, served_.site);
    std::optional<Aim> aim;
    if (where) aim = EyeHeadDynamics::aim_at(*where, body);
    GazeShift g = eyes_.launch(now, aim, where ? glm::length(*where - body.eye) : 10.0f, body, state_, params_);
    g.level = served_.level;
    g.behavior = served_.behavior;
    g.target = served_.target.name;
    g.averted_from = served_.averted_from;
    shifts_.push_back(g);
    state_.target = served_.target.name;
    state_.target_body = served_.target.kind == GazeTarget::Kind::Body ? served_.target.body : -1;
  }

  eyes_.advance(now, served_.key.has_value(), state_, params_);

  EyeHeadDynamics::settle(state_, body);
  // With nothing served the gaze is on nothing in particular, except in the
  // onset of idling, when the eyes are still on the last target.
  if (!served_.key && !eyes_.shifting() && !idle_.holding(now, params_.idle_onset_s)) {
    state_.target.clear();
    state_.target_body = -1;
  }

  blink(now, dt, k.rng, first_shift);

  // 6. Uncertainty resets while an item is fixated.
  if (served_.key && fixating(served_.key->entry)) intentions_.fixated(served_.key->entry, now);

  last_tick_ = perception.tick;
  last_now_ = now;
  last_eye_ = body.eye;
  have_last_eye_ = true;
}

void GazeNet::serve(const Bid* win, double now, const BodyFrame& body, const world::World& world) {
  if (win && (!served_.key || !(*served_.key == win->key))) {
    // A new winner: a gaze shift after the latency (shorter for a capture).
    auto a = desired(world, body, win->target, win->site);
    if (!a) return;
    served_.key = win->key;
    served_.target = win->target;
    served_.is_target = win->is_target;
    served_.level = win->key.level;
    served_.behavior = win->behavior;
    served_.averted_from = win->averted_from;
    float delay = win->key.level == Level::Exogenous ? params_.exogenous_latency_s : latency();
    // Latency runs from when the bid was asked for, not from now.
    delay = std::max(0.0f, delay - static_cast<float>(now - win->posted));
    eyes_.begin(now, win->posted, a->yaw, a->pitch, delay, params_);
    if (win->site.empty()) served_.site.clear();
    else served_.site = win->site;
  } else if (win && served_.key) {
    // Same bid: a point that moves with the body (the ground ahead) is re-aimed.
    served_.target = win->target;
  } else if (!win && served_.key) {
    served_.key.reset();
    eyes_.lose_target();
  }
}

}  // namespace vh::attention
