#include "vh/motion/emote.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "vh/base/angles.h"

namespace vh::motion {

namespace {


float unit_factor(float f) {
  if (!std::isfinite(f)) return std::isnan(f) ? 0.0f : (f > 0 ? 1.0f : -1.0f);
  return std::clamp(f, -1.0f, 1.0f);
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Area under the line through (xa, ya) and (xb, yb) from xa to x (xa <= x <= xb).
float ramp_area(float xa, float ya, float xb, float yb, float x) {
  if (xb - xa <= 0.0f) return 0.0f;
  const float y = ya + (yb - ya) * (x - xa) / (xb - xa);
  return 0.5f * (x - xa) * (ya + y);
}

}  // namespace

EffortElements effort_elements(const par::Effort& e) {
  const float space = unit_factor(e.space), weight = unit_factor(e.weight);
  const float time = unit_factor(e.time), flow = unit_factor(e.flow);
  EffortElements x;
  x.ind = std::max(0.0f, -space);
  x.dir = std::max(0.0f, space);
  x.lgt = std::max(0.0f, -weight);
  x.str = std::max(0.0f, weight);
  x.sus = std::max(0.0f, -time);
  x.sud = std::max(0.0f, time);
  x.fre = std::max(0.0f, -flow);
  x.bnd = std::max(0.0f, flow);
  return x;
}

const char* interpolation_space_name(InterpolationSpace s) {
  switch (s) {
    case InterpolationSpace::EndEffector: return "end-effector";
    case InterpolationSpace::JointAngles: return "joint angles";
    case InterpolationSpace::ElbowPosition: return "elbow position";
  }
  return "";
}

EmoteParams emote_params(const par::Effort& effort) {
  const EffortElements e = effort_elements(effort);
  using std::max;
  using std::min;
  EmoteParams p;
  p.tension = std::clamp(-e.ind + min(e.ind, e.fre) + e.dir, -1.0f, 1.0f);
  p.t0 = 0.2f * e.str + 0.01f;
  p.t1 = 0.99f;
  // ti can leave (t0, t1) for mixed elements (Bound Light Sudden gives 1.3):
  // keep it strictly inside so every piece of the velocity profile exists.
  p.ti = std::clamp(0.5f + 0.4f * max(e.str, e.sud) - 0.4f * max(e.lgt, e.sus) + 0.8f * min(e.bnd, e.lgt),
                    p.t0 + 0.02f, p.t1 - 0.02f);
  p.texp = 1.0f + 2.0f * e.sud + 0.2f * min(e.str, e.sud) - 0.6f * min(e.fre, e.sud) -
           0.2f * max(e.str, 0.5f * min(e.dir, e.sus)) - 0.4f * e.fre - 0.1f * min(e.ind, e.fre);
  p.v0 = max(0.0f, 0.1f * e.str - max(0.06f * min(e.sus, e.str), 0.1f * min(e.fre, e.str)));
  p.v1 = max(0.03f * max(e.lgt, e.sus), 0.2f * e.fre - 0.1f * min(e.ind, e.fre));
  p.wb = max({0.6f * e.ind, 0.5f * e.lgt, 0.4f * e.fre});
  p.wx = -0.3f * e.lgt + 0.3f * e.fre - 0.9f * min(e.str, e.fre);
  p.d = p.et = p.wt = 0.4f * e.ind;
  p.ef = p.wf = 2.0f * e.ind;
  p.squash = max(0.2f * e.lgt, 0.15f * e.fre);
  p.speed = 2.0f + max(e.sud, 0.5f * e.str) - max({e.sus, 0.2f * e.lgt, 0.2f * e.bnd});
  if (e.ind >= 0.5f && e.ind >= e.fre) {
    p.space = InterpolationSpace::ElbowPosition;
  } else if (e.fre >= 0.5f) {
    p.space = InterpolationSpace::JointAngles;
  } else {
    p.space = InterpolationSpace::EndEffector;
  }
  return p;
}

TimingCurve TimingCurve::from(const EmoteParams& p) {
  TimingCurve c;
  c.t0 = p.t0;
  c.ti = p.ti;
  c.t1 = p.t1;
  c.texp = p.texp;
  c.v0 = p.v0;
  c.v1 = p.v1;
  return c;
}

bool TimingCurve::Validate() const {
  for (float f : {t0, ti, t1, texp, v0, v1}) {
    if (!std::isfinite(f)) return false;
  }
  return 0.0f <= t0 && t0 < ti && ti < t1 && t1 <= 1.0f && texp > 0.0f && v0 >= 0.0f && v1 >= 0.0f;
}

float TimingCurve::peak_velocity() const { return (2.0f + v0 * ti + v1 * (1.0f - ti)) / (t1 - t0); }

float TimingCurve::velocity(float w) const {
  const float vi = peak_velocity();
  auto lerp = [](float xa, float ya, float xb, float yb, float x) {
    return xb - xa <= 0.0f ? yb : ya + (yb - ya) * (x - xa) / (xb - xa);
  };
  if (w <= t0) return lerp(0.0f, 0.0f, t0, -v0, w);
  if (w <= ti) return lerp(t0, -v0, ti, vi, w);
  if (w <= t1) return lerp(ti, vi, t1, -v1, w);
  return lerp(t1, -v1, 1.0f, 0.0f, w);
}

float TimingCurve::s(float tp) const {
  const float w = std::pow(std::clamp(tp, 0.0f, 1.0f), texp);
  const float vi = peak_velocity();
  if (w <= t0) return ramp_area(0.0f, 0.0f, t0, -v0, w);
  float a = ramp_area(0.0f, 0.0f, t0, -v0, t0);
  if (w <= ti) return a + ramp_area(t0, -v0, ti, vi, w);
  a += ramp_area(t0, -v0, ti, vi, ti);
  if (w <= t1) return a + ramp_area(ti, vi, t1, -v1, w);
  a += ramp_area(ti, vi, t1, -v1, t1);
  return a + ramp_area(t1, -v1, 1.0f, 0.0f, w);
}

glm::vec3 apply_shape(const Shape& shape, Side side, const glm::vec3& p) {
  const float out = side == Side::Left ? 1.0f : -1.0f;
  struct Plane {
    glm::vec3 u, v;
    float amount;
  };
  const Plane planes[3] = {
      {{0, 0, 1}, {out, 0, 0}, shape.horizontal},  // forward → spreading outward
      {{out, 0, 0}, {0, 1, 0}, shape.vertical},    // outward → rising
      {{0, -1, 0}, {0, 0, 1}, shape.sagittal},     // down → advancing forward
  };
  constexpr float kLong = 2.5f;  // ellipse semi-axis along v; 1 along u
  glm::vec3 moved = p;
  for (const Plane& pl : planes) {
    const float a = std::clamp(pl.amount, -1.0f, 1.0f);
    if (a == 0.0f) continue;
    const float pu = glm::dot(p, pl.u), pv = glm::dot(p, pl.v);
    const float eu = pu, ev = pv / kLong;
    const float r = std::sqrt(eu * eu + ev * ev);
    if (r < 1e-6f) continue;
    const float phi = std::atan2(ev, eu);
    if (std::abs(phi) > kPi / 2) continue;  // not in this plane's half: Shape leaves it
    const float phi2 = std::clamp(phi + a * kPi / 6, -kPi / 2, kPi / 2);
    const float nu = r * std::cos(phi2), nv = r * kLong * std::sin(phi2);
    moved += (nu - pu) * pl.u + (nv - pv) * pl.v;
  }
  return moved;
}

Pose torso_shape(const Shape& shape) {
  const float v = std::clamp(shape.vertical, -1.0f, 1.0f);
  const float h = std::clamp(shape.horizontal, -1.0f, 1.0f);
  const float sg = std::clamp(shape.sagittal, -1.0f, 1.0f);
  const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  Pose p;
  // +x flexes the spine forward, so rising is -x.
  p.rotation[index(Joint::Spine)] = glm::angleAxis(0.12f * sg, x);
  p.rotation[index(Joint::Spine1)] = glm::angleAxis(-0.08f * v, x);
  p.rotation[index(Joint::Spine2)] = glm::angleAxis(-0.08f * v, x);
  p.rotation[index(Joint::Neck)] = glm::angleAxis(-0.06f * v + 0.03f * sg, x);
  // Left clavicle (along +X): +y swings its outer end back (retraction), +z
  // lifts it; the right one mirrors (y and z negated).
  p.rotation[index(Joint::LeftShoulder)] = glm::angleAxis(0.15f * h, y) * glm::angleAxis(0.05f * h, z);
  p.rotation[index(Joint::RightShoulder)] = glm::angleAxis(-0.15f * h, y) * glm::angleAxis(-0.05f * h, z);
  return p;
}

namespace {

// Where the Reaching stroke's anticipation ends and an overshoot turns back,
// in the segment's normalised time.
constexpr float kAnticipationEnd = 0.2f;
constexpr float kOvershootTurn = 0.75f;
// Full-size anticipation and overshoot, m, reached for paths of kFullPath m.
constexpr float kSignature = 0.03f;
constexpr float kFullPath = 0.25f;
// Where the path's end directions are taken, as a fraction of the section.
constexpr float kTangentStep = 0.02f;
// The fastest a Reaching stroke's wrist goes, m/s (people's fast reaches of
// 0.3–0.75 m peak at 1.5–3 m/s).
constexpr float kMaxReachSpeed = 2.8f;
// Indirect's bow, as a fraction of the chord.
constexpr float kBow = 0.16f;

}  // namespace

ReachCurve ReachCurve::from(const par::Effort& effort, float path_m) {
  const EffortElements e = effort_elements(effort);
  ReachCurve c;
  c.peak = std::clamp(0.46f + 0.04f * std::max(e.str, e.sud) - 0.08f * std::max(e.lgt, e.sus), 0.35f, 0.5f);
  const float length = std::max(path_m, 1e-3f);
  const float size = kSignature * std::min(1.0f, length / kFullPath);
  c.anticipation = e.str * size / length;
  c.overshoot = std::max(e.lgt, e.fre) * size / length;
  return c;
}

float ReachCurve::base(float tp) const {
  // Speed ∝ x² (1 - x)^b; its integral from x to 1 is F(1 - x) with
  // F(q) = q^(b+1)/(b+1) - 2 q^(b+2)/(b+2) + q^(b+3)/(b+3), F(1) = 2 / ((b+1)(b+2)(b+3)).
  const double x = std::clamp(static_cast<double>(tp), 0.0, 1.0);
  const double b = 2.0 * (1.0 - peak) / peak;
  auto f = [b](double q) {
    const double p = std::pow(q, b + 1.0);
    return p * (1.0 / (b + 1.0) - 2.0 * q / (b + 2.0) + q * q / (b + 3.0));
  };
  return static_cast<float>(1.0 - f(1.0 - x) / f(1.0));
}

float ReachCurve::peak_ratio() const {
  const double b = 2.0 * (1.0 - peak) / peak;
  return static_cast<float>(peak * peak * std::pow(1.0 - peak, b) * (b + 1.0) * (b + 2.0) * (b + 3.0) / 2.0);
}

float ReachCurve::s(float tp) const {
  // Each leg (back, out, home) the same bell-shaped course, at rest where
  // the next begins.
  ReachCurve leg = *this;
  leg.peak = 0.5f;
  float x = std::clamp(tp, 0.0f, 1.0f);
  const float start = anticipation > 0.0f ? kAnticipationEnd : 0.0f;
  if (x < start) return -anticipation * leg.base(x / start);
  const float turn = overshoot > 0.0f ? kOvershootTurn : 1.0f;
  if (x <= turn) return -anticipation + (1.0f + anticipation + overshoot) * base((x - start) / (turn - start));
  return 1.0f + overshoot * (1.0f - leg.base((x - turn) / (1.0f - turn)));
}

float default_segment_duration(float length_m) { return 0.25f + 1.1f * std::max(0.0f, length_m); }

float default_reach_duration(float length_m) { return 0.35f + 0.75f * std::max(0.0f, length_m); }

bool ArmMotionDef::Validate(std::string* why) const {
  auto fail = [&](const std::string& msg) {
    if (why) *why = msg;
    return false;
  };
  if (keypoints.size() < 2) return fail("an arm motion needs at least two keypoints");
  if (!keypoints.front().goal || !keypoints.back().goal) {
    return fail("the first and last keypoints must be goals");
  }
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    const Keypoint& k = keypoints[i];
    const std::string at = "keypoint " + std::to_string(i) + ": ";
    if (!finite(k.position)) return fail(at + "position is not finite");
    if (!std::isfinite(k.duration) || k.duration < 0.0f) return fail(at + "duration must be >= 0 seconds");
    if (!std::isfinite(k.swivel)) return fail(at + "swivel is not finite");
  }
  if (!std::isfinite(tempo) || tempo <= 0.0f) return fail("tempo must be > 0");
  if (shape && !(std::isfinite(shape->horizontal) && std::isfinite(shape->vertical) &&
                 std::isfinite(shape->sagittal))) {
    return fail("shape values must be finite");
  }
  return true;
}

ArmMotion::ArmMotion(const Skeleton& skeleton, const ArmMotionDef& def)
    : skeleton_(skeleton), side_(def.side), stroke_(def.stroke) {
  std::string why;
  if (!def.Validate(&why)) throw std::invalid_argument("ArmMotion: " + why);
  params_ = emote_params(def.effort);
  timing_ = TimingCurve::from(params_);
  // A reach's wrist goes where it is aimed: the Reaching stroke bends its
  // path by the bow, not through the joint-angle or elbow spaces.
  space_ = def.space.value_or(stroke_ == Stroke::Reaching ? InterpolationSpace::EndEffector : params_.space);
  keys_ = def.keypoints;
  if (def.shape) {
    for (Keypoint& k : keys_) k.position = apply_shape(*def.shape, side_, k.position);
  }
  const std::size_t n = keys_.size();
  std::vector<glm::vec3> wrists(n);
  for (std::size_t i = 0; i < n; ++i) wrists[i] = keys_[i].position;
  spacing_.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) spacing_[i] = std::max(glm::length(wrists[i + 1] - wrists[i]), 1e-4f);
  // A Reaching path keeps tension 0, parameterised by chord length, so the
  // timing curve alone sets the hand's speed (tension ±1 would slow or speed
  // it near the keys: a stop at Direct's via points, a dip mid-way for
  // Indirect); Space shows as Indirect's bow instead.
  const std::vector<Tcb> tcb{Tcb{stroke_ == Stroke::Reaching ? 0.0f : params_.tension, 0.0f, 0.0f}};
  wrist_path_ = KbSpline<glm::vec3>(wrists, spacing_, tcb);

  // Goal-to-goal sections and their timing.
  const float scale = 2.0f / params_.speed * def.tempo;
  segment_start_.push_back(0.0f);
  std::size_t first = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (!keys_[i].goal) continue;
    Section sec;
    sec.first_key = first;
    sec.last_key = i;
    float length = 0.0f;
    for (std::size_t j = first; j < i; ++j) length += spacing_[j];
    float acc = 0.0f;
    for (std::size_t j = first; j < i; ++j) {
      sec.cumulative.push_back(acc / length);
      acc += spacing_[j];
    }
    sec.cumulative.push_back(1.0f);
    if (stroke_ == Stroke::Reaching) {
      reach_curves_.push_back(ReachCurve::from(def.effort, length));
      // Indirect bows out and up from the chord.
      const glm::vec3 chord = wrists[i] - wrists[first];
      const float cl = glm::length(chord);
      const float ind = effort_elements(def.effort).ind;
      glm::vec3 bow(0.0f);
      if (cl > 1e-4f && ind > 0.0f) {
        const glm::vec3 u = chord / cl;
        const glm::vec3 up_out(side_ == Side::Left ? 0.6f : -0.6f, 0.8f, 0.0f);
        glm::vec3 n = up_out - glm::dot(up_out, u) * u;
        if (glm::length(n) < 1e-3f) n = glm::vec3(0.0f, 0.0f, 1.0f) - u.z * u;
        bow = kBow * ind * cl * glm::normalize(n);
      }
      bows_.push_back(bow);
    }
    sections_.push_back(std::move(sec));
    const float neutral = keys_[i].duration > 0.0f    ? keys_[i].duration
                          : stroke_ == Stroke::Reaching ? default_reach_duration(length)
                                                        : default_segment_duration(length);
    float seconds = neutral * scale;
    if (stroke_ == Stroke::Reaching) {
      // However quick the manner, a reach stays under kMaxReachSpeed.
      const ReachCurve& c = reach_curves_.back();
      const float legs = (1.0f - (c.anticipation > 0.0f ? kAnticipationEnd : 0.0f)) *
                         (c.overshoot > 0.0f ? kOvershootTurn : 1.0f);
      seconds = std::max(seconds, c.peak_ratio() * length * (1.0f + c.anticipation + c.overshoot) /
                                      (kMaxReachSpeed * legs));
    }
    segment_start_.push_back(segment_start_.back() + seconds);
    first = i;
  }

  if (space_ != InterpolationSpace::EndEffector) {
    std::vector<glm::vec3> elbows(n);
    std::vector<glm::vec4> angles(n);
    for (std::size_t i = 0; i < n; ++i) {
      LimbRotations rot;
      const IkResult r = solve_arm_local(skeleton_, side_, wrists[i], keys_[i].swivel, 0.0f, rot);
      elbows[i] = r.elbow;
      const glm::vec3 a = joint_angles(rot.upper);
      const float bend = glm::length(glm::vec3(joint_angles(rot.lower)));
      glm::vec4 v(a, bend);
      if (i > 0) {
        // Keep Euler angles continuous from key to key (no 2π wraps).
        for (int k = 0; k < 3; ++k) {
          while (v[k] - angles[i - 1][k] > kPi) v[k] -= 2 * kPi;
          while (v[k] - angles[i - 1][k] < -kPi) v[k] += 2 * kPi;
        }
      }
      angles[i] = v;
    }
    elbow_path_ = KbSpline<glm::vec3>(elbows, spacing_, tcb);
    angle_path_ = KbSpline<glm::vec4>(angles, spacing_, tcb);
  }
}

namespace {

// Which interval of a section holds section parameter s in [0, 1], and where.
template <class Cum>
std::pair<std::size_t, float> locate_interval(const Cum& cum, float s) {
  std::size_t j = 0;
  while (j + 2 < cum.size() && s >= cum[j + 1]) ++j;
  const float span = cum[j + 1] - cum[j];
  const float u = span > 0.0f ? std::clamp((s - cum[j]) / span, 0.0f, 1.0f) : 0.0f;
  return {j, u};
}

}  // namespace

glm::vec3 ArmMotion::path_point(const KbSpline<glm::vec3>& spline, const Section& sec, float s) const {
  // Outside [0, 1] the path is reflected about the end key it has passed:
  // anticipation backs away from the start, overshoot runs past the goal.
  if (s < 0.0f) return 2.0f * spline.key(sec.first_key) - path_point(spline, sec, std::min(-s, 1.0f));
  if (s > 1.0f) return 2.0f * spline.key(sec.last_key) - path_point(spline, sec, std::max(2.0f - s, 0.0f));
  const auto [j, u] = locate_interval(sec.cumulative, s);
  return spline.eval(sec.first_key + j, u);
}

glm::vec3 ArmMotion::wrist_point(std::size_t section, float s) const {
  if (stroke_ != Stroke::Reaching) return path_point(wrist_path_, sections_[section], s);
  // Anticipation backs straight away from where the path sets off and
  // overshoot runs straight on the way it arrives, s × the path's length.
  const Section& sec = sections_[section];
  if (s < 0.0f || s > 1.0f) {
    const bool before = s < 0.0f;
    const glm::vec3 end = wrist_path_.key(before ? sec.first_key : sec.last_key);
    const glm::vec3 near = path_point(wrist_path_, sec, before ? kTangentStep : 1.0f - kTangentStep);
    const glm::vec3 d = before ? near - end : end - near;
    const float len = glm::length(d);
    if (len < 1e-7f) return end;
    return end + (before ? s : s - 1.0f) * (len / kTangentStep) * (d / len);
  }
  // sin² leaves the path tangent to the chord at both ends, so the bow adds no
  // speed where the hand starts, stops or runs on past the goal.
  const float bow = std::sin(kPi * s);
  return path_point(wrist_path_, sec, s) + bows_[section] * (bow * bow);
}

glm::vec4 ArmMotion::angle_point(const Section& sec, float s) const {
  if (s < 0.0f) return 2.0f * angle_path_.key(sec.first_key) - angle_point(sec, std::min(-s, 1.0f));
  if (s > 1.0f) return 2.0f * angle_path_.key(sec.last_key) - angle_point(sec, std::max(2.0f - s, 0.0f));
  const auto [j, u] = locate_interval(sec.cumulative, s);
  return angle_path_.eval(sec.first_key + j, u);
}

float ArmMotion::swivel_at(const Section& sec, float s) const {
  const auto [j, u] = locate_interval(sec.cumulative, std::clamp(s, 0.0f, 1.0f));
  const std::size_t k = sec.first_key + j;
  return keys_[k].swivel + (keys_[k + 1].swivel - keys_[k].swivel) * u;
}

ArmSample ArmMotion::evaluate(float t) const {
  ArmSample out;
  const float total = duration();
  const float tc = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, total);
  std::size_t k = 0;
  while (k + 1 < sections_.size() && tc >= segment_start_[k + 1]) ++k;
  const float len = segment_start_[k + 1] - segment_start_[k];
  const float tp = len > 0.0f ? std::clamp((tc - segment_start_[k]) / len, 0.0f, 1.0f) : 1.0f;
  const Section& sec = sections_[k];
  const float s = stroke_ == Stroke::Reaching ? reach_curves_[k].s(tp) : timing_.s(tp);
  out.segment = static_cast<int>(k);
  out.tn = tp;
  out.s = s;
  out.done = t >= total;

  const EmoteParams& p = params_;
  const float elbow_disp = p.d * std::sin(2.0f * kPi * tp);
  const float forearm_twist = p.et * std::sin(p.ef * kPi * tp);
  const float wrist_twist = p.wt * std::sin(p.wf * kPi * tp);
  const float bend = p.wb * (std::sin(2.0f * kPi * (tp + 0.75f)) + 1.0f - p.wx);
  out.torso_squash = 1.0f + p.squash * std::sin(kPi * std::pow(tp, 1.6f));

  const ArmJoints joints = arm_joints(side_);
  switch (space_) {
    case InterpolationSpace::EndEffector:
    case InterpolationSpace::ElbowPosition: {
      const glm::vec3 target = wrist_point(k, s);
      float swivel = swivel_at(sec, s);
      if (space_ == InterpolationSpace::ElbowPosition) {
        swivel = swivel_of(side_, target, path_point(elbow_path_, sec, s));
      }
      const IkResult r = solve_arm_local(skeleton_, side_, target, swivel + elbow_disp, forearm_twist, out.arm);
      out.ik = r.status;
      break;
    }
    case InterpolationSpace::JointAngles: {
      const glm::vec4 a = angle_point(sec, s);
      glm::quat upper = from_joint_angles(glm::vec3(a));
      const JointLimits& el = skeleton_.limits[index(joints.elbow)];
      const float bend_max = side_ == Side::Left ? -el.min.y : el.max.y;
      const float flex = std::clamp(a.w, 0.0f, bend_max);
      const float tw = std::clamp(forearm_twist, el.min.x, el.max.x);
      const glm::vec3 bend_axis(0.0f, side_ == Side::Left ? -1.0f : 1.0f, 0.0f);
      out.arm.lower = glm::angleAxis(flex, bend_axis) * glm::angleAxis(tw, glm::vec3(1, 0, 0));
      glm::vec3 e, w;
      out.arm.upper = upper;
      arm_positions(skeleton_, side_, out.arm, e, w);
      // Elbow displacement: swing the whole arm about the shoulder–wrist axis,
      // which keeps the wrist where it is.
      const float wl = glm::length(w);
      if (wl > 1e-6f && elbow_disp != 0.0f) {
        const float outward = side_ == Side::Left ? 1.0f : -1.0f;
        upper = glm::angleAxis(outward * elbow_disp, w / wl) * upper;
      }
      const JointLimits& sl = skeleton_.limits[index(joints.shoulder)];
      out.arm.upper = within_limits(upper, sl, 0.0f) ? upper : clamp_to_limits(upper, sl);
      out.ik = IkStatus::Reached;
      break;
    }
  }
  arm_positions(skeleton_, side_, out.arm, out.elbow, out.wrist);

  // Wrist: flexion toward the palm is -Z for the left hand (palm down in the
  // T-pose), +Z for the right; the twist is a roll about the hand's X.
  const float flex_sign = side_ == Side::Left ? -1.0f : 1.0f;
  out.wrist_rotation = clamp_to_limits(from_joint_angles({wrist_twist, 0.0f, flex_sign * bend}),
                                       skeleton_.limits[index(joints.wrist)]);
  return out;
}

void ArmMotion::apply(const ArmSample& sample, Pose& pose, bool torso) const {
  const ArmJoints j = arm_joints(side_);
  pose.rotation[index(j.shoulder)] = sample.arm.upper;
  pose.rotation[index(j.elbow)] = sample.arm.lower;
  pose.rotation[index(j.wrist)] = sample.wrist_rotation;
  if (torso) {
    const glm::quat lift = glm::angleAxis(-0.25f * (sample.torso_squash - 1.0f), glm::vec3(1, 0, 0));
    pose.rotation[index(Joint::Spine1)] = lift;
    pose.rotation[index(Joint::Spine2)] = lift;
  }
}

}  // namespace vh::motion
