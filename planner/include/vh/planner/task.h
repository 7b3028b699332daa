#pragma once
// A task: one primitive the task manager runs for an agent (walk somewhere, look
// at something, wait, turn, speak). It claims body resources while it runs.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vh/par/par.h"
#include "vh/planner/agent_body.h"
#include "vh/world/nav_mesh.h"

namespace vh::world {
class RayScene;
}

namespace vh::planner {

enum class TaskStatus : std::uint8_t { Queued, Started, Running, Done, Failed, Interrupted };
const char* to_string(TaskStatus s);

// What the agent's tasks want of the body this tick. The runtime resets it
// before the tasks run and its motion stages read it after: a task says what it
// wants on each tick it wants it, so nothing lingers once the task is gone.
struct Intent {
  // The Effort the walk under way moves with; none: the agent's own (effort).
  std::optional<par::Effort> locomotion_effort;
  // Lean and crouch for the body to move toward; {0, 0}: upright.
  AgentBody::Posture posture;
  // How long the body should take to get there, seconds (a reach times its
  // bend to its arm's contact); 0: its own pace.
  float posture_seconds = 0.0f;
};

// A line an agent speaks: the words, to whom (an agent's name; empty: to no
// one in particular) and how long saying them takes (s).
struct SpokenLine {
  std::string text;
  std::string to;
  double seconds = 0.0;
};

// What a task sees each tick.
struct TaskContext {
  AgentBody& agent;
  world::World& world;
  double now = 0.0;  // seconds
  float dt = 0.0f;   // seconds, > 0
  std::vector<SpokenLine>& says;   // lines the agent speaks this tick
  Intent& intent;                  // filled by the tasks that run this tick
  const world::NavMesh* nav = nullptr;  // walkable area; null: walk straight lines
  std::span<AgentBody* const> agents;   // everyone, this agent included (giving, following)
  const world::RayScene* rays = nullptr;  // what can be seen; null: nothing is
  std::uint64_t tick = 0;                 // the simulation tick (World's moved_tick clock)
};

class Task {
 public:
  Task(std::string name, par::Resources resources) : name_(std::move(name)), resources_(resources) {}
  virtual ~Task() = default;

  const std::string& name() const { return name_; }
  // What it acts on, by name ("table"), or empty.
  const std::string& object() const { return object_; }
  par::Resources resources() const { return resources_; }
  // Why it failed or what it achieved, in words the agent can say.
  const std::string& reason() const { return reason_; }
  // Whether the agent says reason() when the task is done (a search that
  // found its target), not only when it fails.
  virtual bool announce() const { return false; }
  // Whether a seated body must stand up before this starts (the task manager
  // puts a stand up before it): any task that moves the legs.
  virtual bool needs_standing() const { return (resources_ & par::kLegs) != 0; }

  virtual void start(TaskContext& ctx) = 0;
  // Running, Done or Failed.
  virtual TaskStatus step(TaskContext& ctx) = 0;
  // Called once when the task leaves the running set for any reason: withdraw
  // attention requests, stop the legs.
  virtual void finish(TaskContext& ctx, TaskStatus how) = 0;

 protected:
  std::string reason_;
  std::string object_;

 private:
  std::string name_;
  par::Resources resources_;
};

}  // namespace vh::planner
