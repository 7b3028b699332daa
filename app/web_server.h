#pragma once
// The HTTP side of `vhuman serve` (cpp-httplib, kept to web_server.cpp): the
// page and its scripts (embedded), three.js (read once at start from the npm
// package scripts/setup.sh installs), the scene as glTF, the pose and log
// stream (server-sent events) and the instruction and control endpoints
// (docs/viewer.md). It serves a fixed table of names: no part of a request
// path ever reaches the file system.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "live.h"

namespace vh::app {

// Request bodies above this many bytes get 413 (an instruction is at most
// parser::kMaxInputBytes, 16 KiB, and the JSON around it small).
inline constexpr std::size_t kMaxRequestBytes = 64 * 1024;
// Streams at once; one more gets 503. Each holds a server thread.
inline constexpr int kMaxViewers = 64;
// Instructions accepted from all pages together: a bucket of this many,
// refilled at kInstructionsPerSecond; past it, 429.
inline constexpr double kInstructionBurst = 8.0;
inline constexpr double kInstructionsPerSecond = 4.0;
// A viewer whose socket takes no bytes for this long is dropped (seconds).
inline constexpr int kWriteTimeoutSeconds = 5;
// Largest three.js file read at start, bytes (three.core.js is 1.5 MB).
inline constexpr std::size_t kMaxAssetBytes = 8u << 20;

struct WebOptions {
  std::string host = "127.0.0.1";
  int port = 8017;
  std::string three_dir;  // the npm package's folder (node_modules/three)
};

// A finished run to play back (vhuman serve --replay OUT/): its trace.json.
struct ReplayRun {
  std::string trace;      // the file's text, as written
  std::string state_json; // what /api/state answers: mode, fps, duration, agents, joints
};

class WebServer {
 public:
  // Serves the live run, or (live null) the replay. Reads the three.js files;
  // a missing one is reported by missing_assets() and answered with 404
  // naming the set-up script.
  WebServer(LiveRun* live, std::vector<std::uint8_t> scene_glb, WebOptions options, ReplayRun replay = {});
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  // Binds (throws std::runtime_error naming host and port if it cannot) and
  // serves on a thread of its own; returns the port (the one asked for, or
  // the one the system chose for port 0).
  int start();
  // Ends every stream and stops serving; idempotent.
  void stop();

  std::vector<std::string> missing_assets() const;
  int viewers() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vh::app
