// Visual search (AVA): a target in sight is reached by one saccade, which
// falls short by search_undershoot of a large amplitude, plus a small
// correction (Findlay and Gilchrist 2003); a target out of sight is looked for
// by a serpentine sweep of the field. Each search fixation lasts
// search_fixation_s, the next saccade being programmed during it (its latency
// runs from the landing), so fixations are ≈ 250–300 ms as in scene search
// (Henderson 2003), longer only when load makes the latency longer. Outcome:
// found (known_position) or not found after the sweep.
#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "behaviours.h"
#include "gaze_geometry.h"

namespace vh::attention {
namespace {

using Phase = Intention::Phase;

// A sweep fixation point is placed this far along its direction, m.
constexpr float kSweepDistanceM = 4.0f;
// Sub-key of a search bid that is the request's own target.
constexpr int kTargetSub = 1 << 20;
// Sub-keys of the sweep's fixations start here (100 + the point's index).
constexpr int kSweepSub = 100;

// When the gaze landed on request e's bid `sub` and has dwelt `dwell` s
// there since; nullopt when it has not.
std::optional<double> dwelt(const Intention& e, const Tick& k, int sub, float dwell) {
  const std::optional<BidKey>& served = k.served.key;
  if (served && served->level == Level::Deliberate && served->entry == e.id && served->sub == sub &&
      k.on_target_since >= 0.0 && k.now - k.on_target_since >= dwell)
    return k.on_target_since;
  return std::nullopt;
}

// Starts a search: straight to the target if it is in sight, else a
// serpentine sweep of the field, starting from the side the gaze is on.
void start(Intention& e, const Tick& k) {
  if (e.seen.visible) {
    e.phase = Phase::Approach;
    return;
  }
  const GazeParams& params = k.params;
  e.phase = Phase::Sweep;
  float span = params.search_sweep_yaw_deg;
  int n = std::max(1, static_cast<int>(std::ceil(2.0f * span / params.search_sweep_step_deg)) + 1);
  bool from_left = k.state.gaze_yaw > 0.0f;
  std::array<float, 2> rows = {params.search_sweep_upper_pitch_deg, params.search_sweep_lower_pitch_deg};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (int i = 0; i < n; ++i) {
      float f = n == 1 ? 0.5f : static_cast<float>(i) / static_cast<float>(n - 1);
      bool left_to_right = from_left == (r % 2 == 0);
      float yaw = left_to_right ? span - 2.0f * span * f : -span + 2.0f * span * f;
      e.sweep.push_back(k.body.eye + direction_of(k.body.heading, yaw * kDeg, rows[r] * kDeg) * kSweepDistanceM);
    }
  }
  e.sweep_next = 0;
  e.step_asked = k.now;
}

// One update of the sweep; false when the target came into sight (approach it).
bool sweep(Intention& e, const Tick& k, std::vector<Bid>& bids) {
  if (e.seen.visible) {
    e.phase = Phase::Approach;
    e.step_point.reset();
    return false;
  }
  if (e.sweep_next < e.sweep.size())
    if (auto landed = dwelt(e, k, kSweepSub + static_cast<int>(e.sweep_next), k.params.search_fixation_s)) {
      ++e.sweep_next;
      e.step_asked = *landed;  // programmed during the fixation
    }
  if (e.sweep_next >= e.sweep.size()) {
    e.phase = Phase::Done;
    e.status = RequestStatus::NotFound;
    return true;
  }
  Bid b;
  b.key = {Level::Deliberate, e.id, kSweepSub + static_cast<int>(e.sweep_next)};
  b.behavior = Behavior::Search;
  b.target.point = e.sweep[e.sweep_next];
  b.priority = e.request.priority;
  b.posted = e.step_asked;
  bids.push_back(b);
  return true;
}

// The first saccade to a target in sight (seen at `pos`): the whole way when
// falling search_undershoot short would still land within kOnTargetDeg of it,
// else that much short along the great circle, as far from the eye as the
// target (the correction follows from there).
void primary(Intention& e, const Tick& k, const glm::vec3& pos, const YawPitch& want) {
  const GazeState& state = k.state;
  float remaining = angle_between(state.gaze_yaw, state.gaze_pitch, want.yaw, want.pitch);
  e.step_asked = k.now;
  float f = 1.0f - k.params.search_undershoot;
  if (remaining * k.params.search_undershoot <= kOnTargetDeg) {
    e.step_point = pos;
    e.sub = kTargetSub;
    return;
  }
  ++e.sub;
  glm::vec3 from = direction_of(0.0f, state.gaze_yaw, state.gaze_pitch);
  glm::vec3 to = direction_of(0.0f, want.yaw, want.pitch);
  float omega = remaining * kDeg;
  glm::vec3 d = (std::sin((1 - f) * omega) * from + std::sin(f * omega) * to) / std::sin(omega);
  float yaw = heading_of(d);
  float pitch = std::asin(std::clamp(d.y, -1.0f, 1.0f));
  e.step_point = k.body.eye + direction_of(k.body.heading, yaw, pitch) * glm::length(pos - k.body.eye);
}

// Approaching the target (and holding it once found).
void approach(Intention& e, const Tick& k, std::vector<Bid>& bids) {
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
  if (!e.step_point && e.status != RequestStatus::Found) primary(e, k, *pos, want);
  // The primary saccade landed short: the correction, programmed during its
  // fixation, goes to the target itself.
  if (e.sub != kTargetSub && e.status != RequestStatus::Found)
    if (auto landed = dwelt(e, k, e.sub, 0.0f)) {
      e.sub = kTargetSub;
      e.step_asked = *landed;
    }
  if (e.sub == kTargetSub && dwelt(e, k, kTargetSub, k.params.search_fixation_s) &&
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

}  // namespace

void bid_search(Intention& e, const Tick& k, std::vector<Bid>& bids) {
  if (e.phase == Phase::Start) start(e, k);
  if (e.phase == Phase::Sweep && sweep(e, k, bids)) return;
  if (e.phase == Phase::Approach || e.phase == Phase::Done) approach(e, k, bids);
}

}  // namespace vh::attention
