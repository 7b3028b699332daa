#pragma once
// The simulation: the world, the agents and the fixed-step loop. Every tick runs
// the same named stages (docs/architecture.md), each timed in SimProfile: tasks
// (start, advance, finish; they post attention requests) → attention (GazeNet
// arbitration and eye/head dynamics) → locomotion (paths and the crowd) → pose
// (one motion::PoseJob per agent, held objects follow the hands) → world sync
// (bodies, nav mesh, ray scene) → record (a trace frame). Stages emit typed
// records (io/sim_events.h) into the step's event array; after the stages they
// become trace lines and narration, so no JSON and no sentence is built while
// the stages run. Same scene, instructions and seed ⇒ byte-identical trace.
//
// Every agent on the walkable area is a member of one world::NavCrowd: each
// walk steers along its own path (motion::Locomotion) and the crowd only
// avoids — a walker slows or steps aside for the others and stays on the
// navigation mesh; someone standing is an obstacle that pushes do not move.
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vh/base/random.h"
#include "vh/io/narrator.h"
#include "vh/io/sim_events.h"
#include "vh/io/trace_recorder.h"
#include "vh/parser/parser.h"
#include "vh/planner/agent_body.h"
#include "vh/planner/task_manager.h"
#include "vh/world/nav_mesh.h"
#include "vh/world/ray_scene.h"
#include "vh/world/scene.h"
#include "vh/world/world.h"

namespace vh::runtime {

class BmlRealizer;

struct SimOptions {
  int fps = 60;             // ticks per second, [1, 1000]
  std::uint64_t seed = 1;   // seeds every agent's random stream
  int trace_every = 1;      // record a trace frame every N ticks, >= 1
  // false: no trace at all (trace() stays empty). `vhuman test` writes none,
  // and recording one was ~7 % of its instructions.
  bool record_trace = true;
  // said() keeps what was said over the last this many seconds (> 0): a
  // story keeps it all (its expectations may look back over any span); a
  // run of hours bounds it so memory stays flat.
  double said_seconds = INFINITY;
};

using io::Narration;

// Counts for the end-of-run summary.
struct SimStats {
  int tasks_done = 0;
  int tasks_failed = 0;
  int gaze_shifts[3] = {0, 0, 0};  // by attention::Level
};

// Where the ticks' time went: wall-clock seconds per stage, summed over every
// step() so far. For profiling only; nothing the simulation does depends on it.
struct SimProfile {
  double tasks = 0.0;   // tasks stage: task managers (planning, walking decisions, conditions)
  double gaze = 0.0;    // attention stage: perception, arbitration, eye/head dynamics
  double crowd = 0.0;   // locomotion stage: paths and crowd avoidance
  double pose = 0.0;    // pose stage: gait, arms, layers, limits, forward kinematics
  double world = 0.0;   // world sync: bodies to the world, nav mesh update
  double rays = 0.0;    // world sync: ray scene update (the bodies' BVH)
  double trace = 0.0;   // record stage and the step's events to trace lines and narration
  std::uint64_t ticks = 0;
};

struct Agent {
  Agent(std::string name, float height) : body(std::move(name), height) {}
  planner::AgentBody body;
  planner::TaskManager tasks;
  planner::Intent intent;  // what its tasks want this tick (the tasks stage fills it)
  Random rng;
  // Its member of the crowd (-1: none, nothing walkable near), and how far
  // the root stands off the crowd's walkable point (a start off the mesh;
  // closed while walking).
  int crowd = -1;
  glm::vec3 crowd_offset{0.0f};
  // The agent it is in mutual gaze with (empty: none) and since when, s.
  std::string mutual_with;
  double mutual_since = 0.0;
};

// True for "look for the umbrella" when nothing in the scene is an umbrella:
// one look_for whose only errors say its noun names nothing here. The agent
// searches for it like a hidden thing and then says there is none, instead
// of answering without looking (issue 16 part 4).
bool searches_for_absent(const parser::ParseResult& result);

class Simulation {
 public:
  // Throws InputError if the scene's agent parameters are invalid.
  Simulation(const world::SceneDesc& scene, SimOptions options);
  ~Simulation();

  // Parses one instruction and acts on it: plans tasks, answers questions, or
  // replies with what was not understood. addressee: who it is for when the
  // text names nobody (empty: the first agent). False when it could not be
  // carried out: the parser found an error, or a plan was refused (the reply
  // says why). A clarification question is not a failure.
  bool instruct(std::string_view text, std::string_view addressee = {});

  // Advances one tick of 1/fps seconds.
  void step();
  // Steps until every agent is idle or max_seconds of simulated time pass.
  void run_until_idle(double max_seconds);

  double time() const { return static_cast<double>(tick_) / options_.fps; }
  std::uint64_t tick() const { return tick_; }
  int fps() const { return options_.fps; }
  bool idle() const;

  const world::World& world() const { return world_; }
  world::World& world() { return world_; }
  // The ray scene, brought up to date with the world first.
  const world::RayScene& rays() const;
  const world::NavMesh& nav() const { return *nav_; }
  const std::vector<std::unique_ptr<Agent>>& agents() const { return agents_; }
  Agent* agent(std::string_view name);
  std::vector<std::string> agent_names() const;

  std::vector<Narration> take_narration();
  const SimStats& stats() const { return stats_; }
  const SimProfile& profile() const { return profile_; }
  const io::TraceWriter& trace() const { return recorder_.writer(); }
  // What happened since the current step began (the step's stages, then any
  // instruction or world event told after it), in order.
  const std::vector<io::SimEvent>& events() const { return events_; }
  void write_trace(const std::string& path) const;

  // Records a line an agent speaks (a say event) and narrates it.
  void say(Agent& agent, const std::string& text);
  // Every line spoken so far, in order (agent = the speaker).
  const std::deque<Narration>& said() const { return said_; }

  // Brings a new agent into the running scene (a person entering the room).
  // Throws InputError if the name is taken.
  Agent& add_agent(const world::AgentDesc& desc);
  // Records a scripted world event in the trace and narrates it.
  void world_event(const std::string& text);

  // The BML realizer (bml.h), made on first use; blocks posted to it run on
  // the agents' task managers from the next step.
  BmlRealizer& bml();
  const BmlRealizer* bml_realizer() const { return bml_.get(); }

 private:
  friend class BmlRealizer;  // emits feedback records and stops its blocks' tasks
  bool act(Agent& agent, const par::Par& par);  // false: the plan was refused
  void join_crowd(Agent& agent);
  bool crowd_has_room();
  // Movable objects in motion on the walkable area join the crowd as
  // obstacles the walkers steer round, and leave once they rest or are held.
  void track_obstacles(float dt);
  void compose_pose(Agent& agent);
  void move_held_objects(Agent& agent);
  planner::TaskContext task_context(Agent& agent, std::vector<planner::SpokenLine>& says);
  // Mutual gaze begun or ended between agents this tick (trace "mutual_gaze").
  void mutual_gaze(double now);

  // The step's stages, in order.
  void stage_tasks();
  void stage_attention(double now, float dt);
  void stage_locomotion(float dt);
  void stage_pose(float dt);
  void stage_world_sync();  // then the ray scene's refit, timed apart
  void stage_record();

  void emit(const std::string& agent, io::EventData data);
  // The events not yet reported become trace lines, narration and said().
  void report();

  SimOptions options_;
  world::World world_;
  std::unique_ptr<world::RayScene> rays_;
  std::unique_ptr<world::NavMesh> nav_;
  std::unique_ptr<world::NavCrowd> crowd_;
  std::vector<glm::vec3> wanted_;  // stage_locomotion's scratch: each walk's velocity this tick
  std::vector<world::Capsule> capsules_;  // step's scratch: one body's capsules
  struct CrowdObstacle {
    world::ObjectId object;
    int member = -1;      // in crowd_
    glm::vec3 at{0.0f};   // its footprint's centre last tick
  };
  std::vector<CrowdObstacle> obstacles_;
  std::vector<std::unique_ptr<Agent>> agents_;
  std::vector<planner::AgentBody*> bodies_;  // agents_' bodies, for tasks that involve others
  parser::Parser parser_;
  io::TraceRecorder recorder_;
  io::Narrator narrator_;
  std::vector<io::SimEvent> events_;
  std::size_t reported_ = 0;  // events_ already reported
  std::vector<Narration> narration_;
  std::deque<Narration> said_;
  std::uint64_t tick_ = 0;
  SimStats stats_;
  SimProfile profile_;
  std::unique_ptr<BmlRealizer> bml_;
};

}  // namespace vh::runtime
