#include "vh/motion/skeleton.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "vh/base/angles.h"

namespace vh::motion {

namespace {

constexpr float kDeg = kDegToRad;

constexpr std::array<const char*, kJointCount> kNames = {
    "Hips",         "Spine",       "Spine1",       "Spine2",      "Neck",
    "Head",         "LeftEye",     "RightEye",     "LeftShoulder", "LeftArm",
    "LeftForeArm",  "LeftHand",    "RightShoulder", "RightArm",   "RightForeArm",
    "RightHand",    "LeftUpLeg",   "LeftLeg",      "LeftFoot",    "LeftToeBase",
    "RightUpLeg",   "RightLeg",    "RightFoot",    "RightToeBase", "Jaw",
    "LeftEyelid",   "RightEyelid"};

JointLimits deg_limits(float xmin, float xmax, float ymin, float ymax, float zmin, float zmax) {
  return JointLimits{glm::vec3(xmin, ymin, zmin) * kDeg, glm::vec3(xmax, ymax, zmax) * kDeg};
}

// Mirroring through the body's mid-sagittal plane (x -> -x) keeps rotations
// about X and negates those about Y and Z.
JointLimits mirrored(const JointLimits& l) {
  return JointLimits{glm::vec3(l.min.x, -l.max.y, -l.max.z), glm::vec3(l.max.x, -l.min.y, -l.min.z)};
}

glm::vec3 mirrored(const glm::vec3& v) { return glm::vec3(-v.x, v.y, v.z); }

float clampf(float v, float lo, float hi) { return std::min(std::max(v, lo), hi); }

}  // namespace

const char* joint_name(Joint j) {
  const auto i = index(j);
  return i < kJointCount ? kNames[i] : "";
}

// Proportions: Drillis & Contini (1966), "Body segment parameters", as tabulated
// by D. A. Winter, Biomechanics and Motor Control of Human Movement (4th ed.,
// Fig. 4.1), fractions of standing height H:
//   shoulder (acromion) height 0.818, chin 0.870, eyes 0.936, hip (greater
//   trochanter) 0.530, knee 0.285, ankle 0.039; upper arm 0.186, forearm 0.146,
//   hand 0.108, thigh 0.245, shank 0.246, foot length 0.152, head (chin to
//   crown) 0.130.
// The lateral positions are our choice, from typical adult joint-centre
// spacing: glenohumeral centres ±0.10 H (narrower than Winter's 0.259 H
// shoulder breadth, which is measured over the deltoids), hip joint centres
// ±0.05 H, eyes ±0.018 H (interpupillary ≈ 63 mm at 1.75 m).
// Vertically the chain floor → ankle → knee → hip → shoulder → chin → crown adds
// up to exactly H: 0.039 + 0.246 + 0.245 + 0.288 + 0.052 + 0.130 = 1.000.
Skeleton Skeleton::humanoid(float height_m) {
  if (!(height_m > 0.5f && height_m < 2.5f)) {
    throw std::invalid_argument("Skeleton::humanoid: height must be in (0.5, 2.5) m");
  }
  const float h = height_m;
  Skeleton s;
  s.height = h;
  auto set = [&](Joint j, Joint parent, glm::vec3 offset_frac) {
    s.parent[index(j)] = parent == Joint::Count ? -1 : static_cast<int>(index(parent));
    s.offset[index(j)] = offset_frac * h;
  };
  const Joint none = Joint::Count;

  // Trunk: Hips at hip-joint height, the spine split in four up to the base of
  // the neck at shoulder height (0.818 H).
  set(Joint::Hips, none, {0.0f, 0.530f, 0.0f});
  set(Joint::Spine, Joint::Hips, {0.0f, 0.060f, -0.005f});
  set(Joint::Spine1, Joint::Spine, {0.0f, 0.075f, 0.0f});
  set(Joint::Spine2, Joint::Spine1, {0.0f, 0.075f, 0.005f});
  set(Joint::Neck, Joint::Spine2, {0.0f, 0.078f, -0.010f});
  set(Joint::Head, Joint::Neck, {0.0f, 0.052f, 0.010f});  // skull base, chin level 0.870 H
  set(Joint::LeftEye, Joint::Head, {0.018f, 0.066f, 0.045f});  // eye height 0.936 H
  set(Joint::RightEye, Joint::Head, {-0.018f, 0.066f, 0.045f});
  // The jaw hinges in front of the ear, below eye level (0.915 H) and behind
  // the chin; the upper lids pivot about the eyes' centres.
  set(Joint::Jaw, Joint::Head, {0.0f, 0.045f, -0.010f});
  set(Joint::LeftEyelid, Joint::Head, {0.018f, 0.066f, 0.045f});
  set(Joint::RightEyelid, Joint::Head, {-0.018f, 0.066f, 0.045f});

  // Arms (left along +X). The clavicle root sits on the upper chest; the
  // shoulder joint is at acromion height.
  const glm::vec3 clavicle{0.020f, 0.068f, 0.0f};             // from Spine2, y = 0.808 H
  const glm::vec3 shoulder{0.080f, 0.010f, 0.0f};             // to glenohumeral, x = 0.10 H
  const glm::vec3 upper_arm{0.186f, 0.0f, 0.0f};
  const glm::vec3 forearm{0.146f, 0.0f, 0.0f};
  set(Joint::LeftShoulder, Joint::Spine2, clavicle);
  set(Joint::LeftArm, Joint::LeftShoulder, shoulder);
  set(Joint::LeftForeArm, Joint::LeftArm, upper_arm);
  set(Joint::LeftHand, Joint::LeftForeArm, forearm);
  set(Joint::RightShoulder, Joint::Spine2, mirrored(clavicle));
  set(Joint::RightArm, Joint::RightShoulder, mirrored(shoulder));
  set(Joint::RightForeArm, Joint::RightArm, mirrored(upper_arm));
  set(Joint::RightHand, Joint::RightForeArm, mirrored(forearm));

  // Legs: thigh 0.245 H, shank 0.246 H, ankle 0.039 H above the floor; the
  // ball of the foot 0.065 H ahead of the ankle, 0.019 H above the floor.
  const glm::vec3 hip{0.050f, 0.0f, 0.0f};
  const glm::vec3 thigh{0.0f, -0.245f, 0.0f};
  const glm::vec3 shank{0.0f, -0.246f, 0.0f};
  const glm::vec3 foot{0.0f, -0.020f, 0.065f};
  set(Joint::LeftUpLeg, Joint::Hips, hip);
  set(Joint::LeftLeg, Joint::LeftUpLeg, thigh);
  set(Joint::LeftFoot, Joint::LeftLeg, shank);
  set(Joint::LeftToeBase, Joint::LeftFoot, foot);
  set(Joint::RightUpLeg, Joint::Hips, mirrored(hip));
  set(Joint::RightLeg, Joint::RightUpLeg, thigh);
  set(Joint::RightFoot, Joint::RightLeg, shank);
  set(Joint::RightToeBase, Joint::RightFoot, foot);

  s.head_length = 0.130f * h;
  s.hand_length = 0.108f * h;
  s.toe_length = 0.040f * h;
  s.eye_radius = 0.0069f * h;  // 24 mm eyeball at 1.75 m

  // Limits (degrees, left side; the right side is mirrored). Ranges are adult
  // active ranges of motion (AAOS, Greene & Heckman 1994) rounded, expressed
  // relative to the T-pose. Arms: +z raises, -y swings forward; legs: -x
  // flexes the hip forward, +x bends the knee back; spine: +x bends forward.
  auto lim = [&](Joint j, JointLimits l) { s.limits[index(j)] = l; };
  lim(Joint::Hips, deg_limits(-180, 180, -180, 180, -180, 180));
  lim(Joint::Spine, deg_limits(-20, 35, -25, 25, -20, 20));
  lim(Joint::Spine1, deg_limits(-20, 35, -25, 25, -20, 20));
  lim(Joint::Spine2, deg_limits(-20, 35, -25, 25, -20, 20));
  lim(Joint::Neck, deg_limits(-30, 40, -40, 40, -25, 25));
  lim(Joint::Head, deg_limits(-35, 35, -45, 45, -25, 25));
  lim(Joint::LeftEye, deg_limits(-45, 45, -45, 45, -5, 5));
  lim(Joint::RightEye, mirrored(deg_limits(-45, 45, -45, 45, -5, 5)));
  // Jaw: opens (+x, the chin down) up to 30° (≈ 50 mm between the incisors),
  // a little protrusion back. Lids: from raised with an upward look (-x) to
  // shut over the cornea (+x).
  lim(Joint::Jaw, deg_limits(-2, 30, -5, 5, -5, 5));
  lim(Joint::LeftEyelid, deg_limits(-30, 90, -2, 2, -2, 2));
  lim(Joint::RightEyelid, deg_limits(-30, 90, -2, 2, -2, 2));

  // Clavicle: elevation 30 / depression 10 (z), protraction/retraction (y).
  const JointLimits clav = deg_limits(-10, 10, -20, 20, -10, 30);
  // Humerus: external rotation 100 (-x: a forward-bent forearm turns up) /
  // internal 70, measured from the T-pose with the elbow bending forward;
  // horizontal flexion 135 forward / 45 back (y); elevation from the arm at
  // the side (-95) to overhead (+95) (z).
  const JointLimits arm = deg_limits(-100, 70, -135, 45, -95, 95);
  // Elbow: flexion 150 forward (y), forearm supination 85 (-x) / pronation 80.
  const JointLimits elbow = deg_limits(-85, 80, -150, 5, -5, 5);
  // Wrist: flexion 80 (-z) / extension 70, radial 20 (-y) / ulnar 35 deviation,
  // a small roll (x) for the residual distal twist.
  const JointLimits wrist = deg_limits(-25, 25, -20, 35, -80, 70);
  lim(Joint::LeftShoulder, clav);
  lim(Joint::LeftArm, arm);
  lim(Joint::LeftForeArm, elbow);
  lim(Joint::LeftHand, wrist);
  lim(Joint::RightShoulder, mirrored(clav));
  lim(Joint::RightArm, mirrored(arm));
  lim(Joint::RightForeArm, mirrored(elbow));
  lim(Joint::RightHand, mirrored(wrist));

  // Hip: flexion 120 (-x) / extension 20, rotation ±40 (y), abduction 45 (+z)
  // / adduction 25. Knee: flexion 150 (+x). Ankle: dorsiflexion 20 (-x) /
  // plantarflexion 50, inversion 30 (-z) / eversion 20. Toes: extension 60.
  const JointLimits hipl = deg_limits(-120, 20, -40, 40, -25, 45);
  const JointLimits knee = deg_limits(0, 150, -10, 10, -3, 3);
  const JointLimits ankle = deg_limits(-20, 50, -20, 20, -30, 20);
  const JointLimits toe = deg_limits(-60, 30, -5, 5, -5, 5);
  lim(Joint::LeftUpLeg, hipl);
  lim(Joint::LeftLeg, knee);
  lim(Joint::LeftFoot, ankle);
  lim(Joint::LeftToeBase, toe);
  lim(Joint::RightUpLeg, mirrored(hipl));
  lim(Joint::RightLeg, mirrored(knee));
  lim(Joint::RightFoot, mirrored(ankle));
  lim(Joint::RightToeBase, mirrored(toe));
  return s;
}

Pose rest_pose(const Skeleton& skeleton) {
  Pose p;
  p.root = skeleton.offset[index(Joint::Hips)];
  return p;
}

void forward_kinematics(const Skeleton& skeleton, const Pose& pose, WorldPose& out) {
  out.position[0] = pose.root;
  out.orientation[0] = pose.rotation[0];
  for (std::size_t i = 1; i < kJointCount; ++i) {
    const auto p = static_cast<std::size_t>(skeleton.parent[i]);
    out.position[i] = out.position[p] + out.orientation[p] * skeleton.offset[i];
    out.orientation[i] = out.orientation[p] * pose.rotation[i];
  }
}

namespace {

// The terms of a unit quaternion's rotation matrix that its joint angles are
// read from. With q = Ry(y) Rz(z) Rx(x): M10 = sin z, (M11, M12) = cos z
// (cos x, -sin x), (M00, M20) = cos z (cos y, -sin y); M02, M22 give y at
// gimbal lock.
struct AngleTerms {
  float sz, m00, m20, m11, m12, m02, m22;
};

AngleTerms angle_terms(const glm::quat& n) {
  const glm::mat3 m = glm::mat3_cast(n);  // column-major: m[col][row]
  return {clampf(m[0][1], -1.0f, 1.0f), m[0][0], m[0][2], m[1][1], m[2][1], m[2][0], m[2][2]};
}

bool gimbal_locked(const AngleTerms& t) { return std::abs(t.sz) > 0.99999f; }

glm::vec3 angles_of(const AngleTerms& t) {
  const float z = std::asin(t.sz);
  // Gimbal lock: x and y rotate about the same axis; put it all in y.
  if (gimbal_locked(t)) return {0.0f, std::atan2(t.m02, t.m22), z};
  return {std::atan2(-t.m12, t.m11), std::atan2(-t.m20, t.m00), z};
}

// atan2 to within 2e-6 rad (a minimax polynomial for atan on [0, 1]), and
// without branches: the joints' signs and octants vary call to call.
float rough_atan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float hi = std::max(std::max(ax, ay), std::numeric_limits<float>::min());
  const float t = std::min(ax, ay) / hi, t2 = t * t;
  const float a = t * (0.99997726f +
                       t2 * (-0.33262347f + t2 * (0.19354346f + t2 * (-0.11643287f + t2 * (0.05265332f - t2 * 0.01172120f)))));
  const float octant = ay > ax ? 1.57079633f - a : a;
  return std::copysign(x < 0.0f ? 3.14159265f - octant : octant, y);
}

// True when the joint angles are surely within the limits: read with
// rough_atan2, at least kSureMargin inside every limit (far more than that
// estimate's error, so std::atan2 and std::asin would find them inside too).
// False near gimbal lock, where the estimate of z loses precision.
constexpr float kSureMargin = 1e-3f;
bool surely_within(const AngleTerms& t, const JointLimits& l) {
  if (std::abs(t.sz) > 0.999f) return false;
  const float cz = std::sqrt(1.0f - t.sz * t.sz);
  const glm::vec3 a{rough_atan2(-t.m12, t.m11), rough_atan2(-t.m20, t.m00), rough_atan2(t.sz, cz)};
  return glm::all(glm::greaterThanEqual(a, l.min + kSureMargin)) && glm::all(glm::lessThanEqual(a, l.max - kSureMargin));
}

// n, or -n: the one from_joint_angles gives for n's joint angles (gimbal
// lock aside). Its w has the sign of cos(x/2) cos(y/2) cos(z/2) - sin(x/2)
// sin(y/2) sin(z/2); the half-angle cosines are >= 0 (|x|, |y| <= pi, |z| <=
// pi/2), so that is the sign of 1 - tan(x/2) tan(y/2) tan(z/2), with tan(x/2)
// = -M12 / (cos z + M11), tan(y/2) = -M20 / (cos z + M00) and tan(z/2) =
// sin z / (1 + cos z), every denominator >= 0.
glm::quat as_from_angles(const glm::quat& n, const AngleTerms& t) {
  const float cz = std::sqrt(std::max(0.0f, 1.0f - t.sz * t.sz));
  const float den = (cz + t.m11) * (cz + t.m00) * (1.0f + cz);
  const float num = t.m12 * t.m20 * t.sz;
  return (den >= num) == (n.w >= 0.0f) ? n : -n;
}

}  // namespace

glm::vec3 joint_angles(const glm::quat& q) { return angles_of(angle_terms(glm::normalize(q))); }

glm::quat from_joint_angles(const glm::vec3& a) {
  // Ry(y) · Rz(z) · Rx(x) with the products' zero terms left out (the same
  // values as multiplying the three quaternions in full).
  const float cx = std::cos(0.5f * a.x), sx = std::sin(0.5f * a.x);
  const float cy = std::cos(0.5f * a.y), sy = std::sin(0.5f * a.y);
  const float cz = std::cos(0.5f * a.z), sz = std::sin(0.5f * a.z);
  const float w = cy * cz, x = sy * sz, y = sy * cz, z = cy * sz;  // Ry · Rz
  return glm::quat(w * cx - x * sx, w * sx + x * cx, y * cx + z * sx, z * cx - y * sx);
}

glm::quat clamp_to_limits(const glm::quat& q, const JointLimits& limits) {
  // A rotation within its limits stays as it is (as from_joint_angles would
  // give it back); only one outside is rebuilt from its clamped angles.
  const glm::quat n = glm::normalize(q);
  const AngleTerms t = angle_terms(n);
  if (surely_within(t, limits)) return as_from_angles(n, t);
  const glm::vec3 a = angles_of(t);
  const glm::vec3 clamped = glm::clamp(a, limits.min, limits.max);
  if (gimbal_locked(t) || clamped != a) return from_joint_angles(clamped);
  return as_from_angles(n, t);
}

bool within_limits(const glm::quat& q, const JointLimits& limits, float tolerance) {
  const AngleTerms t = angle_terms(glm::normalize(q));
  if (tolerance >= 0.0f && surely_within(t, limits)) return true;
  const glm::vec3 a = angles_of(t);
  for (int k = 0; k < 3; ++k) {
    if (a[k] < limits.min[k] - tolerance || a[k] > limits.max[k] + tolerance) return false;
  }
  return true;
}

std::vector<world::Capsule> body_capsules(const Skeleton& skeleton, const WorldPose& pose) {
  std::vector<world::Capsule> c;
  body_capsules(skeleton, pose, c);
  return c;
}

void body_capsules(const Skeleton& skeleton, const WorldPose& pose, std::vector<world::Capsule>& c) {
  const float h = skeleton.height;
  const auto& p = pose.position;
  const auto& o = pose.orientation;
  auto at = [&](Joint j) { return p[index(j)]; };
  // A point in joint j's frame, offset by a fraction of height.
  auto local = [&](Joint j, glm::vec3 frac) { return p[index(j)] + o[index(j)] * (frac * h); };
  // Written in place: the buffer is sized once for all of them.
  constexpr std::size_t kCapsules = 23;
  c.resize(kCapsules);
  std::size_t n = 0;
  auto add = [&](glm::vec3 a, glm::vec3 b, float radius_frac) {
    c[n++] = world::Capsule{a, b, radius_frac * h};
  };
  // Radii are half the typical segment breadths (Winter, Table 4.1 circumferences
  // / 2π), e.g. chest depth ≈ 0.13 H, thigh ≈ 0.08 H, upper arm ≈ 0.05 H.
  add(at(Joint::LeftUpLeg), at(Joint::RightUpLeg), 0.060f);  // pelvis
  add(at(Joint::Hips), at(Joint::Spine), 0.070f);
  add(at(Joint::Spine), at(Joint::Spine1), 0.070f);
  add(at(Joint::Spine1), at(Joint::Spine2), 0.075f);
  add(at(Joint::Spine2), local(Joint::Spine2, {0.0f, 0.055f, 0.0f}), 0.075f);  // chest
  add(at(Joint::LeftShoulder), at(Joint::LeftArm), 0.030f);
  add(at(Joint::RightShoulder), at(Joint::RightArm), 0.030f);
  add(at(Joint::Neck), at(Joint::Head), 0.030f);
  // Head: a short vertical capsule, chin (Head joint) to crown, radius 0.05 H.
  const float head_r = 0.050f;
  const float crown = skeleton.head_length / h;
  add(local(Joint::Head, {0.0f, 0.030f, 0.012f}), local(Joint::Head, {0.0f, crown - head_r, 0.012f}),
      head_r);
  for (int side = 0; side < 2; ++side) {
    const bool left = side == 0;
    const float sx = left ? 1.0f : -1.0f;
    const Joint arm = left ? Joint::LeftArm : Joint::RightArm;
    const Joint fore = left ? Joint::LeftForeArm : Joint::RightForeArm;
    const Joint hand = left ? Joint::LeftHand : Joint::RightHand;
    const Joint up = left ? Joint::LeftUpLeg : Joint::RightUpLeg;
    const Joint leg = left ? Joint::LeftLeg : Joint::RightLeg;
    const Joint foot = left ? Joint::LeftFoot : Joint::RightFoot;
    const Joint toe = left ? Joint::LeftToeBase : Joint::RightToeBase;
    add(at(arm), at(fore), 0.026f);
    add(at(fore), at(hand), 0.021f);
    const float hand_r = 0.015f;
    add(at(hand), local(hand, {sx * (skeleton.hand_length / h - hand_r), 0.0f, 0.0f}), hand_r);
    add(at(up), at(leg), 0.040f);
    add(at(leg), at(foot), 0.030f);
    // Foot: heel (below and behind the ankle, resting on the floor) to the ball.
    const float foot_r = 0.020f;
    add(local(foot, {0.0f, foot_r - 0.039f, -0.025f}), at(toe), foot_r);
    add(at(toe), local(toe, {0.0f, 0.0f, skeleton.toe_length / h - 0.015f}), 0.015f);
  }
  assert(n == kCapsules);
}

}  // namespace vh::motion
