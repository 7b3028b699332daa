#include "vh/motion/pose_job.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "vh/base/angles.h"
#include "vh/motion/ik.h"
#include "vh/motion/pose_layers.h"

namespace vh::motion {
namespace {

// Relaxed arms: the T-pose's upper arms lowered this far (radians) toward the sides.
constexpr float kArmsDown = 1.3f;
// The head's gaze share is spread over neck and head in this proportion: at
// GazeNet's largest head turn (75°) the Head turns 45° and the Neck 30°, each
// within its limits.
constexpr float kNeckShare = 0.4f;
// The face. The upper lid follows the eye's vertical turn (lid–eye
// coordination: Becker & Fuchs 1988, about 0.8 of it) and shuts by turning
// down over the cornea to kLidShut about the eye's centre, where the lid's
// edge (at 25° above the eye's axis when open, body_mesh.h) passes 55°
// below it. The jaw opens up to kJawOpen at jaw_open = 1, about 40 mm between
// the incisors (speech uses the first third or so).
constexpr float kLidFollow = 0.8f;
constexpr float kLidShut = 80.0f * kDegToRad;
constexpr float kJawOpen = 25.0f * kDegToRad;

glm::quat yaw_pitch(float yaw, float pitch) {
  // Yaw about +Y (left positive), then pitch about the turned +X (up positive).
  return glm::angleAxis(yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(-pitch, glm::vec3(1, 0, 0));
}

bool finite(float v) { return std::isfinite(v); }

}  // namespace

void apply_lean(Pose& pose, float lean) {
  // People bend mostly at the hips: the pelvis tips forward over the legs,
  // which keep their place, and the spine curves the rest of the way.
  // Positive rotation about +X tips +Y (up) towards +Z (forward).
  constexpr float kHipShare = 0.7f;
  const glm::vec3 x{1.0f, 0.0f, 0.0f};
  glm::quat hip = glm::angleAxis(kHipShare * lean, x);
  pose.rotation[index(Joint::Hips)] = pose.rotation[index(Joint::Hips)] * hip;
  for (Joint leg : {Joint::LeftUpLeg, Joint::RightUpLeg})
    pose.rotation[index(leg)] = glm::inverse(hip) * pose.rotation[index(leg)];
  glm::quat spine = glm::angleAxis((1.0f - kHipShare) * lean / 3.0f, x);
  for (Joint j : {Joint::Spine, Joint::Spine1, Joint::Spine2})
    pose.rotation[index(j)] = pose.rotation[index(j)] * spine;
}

namespace {

// Most the knees soften (hip-to-ankle distance below the leg's length) in a
// full lean, and the lean at which they have: about 20° of knee flexion.
constexpr float kSoftKnee = 0.015f;
constexpr float kSoftKneeLean = 0.5f;
// The pelvis takes back this share of the centre of mass's forward travel in
// a bend: the rest carries it toward the balls of the feet, as a person
// leaning over a table shifts weight forward, well inside the support.
constexpr float kBalanceShare = 0.6f;
// Passes of the pelvis shift (each moves the pelvis by what is left of the
// centre of mass's shift; the legs' share makes it converge geometrically).
constexpr int kBalancePasses = 3;

// Centre of mass of trunk, head and legs (Winter, Table 4.1: mass fractions
// and centre positions from the proximal joint), world frame.
glm::vec3 body_centre(const WorldPose& w) {
  struct Seg {
    Joint a, b;
    float mass, along;
  };
  static constexpr Seg kSegs[] = {
      {Joint::Hips, Joint::Neck, 0.497f, 0.5f},         {Joint::Neck, Joint::Head, 0.081f, 1.0f},
      {Joint::LeftUpLeg, Joint::LeftLeg, 0.1f, 0.433f},  {Joint::RightUpLeg, Joint::RightLeg, 0.1f, 0.433f},
      {Joint::LeftLeg, Joint::LeftFoot, 0.0465f, 0.433f}, {Joint::RightLeg, Joint::RightFoot, 0.0465f, 0.433f},
  };
  glm::vec3 sum{0.0f};
  float mass = 0.0f;
  for (const Seg& s : kSegs) {
    const glm::vec3 a = w.position[index(s.a)], b = w.position[index(s.b)];
    sum += s.mass * (a + s.along * (b - a));
    mass += s.mass;
  }
  return sum / mass;
}

}  // namespace

float eased_weight(float w) {
  const float x = std::clamp(w, 0.0f, 1.0f);
  return x * x * (3.0f - 2.0f * x);
}

namespace {

// Seated, the hip joints are this far (× height) above the seat: the
// ischial tuberosities and the flesh under them (about 8 cm in an adult).
constexpr float kSeatToHip = 0.05f;
// Seated, the pelvis is this share of the thigh's length behind the ankles:
// the shins near vertical, the knees bent about 85°.
constexpr float kSeatBack = 0.95f;
// Seated hands rest on the thighs this share of the way from hip to knee,
// a little above the thigh's line (× height) and out from its middle (m).
constexpr float kThighRest = 0.7f;
constexpr float kThighTop = 0.045f;
constexpr float kHandsOut = 0.06f;

glm::vec3 facing_of(const WorldPose& w) {
  glm::vec3 fwd = w.orientation[index(Joint::Hips)] * glm::vec3(0.0f, 0.0f, 1.0f);
  fwd.y = 0.0f;
  return glm::length(fwd) > 1e-6f ? glm::normalize(fwd) : glm::vec3(0.0f, 0.0f, 1.0f);
}

}  // namespace

float seat_travel(const Skeleton& s) { return kSeatBack * glm::length(s.offset[index(Joint::LeftLeg)]); }

void apply_sit(const Skeleton& s, Pose& p, const glm::vec3& floor, float sit, float seat_height) {
  if (sit <= 0.0f) return;
  const float u = std::min(sit, 1.0f);
  WorldPose standing;
  forward_kinematics(s, p, standing);
  const glm::vec3 fwd = facing_of(standing);
  const float seated_hips = floor.y + seat_height + kSeatToHip * s.height;
  const float drop = std::max(0.0f, p.root.y - seated_hips);
  const float back = seat_travel(s);
  p.root -= fwd * (back * u);
  p.root.y -= drop * u;
  WorldPose seated;
  forward_kinematics(s, p, seated);
  for (Side side : {Side::Left, Side::Right}) {
    const Joint ankle = side == Side::Left ? Joint::LeftFoot : Joint::RightFoot;
    solve_leg(s, side, seated, standing.position[index(ankle)], 0.0f, p, standing.orientation[index(ankle)]);
  }
}

void rest_hands_on_thighs(const Skeleton& s, Pose& p, float sit, std::array<float, 2> free) {
  if (sit <= 0.0f) return;
  struct Limb {
    Side side;
    Joint hip, knee;
    float out;
  };
  constexpr Limb kLimbs[] = {{Side::Left, Joint::LeftUpLeg, Joint::LeftLeg, 1.0f},
                             {Side::Right, Joint::RightUpLeg, Joint::RightLeg, -1.0f}};
  for (const Limb& l : kLimbs) {
    const float w = std::min(sit, 1.0f) * std::clamp(free[static_cast<std::size_t>(l.side)], 0.0f, 1.0f);
    if (w <= 0.0f) continue;
    WorldPose now;
    forward_kinematics(s, p, now);
    const glm::vec3 hip = now.position[index(l.hip)], knee = now.position[index(l.knee)];
    const glm::vec3 left = now.orientation[index(Joint::Hips)] * glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 rest = hip + kThighRest * (knee - hip) + glm::vec3(0.0f, kThighTop * s.height, 0.0f) +
                           left * (l.out * kHandsOut);
    const ArmJoints j = arm_joints(l.side);
    const glm::vec3 hanging = now.position[index(j.wrist)];
    Pose on = p;
    solve_arm(s, l.side, now, hanging + w * (rest - hanging), 0.3f, on);
    for (Joint k : {j.shoulder, j.elbow}) p.rotation[index(k)] = on.rotation[index(k)];
  }
}

void apply_bend(const Skeleton& s, Pose& p, float lean, float crouch, std::array<float, 2> hang, float seated) {
  if (lean <= 0.0f && crouch <= 0.0f) return;
  WorldPose upright;
  forward_kinematics(s, p, upright);
  const glm::vec3 fwd = facing_of(upright);
  const glm::vec3 centre = body_centre(upright);
  p.root.y -= crouch;
  apply_lean(p, lean);
  const float stretch = 1.0f - kSoftKnee * std::min(1.0f, lean / kSoftKneeLean);
  struct Leg {
    Side side;
    Joint hip, knee, ankle;
  };
  constexpr Leg kLegs[] = {{Side::Left, Joint::LeftUpLeg, Joint::LeftLeg, Joint::LeftFoot},
                           {Side::Right, Joint::RightUpLeg, Joint::RightLeg, Joint::RightFoot}};
  WorldPose bent;
  forward_kinematics(s, p, bent);
  const float forward_travel = glm::dot(body_centre(bent) - centre, fwd);
  for (int pass = 0; pass < kBalancePasses; ++pass) {
    forward_kinematics(s, p, bent);
    // Back by the pelvis's share of what the centre of mass has moved forward
    // (the first pass measures it with the legs as they were).
    p.root -= (1.0f - seated) * fwd *
              (glm::dot(body_centre(bent) - centre, fwd) - (1.0f - kBalanceShare) * forward_travel);
    forward_kinematics(s, p, bent);
    // Down as far as the legs need to reach the feet with the knees soft.
    float drop = 0.0f;
    for (const Leg& l : kLegs) {
      const float len = stretch * (glm::length(s.offset[index(l.knee)]) + glm::length(s.offset[index(l.ankle)]));
      const glm::vec3 d = upright.position[index(l.ankle)] - bent.position[index(l.hip)];
      const float across = d.x * d.x + d.z * d.z;
      const float height = len * len > across ? std::sqrt(len * len - across) : 0.0f;
      drop = std::max(drop, -d.y - height);
    }
    p.root.y -= drop;
    forward_kinematics(s, p, bent);
    for (const Leg& l : kLegs)
      solve_leg(s, l.side, bent, upright.position[index(l.ankle)], 0.0f, p, upright.orientation[index(l.ankle)]);
  }
  forward_kinematics(s, p, bent);
  // A free arm hangs: its upper arm keeps the world orientation it had upright.
  for (Side side : {Side::Left, Side::Right}) {
    const float h = std::clamp(hang[static_cast<std::size_t>(side)], 0.0f, 1.0f);
    if (h <= 0.0f) continue;
    const ArmJoints j = arm_joints(side);
    const glm::quat hung =
        glm::conjugate(bent.orientation[index(j.clavicle)]) * upright.orientation[index(j.shoulder)];
    p.rotation[index(j.shoulder)] = glm::slerp(p.rotation[index(j.shoulder)], hung, h);
  }
}

bool PoseJob::Validate() const {
  if (!skeleton || !gait || !pose || !world_pose) return false;
  for (float v : {root.x, root.y, root.z, heading, lean, crouch, head_yaw, head_pitch, eye_yaw, eye_pitch})
    if (!finite(v)) return false;
  if (lean < 0.0f || crouch < 0.0f) return false;
  if (!(sit >= 0.0f && sit <= 1.0f && seat_height >= 0.0f && std::isfinite(seat_height))) return false;
  if (!(lid_close >= 0.0f && lid_close <= 1.0f && jaw_open >= 0.0f && jaw_open <= 1.0f)) return false;
  return std::all_of(arms.begin(), arms.end(),
                     [](const ArmLayer& l) { return l.weight >= 0.0f && l.weight <= 1.0f; });
}

bool PoseJob::Run() const {
  if (!Validate()) return false;
  const Skeleton& s = *skeleton;
  Pose& p = *pose;
  p = Pose{};
  p.root = root + s.offset[index(Joint::Hips)];
  p.rotation[index(Joint::Hips)] = glm::angleAxis(heading, glm::vec3(0, 1, 0));
  p.rotation[index(Joint::LeftArm)] = glm::angleAxis(-kArmsDown, glm::vec3(0, 0, 1));
  p.rotation[index(Joint::RightArm)] = glm::angleAxis(kArmsDown, glm::vec3(0, 0, 1));
  auto layer_weight = [&](const ArmLayer& l) { return l.arm && l.arm->active() ? eased_weight(l.weight) : 0.0f; };
  const std::array<float, 2> w{layer_weight(arms[0]), layer_weight(arms[1])};
  // An arm busy with a task takes over from the gait's arm swing.
  gait->apply(p, 1.0f - std::max(w[0], w[1]));
  for (Side side : {Side::Left, Side::Right}) {
    const std::size_t i = static_cast<std::size_t>(side);
    if (w[i] <= 0.0f) continue;
    Pose layer = p;
    arms[i].arm->write(layer);
    blend_pose(p, layer, JointMask::arm(side), w[i]);
  }
  apply_sit(s, p, root, sit, seat_height);
  apply_bend(s, p, lean, crouch, {1.0f - w[0], 1.0f - w[1]}, sit);
  rest_hands_on_thighs(s, p, hands_on_thighs ? sit : 0.0f, {1.0f - w[0], 1.0f - w[1]});
  p.rotation[index(Joint::Neck)] = yaw_pitch(kNeckShare * head_yaw, kNeckShare * head_pitch);
  p.rotation[index(Joint::Head)] = yaw_pitch((1 - kNeckShare) * head_yaw, (1 - kNeckShare) * head_pitch);
  if (head_gesture) add_pose(p, head_gesture->delta(), JointMask::head(), 1.0f);
  p.rotation[index(Joint::LeftEye)] = yaw_pitch(eye_yaw, eye_pitch);
  p.rotation[index(Joint::RightEye)] = yaw_pitch(eye_yaw, eye_pitch);
  // +x turns the lid's front and the chin down.
  const float lid = (1.0f - lid_close) * (-kLidFollow * eye_pitch) + lid_close * kLidShut;
  p.rotation[index(Joint::LeftEyelid)] = glm::angleAxis(lid, glm::vec3(1, 0, 0));
  p.rotation[index(Joint::RightEyelid)] = glm::angleAxis(lid, glm::vec3(1, 0, 0));
  p.rotation[index(Joint::Jaw)] = glm::angleAxis(jaw_open * kJawOpen, glm::vec3(1, 0, 0));
  // The layers together may ask for more than a joint allows (a running arm
  // swing): every joint but the Hips, which carries the heading, is held to its
  // limits.
  for (std::size_t j = 1; j < kJointCount; ++j) p.rotation[j] = clamp_to_limits(p.rotation[j], s.limits[j]);
  forward_kinematics(s, p, *world_pose);
  return true;
}

}  // namespace vh::motion
