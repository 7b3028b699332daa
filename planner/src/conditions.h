#pragma once
// Start and end conditions from the language ("when the light turns green",
// "until you reach the table"), made into tests the task manager can run
// every tick, and the tasks that use them.
#include <memory>
#include <optional>
#include <string>

#include "tasks.h"
#include "vh/par/par.h"

namespace vh::planner {

class ConditionTest {
 public:
  // The test for a condition, or nullopt with `error` set to what to say when
  // it names nothing the agent can check. `theme` stands in for "it".
  static std::optional<ConditionTest> from(const par::Condition& c, const world::World& world,
                                           const std::optional<Place>& theme, std::string& error);

  bool holds(const TaskContext& ctx) const;
  const Place& subject() const { return subject_; }
  // Whether watching the subject is how to know (a light's state): the agent
  // monitors it while waiting.
  bool watched() const { return kind_ == Kind::State; }
  const std::string& text() const { return text_; }

 private:
  enum class Kind : std::uint8_t { State, Reach, Sees, Stops };
  Kind kind_ = Kind::State;
  Place subject_;
  std::string value_;
  std::string text_;
};

// Waits, doing nothing with the body, until a condition holds; watches its
// subject meanwhile when that is how to tell (limit monitoring of a light).
class WaitForTask : public Task {
 public:
  explicit WaitForTask(ConditionTest test);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  ConditionTest test_;
  int request_ = 0;
  bool turning_ = false;  // turning the body towards the watched thing
};

// Runs a task until a condition holds, then stops it (as an interruption, so
// a walk decelerates where it is) and counts as done.
class UntilTask : public Task {
 public:
  UntilTask(std::unique_ptr<Task> inner, ConditionTest test);
  void start(TaskContext& ctx) override;
  TaskStatus step(TaskContext& ctx) override;
  void finish(TaskContext& ctx, TaskStatus how) override;

 private:
  std::unique_ptr<Task> inner_;
  ConditionTest test_;
  bool met_ = false;
};

}  // namespace vh::planner
