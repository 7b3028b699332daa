#include "tasks.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vh::planner {
namespace {

constexpr float kPi = 3.14159265358979f;
// How far from an object's footprint an agent stops, metres: close enough to
// reach it (arm length is about 0.35 × height), clear of touching it.
constexpr float kStandOff = 0.35f;
// Radius of another agent's body, metres.
constexpr float kBodyRadius = 0.25f;
// A destination that moves further than this re-plans the walk, metres.
constexpr float kReplanDistance = 0.3f;
// A look turns the body when the target lies beyond this bearing (radians,
// about 100°: eyes and head reach about 110°), until it is within kTurnedToLook.
constexpr float kTurnToLook = 1.75f;
constexpr float kTurnedToLook = 0.5f;
// Speaking rate for how long the voice is busy, seconds per word.
constexpr double kSecondsPerWord = 0.35;

float wrap(float a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

}  // namespace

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

WalkTask::WalkTask(Place place, float speed_factor, bool run)
    : Task(run ? "run" : "walk", par::kLegs), place_(std::move(place)), speed_factor_(speed_factor) {
  object_ = place_->name();
}

WalkTask::WalkTask(float direction, float distance, float speed_factor)
    : Task("walk", par::kLegs), direction_(direction), distance_(distance), speed_factor_(speed_factor) {}

std::optional<glm::vec3> WalkTask::goal(const TaskContext& ctx) const {
  const AgentBody& a = ctx.agent;
  if (!place_) {
    float h = a.heading + direction_;
    return a.root + glm::vec3(std::sin(h), 0.0f, std::cos(h)) * distance_;
  }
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
    stop = kStandOff;
  } else if (place_->target.kind == attention::GazeTarget::Kind::Body) {
    stop = kStandOff + kBodyRadius;
  }
  glm::vec3 away = from - near;
  float len = glm::length(away);
  if (len <= stop) return from;
  if (len < 1e-4f) return from;
  return near + away / len * stop;
}

bool WalkTask::route(TaskContext& ctx, const glm::vec3& goal) {
  planned_ = goal;
  if (!ctx.nav) {
    ctx.agent.locomotion.follow({goal}, speed_factor_);
    return true;
  }
  world::NavPath path = ctx.nav->find_path(ctx.agent.root, goal);
  if (!path.found()) {
    std::string where = place_ ? "the " + place_->name() : "there";
    std::replace(where.begin(), where.end(), '_', ' ');
    reason_ = "I can't get to " + where + ": " + path.reason + ".";
    return false;
  }
  // The first point is where the agent stands.
  std::vector<glm::vec3> points(path.points.begin() + (path.points.size() > 1 ? 1 : 0),
                                path.points.end());
  ctx.agent.locomotion.follow(std::move(points), speed_factor_);
  return true;
}

void WalkTask::start(TaskContext& ctx) {
  auto g = goal(ctx);
  if (!g) return;
  blocked_ = !route(ctx, *g);
  if (place_) {
    attention::AttentionRequest r;
    r.behavior = "locomotion";
    r.target = place_->target;
    r.priority = 1;
    gaze_request_ = ctx.agent.gaze.post(r, ctx.now);
  }
}

TaskStatus WalkTask::step(TaskContext& ctx) {
  auto g = goal(ctx);
  if (!g) {
    reason_ = "I can't see the " + place_->name() + " any more.";
    return TaskStatus::Failed;
  }
  if (blocked_) return TaskStatus::Failed;
  if (glm::length(*g - planned_) > kReplanDistance && !route(ctx, *g)) return TaskStatus::Failed;
  if (ctx.agent.locomotion.arrived()) {
    reason_ = place_ ? "I'm at the " + place_->name() + "." : "";
    return TaskStatus::Done;
  }
  return TaskStatus::Running;
}

void WalkTask::finish(TaskContext& ctx, TaskStatus how) {
  if (gaze_request_) ctx.agent.gaze.withdraw(gaze_request_);
  if (how != TaskStatus::Done) ctx.agent.locomotion.stop();
}

LookTask::LookTask(std::string name, Place place, double hold_s, std::string behavior, int priority)
    : Task(std::move(name), par::kNoResource),
      place_(std::move(place)),
      hold_s_(hold_s),
      behavior_(std::move(behavior)),
      priority_(priority) {
  object_ = place_.name();
}

void LookTask::start(TaskContext& ctx) {
  attention::AttentionRequest r;
  r.behavior = behavior_;
  r.target = place_.target;
  r.priority = priority_;
  request_ = ctx.agent.gaze.post(r, ctx.now);
}

TaskStatus LookTask::step(TaskContext& ctx) {
  auto p = place_.position(ctx.world);
  if (!p) {
    reason_ = "The " + place_.name() + " is gone.";
    return TaskStatus::Failed;
  }
  AgentBody& a = ctx.agent;
  float bearing = wrap(std::atan2(p->x - a.root.x, p->z - a.root.z) - a.heading);
  if (a.locomotion.active()) turning_ = false;
  else if (std::abs(bearing) > kTurnToLook) turning_ = true;
  else if (std::abs(bearing) < kTurnedToLook) turning_ = false;
  if (turning_) {
    float rate = a.locomotion.params().spot_turn_rate * ctx.dt;
    a.heading = wrap(a.heading + std::clamp(bearing, -rate, rate));
  }
  if (std::isfinite(hold_s_) && ctx.agent.gaze.fixated_for(request_, ctx.now) >= hold_s_)
    return TaskStatus::Done;
  return TaskStatus::Running;
}

void LookTask::finish(TaskContext& ctx, TaskStatus) { ctx.agent.gaze.withdraw(request_); }

TurnTask::TurnTask(Place place) : Task("turn", par::kLegs), place_(std::move(place)) {
  object_ = place_->name();
}
TurnTask::TurnTask(float angle) : Task("turn", par::kLegs), angle_(angle) {}

void TurnTask::start(TaskContext& ctx) {
  goal_heading_ = wrap(ctx.agent.heading + angle_);
  if (place_) {
    if (auto p = place_->position(ctx.world))
      goal_heading_ = std::atan2(p->x - ctx.agent.root.x, p->z - ctx.agent.root.z);
  }
}

TaskStatus TurnTask::step(TaskContext& ctx) {
  float rate = ctx.agent.locomotion.params().spot_turn_rate;
  float err = wrap(goal_heading_ - ctx.agent.heading);
  float turn = std::clamp(err, -rate * ctx.dt, rate * ctx.dt);
  ctx.agent.heading = wrap(ctx.agent.heading + turn);
  return std::abs(err - turn) < 1e-3f ? TaskStatus::Done : TaskStatus::Running;
}

WaitTask::WaitTask(double seconds) : Task("wait", par::kNoResource), seconds_(seconds) {}
void WaitTask::start(TaskContext& ctx) { until_ = ctx.now + seconds_; }
TaskStatus WaitTask::step(TaskContext& ctx) {
  return ctx.now + 1e-9 >= until_ ? TaskStatus::Done : TaskStatus::Running;
}

SayTask::SayTask(std::string text) : Task("say", par::kVoice), text_(std::move(text)) {}
void SayTask::start(TaskContext& ctx) {
  ctx.says.push_back(text_);
  auto words = std::count(text_.begin(), text_.end(), ' ') + 1;
  until_ = ctx.now + kSecondsPerWord * static_cast<double>(words);
}
TaskStatus SayTask::step(TaskContext& ctx) {
  return ctx.now + 1e-9 >= until_ ? TaskStatus::Done : TaskStatus::Running;
}

}  // namespace vh::planner
