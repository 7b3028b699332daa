#pragma once
// Storyboards (docs/storyboard.md): line-oriented scripts that direct a scene.
//   scene default | scene PATH            the scene (default: the embedded one)
//   seed N   fps N   end T                settings (T in seconds, "2.5" or "2.5s")
//   camera X Y Z looking at X Y Z         the view for frames and the contact sheet
//   AGENT PARAM VALUE                     an agent parameter ("ava distractibility 0.8")
//   AGENT effort WORD [AMOUNT]...         default Effort ("ava effort light free")
//   at T: AGENT, INSTRUCTION              an instruction in the REPL's English
//   at T: world, EVENT                    move / set / bring in / remove
//   after AGENT finishes: AGENT, ...      when AGENT goes idle (in file order)
//   when AGENT reaches X: AGENT, ...      the first time AGENT is near X
//   when AGENT sees X: AGENT, ...         the first time AGENT sees X
//   expect ...                            expectations (expectation.h)
//   # comment
// Every malformed line is reported with file:line:column, what was expected and
// a suggestion for a misspelt word; the story does not start if any line is wrong.
// An instruction's English is read by run_story (story_runner.h), which knows
// the scene's agents.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "vh/base/diagnostic.h"
#include "vh/par/effort.h"
#include "vh/runtime/expectation.h"

namespace vh::runtime {

// A scripted change to the world ("at 4: world, move the ball to 2 0 3 over 1.5s").
struct WorldEvent {
  enum class Kind { Move, SetState, BringIn, Remove };
  Kind kind = Kind::Move;
  std::string object;  // phrase as written: "the ball"; BringIn: where ("the door")
  SourceLoc object_loc;
  glm::vec3 to{0.0f};  // Move: destination base centre, metres
  double over_s = 0.0; // Move: duration, seconds (0: at once)
  std::string value;   // SetState: the state value; BringIn: the newcomer's name
  SourceLoc value_loc;
};

// What starts a cue.
struct Trigger {
  enum class Kind { At, AfterFinishes, WhenReaches, WhenSees };
  Kind kind = Kind::At;
  std::string agent;   // whose finishing, reaching or seeing
  std::string target;  // X of reaches / sees, as written
  SourceLoc agent_loc, target_loc;
};

struct Cue {
  double t = 0.0;  // seconds, for Trigger::Kind::At
  Trigger when;
  std::string agent;        // who is told, or "world"
  std::string instruction;  // the text after "AGENT," (for world events too)
  std::optional<WorldEvent> world;  // set when agent == "world"
  SourceLoc loc;            // where "AGENT, INSTRUCTION" starts (the agent's name)
  SourceLoc agent_loc;
  // Where the instruction text itself starts: a parser diagnostic's byte span
  // is counted from here (column + begin).
  SourceLoc text_loc;
};

struct AgentSetting {
  std::string agent;
  std::map<std::string, double> params;  // by name; validated by the owning module
  std::map<std::string, SourceLoc> param_locs;  // where each value is
  std::map<std::string, SourceLoc> name_locs;   // where each name is
  std::optional<par::Effort> effort;  // replaces the scene's
  SourceLoc loc;
};

struct StoryCamera {
  glm::vec3 position{0.0f};
  glm::vec3 target{0.0f};
};

struct Story {
  std::string file;
  std::string scene = "default";  // "default" or a path relative to the story's folder
  SourceLoc scene_loc;            // where the scene line names it (line 0: no such line)
  std::optional<std::uint64_t> seed;
  std::optional<int> fps;
  std::optional<double> end;  // seconds; nullopt: when every agent is idle
  SourceLoc end_loc;           // where the end line's time is
  std::optional<StoryCamera> camera;
  std::vector<Cue> cues;       // timed, sorted by time, stable
  std::vector<Cue> reactions;  // event-triggered, in file order
  std::vector<AgentSetting> settings;  // one per agent, merged
  std::vector<Expectation> expectations;  // in file order
  std::size_t statements = 0;  // lines that are neither blank nor a comment

  // Names of agents that world events bring in.
  std::vector<std::string> newcomers() const;
};

// Throws InputError listing every bad line (one per line of the message; after
// 20, reading stops and the message says so). A line is at most 32 KiB of UTF-8 text without
// control characters other than tab; an instruction at most
// parser::kMaxInputBytes.
Story parse_story(std::string_view text, const std::string& filename);
// Also refuses a file over 4 MiB (read no further) and one with no statements.
Story load_story_file(const std::string& path);
// The embedded demo storyboard (data/demo.story).
Story demo_story();

}  // namespace vh::runtime
