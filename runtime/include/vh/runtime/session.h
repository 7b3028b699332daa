#pragma once
// The REPL's logic, independent of the terminal: one line in (a ':' command or
// an instruction), text out. The readline front end and piped input both use it,
// so what a user sees and what a test checks are the same.
#include <atomic>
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

  // Handles one line; returns what to print (may be empty). ":quit" (or a bare
  // "quit", "exit") sets quit(); "help" is ":help"; a line starting with '#'
  // is a comment. addressee: who an instruction naming nobody is for (empty:
  // the first agent).
  std::string handle(std::string_view line, std::string_view addressee = {});
  bool quit() const { return quit_; }
  // The last line handled could not be carried out: refused (too long, not
  // text), an unknown command or bad arguments, or an instruction the parser
  // or the planner refused. A clarification question is not a failure.
  bool failed() const { return failed_; }
  // A line worth keeping in the history: text, within the parser's size limit.
  static bool storable(std::string_view line);

  // Asks the instruction running in handle() to stop: its agents are told to
  // stop and handle() returns at the next tick. Safe to call from a signal
  // handler (it only sets a lock-free flag).
  void interrupt() { interrupted_.store(true, std::memory_order_relaxed); }

  // Live: the simulation runs on its own clock (vhuman serve), so an
  // instruction is only told to it, not run until its agents are idle; its
  // narration is the stepper's to take, and :wait is refused.
  void set_live(bool live) { live_ = live; }
  bool live() const { return live_; }

  // Words that complete `prefix`, the word being typed, where `before` is the
  // line up to it: commands after ':'; at the start of the line agents, verbs
  // and the bare commands; after an agent's name, verbs; after a verb, the
  // scene's object names, categories and adjectives.
  std::vector<std::string> completions(std::string_view before, std::string_view prefix) const;
  std::vector<std::string> completions(std::string_view prefix) const { return completions({}, prefix); }

  Simulation& sim() { return sim_; }
  static std::string help();

 private:
  std::string run_for(double seconds, bool until_idle);
  std::string scene_summary() const;
  std::string agents_summary() const;
  std::string objects_summary() const;
  std::string command(std::string_view cmd, std::string_view arg);
  std::string trace_command(std::string_view cmd, std::string_view arg);

  world::SceneDesc scene_;
  std::unique_ptr<Simulation> owned_;  // null when the simulation is borrowed
  Simulation& sim_;
  double max_wait_s_;
  bool quit_ = false;
  bool live_ = false;
  bool failed_ = false;
  std::atomic<bool> interrupted_{false};
  static_assert(std::atomic<bool>::is_always_lock_free);
};

// "[  1.20s] ava: starts to walk to the table"
std::string format_narration(const Narration& n);

}  // namespace vh::runtime
