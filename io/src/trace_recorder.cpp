#include "vh/io/trace_recorder.h"

#include <cmath>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "vh/base/angles.h"

namespace vh::io {
namespace {

using nlohmann::ordered_json;

// Trace numbers are rounded so that the file reads well and diffs stay small;
// 0.1 mm and 1e-4 rad are below anything a viewer can see.
double round4(double v) { return std::round(v * 1e4) / 1e4; }
ordered_json vec(const glm::vec3& v) { return {round4(v.x), round4(v.y), round4(v.z)}; }
ordered_json name_or_null(const std::string& s) { return s.empty() ? ordered_json() : ordered_json(s); }

ordered_json effort_json(const par::Effort& e) {
  return {{"space", round4(e.space)}, {"weight", round4(e.weight)}, {"time", round4(e.time)},
          {"flow", round4(e.flow)}};
}

const char* type_of(const EventData& d) {
  struct Visitor {
    const char* operator()(const InstructionEvent&) const { return "instruction"; }
    const char* operator()(const ParEvent&) const { return "par"; }
    const char* operator()(const SayEvent&) const { return "say"; }
    const char* operator()(const WorldEvent&) const { return "world"; }
    const char* operator()(const NoticeEvent&) const { return nullptr; }
    const char* operator()(const planner::TaskEvent&) const { return "task"; }
    const char* operator()(const attention::CaptureEvent&) const { return "capture"; }
    const char* operator()(const attention::GazeShift&) const { return "gaze_shift"; }
    const char* operator()(const attention::Blink&) const { return "blink"; }
    const char* operator()(const MutualGazeEvent&) const { return "mutual_gaze"; }
    const char* operator()(const GazeAversionEvent&) const { return "gaze_aversion"; }
    const char* operator()(const BmlFeedback&) const { return "bml"; }
  };
  return std::visit(Visitor{}, d);
}

// The fields after t, agent and type, in the trace's order.
void add_fields(ordered_json& e, const EventData& d) {
  std::visit(
      [&e](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, InstructionEvent> || std::is_same_v<T, WorldEvent>) {
          e["text"] = v.text;
        } else if constexpr (std::is_same_v<T, SayEvent>) {
          e["text"] = v.text;
          if (!v.to.empty()) e["to"] = v.to;
          if (v.duration_s > 0.0) e["duration_s"] = round4(v.duration_s);
        } else if constexpr (std::is_same_v<T, attention::Blink>) {
          e["close_s"] = round4(v.close_s);
          e["closed_s"] = round4(v.closed_s);
          e["open_s"] = round4(v.open_s);
          e["duration_s"] = round4(v.close_s + v.closed_s + v.open_s);
          e["gaze_evoked"] = v.gaze_evoked;
        } else if constexpr (std::is_same_v<T, MutualGazeEvent>) {
          e["with"] = v.with;
          e["status"] = v.start ? "start" : "end";
          if (!v.start) e["duration_s"] = round4(v.duration_s);
        } else if constexpr (std::is_same_v<T, GazeAversionEvent>) {
          e["from"] = v.from;
        } else if constexpr (std::is_same_v<T, ParEvent>) {
          nlohmann::json pj;
          par::to_json(pj, v.par);
          e["par"] = ordered_json(pj);
        } else if constexpr (std::is_same_v<T, planner::TaskEvent>) {
          e["task"] = v.task;
          e["id"] = v.id;
          e["object"] = name_or_null(v.object);
          e["status"] = planner::to_string(v.status);
          e["reason"] = name_or_null(v.reason);
        } else if constexpr (std::is_same_v<T, attention::CaptureEvent>) {
          e["object"] = v.object;
          e["noticed"] = v.noticed;
          e["person"] = v.person;
          e["collision"] = v.collision;
          e["probability"] = round4(v.probability);
          e["exposure_s"] = round4(v.exposure_s);
        } else if constexpr (std::is_same_v<T, attention::GazeShift>) {
          e["level"] = attention::to_string(v.level);
          e["behavior"] = attention::to_string(v.behavior);
          e["target"] = name_or_null(v.target);
          e["point"] = vec(v.point);
          e["amplitude_deg"] = round4(v.amplitude_deg);
          e["duration_s"] = round4(v.duration_s);
          e["peak_velocity_dps"] = round4(v.peak_velocity_dps);
          e["latency_s"] = round4(v.latency_s);
          e["head_amplitude_deg"] = round4(v.head_amplitude_deg);
          e["load"] = round4(v.load);
        } else if constexpr (std::is_same_v<T, BmlFeedback>) {
          e["feedback"] = to_string(v.kind);
          e["id"] = v.id;
          e["time"] = round4(v.time);
          e["global_time"] = round4(v.global_time);
          e["warning"] = name_or_null(v.type);
          e["text"] = name_or_null(v.text);
        }
      },
      d);
}

}  // namespace

void TraceRecorder::add_agent(const AgentInfo& a) {
  ordered_json params = ordered_json::object();
  for (const auto& [k, v] : a.parameters) params[k] = v;
  writer_.add_agent(
      {{"name", a.name}, {"height", round4(a.height)}, {"effort", effort_json(a.effort)}, {"parameters", params}});
}

void TraceRecorder::record(const SimEvent& event) {
  const char* type = type_of(event.data);
  if (!type) return;
  ordered_json e = {{"t", round4(event.t)}, {"agent", event.agent}, {"type", type}};
  add_fields(e, event.data);
  writer_.add_event(e);
}

void TraceRecorder::record(const FrameSample& frame) {
  ordered_json agents = ordered_json::object();
  for (const AgentSample& a : frame.agents) {
    ordered_json holding = ordered_json::array();
    for (const std::string& h : a.holding) holding.push_back(h);
    ordered_json tasks = ordered_json::array();
    for (const std::string& t : a.tasks) tasks.push_back(t);
    agents[a.name] = {{"root", vec(a.root)},
                      {"heading_deg", round4(a.heading * kRadToDeg)},
                      {"eye", vec(a.eye)},
                      {"gaze_target", name_or_null(a.gaze_target)},
                      {"gaze_dir", vec(a.gaze_dir)},
                      {"eye_yaw_deg", round4(a.eye_yaw * kRadToDeg)},
                      {"eye_pitch_deg", round4(a.eye_pitch * kRadToDeg)},
                      {"head_yaw_deg", round4(a.head_yaw * kRadToDeg)},
                      {"head_pitch_deg", round4(a.head_pitch * kRadToDeg)},
                      {"eyelid", round4(a.eyelid)},
                      {"jaw", round4(a.jaw)},
                      {"left_hand", vec(a.left_hand)},
                      {"right_hand", vec(a.right_hand)},
                      {"holding", holding},
                      {"tasks", tasks},
                      {"effort", effort_json(a.effort)}};
  }
  writer_.add_frame({{"t", round4(frame.t)}, {"agents", agents}});
}

}  // namespace vh::io
