#include "conditions.h"

#include <algorithm>
#include <cmath>

#include "vh/world/ray_scene.h"

namespace vh::planner {
namespace {

// "Reach" a place: within arm's reach of its footprint, metres.
constexpr float kReached = 0.6f;
// A thing has stopped when it has not moved for this many seconds.
constexpr double kStillFor = 0.5;
// Seen: this fraction of the object's sample points visible.
constexpr float kSeen = 0.2f;

bool mentions(const std::string& text, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(),
                     [&](const char* w) { return text.find(w) != std::string::npos; });
}

}  // namespace

std::optional<ConditionTest> ConditionTest::from(const par::Condition& c, const world::World& world,
                                                 const std::optional<Place>& theme, std::string& error) {
  ConditionTest t;
  t.text_ = c.text;
  std::optional<Place> subject = c.subject.empty() ? std::nullopt : place_named(c.subject, world);
  if (!subject && (c.text.rfind("it ", 0) == 0 || c.text.rfind("they ", 0) == 0)) subject = theme;
  if (!subject) {
    error = "I don't know what to watch for in '" + c.text + "'.";
    return std::nullopt;
  }
  t.subject_ = *subject;
  const world::Object* o = subject->target.kind == attention::GazeTarget::Kind::Object
                               ? world.get(subject->target.object)
                               : nullptr;
  if (!c.value.empty() && o && o->desc.state) {
    t.kind_ = Kind::State;
    t.value_ = c.value;
  } else if (mentions(c.text, {"see ", "spot ", "notice "})) {
    t.kind_ = Kind::Sees;
  } else if (mentions(c.text, {"stop", "still", "rest"})) {
    t.kind_ = Kind::Stops;
  } else if (mentions(c.text, {"reach", "get to", "arrive", "are at", "are next to", "are near"})) {
    t.kind_ = Kind::Reach;
  } else {
    error = "I can't tell when '" + c.text + "' happens.";
    return std::nullopt;
  }
  return t;
}

bool ConditionTest::holds(const TaskContext& ctx) const {
  const world::World& w = ctx.world;
  switch (kind_) {
    case Kind::State: {
      const world::Object* o = w.get(subject_.target.object);
      return o && o->desc.state && o->desc.state->value == value_;
    }
    case Kind::Reach: {
      if (subject_.target.kind == attention::GazeTarget::Kind::Object)
        return w.get(subject_.target.object) && ctx.agent.reach_distance(w, subject_.target.object) <= kReached;
      auto p = subject_.position(w);
      return p && std::hypot(p->x - ctx.agent.root.x, p->z - ctx.agent.root.z) <= kReached + 0.25f;
    }
    case Kind::Sees: {
      if (!ctx.rays) return false;
      glm::vec3 eye = ctx.agent.eye();
      if (subject_.target.kind == attention::GazeTarget::Kind::Object)
        return ctx.rays->visibility(eye, subject_.target.object, ctx.agent.body, kSeen) >= kSeen;
      return ctx.rays->body_visibility(eye, subject_.target.body, ctx.agent.body, kSeen) >= kSeen;
    }
    case Kind::Stops: {
      std::uint64_t moved = 0;
      if (subject_.target.kind == attention::GazeTarget::Kind::Object) {
        const world::Object* o = w.get(subject_.target.object);
        if (!o) return true;
        moved = o->moved_tick;
      } else if (subject_.target.body >= 0 && subject_.target.body < static_cast<int>(w.bodies().size())) {
        moved = w.bodies()[static_cast<std::size_t>(subject_.target.body)].moved_tick;
      }
      double still = static_cast<double>(ctx.tick - std::min(moved, ctx.tick)) * ctx.dt;
      return still >= kStillFor;
    }
  }
  return false;
}

WaitForTask::WaitForTask(ConditionTest test) : Task("wait", par::kNoResource), test_(std::move(test)) {
  object_ = test_.subject().name();
}

void WaitForTask::start(TaskContext& ctx) {
  if (!test_.watched()) return;
  attention::AttentionRequest r;
  r.behavior = attention::Behavior::Monitor;
  r.target = test_.subject().target;
  r.priority = 4;
  request_ = ctx.agent.gaze.post(r, ctx.now);
}

TaskStatus WaitForTask::step(TaskContext& ctx) {
  // A watched thing out of reach of eyes and head (the light behind a
  // waiting walker) turns a standing body toward it, so it can be checked.
  if (request_)
    if (auto at = test_.subject().position(ctx.world)) keep_in_view(ctx.agent, *at, ctx.dt, turning_);
  if (!test_.holds(ctx)) return TaskStatus::Running;
  reason_ = test_.text();
  return TaskStatus::Done;
}

void WaitForTask::finish(TaskContext& ctx, TaskStatus) {
  if (request_) ctx.agent.gaze.withdraw(request_);
}

UntilTask::UntilTask(std::unique_ptr<Task> inner, ConditionTest test)
    : Task(inner->name(), inner->resources()), inner_(std::move(inner)), test_(std::move(test)) {
  object_ = inner_->object();
}

void UntilTask::start(TaskContext& ctx) { inner_->start(ctx); }

TaskStatus UntilTask::step(TaskContext& ctx) {
  if (test_.holds(ctx)) {
    met_ = true;
    reason_ = "until " + test_.text();
    return TaskStatus::Done;
  }
  TaskStatus s = inner_->step(ctx);
  reason_ = inner_->reason();
  return s;
}

void UntilTask::finish(TaskContext& ctx, TaskStatus how) {
  // Stopped by its condition, the inner task is cut short, not completed.
  inner_->finish(ctx, met_ ? TaskStatus::Interrupted : how);
}

}  // namespace vh::planner
