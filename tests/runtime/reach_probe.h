#pragma once
// Measures a reach the way a viewer sees it: from the skeleton's world
// positions the runtime produces each tick (not from any controller's
// variables). What it reports, and how:
//   * contact: the hand coming to rest at the target (the stroke's stop,
//     below), counted from the instruction; the wrist's closest approach to
//     the target (the grasp site) says it is there;
//   * the stroke: the wrist's speed relative to the shoulder in the trunk
//     frame (Spine2's orientation), onset and stop at 5 % of its peak, up to
//     contact; the peak's place in the stroke, the world-frame peak speed and
//     the speed over the stroke's last 10 %;
//   * overshoot: how far the wrist goes past where it stops, along the way it
//     came in from its peak speed, and anticipation: how far it first backs
//     away from the onset-to-stop chord's direction;
//   * curvature: the wrist path's largest distance from the onset-to-stop
//     chord over the chord's length, in the trunk frame;
//   * posture at contact: trunk inclination from vertical (Hips → Neck), hip
//     flexion (trunk against thigh), knee flexion (thigh against shank), the
//     pelvis's shift back from over the ankles along the facing direction, and
//     the centre of mass (Winter's segment masses) against the feet's support.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "vh/runtime/simulation.h"

namespace vh::runtime::probe {

using motion::Joint;
using motion::WorldPose;

struct Tick {
  double t = 0.0;
  WorldPose wp;
  float heading = 0.0f;
  glm::vec3 root{0.0f};
};

inline glm::vec3 at(const WorldPose& w, Joint j) { return w.position[motion::index(j)]; }

inline float deg(float rad) { return rad * 57.29578f; }

inline float angle(glm::vec3 a, glm::vec3 b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f));
}

// Winter (Biomechanics and Motor Control of Human Movement, Table 4.1):
// segment mass fractions and centre of mass from the proximal end.
inline glm::vec3 centre_of_mass(const WorldPose& w) {
  struct Seg {
    Joint a, b;
    float mass, along;
  };
  static const Seg segs[] = {
      {Joint::Hips, Joint::Neck, 0.497f, 0.5f},          {Joint::Neck, Joint::Head, 0.081f, 1.0f},
      {Joint::LeftArm, Joint::LeftForeArm, 0.028f, 0.436f}, {Joint::RightArm, Joint::RightForeArm, 0.028f, 0.436f},
      {Joint::LeftForeArm, Joint::LeftHand, 0.016f, 0.43f}, {Joint::RightForeArm, Joint::RightHand, 0.016f, 0.43f},
      {Joint::LeftUpLeg, Joint::LeftLeg, 0.1f, 0.433f},      {Joint::RightUpLeg, Joint::RightLeg, 0.1f, 0.433f},
      {Joint::LeftLeg, Joint::LeftFoot, 0.0465f, 0.433f},    {Joint::RightLeg, Joint::RightFoot, 0.0465f, 0.433f},
      {Joint::LeftFoot, Joint::LeftToeBase, 0.0145f, 0.5f},  {Joint::RightFoot, Joint::RightToeBase, 0.0145f, 0.5f},
  };
  glm::vec3 sum{0.0f};
  float m = 0.0f;
  for (const Seg& s : segs) {
    sum += s.mass * (at(w, s.a) + s.along * (at(w, s.b) - at(w, s.a)));
    m += s.mass;
  }
  // The hands (0.006 each) at the wrists.
  sum += 0.006f * (at(w, Joint::LeftHand) + at(w, Joint::RightHand));
  return sum / (m + 0.012f);
}

inline glm::vec3 facing(float heading) { return {std::sin(heading), 0.0f, std::cos(heading)}; }

struct Posture {
  float trunk = 0, hip = 0, knee = 0;  // degrees
  float pelvis_back = 0;               // m, behind the ankles' midpoint along the facing
  float com_ahead = 0;                 // m, COM ahead of the support's centre along the facing
  float support_half = 0;              // m, half the support's length along the facing
};

inline Posture posture(const Tick& k) {
  const WorldPose& w = k.wp;
  const glm::vec3 f = facing(k.heading);
  Posture p;
  const glm::vec3 trunk = at(w, Joint::Neck) - at(w, Joint::Hips);
  p.trunk = deg(angle(trunk, {0, 1, 0}));
  float hip = 0.0f, knee = 0.0f;
  for (auto [up, mid, low] : {std::tuple{Joint::LeftUpLeg, Joint::LeftLeg, Joint::LeftFoot},
                              std::tuple{Joint::RightUpLeg, Joint::RightLeg, Joint::RightFoot}}) {
    const glm::vec3 thigh = at(w, mid) - at(w, up), shank = at(w, low) - at(w, mid);
    hip += 0.5f * (180.0f - deg(angle(trunk, thigh)));
    knee += 0.5f * deg(angle(thigh, shank));
  }
  p.hip = hip;
  p.knee = knee;
  const glm::vec3 ankles = 0.5f * (at(w, Joint::LeftFoot) + at(w, Joint::RightFoot));
  p.pelvis_back = glm::dot(ankles - at(w, Joint::Hips), f);
  // The support along the facing: from behind the heels (the ankle joints
  // less 6 cm) to in front of the balls of the feet (+4 cm).
  float lo = 1e9f, hi = -1e9f;
  for (Joint j : {Joint::LeftFoot, Joint::RightFoot}) lo = std::min(lo, glm::dot(at(w, j), f) - 0.06f);
  for (Joint j : {Joint::LeftToeBase, Joint::RightToeBase}) hi = std::max(hi, glm::dot(at(w, j), f) + 0.04f);
  p.support_half = 0.5f * (hi - lo);
  p.com_ahead = glm::dot(centre_of_mass(w), f) - 0.5f * (lo + hi);
  return p;
}

struct Reach {
  double instructed = 0.0;
  double contact = -1.0;         // s after the instruction; < 0: never
  float closest = 1e9f;          // m, wrist to target at its closest
  float peak_world = 0.0f;       // m/s, wrist in the world
  float peak_local = 0.0f;       // m/s, wrist about the shoulder, trunk frame
  float peak_at = 0.0f;          // fraction of the stroke
  float stroke_s = 0.0f;         // s
  float end_speed = 0.0f;        // m/s (local), largest over the stroke's last 10 %
  float end_decel = 0.0f;        // m/s², largest world deceleration over the stroke's last 30 %
  float stop_speed = 0.0f;       // m/s, about the shoulder, at the stroke's stop
  float stop_world = 0.0f;       // m/s, world, then (the body may still settle)
  float overshoot = 0.0f;        // m past the contact point
  float anticipation = 0.0f;     // m backwards before the stroke
  float curvature = 0.0f;        // largest distance from the chord / chord length
  float heading_change = 0.0f;   // degrees, largest |heading - heading at instruction|
  Posture at_contact;
  std::string hand;
};

// The wrist relative to the shoulder in the trunk (Spine2) frame.
inline glm::vec3 local_wrist(const WorldPose& w, bool left) {
  const Joint sh = left ? Joint::LeftArm : Joint::RightArm, wr = left ? Joint::LeftHand : Joint::RightHand;
  return glm::conjugate(w.orientation[motion::index(Joint::Spine2)]) * (at(w, wr) - at(w, sh));
}

// Steps sim (fps ticks/s) after an instruction for up to `seconds`, recording ticks.
inline std::vector<Tick> record(Simulation& sim, const char* agent, double seconds) {
  std::vector<Tick> out;
  const Agent* a = sim.agent(agent);
  out.push_back({sim.time(), a->body.world_pose, a->body.heading, a->body.root});
  const double until = sim.time() + seconds;
  while (sim.time() < until) {
    sim.step();
    out.push_back({sim.time(), a->body.world_pose, a->body.heading, a->body.root});
  }
  return out;
}

inline Reach measure(const std::vector<Tick>& ticks, const glm::vec3& target) {
  Reach r;
  r.instructed = ticks.front().t;
  for (const Tick& k : ticks)
    r.heading_change = std::max(r.heading_change, std::abs(deg(std::remainder(k.heading - ticks.front().heading,
                                                                               6.2831853f))));
  // Which hand: the one that comes nearer the target.
  float dl = 1e9f, dr = 1e9f;
  for (const Tick& k : ticks) {
    dl = std::min(dl, glm::length(at(k.wp, Joint::LeftHand) - target));
    dr = std::min(dr, glm::length(at(k.wp, Joint::RightHand) - target));
  }
  const bool left = dl < dr;
  r.hand = left ? "left" : "right";
  const Joint wr = left ? Joint::LeftHand : Joint::RightHand;
  r.closest = std::min(dl, dr);
  std::size_t ci = 0;
  for (; ci < ticks.size(); ++ci)
    if (glm::length(at(ticks[ci].wp, wr) - target) <= r.closest + 0.01f) break;
  if (ci >= ticks.size()) return r;
  r.contact = ticks[ci].t - r.instructed;
  r.at_contact = posture(ticks[ci]);
  // Speeds (local and world), tick to tick.
  const std::size_t n = ticks.size();
  std::vector<float> vl(n, 0.0f), vw(n, 0.0f);
  for (std::size_t i = 1; i < n; ++i) {
    const float dt = static_cast<float>(ticks[i].t - ticks[i - 1].t);
    vl[i] = glm::length(local_wrist(ticks[i].wp, left) - local_wrist(ticks[i - 1].wp, left)) / dt;
    vw[i] = glm::length(at(ticks[i].wp, wr) - at(ticks[i - 1].wp, wr)) / dt;
  }
  // The stroke: the local speed's peak before contact (+ a settling margin),
  // back to 5 % before it and on to 5 % after it.
  const std::size_t settle = std::min(n - 1, ci + 30);
  std::size_t ip = 1;
  for (std::size_t i = 1; i <= settle; ++i)
    if (vl[i] > vl[ip]) ip = i;
  r.peak_local = vl[ip];
  // Onset at 5 % of the peak; the stop at 5 % too, or where the hand is
  // slowest on its way to contact and a little after (a hand that leaves at
  // once has no 5 % point).
  // (An overshoot's turn-about dips below 5 % for a few ticks: the stop is
  // where the speed stays below it for six, the hand resting at contact.)
  std::size_t on = ip, off = ip;
  while (on > 1 && vl[on - 1] > 0.05f * r.peak_local) --on;
  auto still = [&](std::size_t i) {
    for (std::size_t k = i; k < i + 6; ++k)
      if (k >= n || vl[k] > 0.05f * r.peak_local) return false;
    return true;
  };
  while (off + 1 <= settle && !still(off + 1)) ++off;
  if (off + 1 <= settle) {
    ++off;
  } else {
    off = ip;
    for (std::size_t i = ip; i <= settle; ++i)
      if (vl[i] < vl[off]) off = i;
  }
  const double t_on = ticks[on - 1].t, t_off = ticks[off].t;
  // Contact is where the hand comes to rest on the target: the stroke's stop.
  r.contact = t_off - r.instructed;
  r.stroke_s = static_cast<float>(t_off - t_on);
  // The speed sample i is the mean over (t[i-1], t[i]): place it mid-tick.
  const double t_peak = 0.5 * (ticks[ip].t + ticks[ip - 1].t);
  r.peak_at = static_cast<float>((t_peak - t_on) / (t_off - t_on));
  for (std::size_t i = on; i <= off; ++i) r.peak_world = std::max(r.peak_world, vw[i]);
  for (std::size_t i = on; i <= off; ++i) {
    const double u = (0.5 * (ticks[i].t + ticks[i - 1].t) - t_on) / (t_off - t_on);
    if (u >= 0.9) r.end_speed = std::max(r.end_speed, vl[i]);
    if (u >= 0.7 && i > on) {
      const float dt = static_cast<float>(ticks[i].t - ticks[i - 1].t);
      r.end_decel = std::max(r.end_decel, (vw[i - 1] - vw[i]) / dt);
    }
  }
  // Path shape in the trunk frame, from onset to the stop.
  const glm::vec3 start = local_wrist(ticks[on - 1].wp, left), rest = local_wrist(ticks[off].wp, left);
  const glm::vec3 chord = rest - start;
  const float len = glm::length(chord);
  if (len > 1e-4f) {
    const glm::vec3 u = chord / len;
    for (std::size_t i = on - 1; i <= off; ++i) {
      const glm::vec3 rel = local_wrist(ticks[i].wp, left) - start;
      r.curvature = std::max(r.curvature, glm::length(rel - glm::dot(rel, u) * u) / len);
    }
    for (std::size_t i = on - 1; i <= ip; ++i)
      r.anticipation = std::max(r.anticipation, -glm::dot(local_wrist(ticks[i].wp, left) - start, u));
    // Past the stop along the way the hand came in from its peak speed.
    const glm::vec3 in = rest - local_wrist(ticks[ip].wp, left);
    if (glm::length(in) > 1e-4f) {
      const glm::vec3 v = glm::normalize(in);
      for (std::size_t i = ip; i <= off; ++i)
        r.overshoot = std::max(r.overshoot, glm::dot(local_wrist(ticks[i].wp, left) - rest, v));
    }
  }
  r.stop_speed = vl[off];
  r.stop_world = vw[off];
  return r;
}

}  // namespace vh::runtime::probe
