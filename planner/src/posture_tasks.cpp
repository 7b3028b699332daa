#include "posture_tasks.h"

#include <algorithm>
#include <cmath>

#include "vh/base/angles.h"
#include "vh/motion/emote.h"
#include "vh/motion/pose_job.h"

namespace vh::planner {
namespace {

// Neutral durations, seconds (scaled by 2 / EMOTE speed): the way down onto a
// seat, and the way up from it, flexing then rising.
constexpr float kSitDown = 1.8f;
constexpr float kStandFlex = 0.5f;
constexpr float kStandRise = 0.9f;
// Trunk lean on the way down and, at seat-off, on the way up, radians (≈ 30°
// and ≈ 40°).
constexpr float kSitLean = 0.52f;
constexpr float kRiseLean = 0.7f;
// Longest wait for the gait to plant both feet after the step, seconds.
constexpr double kPlantPatience = 0.8;
// Lean and sit count as reached within these (radians; share of the way).
constexpr float kLeanTolerance = 0.03f;
constexpr float kSitTolerance = 1e-3f;

float time_scale(const par::Effort& e) { return 2.0f / motion::emote_params(e).speed; }

AgentBody* sitter_on(const TaskContext& ctx, world::ObjectId seat) {
  for (AgentBody* a : ctx.agents)
    if (a && a != &ctx.agent && a->seated() && a->seat == seat) return a;
  return nullptr;
}

}  // namespace

std::optional<SeatSpot> seat_spot(const world::World& world, world::ObjectId seat, const motion::Skeleton& body) {
  const world::Object* o = world.get(seat);
  if (!o) return std::nullopt;
  auto top = world.site(seat, "seat");
  if (!top) return std::nullopt;
  SeatSpot s;
  s.heading = o->desc.yaw;
  s.height = top->y - o->desc.position.y;
  s.feet = glm::vec3(top->x, o->desc.position.y, top->z) + forward(s.heading) * motion::seat_travel(body);
  return s;
}

SitTask::SitTask(Place seat, par::Effort effort)
    : Task("sit_down", par::kLegs), seat_(std::move(seat)), effort_(effort) {
  object_ = seat_.name();
}

void SitTask::start(TaskContext& ctx) {
  AgentBody& a = ctx.agent;
  time_scale_ = time_scale(effort_);
  const world::ObjectId id = seat_.target.object;
  auto spot = seat_spot(ctx.world, id, a.skeleton);
  if (!spot) {
    reason_ = "I can't sit on the " + seat_.name() + ".";
    failed_ = true;
    return;
  }
  if (AgentBody* other = sitter_on(ctx, id)) {
    reason_ = other->name + " is sitting on the " + seat_.name() + ".";
    failed_ = true;
    return;
  }
  const glm::vec3 to{spot->feet.x, a.root.y, spot->feet.z};
  const float turn = wrap_angle(spot->heading - a.heading);
  shift_ = BodyShift{a.root, to, a.heading, a.heading + turn, ctx.now,
                     time_scale_ * shift_seconds(turn, glm::length(to - a.root))};
  a.seat = id;
  a.seat_height = spot->height;
}

TaskStatus SitTask::step(TaskContext& ctx) {
  if (failed_) return TaskStatus::Failed;
  AgentBody& a = ctx.agent;
  if (phase_ == Phase::Step) {
    shift_.apply(a, ctx.now);
    // The feet are planted before the body goes down (the gait may take a
    // moment to finish its last step after the shift).
    if (ctx.now < shift_.end() || (!a.gait.standing() && ctx.now < shift_.end() + kPlantPatience))
      return TaskStatus::Running;
    phase_ = Phase::Lower;
    lower_start_ = ctx.now;
    sit_ = motion::MinJerkTrack(a.sit);
    sit_.retarget(1.0f, time_scale_ * kSitDown);
  }
  sit_.update(ctx.dt);
  a.sit = std::clamp(sit_.value(), 0.0f, 1.0f);
  const float half = 0.5f * time_scale_ * kSitDown;
  const bool first_half = ctx.now - lower_start_ < half;
  ctx.intent.posture = {first_half ? kSitLean : 0.0f, 0.0f};
  ctx.intent.posture_seconds = half;
  if (sit_.settled() && a.sit >= 1.0f - kSitTolerance && a.lean < kLeanTolerance) {
    a.sit = 1.0f;
    reason_ = "I'm sitting on the " + seat_.name() + ".";
    return TaskStatus::Done;
  }
  return TaskStatus::Running;
}

void SitTask::finish(TaskContext& ctx, TaskStatus) {
  ctx.intent.posture = {};
  ctx.intent.posture_seconds = 0.0f;
  // Stopped before it was down: the body stays as far down as it got (a stand
  // task brings it up), and a seat never reached is not its seat.
  if (!ctx.agent.seated()) ctx.agent.seat = {};
}

StandTask::StandTask(par::Effort effort) : Task("stand_up", par::kLegs), effort_(effort) {}

void StandTask::start(TaskContext& ctx) {
  time_scale_ = time_scale(effort_);
  phase_start_ = ctx.now;
  sit_ = motion::MinJerkTrack(ctx.agent.sit);
  if (!ctx.agent.seated()) phase_ = Phase::Upright;
}

TaskStatus StandTask::step(TaskContext& ctx) {
  AgentBody& a = ctx.agent;
  switch (phase_) {
    case Phase::Flex:
      // The weight goes forward over the feet before the seat is left.
      ctx.intent.posture = {kRiseLean, 0.0f};
      ctx.intent.posture_seconds = time_scale_ * kStandFlex;
      if (ctx.now - phase_start_ + 1e-9 < time_scale_ * kStandFlex) return TaskStatus::Running;
      phase_ = Phase::Rise;
      phase_start_ = ctx.now;
      sit_.retarget(0.0f, time_scale_ * kStandRise);
      [[fallthrough]];
    case Phase::Rise:
      sit_.update(ctx.dt);
      a.sit = std::clamp(sit_.value(), 0.0f, 1.0f);
      ctx.intent.posture = {};
      ctx.intent.posture_seconds = time_scale_ * kStandRise;
      if (!sit_.settled()) return TaskStatus::Running;
      a.sit = 0.0f;
      a.seat = {};
      phase_ = Phase::Upright;
      [[fallthrough]];
    case Phase::Upright:
      return a.lean < kLeanTolerance ? TaskStatus::Done : TaskStatus::Running;
  }
  return TaskStatus::Running;
}

void StandTask::finish(TaskContext& ctx, TaskStatus) {
  ctx.intent.posture = {};
  ctx.intent.posture_seconds = 0.0f;
}

}  // namespace vh::planner
