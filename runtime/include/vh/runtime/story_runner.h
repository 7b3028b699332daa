#pragma once
// Runs a storyboard headless: cues, world events, event-triggered lines and
// expectations, tick by tick; writes its outputs (docs/outputs.md).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vh/runtime/expectation.h"
#include "vh/runtime/simulation.h"
#include "vh/runtime/story.h"

namespace vh::runtime {

struct RunOptions {
  std::string scene;                  // overrides the story's scene when non-empty
  // A scene already in memory, used instead of loading one (the sim fuzz
  // target); not owned.
  const world::SceneDesc* scene_desc = nullptr;
  std::string out_dir = "out";        // created if missing
  std::optional<int> fps;             // override the story's
  std::optional<std::uint64_t> seed;  // override the story's
  int trace_every = 1;
  // false: run headless and write nothing (`vhuman test`).
  bool write_outputs = true;
  int frames_every = 0;                 // write OUT/frames/frame_NNNNN.png every N ticks; 0: none
  int frame_width = 960, frame_height = 540;  // pixels
  // Contact sheet OUT/sheet.png: a frame every N ticks tiled into one image; 0: none.
  int sheet_every = 0;
  int sheet_tile_width = 320, sheet_tile_height = 180;  // pixels per tile
  // After the last cue and expectation, with no `end`, run at most this long
  // for agents to go idle, seconds.
  double idle_limit_s = 120.0;
  // Stop after this many ticks whatever the story says (the sim fuzz target
  // runs a few); 0: no limit.
  std::uint64_t max_ticks = 0;
  std::function<void(const Narration&)> on_narration;  // called as lines happen
  // Called once a tick, after the tick's cues and before its step, with the
  // running simulation (vhuman serve paces the run in real time here and
  // tells it its viewers' instructions); returning false ends the run.
  std::function<bool(Simulation&)> on_tick;
  // true: the run ends only when on_tick says so, not with the story's end,
  // its last cue or its agents going idle (a live view goes on after the
  // story). Use with write_outputs = false, whose limits bound a recording;
  // the trace is still recorded (spilling to a temporary file past 4 MiB),
  // for the REPL's :trace.
  bool open_ended = false;
  // Called every tick with the simulated time and the expected end (seconds;
  // the end may grow while the story waits for agents to go idle).
  std::function<void(double t, double expected_end)> on_progress;
};

struct RunSummary {
  double duration = 0.0;  // simulated seconds
  SimStats stats;
  std::vector<std::string> files;  // written, in order
  // One per expectation, in file order; they point into the Story run.
  std::vector<ExpectationResult> expectations;
  int passed() const;
  int failed() const;
};

// The scene a story names: the embedded default or a file (throws InputError).
world::SceneDesc load_story_scene(const std::string& scene);

// Throws InputError for a bad scene, a name the story uses that the scene
// lacks (agents, objects, state values) or an instruction the parser cannot
// read whatever the world holds when it runs (an unknown verb, "or", an empty
// clause; at the column of the word at fault): every one, each at its line,
// before anything is written. What depends on the world then (an object
// removed, an agent not yet in, which of two cups) is answered during the run.
// std::runtime_error if outputs cannot be written (nothing partial is left).
RunSummary run_story(const Story& story, const RunOptions& options);

// "walk.story:12:1: expect by 4: ava is near the table" and the two indented
// lines "expected: …" and "happened: …".
std::string format_failure(const ExpectationResult& r);

}  // namespace vh::runtime
