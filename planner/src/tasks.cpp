#include "tasks.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <glm/geometric.hpp>

#include "vh/base/angles.h"

namespace vh::planner {
namespace {

// How far from an object's footprint an agent stops, metres: close enough to
// reach it (arm length is about 0.35 × height), clear of touching it.
constexpr float kStandOff = 0.35f;
// Small things to pick up are approached closer: feet beside them.
constexpr float kStandOffSmall = 0.2f;
// How far from an object to look for floor to stand on, metres.
constexpr float kFindFloor = 3.0f;
// Radius of another agent's body, metres.
constexpr float kBodyRadius = 0.25f;
// A destination that moves further than this re-plans the walk, metres.
constexpr float kReplanDistance = 0.3f;
// A path ending this far (m) or more short of the goal is said to be partial.
constexpr float kSayGap = 0.3f;
// A walk that comes no kHeadway metres nearer its goal in kStuckTime seconds
// is held up by others: done when within kNearEnough, else failed.
constexpr float kHeadway = 0.1f;
constexpr double kStuckTime = 4.0;
constexpr float kNearEnough = 1.5f;
// A walk shorter than this (m) is a step, not a walk.
constexpr float kShortWalk = 0.8f;
// An arm task or a step turns the body toward a target beyond this bearing,
// radians (≈ 30°: nearer the front, the arm reaches across).
constexpr float kFacedWithin = 0.52f;
// A look that has not held its target this long past its hold gives up, s.
constexpr double kLookPatience = 5.0;
// A look turns the body when the target lies beyond this bearing (radians,
// about 100°: eyes and head reach about 110°), until it is within kTurnedToLook.
constexpr float kTurnToLook = 1.75f;
constexpr float kTurnedToLook = 0.5f;
// Speaking rate within a phrase, seconds per word (170 words a minute), and
// the breaks after a comma-like mark and after a sentence, s: a line of
// several phrases comes out at 150–170 words a minute.
constexpr double kSecondsPerWord = 60.0 / 170.0;
constexpr double kPhraseBreak = 0.2;
constexpr double kSentenceBreak = 0.35;
// A line this long (s) is a talk: the two turn to face each other.
constexpr double kLongTalk = 4.0;
// Speak and listen requests outrank a walk's looks and tie with a look task's
// (the newer wins: an agent addressed looks at the speaker).
constexpr int kConversePriority = 5;
// Facing the other within this bearing (radians, about 15°) is enough.
constexpr float kFacingEnough = 0.25f;



// How long the hand waits for the eyes to land on its target, seconds: the
// eye leads the hand by about 100–300 ms (human-data.md).
constexpr double kEyeLeadMax = 0.4;
// A search that has found nothing in this long gives up, seconds (two sweeps
// and a turn take about 20 s).
constexpr double kSearchPatience = 45.0;
// While a search sweeps the room, the body turns with the head, as people's
// trunk joins eyes and head in large turns of gaze (Land 2004): the head's
// yaw on the body beyond this (radians, ≈ 20°) is taken up by the body at up
// to kBodyFollowsHead × the spot turn rate. The gaze holds its fixation in
// the world meanwhile (GazeNet's VOR), so the head comes back toward the
// body's front as it turns.
constexpr float kHeadLeadsBody = 0.35f;
constexpr float kBodyFollowsHead = 0.5f;
// Lean and crouch count as reached within these, radians and metres.
constexpr float kLeanTolerance = 0.03f;
constexpr float kCrouchTolerance = 0.02f;
// Where a thing put on the floor goes: ahead of the feet and out to the side
// of the hand that holds it, metres.
constexpr float kFloorSpotAhead = 0.35f;
constexpr float kFloorSpotSide = 0.18f;
// Wrist to the middle of the palm, metres (≈ 0.04 × height).
constexpr float kPalm = 0.07f;
// The deepest lean a reach takes without stepping, radians (≈ 52°).
constexpr float kStandingLean = 0.9f;
// A target below this height (× height, mid-thigh) is reached with bent knees.
constexpr float kLowTarget = 0.4f;
// A reach that needs a step stands this far from the target (× height), and
// steps at most kMaxStep metres.
constexpr float kStepStand = 0.3f;
constexpr float kMaxStep = 0.9f;
// How far past the walkable area's edge toward a target a step may stand, m.
constexpr float kUnderTable = 0.12f;
// The trunk reaches its contact posture at this fraction of the arm's time to
// contact (the hand finishes its transport as the trunk settles), and takes
// at least kMinBendSeconds for any change.
constexpr float kBendShare = 0.85f;
constexpr float kMinBendSeconds = 0.3f;
// How far a put-down spot is kept inside a support's edges, metres.
constexpr float kEdgeInset = 0.12f;

std::string plain(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

std::size_t slot(Hand h) { return static_cast<std::size_t>(h); }

AgentBody* agent_with_body(const TaskContext& ctx, int body) {
  for (AgentBody* a : ctx.agents)
    if (a->body == body) return a;
  return nullptr;
}

}  // namespace

std::optional<Place> place_named(const std::string& name, const world::World& world) {
  Place p;
  p.target.name = name;
  if (auto id = world.find_by_name(name)) {
    p.target.kind = attention::GazeTarget::Kind::Object;
    p.target.object = *id;
    return p;
  }
  const auto& bodies = world.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].agent != name) continue;
    p.target.kind = attention::GazeTarget::Kind::Body;
    p.target.body = static_cast<int>(i);
    return p;
  }
  return std::nullopt;
}

std::optional<glm::vec3> Place::position(const world::World& world) const {
  using Kind = attention::GazeTarget::Kind;
  switch (target.kind) {
    case Kind::Point: return target.point;
    case Kind::Object:
      if (!world.get(target.object)) return std::nullopt;
      return world.bounds(target.object).center();
    case Kind::Body: {
      const auto& bodies = world.bodies();
      if (target.body < 0 || target.body >= static_cast<int>(bodies.size())) return std::nullopt;
      const auto& caps = bodies[static_cast<std::size_t>(target.body)].capsules;
      if (caps.empty()) return std::nullopt;
      glm::vec3 lo = caps.front().a, hi = caps.front().a;
      for (const auto& c : caps) {
        lo = glm::min(lo, glm::min(c.a, c.b));
        hi = glm::max(hi, glm::max(c.a, c.b));
      }
      return (lo + hi) * 0.5f;
    }
  }
  return std::nullopt;
}

WalkTask::WalkTask(Place place, float speed_factor, bool run, par::Effort effort, bool follow)
    : Task(follow ? "follow" : run ? "run" : "walk", par::kLegs),
      place_(std::move(place)),
      speed_factor_(speed_factor),
      effort_(effort),
      follow_(follow) {
  object_ = place_->name();
}

WalkTask::WalkTask(float direction, float distance, float speed_factor, par::Effort effort)
    : Task("walk", par::kLegs),
      direction_(direction),
      distance_(distance),
      speed_factor_(speed_factor),
      effort_(effort) {}

std::optional<glm::vec3> WalkTask::goal(const TaskContext& ctx) const {
  const AgentBody& a = ctx.agent;
  if (!place_) return destination_;
  auto centre = place_->position(ctx.world);
  if (!centre) return std::nullopt;
  glm::vec3 from{a.root.x, 0.0f, a.root.z};
  // Stop kStandOff short of the target's footprint (another agent: a body
  // radius more), on the side the agent comes from.
  glm::vec3 near{centre->x, 0.0f, centre->z};
  float stop = 0.0f;
  if (place_->target.kind == attention::GazeTarget::Kind::Object) {
    world::Aabb b = ctx.world.bounds(place_->target.object);
    near = {std::clamp(from.x, b.min.x, b.max.x), 0.0f, std::clamp(from.z, b.min.z, b.max.z)};
    const world::Object* o = ctx.world.get(place_->target.object);
    stop = o && (o->desc.flags & world::kGraspable) ? kStandOffSmall : kStandOff;
  } else if (place_->target.kind == attention::GazeTarget::Kind::Body) {
    stop = kStandOff + kBodyRadius;
  }
  glm::vec3 away = from - near;
  float len = glm::length(away);
  if (len <= stop) return from;
  if (len < 1e-4f) return from;
  glm::vec3 goal = near + away / len * stop;
  // Something on a table or a shelf: stand where the floor comes closest to it.
  if (ctx.nav && !ctx.nav->walkable(goal))
    if (auto closest = ctx.nav->nearest_point(glm::vec3(centre->x, 0.0f, centre->z), kFindFloor))
      return *closest;
  return goal;
}

bool WalkTask::route(TaskContext& ctx, const glm::vec3& goal) {
  planned_ = goal;
  std::vector<glm::vec3> points{goal};
  if (ctx.nav) {
    world::NavPath path = ctx.nav->find_path(ctx.agent.root, goal);
    const std::string where = place_ ? "the " + plain(place_->name()) : "there";
    if (!path.found()) {
      reason_ = "I can't get to " + where + ": " + path.reason + ".";
      return false;
    }
    partial_ = path.status == world::PathStatus::Partial && path.goal_gap >= kSayGap;
    if (partial_) {
      char gap[32];
      std::snprintf(gap, sizeof gap, "%.1f", static_cast<double>(path.goal_gap));
      near_ = std::string("I can only get within ") + gap + " m of " + (place_ ? where : "where I was going") + ".";
    }
    // The first point is where the agent stands.
    points.assign(path.points.begin() + (path.points.size() > 1 ? 1 : 0), path.points.end());
  }
  ctx.agent.locomotion.follow(std::move(points), speed_factor_, effort_.space);
  closest_ = ctx.agent.locomotion.remaining(ctx.agent.root);
  progress_at_ = ctx.now;
  return true;
}

bool WalkTask::stuck(const TaskContext& ctx) {
  const float left = ctx.agent.locomotion.remaining(ctx.agent.root);
  if (left < closest_ - kHeadway) {
    closest_ = left;
    progress_at_ = ctx.now;
  }
  return ctx.now - progress_at_ > kStuckTime;
}

void WalkTask::start(TaskContext& ctx) {
  ctx.intent.locomotion_effort = effort_;
  if (!place_) {
    // Measured from where the walk starts: a goal taken from where the body
    // stands each tick would move ahead with it (7 m became ≈ 9 m).
    const float h = ctx.agent.heading + direction_;
    destination_ = ctx.agent.root + glm::vec3(std::sin(h), 0.0f, std::cos(h)) * distance_;
  }
  auto g = goal(ctx);
  if (!g) return;
  AgentBody& a = ctx.agent;
  const glm::vec3 to{g->x, a.root.y, g->z};
  const float d = std::hypot(to.x - a.root.x, to.z - a.root.z);
  if (place_ && !follow_ && d < kShortWalk && !a.locomotion.active() && (!ctx.nav || ctx.nav->walkable(to))) {
    float heading = a.heading;
    if (auto p = place_->position(ctx.world)) {
      const float bearing = wrap_angle(std::atan2(p->x - to.x, p->z - to.z) - a.heading);
      if (std::abs(bearing) > kFacedWithin) heading = wrap_angle(a.heading + bearing);
    }
    const float pace = std::clamp(speed_factor_, 0.5f, 2.0f);
    step_ = BodyShift{a.root, to, a.heading, heading, ctx.now,
                      shift_seconds(wrap_angle(heading - a.heading), d) / pace};
  } else {
    blocked_ = !route(ctx, *g);
  }
  if (place_) {
    attention::AttentionRequest r;
    r.behavior = attention::Behavior::Locomotion;
    r.target = place_->target;
    r.priority = 1;
    gaze_request_ = ctx.agent.gaze.post(r, ctx.now);
  }
}

TaskStatus WalkTask::step(TaskContext& ctx) {
  ctx.intent.locomotion_effort = effort_;
  if (step_) {
    step_->apply(ctx.agent, ctx.now);
    if (ctx.now < step_->end()) return TaskStatus::Running;
    reason_ = "I'm at the " + place_->name() + ".";
    return TaskStatus::Done;
  }
  auto g = goal(ctx);
  if (!g) {
    reason_ = "I can't see the " + plain(place_->name()) + " any more.";
    return TaskStatus::Failed;
  }
  if (blocked_) return TaskStatus::Failed;
  if (glm::length(*g - planned_) > kReplanDistance && !route(ctx, *g)) return TaskStatus::Failed;
  if (ctx.agent.locomotion.arrived() && !follow_) {
    reason_ = partial_ ? near_ : place_ ? "I'm at the " + place_->name() + "." : "";
    return TaskStatus::Done;
  }
  if (!follow_ && stuck(ctx)) {
    if (closest_ <= kNearEnough) {
      partial_ = true;
      near_ = "I can't get any nearer to " + std::string(place_ ? "the " + plain(place_->name()) : "where I was going") +
              ": people are in the way.";
      reason_ = near_;
      ctx.agent.locomotion.stop();
      return TaskStatus::Done;
    }
    reason_ = "I can't get to " + std::string(place_ ? "the " + plain(place_->name()) : "there") +
              ": people are in the way.";
    return TaskStatus::Failed;
  }
  return TaskStatus::Running;
}

void WalkTask::finish(TaskContext& ctx, TaskStatus how) {
  ctx.intent.locomotion_effort.reset();
  if (gaze_request_) ctx.agent.gaze.withdraw(gaze_request_);
  if (how != TaskStatus::Done) ctx.agent.locomotion.stop();
}

void keep_in_view(AgentBody& a, const glm::vec3& point, float dt, bool& turning) {
  float bearing = wrap_angle(std::atan2(point.x - a.root.x, point.z - a.root.z) - a.heading);
  if (a.locomotion.active()) turning = false;
  else if (std::abs(bearing) > kTurnToLook) turning = true;
  else if (std::abs(bearing) < kTurnedToLook) turning = false;
  if (turning) {
    float rate = a.locomotion.params().spot_turn_rate * dt;
    a.heading = wrap_angle(a.heading + std::clamp(bearing, -rate, rate));
  }
}

LookTask::LookTask(std::string name, Place place, double hold_s, attention::Behavior behavior, int priority)
    : Task(std::move(name), par::kNoResource),
      place_(std::move(place)),
      hold_s_(hold_s),
      behavior_(behavior),
      priority_(priority) {
  object_ = place_.name();
}

void LookTask::start(TaskContext& ctx) {
  attention::AttentionRequest r;
  r.behavior = behavior_;
  r.target = place_.target;
  r.priority = priority_;
  request_ = ctx.agent.gaze.post(r, ctx.now);
  started_ = ctx.now;
}

TaskStatus LookTask::step(TaskContext& ctx) {
  auto p = place_.position(ctx.world);
  if (!p) {
    reason_ = "The " + plain(place_.name()) + " is gone.";
    return TaskStatus::Failed;
  }
  keep_in_view(ctx.agent, *p, ctx.dt, turning_);
  if (std::isfinite(hold_s_) && ctx.agent.gaze.fixated_for(request_, ctx.now) >= hold_s_)
    return TaskStatus::Done;
  if (std::isfinite(hold_s_) && ctx.now - started_ > hold_s_ + kLookPatience) {
    reason_ = "I couldn't keep my eyes on the " + plain(place_.name()) + ".";
    return TaskStatus::Failed;
  }
  return TaskStatus::Running;
}

void LookTask::finish(TaskContext& ctx, TaskStatus) { ctx.agent.gaze.withdraw(request_); }

TurnTask::TurnTask(Place place) : Task("turn", par::kLegs), place_(std::move(place)) {
  object_ = place_->name();
}
TurnTask::TurnTask(float angle) : Task("turn", par::kLegs), angle_(angle) {}

void TurnTask::start(TaskContext& ctx) {
  goal_heading_ = wrap_angle(ctx.agent.heading + angle_);
  if (place_) {
    if (auto p = place_->position(ctx.world))
      goal_heading_ = std::atan2(p->x - ctx.agent.root.x, p->z - ctx.agent.root.z);
  }
}

TaskStatus TurnTask::step(TaskContext& ctx) {
  float rate = ctx.agent.locomotion.params().spot_turn_rate;
  float err = wrap_angle(goal_heading_ - ctx.agent.heading);
  float turn = std::clamp(err, -rate * ctx.dt, rate * ctx.dt);
  ctx.agent.heading = wrap_angle(ctx.agent.heading + turn);
  return std::abs(err - turn) < 1e-3f ? TaskStatus::Done : TaskStatus::Running;
}

WaitTask::WaitTask(double seconds) : Task("wait", par::kNoResource), seconds_(seconds) {}
void WaitTask::start(TaskContext& ctx) { until_ = ctx.now + seconds_; }
TaskStatus WaitTask::step(TaskContext& ctx) {
  return ctx.now + 1e-9 >= until_ ? TaskStatus::Done : TaskStatus::Running;
}

attention::Speech speech_timing(const std::string& text, double start) {
  attention::Speech s;
  s.start = start;
  double t = start;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i == text.size()) break;
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    t += kSecondsPerWord;
    // A break after a phrase comes before the next word, not at the end of the line.
    char last = text[j - 1];
    std::size_t k = j;
    while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
    bool more = k < text.size();
    if (more && (last == '.' || last == '!' || last == '?')) {
      s.pauses.push_back(t);
      t += kSentenceBreak;
    } else if (more && (last == ',' || last == ';' || last == ':')) {
      s.pauses.push_back(t);
      t += kPhraseBreak;
    }
    i = j;
  }
  s.end = std::max(t, start + kSecondsPerWord);
  return s;
}

SayTask::SayTask(std::string text, std::optional<Place> listener)
    : Task("say", par::kVoice), text_(std::move(text)), listener_(std::move(listener)) {
  if (listener_) object_ = listener_->name();
}

AgentBody* SayTask::listener(const TaskContext& ctx) const {
  if (!listener_ || listener_->target.kind != attention::GazeTarget::Kind::Body) return nullptr;
  for (AgentBody* a : ctx.agents)
    if (a && a != &ctx.agent && a->body == listener_->target.body) return a;
  return nullptr;
}

void SayTask::start(TaskContext& ctx) {
  speech_ = speech_timing(text_, ctx.now);
  AgentBody* to = listener(ctx);
  ctx.says.push_back({text_, to ? to->name : std::string(), speech_.end - speech_.start});
  if (!to) return;
  attention::AttentionRequest speak;
  speak.behavior = attention::Behavior::Speak;
  speak.target = listener_->target;
  speak.priority = kConversePriority;
  speak.speech = speech_;
  speak_request_ = ctx.agent.gaze.post(speak, ctx.now);
  attention::AttentionRequest listen;
  listen.behavior = attention::Behavior::Listen;
  listen.target.kind = attention::GazeTarget::Kind::Body;
  listen.target.body = ctx.agent.body;
  listen.target.name = ctx.agent.name;
  listen.priority = kConversePriority;
  listen.speech = speech_;
  listen_request_ = to->gaze.post(listen, ctx.now);
}

TaskStatus SayTask::step(TaskContext& ctx) {
  if (AgentBody* to = listener(ctx); to && speech_.end - speech_.start >= kLongTalk) {
    // A talk: whoever of the two stands idle turns to face the other.
    auto face = [&](AgentBody& who, const AgentBody& other) {
      if (who.locomotion.active()) return;
      float want = std::atan2(other.root.x - who.root.x, other.root.z - who.root.z);
      float err = wrap_angle(want - who.heading);
      if (std::abs(err) < kFacingEnough) return;
      float rate = who.locomotion.params().spot_turn_rate;
      who.heading = wrap_angle(who.heading + std::clamp(err, -rate * ctx.dt, rate * ctx.dt));
    };
    face(ctx.agent, *to);
    face(*to, ctx.agent);
  }
  return ctx.now + 1e-9 >= speech_.end ? TaskStatus::Done : TaskStatus::Running;
}

void SayTask::finish(TaskContext& ctx, TaskStatus) {
  if (speak_request_) ctx.agent.gaze.withdraw(speak_request_);
  if (listen_request_)
    if (AgentBody* to = listener(ctx)) to->gaze.withdraw(listen_request_);
  speak_request_ = listen_request_ = 0;
}


bool BodyShift::moves() const {
  return seconds > 0.0 && (glm::length(to - from) > 1e-4f || std::abs(wrap_angle(heading_to - heading_from)) > 1e-4f);
}

void BodyShift::apply(AgentBody& agent, double now) const {
  if (!moves()) return;
  const float u = static_cast<float>(std::clamp((now - start) / seconds, 0.0, 1.0));
  const float s = u * u * u * (10.0f + u * (-15.0f + 6.0f * u));  // minimum jerk
  const glm::vec3 at = from + (to - from) * s;
  agent.root = {at.x, agent.root.y, at.z};
  agent.heading = wrap_angle(heading_from + wrap_angle(heading_to - heading_from) * s);
}

float shift_seconds(float angle, float step) {
  const float turn = std::abs(angle) > 1e-4f ? 0.25f + 0.4f * std::abs(angle) : 0.0f;
  const float walk = step > 1e-4f ? 0.45f + 0.35f * step : 0.0f;
  return std::max(turn, walk);
}

glm::vec3 ArmTask::wrist_for(const glm::vec3& root, const glm::vec3& contact) const {
  if (!leans()) return contact;
  // The palm, not the wrist, meets the object: the wrist stops short of it
  // along the line from the body.
  glm::vec3 d{contact.x - root.x, 0.0f, contact.z - root.z};
  float len = glm::length(d);
  return len > kPalm ? contact - d / len * kPalm : contact;
}

ArmTask::ArmTask(std::string name, par::Effort effort, std::optional<Place> look)
    : Task(std::move(name), par::kEitherArm), effort_(effort), look_(std::move(look)) {
  if (look_) object_ = look_->name();
}

std::string ArmTask::target_words() const {
  if (!look_) return "there";
  if (look_->target.kind == attention::GazeTarget::Kind::Body) return look_->name();
  return "the " + plain(look_->name());
}

std::optional<Hand> ArmTask::choose_hand(const TaskContext& ctx, const glm::vec3& aim) {
  auto h = ctx.agent.free_hand(ctx.world, aim);
  if (!h) reason_ = "My hands are full.";
  return h;
}

bool ArmTask::plan_body(TaskContext& ctx) {
  AgentBody& a = ctx.agent;
  shift_ = BodyShift{a.root, a.root, a.heading, a.heading, ctx.now, 0.0};
  aim_ = wrist_for(a.root, contact_);
  if (!leans()) return true;
  // Walking legs own the root and heading: reach from wherever they are.
  const bool free_legs = !a.locomotion.active();
  auto facing = [&](const glm::vec3& from) {
    const float bearing = wrap_angle(std::atan2(aim_.x - from.x, aim_.z - from.z) - a.heading);
    return std::abs(bearing) > kFacedWithin && free_legs ? wrap_angle(a.heading + bearing) : a.heading;
  };
  shift_.heading_to = facing(a.root);
  // A body leans over to a target at table height and bends its knees only
  // for one below them (× height) or one it cannot reach otherwise.
  const float knees = aim_.y < kLowTarget * a.height ? kMaxCrouch : 0.0f;
  auto reach_from = [&](const glm::vec3& at, float heading, const glm::vec3& wrist,
                        float max_lean) -> std::optional<AgentBody::Posture> {
    if (auto q = a.posture_to_reach(hand_, wrist, at, heading, max_lean, knees)) return q;
    return a.posture_to_reach(hand_, wrist, at, heading, max_lean);
  };
  std::optional<AgentBody::Posture> p =
      a.posture_to_reach(hand_, aim_, a.root, shift_.heading_to, kStandingLean, knees);
  if (!p && free_legs) {
    // A step toward the target, while turning to it, to where it is a
    // comfortable reach away.
    glm::vec3 d{contact_.x - a.root.x, 0.0f, contact_.z - a.root.z};
    const float len = glm::length(d);
    const float stand = kStepStand * a.height;
    if (len > stand + 1e-3f && len - stand <= kMaxStep) {
      glm::vec3 to = a.root + d / len * (len - stand);
      // Against the furniture: where the floor comes nearest, and on toward
      // the target by a little (the walkable area keeps a whole body's
      // radius from furniture; the toes may go under a table top).
      if (ctx.nav && !ctx.nav->walkable(to)) {
        if (auto floor = ctx.nav->nearest_point(to, kMaxStep)) {
          const glm::vec3 f{floor->x, a.root.y, floor->z};
          const glm::vec3 on = to - f;
          to = f + (glm::length(on) > kUnderTable ? on / glm::length(on) * kUnderTable : on);
        } else {
          to = a.root;
        }
      }
      if (glm::length(to - a.root) <= kMaxStep) {
        const glm::vec3 aim_there = wrist_for(to, contact_);
        const float heading_there = std::atan2(aim_there.x - to.x, aim_there.z - to.z);
        if (auto q = reach_from(to, heading_there, aim_there, kMaxLean)) {
          p = q;
          aim_ = aim_there;
          shift_.to = to;
          shift_.heading_to = heading_there;
        }
      }
    }
  }
  if (!p) p = reach_from(a.root, shift_.heading_to, aim_, kMaxLean);
  if (!p) {
    reason_ = "I can't reach " + target_words() + " from here.";
    return false;
  }
  posture_ = *p;
  shift_.seconds = time_scale_ * shift_seconds(wrap_angle(shift_.heading_to - shift_.heading_from),
                                               glm::length(shift_.to - shift_.from));
  return true;
}

void ArmTask::start(TaskContext& ctx) {
  started_ = ctx.now;
  time_scale_ = 2.0f / motion::emote_params(effort_).speed;
  auto a = aim(ctx);
  auto h = a ? choose_hand(ctx, *a) : std::nullopt;
  if (!a || !h) {
    failed_ = true;
    return;
  }
  contact_ = *a;
  hand_ = *h;
  if (look_) {
    attention::AttentionRequest r;
    r.behavior = attention::Behavior::Reach;
    r.target = look_->target;
    r.priority = 6;
    gaze_request_ = ctx.agent.gaze.post(r, ctx.now);
  }
  if (!plan_body(ctx)) failed_ = true;
}

TaskStatus ArmTask::step(TaskContext& ctx) {
  const TaskStatus st = advance(ctx);
  if (bend_ && st == TaskStatus::Running) {
    ctx.intent.posture = *bend_;
    ctx.intent.posture_seconds = bend_seconds_;
  }
  return st;
}

TaskStatus ArmTask::advance(TaskContext& ctx) {
  if (failed_) return TaskStatus::Failed;
  AgentBody& a = ctx.agent;
  motion::ArmController& arm = a.arms[slot(hand_)];
  if (!a.locomotion.active() && shifting_) shift_.apply(a, ctx.now);
  switch (phase_) {
    case Phase::Prepare: {
      // The eyes land on the target first; then the body turns or steps and
      // the hand goes, the trunk bending with it.
      bool eyes = !gaze_request_ || a.gaze.fixating(gaze_request_) || ctx.now - started_ >= kEyeLeadMax;
      if (!eyes) return TaskStatus::Running;
      if (!shifting_) {
        shifting_ = true;
        shift_.start = ctx.now;
      }
      if (auto fresh = aim(ctx)) {
        contact_ = *fresh;
        aim_ = wrist_for(shift_.to, contact_);
      }
      // The contact must not come before the body has its contact posture:
      // the hand leaves no earlier than its transport (at least the time for
      // the straight line there) before a long turn or step ends.
      const double transport =
          time_scale_ * motion::default_segment_duration(glm::length(aim_ - a.hand(hand_)));
      if (ctx.now + transport < shift_.end()) return TaskStatus::Running;
      const motion::WorldPose at_contact = a.stance(shift_.to, shift_.heading_to, posture_);
      motion::ArmPlan plan = begin(ctx, arm, aim_, at_contact);
      if (!plan.started) {
        reason_ = "I can't reach " + target_words() + " from here.";
        return TaskStatus::Failed;
      }
      const double contact_in = arm.contact_time();
      if (leans()) {
        bend_ = posture_;
        bend_seconds_ = std::max(kMinBendSeconds, kBendShare * static_cast<float>(contact_in));
      }
      phase_ = Phase::Move;
      return TaskStatus::Running;
    }
    case Phase::Move:
      if (arm.contact()) {
        on_contact(ctx);
        touched_ = true;
      }
      // Back up as the hand leaves what it reached, over the arm's return.
      if (touched_ && bend_ && (bend_->lean > 0.0f || bend_->crouch > 0.0f) && arm.time() >= arm.leave_time()) {
        bend_ = AgentBody::Posture{};
        const float rest = arm.motion() ? arm.motion()->duration() - arm.leave_time() : 0.0f;
        bend_seconds_ = std::max(kMinBendSeconds, rest);
      }
      if (!arm.finished()) return TaskStatus::Running;
      bend_.reset();
      phase_ = Phase::Recover;
      return TaskStatus::Running;
    case Phase::Recover: {
      // Upright, and the hand free again (its layer faded) unless it holds something.
      const bool upright = std::abs(a.lean) < kLeanTolerance && std::abs(a.crouch) < kCrouchTolerance;
      const bool hand_done = !arm.active() || ctx.world.get(a.held[slot(hand_)]);
      return upright && hand_done ? TaskStatus::Done : TaskStatus::Running;
    }
  }
  return TaskStatus::Running;
}

void ArmTask::finish(TaskContext& ctx, TaskStatus how) {
  if (gaze_request_) ctx.agent.gaze.withdraw(gaze_request_);
  bend_.reset();
  ctx.intent.posture = {};
  ctx.intent.posture_seconds = 0.0f;
  motion::ArmController& arm = ctx.agent.arms[slot(hand_)];
  // Interrupted: the arm returns, unless it holds something.
  if (how != TaskStatus::Done && arm.active() && !ctx.world.get(ctx.agent.held[slot(hand_)]))
    arm.release();
}

PickUpTask::PickUpTask(Place object, par::Effort effort) : ArmTask("pick_up", effort, std::move(object)) {}

std::optional<glm::vec3> PickUpTask::aim(const TaskContext& ctx) {
  const world::Object* o = ctx.world.get(look_->target.object);
  if (!o) {
    reason_ = "The " + plain(look_->name()) + " is gone.";
    return std::nullopt;
  }
  if (o->held_by == ctx.agent.body) {
    reason_ = "I'm already holding " + target_words() + ".";
    return std::nullopt;
  }
  if (o->held_by >= 0) {
    AgentBody* other = agent_with_body(ctx, o->held_by);
    reason_ = (other ? other->name : std::string("Someone")) + " has " + target_words() + ".";
    return std::nullopt;
  }
  if (!(o->desc.flags & world::kGraspable)) {
    reason_ = "I can't pick up " + target_words() + ".";
    return std::nullopt;
  }
  auto site = ctx.world.site(o->id, "grasp");
  return site ? *site : ctx.world.bounds(o->id).center();
}

motion::ArmPlan PickUpTask::begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                                  const motion::WorldPose& at_contact) {
  return arm.grasp(ctx.agent.world_pose, aim, effort_, &at_contact);
}

void PickUpTask::on_contact(TaskContext& ctx) {
  ctx.agent.held[slot(hand_)] = look_->target.object;
  ctx.world.set_held_by(look_->target.object, ctx.agent.body);
}

HandOverTask::HandOverTask(std::string name, world::ObjectId object, std::string object_name, Place to,
                           par::Effort effort)
    : ArmTask(std::move(name), effort, std::move(to)), object_id_(object) {
  object_ = std::move(object_name);
}

std::optional<Hand> HandOverTask::choose_hand(const TaskContext& ctx, const glm::vec3&) {
  auto h = ctx.agent.holding(object_id_);
  if (!h) reason_ = "I'm not holding the " + plain(object_) + ".";
  return h;
}

void HandOverTask::let_go(TaskContext& ctx) const { ctx.agent.held[slot(hand_)] = {}; }

PutTask::PutTask(world::ObjectId object, std::string object_name, Place destination, par::Effort effort)
    : HandOverTask("put", object, std::move(object_name), destination, effort), destination_(std::move(destination)) {}

std::optional<glm::vec3> PutTask::aim(const TaskContext& ctx) {
  const world::Object* held = ctx.world.get(object_id_);
  if (!held) {
    reason_ = "The " + plain(object_) + " is gone.";
    return std::nullopt;
  }
  const AgentBody& a = ctx.agent;
  if (destination_.target.kind == attention::GazeTarget::Kind::Object) {
    const world::Object* support = ctx.world.get(destination_.target.object);
    if (!support) {
      reason_ = "The " + plain(destination_.name()) + " is gone.";
      return std::nullopt;
    }
    if (!(support->desc.flags & world::kSupport)) {
      reason_ = "I can't put things on " + target_words() + ".";
      return std::nullopt;
    }
    // The spot on the top nearest the agent, kept in from the edges.
    world::Aabb b = ctx.world.bounds(support->id);
    auto inset = [](float v, float lo, float hi) {
      return lo + kEdgeInset > hi - kEdgeInset ? (lo + hi) * 0.5f : std::clamp(v, lo + kEdgeInset, hi - kEdgeInset);
    };
    spot_ = {inset(a.root.x, b.min.x, b.max.x), b.max.y, inset(a.root.z, b.min.z, b.max.z)};
  } else if (destination_.name() == "floor") {
    // At the feet, in front of the hand that holds it.
    glm::vec3 ahead = forward(a.heading);
    glm::vec3 left{std::cos(a.heading), 0.0f, -std::sin(a.heading)};
    auto h = a.holding(object_id_);
    float side = h == Hand::Left ? kFloorSpotSide : -kFloorSpotSide;
    spot_ = a.root + ahead * kFloorSpotAhead + left * side;
    spot_.y = 0.0f;
  } else {
    spot_ = {destination_.target.point.x, 0.0f, destination_.target.point.z};
  }
  // The hand holds the object at its centre.
  return spot_ + glm::vec3(0.0f, 0.5f * held->desc.shape.size.y, 0.0f);
}

motion::ArmPlan PutTask::begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                                  const motion::WorldPose& at_contact) {
  return arm.place(ctx.agent.world_pose, aim, effort_, &at_contact);
}

void PutTask::on_contact(TaskContext& ctx) {
  let_go(ctx);
  ctx.world.set_held_by(object_id_, -1);
  ctx.world.set_transform(object_id_, spot_, ctx.agent.heading, 0);
  reason_ = "The " + plain(object_) + " is on " + target_words() + ".";
}

GiveTask::GiveTask(world::ObjectId object, std::string object_name, Place recipient, par::Effort effort)
    : HandOverTask("give", object, std::move(object_name), recipient, effort), recipient_(std::move(recipient)) {}

std::optional<glm::vec3> GiveTask::aim(const TaskContext& ctx) {
  AgentBody* other = agent_with_body(ctx, recipient_.target.body);
  if (!other) {
    reason_ = "There is nobody to give it to.";
    return std::nullopt;
  }
  if (!other->free_hand(ctx.world, ctx.agent.root)) {
    reason_ = other->name + "'s hands are full.";
    return std::nullopt;
  }
  // Between the two bodies, at the recipient's waist height.
  glm::vec3 mid = 0.5f * (other->root + ctx.agent.root);
  return glm::vec3(mid.x, 0.55f * other->height, mid.z);
}

motion::ArmPlan GiveTask::begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                                  const motion::WorldPose& at_contact) {
  return arm.give(ctx.agent.world_pose, aim, effort_, &at_contact);
}

void GiveTask::on_contact(TaskContext& ctx) {
  AgentBody* other = agent_with_body(ctx, recipient_.target.body);
  if (!other) return;
  auto h = other->free_hand(ctx.world, ctx.agent.root);
  if (!h) return;
  let_go(ctx);
  other->held[slot(*h)] = object_id_;
  ctx.world.set_held_by(object_id_, other->body);
  reason_ = other->name + " has the " + plain(object_) + " now.";
}

GestureTask::GestureTask(std::string action, std::string gesture, std::optional<Place> target,
                         par::Effort effort)
    : ArmTask(std::move(action), effort, std::move(target)), gesture_(std::move(gesture)) {}

std::optional<glm::vec3> GestureTask::aim(const TaskContext& ctx) {
  if (look_) {
    auto p = look_->position(ctx.world);
    if (!p) reason_ = "The " + plain(look_->name()) + " is gone.";
    return p;
  }
  const AgentBody& a = ctx.agent;
  return a.root + glm::vec3(std::sin(a.heading), 1.2f, std::cos(a.heading));
}

motion::ArmPlan GestureTask::begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                                  const motion::WorldPose&) {
  const motion::Gesture* g = motion::GestureLibrary::builtin().find(gesture_);
  if (!g) return {};
  std::optional<glm::vec3> target;
  if (g->needs_target) target = aim;
  return arm.gesture(ctx.agent.world_pose, *g, effort_, target);
}

TouchTask::TouchTask(std::string action, Place object, std::string value, par::Effort effort)
    : ArmTask(std::move(action), effort, std::move(object)), value_(std::move(value)) {}

std::optional<glm::vec3> TouchTask::aim(const TaskContext& ctx) {
  if (look_->target.kind != attention::GazeTarget::Kind::Object) return look_->position(ctx.world);
  const world::Object* o = ctx.world.get(look_->target.object);
  if (!o) {
    reason_ = "The " + plain(look_->name()) + " is gone.";
    return std::nullopt;
  }
  const auto& st = o->desc.state;
  if (value_.empty()) {
    auto site = ctx.world.site(o->id, "grasp");
    return site ? *site : ctx.world.bounds(o->id).center();
  }
  if (!st || std::find(st->values.begin(), st->values.end(), value_) == st->values.end()) {
    reason_ = "I can't make " + target_words() + " " + value_ + ".";
    return std::nullopt;
  }
  for (const char* site : {"switch", "handle"})
    if (auto p = ctx.world.site(o->id, site)) return *p;
  return ctx.world.bounds(o->id).center();
}

motion::ArmPlan TouchTask::begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                                  const motion::WorldPose& at_contact) {
  return arm.reach(ctx.agent.world_pose, aim, effort_, motion::ReachEnd::Retract, &at_contact);
}

void TouchTask::on_contact(TaskContext& ctx) {
  if (value_.empty()) return;
  ctx.world.set_state(look_->target.object, value_);
  std::string what = target_words();
  what[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(what[0])));
  reason_ = what + " is " + value_ + " now.";
}

HeadGestureTask::HeadGestureTask(motion::HeadGesture::Kind kind, par::Effort effort)
    : Task(kind == motion::HeadGesture::Kind::Nod ? "nod" : "shake_head", par::kNoResource),
      kind_(kind),
      effort_(effort) {}

void HeadGestureTask::start(TaskContext& ctx) { ctx.agent.head_gesture.emplace(kind_, effort_); }

TaskStatus HeadGestureTask::step(TaskContext& ctx) {
  return !ctx.agent.head_gesture || ctx.agent.head_gesture->done() ? TaskStatus::Done : TaskStatus::Running;
}

void HeadGestureTask::finish(TaskContext& ctx, TaskStatus) { ctx.agent.head_gesture.reset(); }

SearchTask::SearchTask(Place place) : Task("search", par::kNoResource), place_(std::move(place)) {
  object_ = place_.name();
}

void SearchTask::post(TaskContext& ctx) {
  sweep_heading_ = ctx.agent.heading;
  attention::AttentionRequest r;
  r.behavior = attention::Behavior::Search;
  r.target = place_.target;
  // Above looking and watching (5): a search must have the eyes to progress.
  r.priority = 6;
  request_ = ctx.agent.gaze.post(r, ctx.now);
}

void SearchTask::start(TaskContext& ctx) {
  started_ = ctx.now;
  post(ctx);
}

TaskStatus SearchTask::step(TaskContext& ctx) {
  AgentBody& a = ctx.agent;
  // Someone searching gives up after a while, whatever else holds the eyes
  // or the body.
  if (ctx.now - started_ > kSearchPatience) {
    reason_ = "I can't find the " + plain(place_.name()) + ".";
    return TaskStatus::Failed;
  }
  if (turn_to_) {
    // A walk that starts meanwhile owns the heading: the turn is dropped and
    // the search goes on from wherever the walk faces.
    if (a.locomotion.active()) {
      turn_to_.reset();
      post(ctx);
      return TaskStatus::Running;
    }
    float rate = a.locomotion.params().spot_turn_rate * ctx.dt;
    float err = wrap_angle(*turn_to_ - a.heading);
    a.heading = wrap_angle(a.heading + std::clamp(err, -rate, rate));
    if (std::abs(err) > rate) return TaskStatus::Running;
    turn_to_.reset();
    post(ctx);
    return TaskStatus::Running;
  }
  switch (a.gaze.status(request_)) {
    case attention::RequestStatus::Found:
      reason_ = "There it is: the " + plain(place_.name()) + ".";
      return TaskStatus::Done;
    case attention::RequestStatus::NotFound:
      if (!turned_ && !a.locomotion.active()) {
        turned_ = true;
        a.gaze.withdraw(request_);
        // Round from where the sweep began (the body has turned with the
        // head since), so the two sweeps cover opposite halves of the room.
        turn_to_ = wrap_angle(sweep_heading_ + kPi);
        return TaskStatus::Running;
      }
      // Both sweeps, before and after the turn, saw nothing: what is not in
      // the room at all is reported as such.
      reason_ = place_.position(ctx.world) ? "I can't find the " + plain(place_.name()) + "."
                                           : "I looked everywhere and there is no " + plain(place_.name()) + ".";
      return TaskStatus::Failed;
    default:
      turn_with_head(a, ctx.dt);
      return TaskStatus::Running;
  }
}

void SearchTask::turn_with_head(AgentBody& a, float dt) {
  if (a.locomotion.active()) return;
  float head = a.gaze.state().head_yaw;
  float excess = std::abs(head) - kHeadLeadsBody;
  if (excess <= 0.0f) return;
  float rate = kBodyFollowsHead * a.locomotion.params().spot_turn_rate * dt;
  a.heading = wrap_angle(a.heading + std::copysign(std::min(excess, rate), head));
}

void SearchTask::finish(TaskContext& ctx, TaskStatus) { ctx.agent.gaze.withdraw(request_); }

}  // namespace vh::planner
