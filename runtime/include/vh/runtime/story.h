#pragma once
// Storyboards (docs/storyboard.md): line-oriented scripts that direct a scene.
//   scene default | scene PATH      the scene (default: the embedded one)
//   seed N   fps N   end T          settings (T in seconds, "2.5" or "2.5s")
//   at T: AGENT, INSTRUCTION        an instruction in the REPL's English
//   # comment
// Every malformed line is reported with file:line:column; the story does not
// start if any line is wrong.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vh/par/diagnostic.h"

namespace vh::runtime {

struct Cue {
  double t = 0.0;  // seconds
  std::string agent;
  std::string instruction;
  SourceLoc loc;
};

struct Story {
  std::string file;
  std::string scene = "default";  // "default" or a path relative to the story's folder
  std::optional<std::uint64_t> seed;
  std::optional<int> fps;
  std::optional<double> end;  // seconds; nullopt: when every agent is idle
  std::vector<Cue> cues;      // sorted by time, stable
};

// Throws InputError listing every bad line (one per line of the message).
Story parse_story(std::string_view text, const std::string& filename);
Story load_story_file(const std::string& path);
// The embedded demo storyboard (data/demo.story).
Story demo_story();

}  // namespace vh::runtime
