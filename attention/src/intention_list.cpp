#include "vh/attention/intention_list.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "behaviours.h"
#include "perception.h"

namespace vh::attention {

int IntentionList::post(const AttentionRequest& request, double now) {
  Intention e;
  e.id = next_id_++;
  e.request = request;
  e.posted = now;
  // Only the task behaviours run a request; GazeNet's own (rest, idle,
  // capture) asked for by a task mean "look".
  e.mode = request.behavior <= Behavior::Listen ? request.behavior : Behavior::Look;
  if (e.mode == Behavior::Search) e.status = RequestStatus::Searching;
  // What a task asks to monitor is looked at first: it starts due.
  e.due = true;
  e.due_since = now;
  e.last_fixated = now;
  e.ground_last = now;
  entries_.push_back(std::move(e));
  return entries_.back().id;
}

void IntentionList::withdraw(int id) {
  std::erase_if(entries_, [&](const Intention& e) { return e.id == id; });
}

RequestStatus IntentionList::status(int id, bool fixating) const {
  for (const Intention& e : entries_) {
    if (e.id != id) continue;
    if (e.mode == Behavior::Search) return e.status;
    if (e.status == RequestStatus::Hidden) return e.status;
    return fixating ? RequestStatus::Fixating : RequestStatus::Pending;
  }
  return RequestStatus::Unknown;
}

std::optional<glm::vec3> IntentionList::known_position(int id) const {
  for (const Intention& e : entries_) {
    if (e.id != id) continue;
    if (e.mode == Behavior::Search) return e.known;
    if (e.seen.ever_seen) return e.seen.seen_position;
    return std::nullopt;
  }
  return std::nullopt;
}

void IntentionList::perceive(const Tick& k) {
  for (Intention& e : entries_) {
    auto pos = target_point(e.request.target, k.p.world);
    Percept& pc = e.seen;
    if (!pos) {
      pc.visible = false;
      continue;
    }
    if (k.now - pc.checked >= k.params.visibility_refresh_s - 1e-9) {
      bool field = in_field(yaw_pitch_of(*pos, k.body), k.state, k.params);
      // Walking, the destination is only glanced at for whether it is in sight.
      pc.visible = field && target_visible(e.request.target, k.p, k.body.eye, k.params.min_visible_fraction,
                                           e.mode == Behavior::Locomotion);
      pc.checked = k.now;
    }
    // Position and velocity are what the agent saw, not what is.
    if (pc.visible) {
      sample(k.now, *pos, k.params.track_velocity_smoothing, pc);
      pc.seen_position = *pos;
      pc.seen_at = k.now;
      pc.ever_seen = true;
    }
  }
}

void IntentionList::bid(const Tick& k, std::vector<Bid>& bids) {
  for (Intention& e : entries_) {
    switch (e.mode) {
      case Behavior::Search: bid_search(e, k, bids); break;
      case Behavior::Track: bid_track(e, k, bids); break;
      case Behavior::Monitor:
      case Behavior::Limit: bid_monitor(e, k, bids); break;
      case Behavior::Locomotion: bid_locomotion(e, k, bids); break;
      case Behavior::Speak:
      case Behavior::Listen: bid_converse(e, k, bids); break;
      case Behavior::Look:
      case Behavior::Reach:
      case Behavior::Rest:
      case Behavior::Spontaneous:
      case Behavior::Collision:
      case Behavior::Peripheral:
      case Behavior::Avert: bid_look(e, bids); break;
    }
  }
}

void IntentionList::fixated(int id, double now) {
  for (Intention& e : entries_)
    if (e.id == id) e.last_fixated = now;
}

float IntentionList::item_load(const GazeParams& p) const {
  struct Item {
    GazeTarget::Kind kind;
    std::uint32_t index;
    int body;
    glm::vec3 point;
    float weight;
  };
  std::vector<Item> items;
  for (const Intention& e : entries_) {
    bool monitor = e.mode == Behavior::Monitor || e.mode == Behavior::Limit || e.mode == Behavior::Locomotion;
    float w = monitor ? p.load_weight_monitor : p.load_weight_task;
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
  return total;
}

float IntentionList::diffuseness(int id, const GazeParams& p) const {
  for (const Intention& e : entries_) {
    if (e.id != id) continue;
    switch (e.mode) {
      case Behavior::Search: return p.diffuse_search;
      case Behavior::Monitor:
      case Behavior::Limit: return p.diffuse_monitor;
      case Behavior::Locomotion: return p.diffuse_locomotion;
      case Behavior::Track: return p.diffuse_track;
      case Behavior::Reach: return p.diffuse_reach;
      // A request's mode is one of the task behaviours (post() makes the rest Look).
      case Behavior::Look:
      case Behavior::Speak:
      case Behavior::Listen:
      case Behavior::Rest:
      case Behavior::Spontaneous:
      case Behavior::Collision:
      case Behavior::Peripheral:
      case Behavior::Avert: return p.diffuse_look;
    }
  }
  // A collision threat is being tracked: attention is focused.
  return p.diffuse_track;
}

}  // namespace vh::attention
