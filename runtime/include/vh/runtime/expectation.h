#pragma once
// Expectations: the `expect` lines of a storyboard (docs/storyboard.md), which
// turn a story into a conversational-agent test.
//
//   expect at T: PREDICATE            holds at the tick nearest T
//   expect by T: PREDICATE            holds at some tick from the start to T
//   expect between T1 and T2: PRED    holds at some tick in [T1, T2]
//
// A predicate may say `never` (holds at no tick of the window) or `always`
// (holds at every tick of it): "ava never looks at the ball", "ava is always
// near the table". Predicates, with X an object ("the red cup") or an agent:
//
//   AGENT looks at X    the gaze ray passes within kGazeToleranceDeg of X's bounds
//   AGENT is near X     the root is within kNearDistance of X's footprint
//   AGENT reaches X     the same as `is near`
//   AGENT holds X       X is in one of AGENT's hands
//   AGENT is doing A    a task named A ("walk", "look at", "walking") is running
//   AGENT is idle       no task and no locomotion
//   AGENT says "TEXT"   AGENT spoke a line containing TEXT (case-insensitive)
//                       within the window (for `at`: by T)
//   AGENT sees X        X in the visual field and at least kSeenFraction visible
//   X is on Y           X rests on Y's top surface
//   BLOCK:BEH SYNC      BML feedback: the sync point was reached ("bml1:g1
//                       stroke"; "bml1 end" for a block), docs/bml.md
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vh/base/diagnostic.h"

namespace vh::runtime {

class Simulation;

// Angle between the gaze direction and the nearest point of the target's
// bounds (objects) or body capsules' bounds (agents) for "looks at", degrees.
inline constexpr float kGazeToleranceDeg = 5.0f;
// "is near": horizontal distance from the agent's root to X's footprint
// (another agent: to its root), metres. A walk stops 0.35 m from the footprint.
inline constexpr float kNearDistance = 1.0f;
// "sees": fraction of X's RayScene::visibility samples not blocked, [0, 1] …
inline constexpr float kSeenFraction = 0.2f;
// … and X's centre within this angle of the gaze direction (the visual
// field's half-width), degrees.
inline constexpr float kFieldHalfWidthDeg = 100.0f;

struct Predicate {
  enum class Kind { LooksAt, Near, Holds, Doing, Idle, Says, Sees, On, Bml };
  enum class Mode { Plain, Never, Always };
  Kind kind = Kind::LooksAt;
  Mode mode = Mode::Plain;
  std::string subject;  // agent name, or the object phrase for `On`
  std::string object;   // phrase as written ("the red cup", "ben"); the action for Doing; Bml: the feedback id
  std::string text;     // for Says
  SourceLoc subject_loc, object_loc;
};

struct Expectation {
  enum class Window { At, By, Between };
  Window window = Window::At;
  double t1 = 0.0, t2 = 0.0;  // seconds; At: t1 = t2 = T; By: t1 = 0, t2 = T
  Predicate predicate;
  std::string text;  // the line as written, after "expect "
  SourceLoc loc;     // the line's start
};

// Parses the part after "expect " (e.g. "by 9: ava says \"table\""); `at` is
// where `text` starts (file, line, 1-based column). Throws InputError at the offending
// column with what was expected and, for a misspelt word, a suggestion.
Expectation parse_expectation(std::string_view text, const SourceLoc& at);

struct ExpectationResult {
  const Expectation* expectation = nullptr;
  bool passed = false;
  std::string expected;  // "ava looks at the table (within 5 deg) at 2.00 s"
  std::string happened;  // what was observed when it was decided
  double at = 0.0;       // simulated seconds when it was decided (the story's end if never)
};

// Checks expectations against a running simulation, tick by tick.
class ExpectationChecker {
 public:
  // Resolves every name against the simulation's world and agents (plus
  // `later_agents`, who enter during the story). Throws InputError listing
  // every unknown name, each at its file:line:column with a suggestion.
  ExpectationChecker(const std::vector<Expectation>& expectations, const Simulation& sim,
                     const std::vector<std::string>& later_agents);
  ~ExpectationChecker();
  ExpectationChecker(const ExpectationChecker&) = delete;
  ExpectationChecker& operator=(const ExpectationChecker&) = delete;

  // Observes the simulation at its current time; call once per tick.
  void observe(const Simulation& sim);
  // Decides every expectation still open (the story ended at sim.time()).
  // Results point into the expectations given to the constructor.
  std::vector<ExpectationResult> finish(const Simulation& sim);
  // Last time any expectation needs to be observed, seconds.
  double last_time() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Whether a predicate holds now, and a description of what was seen (for
// failure reports). Exposed for `when AGENT sees X:` and `when AGENT reaches X:`
// triggers. Throws InputError if a name is unknown.
struct Observation {
  bool holds = false;
  std::string seen;
  double measure = 0.0;  // angle (deg) or distance (m) where one applies, else 0
};
Observation observe_predicate(const Predicate& p, const Simulation& sim, double since);

// By edit distance (a swap of neighbours is one edit): the closest of `options` to `word` if it is close
// enough to be a plausible misspelling, else empty.
std::string suggest(std::string_view word, const std::vector<std::string>& options);

}  // namespace vh::runtime
