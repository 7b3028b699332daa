#pragma once
// Typed simulation records (sim_events.h) → the lines a person reads on the
// terminal: "ava: starts to pick up the red cup", "ben: looks at the lamp
// (deliberate look, 32 deg, head 10 deg)". The words for tasks and things live
// here, not in the simulation.
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "vh/io/sim_events.h"

namespace vh::io {

// A line of what happened, for the terminal.
struct Narration {
  double t = 0.0;
  std::string agent;  // empty for the system
  std::string text;
};

class Narrator {
 public:
  // is_agent tells an agent's name (said as it is: "ben") from an object's
  // (said with its article: "the red cup").
  explicit Narrator(std::function<bool(std::string_view)> is_agent) : is_agent_(std::move(is_agent)) {}

  // The line for one event, appended to `out`; events a person need not hear
  // (instructions, PARs, captures, a gaze shift to the target already told)
  // add nothing.
  void narrate(const SimEvent& event, std::vector<Narration>& out);

  // "I couldn't pick up the red cup.": what an agent says for a failed task
  // that gave no reason.
  std::string could_not(std::string_view task, std::string_view object) const;

 private:
  std::string noun_phrase(std::string_view name) const;
  // "pick up the red cup", "wave at ben".
  std::string task_phrase(std::string_view task, std::string_view object) const;

  std::function<bool(std::string_view)> is_agent_;
  std::map<std::string, std::string, std::less<>> told_gaze_;  // by agent: last gaze target told
};

}  // namespace vh::io
