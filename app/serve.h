#pragma once
// `vhuman serve`: the live 3D view (docs/viewer.md). Plays a storyboard (or
// nothing scripted) at real time on the simulation's own thread, serves the
// page over HTTP and keeps the REPL on the terminal, both feeding the same
// session. Runs until Ctrl-C (SIGINT or SIGTERM), or :quit / Ctrl-D on the
// terminal. With a replay folder, serves a finished run's scene.glb and
// trace.json to a page with a timeline instead, until Ctrl-C.
#include <cstdint>
#include <optional>
#include <string>

namespace vh::app {

// The port `vhuman serve` listens on unless told otherwise.
inline constexpr int kDefaultPort = 8017;

struct ServeOptions {
  std::string story;   // storyboard file; empty: none (or the demo)
  bool demo = false;   // play the built-in demo storyboard
  std::string replay;  // an output folder of `vhuman run` to play back instead
  std::string scene;   // scene file overriding the story's; empty: the story's
  std::string host = "127.0.0.1";
  int port = kDefaultPort;  // 0: any free port
  std::string three_dir;    // the npm three package's folder
  std::optional<int> fps;
  std::optional<std::uint64_t> seed;
  double speed = 1.0;
  bool paused = false;
};

// Returns the exit code; throws vh::InputError for a bad story or scene and
// std::runtime_error when the port cannot be had.
int run_serve(const ServeOptions& options);

}  // namespace vh::app
