#include "vh/motion/ik.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "vh/base/angles.h"

namespace vh::motion {

namespace {

constexpr float kSwivelStep = 10.0f * kPi / 180.0f;  // coarse search step
constexpr int kSwivelSteps = 18;                      // ± 180°
constexpr int kBisections = 8;                        // refines the step to 0.04°

// One two-segment limb, described in its parent's frame.
struct Chain {
  float l1 = 0.0f, l2 = 0.0f;     // bone lengths, metres
  glm::vec3 rest_dir{1, 0, 0};    // upper bone direction at rest (parent frame)
  glm::vec3 bend_dir{0, 0, 1};    // where the lower bone swings when the joint flexes, at rest
  glm::vec3 ref{0, -1, 0};        // swivel 0 points the middle joint this way...
  glm::vec3 ref_up{0, 0, -1};     // ...or this way when the limb points along ref
  glm::vec3 ref_down{0, 0, 1};    // ...or this way when the limb points against ref
  float outward = 1.0f;           // sign turning a positive swivel away from the body
  float bend_min = 0.0f, bend_max = kPi;  // flexion range, radians
  JointLimits upper_limits;
  JointLimits lower_limits;
  glm::vec3 twist_axis{1, 0, 0};  // lower bone's own axis for twist (local)
};

// The arm's swivel references, which do not depend on the skeleton's size.
Chain arm_references(Side side) {
  Chain c;
  c.bend_dir = {0, 0, 1};
  // Elbow lowest; for a wrist (nearly) straight below or above the shoulder
  // "lowest" is undefined and the reference turns, over a wide cone so the
  // elbow does not whip round, to behind (hanging arm) or in front (raised).
  c.ref = {0, -1, 0};
  c.ref_up = {0, 0, -1};
  c.ref_down = {0, 0, 1};
  c.outward = side == Side::Left ? 1.0f : -1.0f;
  c.twist_axis = {1, 0, 0};
  return c;
}

Chain arm_chain(const Skeleton& s, Side side) {
  const ArmJoints j = arm_joints(side);
  Chain c = arm_references(side);
  const glm::vec3 upper = s.offset[index(j.elbow)];
  c.l1 = glm::length(upper);
  c.l2 = glm::length(s.offset[index(j.wrist)]);
  c.rest_dir = upper / c.l1;
  c.upper_limits = s.limits[index(j.shoulder)];
  c.lower_limits = s.limits[index(j.elbow)];
  // Flexion is about rest_dir × bend_dir: -Y for the left arm, +Y for the right.
  const bool left = side == Side::Left;
  const JointLimits& e = c.lower_limits;
  c.bend_max = left ? -e.min.y : e.max.y;
  c.bend_min = std::max(0.0f, left ? -e.max.y : e.min.y);
  return c;
}

Chain leg_chain(const Skeleton& s, Side side) {
  const LegJoints j = leg_joints(side);
  Chain c;
  const glm::vec3 upper = s.offset[index(j.knee)];
  c.l1 = glm::length(upper);
  c.l2 = glm::length(s.offset[index(j.ankle)]);
  c.rest_dir = upper / c.l1;
  c.bend_dir = {0, 0, -1};
  c.ref = {0, 0, 1};        // knee ahead
  c.ref_up = {0, 1, 0};     // foot straight ahead of the hip: knee up
  c.ref_down = {0, -1, 0};  // foot straight behind: knee down
  c.outward = side == Side::Left ? -1.0f : 1.0f;
  c.upper_limits = s.limits[index(j.hip)];
  c.lower_limits = s.limits[index(j.knee)];
  c.bend_max = c.lower_limits.max.x;
  c.bend_min = std::max(0.0f, c.lower_limits.min.x);
  c.twist_axis = {0, 1, 0};
  return c;
}

// Rotation taking the orthonormal pair (a, c) onto (u, w).
glm::quat frame_rotation(glm::vec3 a, glm::vec3 c, glm::vec3 u, glm::vec3 w) {
  const glm::mat3 from(a, glm::cross(c, a), c);
  const glm::mat3 to(u, glm::cross(w, u), w);
  return glm::normalize(glm::quat_cast(to * glm::transpose(from)));
}

float limit_violation(const glm::quat& q, const JointLimits& l) {
  if (within_limits(q, l, 0.0f)) return 0.0f;  // the common case, told without std::atan2
  const glm::vec3 a = joint_angles(q);
  float v = 0.0f;
  for (int k = 0; k < 3; ++k) v += std::max(0.0f, l.min[k] - a[k]) + std::max(0.0f, a[k] - l.max[k]);
  return v;
}

struct Frame {
  glm::vec3 n, r, b;  // axis (root → end), swivel reference, and n × r scaled by outward
};

Frame swivel_frame(const Chain& c, glm::vec3 n) {
  const float along = glm::dot(n, c.ref);
  const float w = glm::smoothstep(0.6f, 0.995f, std::abs(along));
  const glm::vec3 fallback = along > 0.0f ? c.ref_up : c.ref_down;
  glm::vec3 r = glm::mix(c.ref, fallback, w);
  r -= glm::dot(r, n) * n;
  const float len = glm::length(r);
  // The blend keeps r away from n except for a reference exactly along the
  // fallback, which the chains above never have; guard anyway.
  r = len > 1e-6f ? r / len : glm::normalize(glm::cross(n, glm::vec3(0.3f, 0.5f, 0.8f)));
  return {n, r, c.outward * glm::cross(n, r)};
}

struct Candidate {
  glm::quat upper, lower;
  glm::vec3 elbow, end;
};

// The limb posed for a wrist on the axis at distance d, with swivel phi.
Candidate pose_for(const Chain& c, const Frame& f, float d, float bend, float phi, float twist) {
  const float cos_a = std::clamp((c.l1 * c.l1 + d * d - c.l2 * c.l2) / (2.0f * c.l1 * d), -1.0f, 1.0f);
  const float sin_a = std::sqrt(std::max(0.0f, 1.0f - cos_a * cos_a));
  const glm::vec3 e_dir = std::cos(phi) * f.r + std::sin(phi) * f.b;
  const glm::vec3 u = cos_a * f.n + sin_a * e_dir;
  // In the arm's plane, perpendicular to u, on the side the lower bone bends to.
  const glm::vec3 w = glm::normalize(sin_a * f.n - cos_a * e_dir);
  Candidate k;
  k.upper = frame_rotation(c.rest_dir, c.bend_dir, glm::normalize(u), w);
  const glm::vec3 bend_axis = glm::cross(c.rest_dir, c.bend_dir);
  k.lower = glm::angleAxis(bend, bend_axis) * glm::angleAxis(twist, c.twist_axis);
  k.elbow = u * c.l1;
  k.end = k.elbow + (std::cos(bend) * u + std::sin(bend) * w) * c.l2;
  return k;
}

IkResult solve_chain(const Chain& c, const glm::vec3& target, float swivel, float twist,
                     LimbRotations& out) {
  IkResult res;
  const float dist = glm::length(target);
  const glm::vec3 n = dist > 1e-6f ? target / dist : glm::normalize(c.rest_dir + c.bend_dir);
  const float d_min = std::sqrt(c.l1 * c.l1 + c.l2 * c.l2 + 2.0f * c.l1 * c.l2 * std::cos(c.bend_max));
  const float d_far = std::sqrt(c.l1 * c.l1 + c.l2 * c.l2 + 2.0f * c.l1 * c.l2 * std::cos(c.bend_min));
  float d = dist;
  if (d > d_far) {
    d = d_far;
    res.status = IkStatus::OutOfReach;
  } else if (d < d_min) {
    d = d_min;
    res.status = IkStatus::OutOfReach;
  }
  const float cos_b = std::clamp((d * d - c.l1 * c.l1 - c.l2 * c.l2) / (2.0f * c.l1 * c.l2), -1.0f, 1.0f);
  const float bend = std::clamp(std::acos(cos_b), c.bend_min, c.bend_max);
  const float tw = std::clamp(twist, c.lower_limits.min.x, c.lower_limits.max.x);
  const Frame f = swivel_frame(c, n);

  Candidate best = pose_for(c, f, d, bend, swivel, tw);
  float best_phi = swivel;
  float best_violation = limit_violation(best.upper, c.upper_limits);
  if (best_violation > 0.0f) {
    // Walk outward on both sides in coarse steps; at the first feasible step,
    // bisect back to the edge of the feasible range, so the swivel used moves
    // continuously as the target does. Keep the least-violating pose in case
    // nothing is feasible.
    float nearest = -1.0f;  // |phi - swivel| of the best feasible edge so far
    for (float sign : {1.0f, -1.0f}) {
      float outside = swivel;
      for (int k = 1; k <= kSwivelSteps; ++k) {
        const float step = static_cast<float>(k) * kSwivelStep;
        if (nearest >= 0.0f && step - kSwivelStep >= nearest) break;  // cannot beat the other side
        const float phi = swivel + sign * step;
        Candidate cand = pose_for(c, f, d, bend, phi, tw);
        const float v = limit_violation(cand.upper, c.upper_limits);
        if (v > 0.0f) {
          if (nearest < 0.0f && v < best_violation) {
            best = cand;
            best_phi = phi;
            best_violation = v;
          }
          outside = phi;
          continue;
        }
        float inside = phi;
        for (int b = 0; b < kBisections; ++b) {
          const float mid = 0.5f * (inside + outside);
          Candidate m = pose_for(c, f, d, bend, mid, tw);
          if (limit_violation(m.upper, c.upper_limits) > 0.0f) {
            outside = mid;
          } else {
            inside = mid;
            cand = m;
          }
        }
        const float dist = std::abs(inside - swivel);
        if (nearest < 0.0f || dist < nearest) {
          nearest = dist;
          best = cand;
          best_phi = inside;
          best_violation = 0.0f;
        }
        break;
      }
    }
  }
  res.swivel = best_phi;
  res.swivel_adjusted = best_phi != swivel;
  if (best_violation > 0.0f) {
    // No swivel fits: clamp the shoulder and report where the wrist ends up.
    best.upper = clamp_to_limits(best.upper, c.upper_limits);
    const glm::vec3 u = best.upper * c.rest_dir;
    best.elbow = u * c.l1;
    best.end = best.elbow + best.upper * (best.lower * c.rest_dir) * c.l2;
    res.status = IkStatus::LimitReached;
  }
  out.upper = best.upper;
  out.lower = best.lower;
  res.elbow = best.elbow;
  res.end = best.end;
  res.error = glm::length(target - best.end);
  return res;
}

glm::quat heading_of(const glm::quat& q) {
  glm::vec3 fwd = q * glm::vec3(0, 0, 1);
  fwd.y = 0.0f;
  if (glm::length(fwd) < 1e-6f) return glm::quat(1, 0, 0, 0);
  return glm::angleAxis(vh::heading_of(fwd), glm::vec3(0, 1, 0));
}

}  // namespace

ArmJoints arm_joints(Side side) {
  if (side == Side::Left) return {Joint::LeftShoulder, Joint::LeftArm, Joint::LeftForeArm, Joint::LeftHand};
  return {Joint::RightShoulder, Joint::RightArm, Joint::RightForeArm, Joint::RightHand};
}

LegJoints leg_joints(Side side) {
  if (side == Side::Left) return {Joint::LeftUpLeg, Joint::LeftLeg, Joint::LeftFoot, Joint::LeftToeBase};
  return {Joint::RightUpLeg, Joint::RightLeg, Joint::RightFoot, Joint::RightToeBase};
}

const char* ik_status_name(IkStatus s) {
  switch (s) {
    case IkStatus::Reached: return "reached";
    case IkStatus::OutOfReach: return "out of reach";
    case IkStatus::LimitReached: return "joint limit";
  }
  return "";
}

IkResult solve_arm_local(const Skeleton& skeleton, Side side, const glm::vec3& target, float swivel,
                         float forearm_twist, LimbRotations& out) {
  return solve_chain(arm_chain(skeleton, side), target, swivel, forearm_twist, out);
}

void arm_positions(const Skeleton& skeleton, Side side, const LimbRotations& rot, glm::vec3& elbow,
                   glm::vec3& wrist) {
  const ArmJoints j = arm_joints(side);
  elbow = rot.upper * skeleton.offset[index(j.elbow)];
  wrist = elbow + rot.upper * (rot.lower * skeleton.offset[index(j.wrist)]);
}

float swivel_of(Side side, const glm::vec3& wrist, const glm::vec3& elbow) {
  const Chain c = arm_references(side);
  const float len = glm::length(wrist);
  if (len < 1e-6f) return 0.0f;
  const Frame f = swivel_frame(c, wrist / len);
  const glm::vec3 e = elbow - glm::dot(elbow, f.n) * f.n;
  return std::atan2(glm::dot(e, f.b), glm::dot(e, f.r));
}

IkResult solve_arm(const Skeleton& skeleton, Side side, const WorldPose& world, const glm::vec3& target,
                   float swivel, Pose& pose, std::optional<glm::quat> hand_orientation) {
  const ArmJoints j = arm_joints(side);
  const glm::quat qc = world.orientation[index(j.clavicle)];
  const glm::vec3 s = world.position[index(j.shoulder)];
  const glm::quat inv = glm::conjugate(qc);
  const float twist = joint_angles(pose.rotation[index(j.elbow)]).x;
  LimbRotations rot;
  IkResult res = solve_arm_local(skeleton, side, inv * (target - s), swivel, twist, rot);
  pose.rotation[index(j.shoulder)] = rot.upper;
  pose.rotation[index(j.elbow)] = rot.lower;
  if (hand_orientation) {
    const glm::quat local = glm::conjugate(qc * rot.upper * rot.lower) * *hand_orientation;
    pose.rotation[index(j.wrist)] = clamp_to_limits(local, skeleton.limits[index(j.wrist)]);
  }
  res.elbow = s + qc * res.elbow;
  res.end = s + qc * res.end;
  return res;
}

IkResult solve_leg(const Skeleton& skeleton, Side side, const WorldPose& world, const glm::vec3& target,
                   float swivel, Pose& pose, std::optional<glm::quat> foot_orientation) {
  const LegJoints j = leg_joints(side);
  const glm::quat qh = world.orientation[index(Joint::Hips)];
  const glm::vec3 h = world.position[index(j.hip)];
  LimbRotations rot;
  IkResult res = solve_chain(leg_chain(skeleton, side), glm::conjugate(qh) * (target - h), swivel, 0.0f, rot);
  pose.rotation[index(j.hip)] = rot.upper;
  pose.rotation[index(j.knee)] = rot.lower;
  const glm::quat desired = foot_orientation ? *foot_orientation : heading_of(qh);
  const glm::quat local = glm::conjugate(qh * rot.upper * rot.lower) * desired;
  pose.rotation[index(j.ankle)] = clamp_to_limits(local, skeleton.limits[index(j.ankle)]);
  res.elbow = h + qh * res.elbow;
  res.end = h + qh * res.end;
  return res;
}

}  // namespace vh::motion
