#pragma once
// Runs a storyboard headless and writes its outputs.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "vh/runtime/simulation.h"
#include "vh/runtime/story.h"

namespace vh::runtime {

struct RunOptions {
  std::string scene;                  // overrides the story's scene when non-empty
  std::string out_dir = "out";        // created if missing
  std::optional<int> fps;             // override the story's
  std::optional<std::uint64_t> seed;  // override the story's
  int trace_every = 1;
  int frames_every = 0;                 // write OUT/frames/frame_NNNNN.png every N ticks; 0: none
  int frame_width = 960, frame_height = 540;  // pixels
  // After the last cue, with no `end`, run at most this long for agents to go idle.
  double idle_limit_s = 120.0;
  std::function<void(const Narration&)> on_narration;  // called as lines happen
};

struct RunSummary {
  double duration = 0.0;  // simulated seconds
  SimStats stats;
  std::vector<std::string> files;  // written, in order
};

// The scene a story names: the embedded default or a file (throws InputError).
world::SceneDesc load_story_scene(const std::string& scene);

// Throws InputError for a bad scene or an agent the story names that the scene
// lacks (before anything is written); std::runtime_error if outputs cannot be
// written (nothing partial is left).
RunSummary run_story(const Story& story, const RunOptions& options);

}  // namespace vh::runtime
