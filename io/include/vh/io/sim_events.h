#pragma once
// What happened in a simulation step, as typed records: the stages of
// runtime::Simulation::step emit them into one array per step (in the order
// they happened), and callers read them after the step. The TraceRecorder
// turns them into trace.json lines and the Narrator into terminal lines; no
// JSON and no sentence is built while the step runs.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/attention/gaze_net.h"
#include "vh/io/bml_feedback.h"
#include "vh/par/effort.h"
#include "vh/par/par.h"
#include "vh/planner/task_manager.h"

namespace vh::io {

// An instruction as it was heard (trace "instruction").
struct InstructionEvent {
  std::string text;
};
// A PAR the instruction was read as, before it is acted on (trace "par").
struct ParEvent {
  par::Par par;
};
// A line the agent speaks (trace "say"). A task that failed without a reason
// leaves `text` empty and names itself in `failed_task`: the words ("I
// couldn't …") are the Narrator's, filled in before the event is recorded.
struct SayEvent {
  std::string text;
  std::string failed_task;
  std::string failed_object;
  std::string to = {};      // the agent spoken to; empty: no one in particular
  double duration_s = 0.0;  // how long saying it takes (0: not timed, a reply)
};
// Two agents look each other in the eye, or stop (trace "mutual_gaze"),
// reported once for the pair under the first of them in the scene.
struct MutualGazeEvent {
  std::string with;
  bool start = true;
  double duration_s = 0.0;  // at the end: how long it lasted
};
// A speaker or listener looks away from the other (trace "gaze_aversion").
struct GazeAversionEvent {
  std::string from;
};
// A scripted world event (trace "world").
struct WorldEvent {
  std::string text;
};
// A line for the terminal only, not the trace (e.g. "There is nobody in the
// scene to instruct.").
struct NoticeEvent {
  std::string text;
};

using EventData = std::variant<InstructionEvent, ParEvent, SayEvent, WorldEvent, NoticeEvent, planner::TaskEvent,
                               attention::CaptureEvent, attention::GazeShift, attention::Blink, MutualGazeEvent,
                               GazeAversionEvent, BmlFeedback>;

struct SimEvent {
  double t = 0.0;     // simulated seconds
  std::string agent;  // empty for the system
  EventData data;
};

// One agent's state in a trace frame (docs/trace-format.md).
struct AgentSample {
  std::string name;
  glm::vec3 root{0.0f};
  float heading = 0.0f;  // radians
  glm::vec3 eye{0.0f};   // midpoint between the eyes, world frame
  std::string gaze_target;
  glm::vec3 gaze_dir{0.0f};
  float eye_yaw = 0.0f, eye_pitch = 0.0f, head_yaw = 0.0f, head_pitch = 0.0f;  // radians
  float eyelid = 0.0f;  // 0 open … 1 shut
  float jaw = 0.0f;     // 0 closed … 1 open (speech's visemes, docs/bml.md)
  glm::vec3 left_hand{0.0f}, right_hand{0.0f};
  std::vector<std::string> holding;
  std::vector<std::string> tasks;
  par::Effort effort;
};

struct FrameSample {
  double t = 0.0;
  std::vector<AgentSample> agents;
};

// An agent as the trace header lists it.
struct AgentInfo {
  std::string name;
  float height = 0.0f;  // metres
  par::Effort effort;
  std::vector<std::pair<std::string, double>> parameters;  // in the scene's order
};

}  // namespace vh::io
