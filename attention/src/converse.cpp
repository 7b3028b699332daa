// Gaze in conversation (Argyle and Cook 1976; Kendon 1967; human-data.md).
// Speaker and listener alternate between looking at the other and looking
// away, each phase drawn from GazeParams' ranges; the means give the share of
// time at the other: a listener ≈ 70–75 % in long glances, a speaker ≈ 40 %.
// A speaker starts a long utterance by looking away, looks up at the listener
// at its pauses, and is back on the listener for its last
// speech_end_look_s. A listener starts at the speaker (addressed, it looks).
// A third person coming near the two draws a glance from each.
#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

#include "behaviours.h"
#include "gaze_geometry.h"

namespace vh::attention {
namespace {

// A point as far away as `at`, aside by `yaw` and below by `pitch` (radians)
// of the line from the eye to it: where a look away goes.
glm::vec3 aside(const Tick& k, const glm::vec3& at, float yaw, float pitch) {
  YawPitch yp = yaw_pitch_of(at, k.body);
  float dist = std::max(0.5f, glm::length(at - k.body.eye));
  return k.body.eye + direction_of(k.body.heading, yp.yaw + yaw, yp.pitch - pitch) * dist;
}

// A third person this near (m, horizontally) to either of the two joins the
// conversation; a newcomer is glanced at for kNewcomerGlanceS.
constexpr float kJoinM = 2.0f;
constexpr double kNewcomerGlanceS = 0.8;

// The bodies other than the two within kJoinM of the eye or of the other.
std::vector<int> company(const Tick& k, const glm::vec3& other, int other_body) {
  std::vector<int> out;
  const auto& bodies = k.p.world.bodies();
  auto near = [](const glm::vec3& a, const glm::vec3& b) {
    float dx = a.x - b.x, dz = a.z - b.z;
    return dx * dx + dz * dz < kJoinM * kJoinM;
  };
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    int b = static_cast<int>(i);
    if (b == k.p.self_body || b == other_body || bodies[i].capsules.empty()) continue;
    if (near(bodies[i].centre, k.body.eye) || near(bodies[i].centre, other)) out.push_back(b);
  }
  return out;
}

}  // namespace

void bid_converse(Intention& e, const Tick& k, std::vector<Bid>& bids) {
  auto other = target_point(e.request.target, k.p.world);
  if (!other) return;
  const GazeParams& p = k.params;
  const Speech& speech = e.request.speech;
  const bool speaker = e.mode == Behavior::Speak;
  constexpr double kForever = std::numeric_limits<double>::infinity();
  auto draw = [&](float lo, float hi) { return static_cast<double>(k.rng.uniform(lo, std::max(lo, hi))); };
  // A new phase is a new bid (a new gaze shift), asked for now.
  auto look = [&](double until) {
    e.away = false;
    e.phase_until = until;
    e.step_asked = k.now;
    ++e.sub;
  };
  auto avert = [&](double until) {
    e.away = true;
    e.phase_until = until;
    e.step_asked = k.now;
    ++e.sub;
    float side = k.rng.uniform(0.0f, 1.0f) < 0.5f ? -1.0f : 1.0f;
    float yaw = p.aversion_yaw_deg * kDeg * k.rng.uniform(0.6f, 1.4f);
    float pitch = p.aversion_pitch_deg * kDeg * k.rng.uniform(0.6f, 1.4f);
    e.away_point = aside(k, *other, side * yaw, pitch);
  };
  auto look_s = [&] {
    return speaker ? draw(p.speaker_look_min_s, p.speaker_look_max_s) : draw(p.listener_look_min_s, p.listener_look_max_s);
  };
  auto away_s = [&] {
    return speaker ? draw(p.speaker_away_min_s, p.speaker_away_max_s) : draw(p.listener_away_min_s, p.listener_away_max_s);
  };

  const bool first_bid = !e.started;
  if (!e.started) {
    e.started = true;
    e.pause_next = 0;
    if (speaker && speech.end - speech.start >= p.long_utterance_s) avert(k.now + away_s());
    else look(k.now + look_s());
    e.step_asked = e.posted;
  }
  if (speaker) {
    // At a pause the speaker looks up to see how it is taken.
    while (e.pause_next < speech.pauses.size() && speech.pauses[e.pause_next] <= k.now) {
      ++e.pause_next;
      if (e.away) look(k.now + p.pause_look_s);
    }
    // Handing the turn over: on the listener to the end.
    if (k.now >= speech.end - p.speech_end_look_s) {
      if (e.away) look(kForever);
      else e.phase_until = kForever;
    }
  }
  if (k.now >= e.phase_until) {
    if (e.away) look(k.now + look_s());
    else avert(k.now + away_s());
  }

  // Someone joining the two draws a glance (from both), then the talk goes on.
  int other_body = e.request.target.kind == GazeTarget::Kind::Body ? e.request.target.body : -1;
  std::vector<int> near = company(k, *other, other_body);
  for (int b : near)
    if (!first_bid && std::find(e.company.begin(), e.company.end(), b) == e.company.end()) {
      e.newcomer = b;
      e.newcomer_until = k.now + kNewcomerGlanceS;
      e.step_asked = k.now;
      ++e.sub;
    }
  e.company = std::move(near);
  if (e.newcomer >= 0 && k.now >= e.newcomer_until) {
    e.newcomer = -1;
    e.step_asked = k.now;
    ++e.sub;
  }

  Bid b;
  b.key = {Level::Deliberate, e.id, e.sub};
  b.priority = e.request.priority;
  b.posted = e.step_asked;
  if (e.newcomer >= 0 && static_cast<std::size_t>(e.newcomer) < k.p.world.bodies().size()) {
    b.behavior = Behavior::Look;
    b.target.kind = GazeTarget::Kind::Body;
    b.target.body = e.newcomer;
    b.target.name = k.p.world.bodies()[static_cast<std::size_t>(e.newcomer)].agent;
  } else if (e.away) {
    b.behavior = Behavior::Avert;
    b.target.point = e.away_point;
    b.averted_from = e.request.target.name;
  } else {
    b.behavior = e.mode;
    b.target = e.request.target;
    b.is_target = true;
  }
  bids.push_back(b);
}

}  // namespace vh::attention
