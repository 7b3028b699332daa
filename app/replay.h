#pragma once
// `vhuman serve --replay OUT/`: a finished run's scene.glb and trace.json,
// read once and checked before anything listens.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "web_server.h"

namespace vh::app {

// Largest files a replay reads, bytes: about an hour of two agents' run
// (the glb is 2.1 KB per agent-frame, the trace about 1 KB).
inline constexpr std::size_t kMaxReplayGlbBytes = std::size_t{512} << 20;
inline constexpr std::size_t kMaxReplayTraceBytes = std::size_t{512} << 20;

struct Replay {
  std::vector<std::uint8_t> glb;
  ReplayRun run;
};

// Throws vh::InputError naming the file: missing, not a regular file, too
// large, a trace that is not vhuman-trace version 1, or a glb that is not
// glTF binary.
Replay load_replay(const std::string& dir);

}  // namespace vh::app
