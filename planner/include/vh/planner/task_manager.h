#pragma once
// Per-agent task manager: a queue plus the running set. Each instruction becomes
// a chain of tasks run in sequence; chains run in parallel when their current
// tasks use different body resources. A new chain that needs a busy resource
// interrupts the chain holding it, unless it was queued ("then …"), in which case
// it waits for every chain submitted before it.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vh/planner/task.h"

namespace vh::planner {

struct TaskEvent {
  int id = 0;
  std::string task;
  std::string object;  // what the task acts on, or empty
  TaskStatus status = TaskStatus::Queued;
  std::string reason;
  bool announce = false;  // the agent says the reason (see Task::announce)
};

class TaskManager {
 public:
  // Takes a chain of tasks (from planner::expand). Queued chains wait.
  void submit(std::vector<std::unique_ptr<Task>> chain, bool queued);
  // Interrupts every chain that has a task for which `which` is true (running or
  // waiting), with all its remaining steps.
  void stop(TaskContext& ctx, const std::function<bool(const Task&)>& which,
            const std::string& reason);
  void step(TaskContext& ctx);

  bool idle() const { return chains_.empty(); }
  // Names of the tasks running now, in start order.
  std::vector<std::string> running() const;
  std::vector<TaskEvent> take_events();

 private:
  struct Slot {
    int id;
    std::unique_ptr<Task> task;
  };
  struct Chain {
    std::vector<Slot> steps;  // front() is the current step
    bool queued = false;
    int waits_for = 0;   // chains with a serial number below this must finish first
    int serial = 0;
    bool running = false;  // front step started
  };

  void finish_front(Chain& chain, TaskContext& ctx, TaskStatus how, const std::string& reason);
  bool blocked(const Chain& chain) const;

  std::vector<Chain> chains_;
  std::vector<TaskEvent> events_;
  int next_id_ = 1;
  int next_serial_ = 1;
};

}  // namespace vh::planner
