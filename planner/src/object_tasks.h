#pragma once
// Arm tasks that act on things in the world beyond taking and putting them:
// knocking on a door.
#include "tasks.h"

namespace vh::planner {

// Knocks three times on an object's surface (a door) at about the height of
// the agent's chin (0.8 × height, kept below the object's top): the arm
// task's eye lead, turn and step bring the body to it, the wrist goes to a
// hand's breadth off the surface and raps the knuckles on it at ≈ 4.5 Hz
// (ArmController::knock), then the hand returns.
class KnockTask : public ArmTask {
 public:
  KnockTask(Place surface, par::Effort effort);

 protected:
  std::optional<glm::vec3> aim(const TaskContext& ctx) override;
  motion::ArmPlan begin(TaskContext& ctx, motion::ArmController& arm, const glm::vec3& aim,
                        const motion::WorldPose& at_contact) override;
  void on_contact(TaskContext& ctx) override;
};

}  // namespace vh::planner
