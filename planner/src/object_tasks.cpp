#include "object_tasks.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vh::planner {
namespace {

// Knocking height (× the agent's height) and how far below an object's top a
// knock stays at least, metres.
constexpr float kKnockHeight = 0.8f;
constexpr float kKnockBelowTop = 0.1f;
// How far the wrist draws back off the surface between raps, metres.
constexpr float kKnockBack = 0.07f;
constexpr int kRaps = 3;

}  // namespace

KnockTask::KnockTask(Place surface, par::Effort effort) : ArmTask("knock", effort, std::move(surface)) {}

std::optional<glm::vec3> KnockTask::aim(const TaskContext& ctx) {
  const world::Object* o = ctx.world.get(look_->target.object);
  if (!o) {
    reason_ = "The " + look_->name() + " is gone.";
    return std::nullopt;
  }
  // The point of the surface nearest the agent, at knocking height.
  const world::Aabb b = ctx.world.bounds(o->id);
  const glm::vec3& r = ctx.agent.root;
  const float y = std::min(kKnockHeight * ctx.agent.height, b.max.y - kKnockBelowTop);
  return glm::vec3(std::clamp(r.x, b.min.x, b.max.x), std::max(y, b.min.y), std::clamp(r.z, b.min.z, b.max.z));
}

motion::ArmPlan KnockTask::begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                                 const motion::WorldPose& at_contact) {
  // Off the surface toward the body that will be standing there.
  const glm::vec3 hips = at_contact.position[motion::index(motion::Joint::Hips)];
  glm::vec3 back{hips.x - aim.x, 0.0f, hips.z - aim.z};
  const float len = glm::length(back);
  back = len > 1e-4f ? back / len : glm::vec3(0.0f);
  return arm.knock(ctx.agent.world_pose, aim + back * kKnockBack, aim, effort_, kRaps, &at_contact);
}

void KnockTask::on_contact(TaskContext&) { reason_ = "I knocked on " + target_words() + "."; }

}  // namespace vh::planner
