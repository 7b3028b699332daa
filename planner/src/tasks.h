#pragma once
// The primitive tasks the planner builds plans from.
#include <optional>
#include <string>

#include "vh/attention/gaze_net.h"
#include "vh/planner/task.h"

namespace vh::planner {

// Where a walk or a look is aimed: an object, another agent, or a floor point.
struct Place {
  attention::GazeTarget target;  // Kind::Object, Kind::Body or Kind::Point
  // Current world position of the target (object bounds centre, body head,
  // point), or nullopt if it no longer exists.
  std::optional<glm::vec3> position(const world::World& world) const;
  const std::string& name() const { return target.name; }
};

// Walks to a place, stopping short of it by the object's footprint plus a
// stand-off, and looks towards it on the way.
class WalkTask : public Task {
 public:
  WalkTask(Place place, float speed_factor, bool run);
  // Walks `distance` metres along `direction` (radians, relative to heading).
  WalkTask(float direction, float distance, float speed_factor);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  std::optional<glm::vec3> goal(const TaskContext& ctx) const;
  // Sends the legs along a path to goal; false (with reason_ set) if there is none.
  bool route(TaskContext& ctx, const glm::vec3& goal);

  std::optional<Place> place_;
  float direction_ = 0.0f;
  float distance_ = 0.0f;
  float speed_factor_;
  glm::vec3 planned_{0.0f};
  int gaze_request_ = 0;
  bool blocked_ = false;  // no path: fails on the next step
};

// Looks at a place until the gaze has rested on it for hold_s seconds
// (forever for watching, until interrupted). When the place is behind the
// agent, beyond what eyes and head reach, and the agent is not walking, the
// body turns towards it.
class LookTask : public Task {
 public:
  LookTask(std::string name, Place place, double hold_s, std::string behavior, int priority);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  Place place_;
  double hold_s_;
  std::string behavior_;
  int priority_;
  int request_ = 0;
  bool turning_ = false;  // turning the body towards a target behind
};

// Turns on the spot to face a place, or by a relative angle (radians, + = left).
class TurnTask : public Task {
 public:
  explicit TurnTask(Place place);
  explicit TurnTask(float angle);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext&, TaskStatus) override {}

 private:
  std::optional<Place> place_;
  float angle_ = 0.0f;
  float goal_heading_ = 0.0f;
};

class WaitTask : public Task {
 public:
  explicit WaitTask(double seconds);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext&, TaskStatus) override {}

 private:
  double seconds_;
  double until_ = 0.0;
};

// Speaks a line; holds the voice for about as long as saying it takes.
class SayTask : public Task {
 public:
  explicit SayTask(std::string text);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext&, TaskStatus) override {}

 private:
  std::string text_;
  double until_ = 0.0;
};

}  // namespace vh::planner
