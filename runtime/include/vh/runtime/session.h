#pragma once
// The REPL's logic, independent of the terminal: one line in (a ':' command or
// an instruction), text out. The readline front end and piped input both use it,
// so what a user sees and what a test checks are the same.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vh/runtime/simulation.h"

namespace vh::runtime {

class Session {
 public:
  // max_wait_s bounds how long an instruction runs before the prompt returns.
  Session(const world::SceneDesc& scene, SimOptions options, double max_wait_s = 60.0);
  // Over a simulation someone else owns and steps (vhuman serve playing a
  // story); it must outlive the session. The session is live (set_live).
  Session(const world::SceneDesc& scene, Simulation& sim);

  // Handles one line; returns what to print (may be empty). ":quit" sets quit().
  // addressee: who an instruction naming nobody is for (empty: the first agent).
  std::string handle(std::string_view line, std::string_view addressee = {});
  bool quit() const { return quit_; }

  // Live: the simulation runs on its own clock (vhuman serve), so an
  // instruction is only told to it, not run until its agents are idle; its
  // narration is the stepper's to take, and :wait is refused.
  void set_live(bool live) { live_ = live; }
  bool live() const { return live_; }

  // Words that complete `prefix` at the start of a word: commands (after ':'),
  // agent names, verbs and object names.
  std::vector<std::string> completions(std::string_view prefix) const;

  Simulation& sim() { return sim_; }
  static std::string help();

 private:
  std::string run_for(double seconds, bool until_idle);
  std::string scene_summary() const;

  world::SceneDesc scene_;
  std::unique_ptr<Simulation> owned_;  // null when the simulation is borrowed
  Simulation& sim_;
  double max_wait_s_;
  bool quit_ = false;
  bool live_ = false;
};

// "[  1.20s] ava: starts to walk to the table"
std::string format_narration(const Narration& n);

}  // namespace vh::runtime
