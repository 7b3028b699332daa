#include "vh/motion/arm_controller.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "vh/base/angles.h"

namespace vh::motion {

namespace {

constexpr float kApproach = 0.08f;     // metres short of the target for the approach via point
constexpr float kPlaceClearance = 0.03f;  // metres above a placing spot
constexpr float kGiveHold = 0.4f;      // seconds the hand is held out before the hand-over
constexpr float kGiveReach = 0.85f;    // fraction of full reach when giving
constexpr float kRapSeconds = 0.11f;   // neutral seconds of each half of a knuckle rap (≈ 4.5 Hz)
constexpr float kGripDwell = 0.15f;    // neutral seconds the hand rests at a grasp or touch

float arm_reach(const Skeleton& s, Side side) {
  const ArmJoints j = arm_joints(side);
  return glm::length(s.offset[index(j.elbow)]) + glm::length(s.offset[index(j.wrist)]);
}

Keypoint key_at(const glm::vec3& p, bool goal = true, float duration = 0.0f) {
  Keypoint k;
  k.position = p;
  k.goal = goal;
  k.duration = duration;
  return k;
}

}  // namespace

const char* arm_action_name(ArmAction a) {
  switch (a) {
    case ArmAction::None: return "none";
    case ArmAction::Reach: return "reach";
    case ArmAction::Grasp: return "grasp";
    case ArmAction::Place: return "place";
    case ArmAction::Give: return "give";
    case ArmAction::Gesture: return "gesture";
    case ArmAction::Knock: return "knock";
  }
  return "";
}

glm::vec3 carry_wrist(const Skeleton& skeleton, Side side) {
  const float scale = skeleton.height / kGestureReferenceHeight;
  const float out = side == Side::Left ? 1.0f : -1.0f;
  return glm::vec3(out * 0.02f, -0.34f, 0.30f) * scale;
}

ArmController::ArmController(const Skeleton& skeleton, Side side) : skeleton_(skeleton), side_(side) {}

glm::vec3 ArmController::to_shoulder(const WorldPose& now, const glm::vec3& p) const {
  const ArmJoints j = arm_joints(side_);
  return glm::conjugate(now.orientation[index(j.clavicle)]) * (p - now.position[index(j.shoulder)]);
}

ArmPlan ArmController::begin(const WorldPose& now, ArmAction action, ArmMotionDef def,
                             std::optional<int> contact_key, const glm::vec3& goal_local, bool fade_at_end) {
  ArmPlan plan;
  plan.reach = arm_reach(skeleton_, side_);
  plan.distance = glm::length(goal_local);
  LimbRotations probe;
  plan.status = solve_arm_local(skeleton_, side_, goal_local, kDefaultSwivel, 0.0f, probe).status;
  if (plan.status == IkStatus::OutOfReach) return plan;
  // Start exactly where the hand and elbow are, so the layer does not jump.
  const ArmJoints j = arm_joints(side_);
  const glm::vec3 wrist = to_shoulder(now, now.position[index(j.wrist)]);
  const glm::vec3 elbow = to_shoulder(now, now.position[index(j.elbow)]);
  def.side = side_;
  def.keypoints.front().position = wrist;
  def.keypoints.front().swivel = swivel_of(side_, wrist, elbow);
  motion_.emplace(skeleton_, def);
  action_ = action;
  t_ = 0.0f;
  contact_now_ = false;
  contact_t_ = -1.0f;
  leave_t_ = -1.0f;
  if (contact_key) {
    // The contact time is the start of the segment after the contact goal.
    int goal_index = 0;
    for (int k = 1; k <= *contact_key; ++k) {
      if (def.keypoints[static_cast<std::size_t>(k)].goal) ++goal_index;
    }
    contact_t_ = motion_->segment_start(goal_index);
    // A goal at the same place next is the hand resting there.
    const std::size_t k = static_cast<std::size_t>(*contact_key);
    leave_t_ = contact_t_;
    if (k + 1 < def.keypoints.size() && def.keypoints[k + 1].goal &&
        glm::length(def.keypoints[k + 1].position - def.keypoints[k].position) < 1e-4f)
      leave_t_ = motion_->segment_start(goal_index + 1);
  }
  fade_at_end_ = fade_at_end;
  fade_from_ = -1.0f;
  last_ = motion_->evaluate(0.0f);
  plan.started = true;
  return plan;
}

ArmPlan ArmController::reach(const WorldPose& now, const glm::vec3& target, const par::Effort& effort,
                             ReachEnd end, const WorldPose* at_contact) {
  const glm::vec3 goal = to_shoulder(at_contact ? *at_contact : now, target);
  ArmMotionDef def;
  def.effort = effort;
  def.stroke = Stroke::Reaching;
  def.keypoints.push_back(key_at(glm::vec3(0.0f)));
  const float d = glm::length(goal);
  if (d > kApproach * 2.0f) def.keypoints.push_back(key_at(goal * ((d - kApproach) / d), false));
  def.keypoints.push_back(key_at(goal));
  const int contact = static_cast<int>(def.keypoints.size()) - 1;
  // The hand rests on what it reached while the grip closes before it leaves.
  if (end != ReachEnd::Hold) def.keypoints.push_back(key_at(goal, true, kGripDwell));
  if (end == ReachEnd::Carry) def.keypoints.push_back(key_at(carry_wrist(skeleton_, side_)));
  if (end == ReachEnd::Retract) def.keypoints.push_back(key_at(rest_wrist(skeleton_, side_)));
  return begin(now, end == ReachEnd::Carry ? ArmAction::Grasp : ArmAction::Reach, def, contact, goal,
               end == ReachEnd::Retract);
}

ArmPlan ArmController::grasp(const WorldPose& now, const glm::vec3& object, const par::Effort& effort,
                             const WorldPose* at_contact) {
  return reach(now, object, effort, ReachEnd::Carry, at_contact);
}

ArmPlan ArmController::place(const WorldPose& now, const glm::vec3& spot, const par::Effort& effort,
                             const WorldPose* at_contact) {
  const glm::vec3 above = to_shoulder(at_contact ? *at_contact : now, spot + glm::vec3(0.0f, kPlaceClearance, 0.0f));
  ArmMotionDef def;
  def.effort = effort;
  def.stroke = Stroke::Reaching;
  def.keypoints = {key_at(glm::vec3(0.0f)), key_at(above + glm::vec3(0.0f, 0.08f, 0.0f), false), key_at(above),
                   key_at(rest_wrist(skeleton_, side_))};
  return begin(now, ArmAction::Place, def, 2, above, true);
}

ArmPlan ArmController::give(const WorldPose& now, const glm::vec3& recipient, const par::Effort& effort,
                            const WorldPose* at_contact) {
  glm::vec3 toward = to_shoulder(at_contact ? *at_contact : now, recipient);
  const float limit = kGiveReach * arm_reach(skeleton_, side_);
  const float d = glm::length(toward);
  if (d > limit) toward *= limit / d;
  ArmMotionDef def;
  def.effort = effort;
  def.stroke = Stroke::Reaching;
  def.keypoints = {key_at(glm::vec3(0.0f)), key_at(toward), key_at(toward, true, kGiveHold),
                   key_at(rest_wrist(skeleton_, side_))};
  return begin(now, ArmAction::Give, def, 2, toward, true);
}

ArmPlan ArmController::knock(const WorldPose& now, const glm::vec3& ready, const glm::vec3& contact,
                             const par::Effort& effort, int raps, const WorldPose* at_contact) {
  const WorldPose& there = at_contact ? *at_contact : now;
  const glm::vec3 off = to_shoulder(there, ready), on = to_shoulder(there, contact);
  ArmMotionDef def;
  def.effort = effort;
  def.stroke = Stroke::Expressive;
  def.keypoints = {key_at(glm::vec3(0.0f)), key_at(off)};
  for (int r = 0; r < std::clamp(raps, 1, 8); ++r) {
    def.keypoints.push_back(key_at(on, true, kRapSeconds));
    def.keypoints.push_back(key_at(off, true, kRapSeconds));
  }
  def.keypoints.push_back(key_at(rest_wrist(skeleton_, side_)));
  return begin(now, ArmAction::Knock, def, 2, on, true);
}

ArmPlan ArmController::gesture(const WorldPose& now, const Gesture& g, const par::Effort& effort,
                               std::optional<glm::vec3> target) {
  std::optional<glm::vec3> local;
  if (target) local = to_shoulder(now, *target);
  if (g.needs_target && !local) {
    ArmPlan plan;
    plan.status = IkStatus::OutOfReach;
    return plan;
  }
  ArmMotionDef def = gesture_motion(g, skeleton_, side_, effort, local);
  // A gesture aimed at a far target (pointing) is fine out of reach; the
  // reachability that matters is its own keypoints'.
  const glm::vec3 goal = def.keypoints.size() > 1 ? def.keypoints[1].position : def.keypoints[0].position;
  return begin(now, ArmAction::Gesture, def, std::nullopt, goal, true);
}

void ArmController::release(float fade_s) {
  if (!motion_) return;
  fade_s_ = std::max(fade_s, 1e-3f);
  if (fade_from_ < 0.0f) fade_from_ = t_;
}

void ArmController::update(float dt) {
  contact_now_ = false;
  if (!motion_) return;
  const float before = t_;
  t_ += dt;
  if (contact_t_ >= 0.0f && before < contact_t_ && t_ >= contact_t_) contact_now_ = true;
  if (fade_from_ < 0.0f) {
    last_ = motion_->evaluate(t_);
    if (fade_at_end_ && t_ >= motion_->duration()) fade_from_ = motion_->duration();
  }
}

bool ArmController::finished() const { return motion_ && t_ >= motion_->duration(); }

float ArmController::weight() const {
  if (!motion_) return 0.0f;
  if (fade_from_ < 0.0f) return 1.0f;
  return std::clamp(1.0f - (t_ - fade_from_) / fade_s_, 0.0f, 1.0f);
}

void ArmController::write(Pose& pose) const {
  if (!motion_) return;
  motion_->apply(last_, pose, false);
}

HeadGesture::HeadGesture(Kind kind, const par::Effort& effort, float amplitude, float duration)
    : kind_(kind), amplitude_(amplitude) {
  duration_ = std::max(duration, 0.05f) * 2.0f / emote_params(effort).speed;
}

void HeadGesture::update(float dt) { t_ = std::min(t_ + dt, duration_); }

Pose HeadGesture::delta() const {
  Pose d;
  // Two full cycles; the sine starts and ends at zero, so the layer joins
  // whatever gaze the head holds.
  const float a = amplitude_ * std::sin(2.0f * kPi * 2.0f * t_ / duration_);
  const glm::vec3 axis = kind_ == Kind::Nod ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  d.rotation[index(Joint::Neck)] = glm::angleAxis(0.4f * a, axis);
  d.rotation[index(Joint::Head)] = glm::angleAxis(0.6f * a, axis);
  return d;
}

}  // namespace vh::motion
