#pragma once
// trace.json (docs/trace-format.md): a header (format, version, fps, seed,
// duration, agents), then events and frames, each on a line of its own so the
// file diffs and greps well. The runtime fills in the fields; this class owns
// the layout and the atomic write.
//
// Memory: each event and frame is kept as its serialised line, not as a json
// object. Once the lines held in memory pass `memory_bytes`, they are moved to
// an anonymous temporary file (std::tmpfile, deleted when the writer goes), so
// a long run holds at most about `memory_bytes` plus one line of trace text;
// write() streams the lists to the output a MiB at a time (the trace is never
// whole in memory), str() builds it; the bytes are the same either way.
// If no temporary file can be made or written, the lines stay in memory.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace vh::io {

inline constexpr const char* kTraceFormat = "vhuman-trace";
inline constexpr int kTraceVersion = 1;
// Default bound on trace text held in memory, bytes (4 MiB: about 30 s of
// events for 50 agents).
inline constexpr std::size_t kTraceMemoryBytes = std::size_t{4} << 20;

class TraceWriter {
 public:
  // memory_bytes: trace text (events and frames together) kept in memory
  // before it goes to the temporary file [Limit: >= 0; 0 spills every line].
  TraceWriter(int fps, std::uint64_t seed, std::size_t memory_bytes = kTraceMemoryBytes);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void add_agent(const nlohmann::ordered_json& agent);
  // An event object with at least "t", "agent" and "type".
  void add_event(const nlohmann::ordered_json& event);
  void add_frame(const nlohmann::ordered_json& frame);

  std::size_t event_count() const;
  std::size_t frame_count() const;
  // Bytes of event and frame text held in memory now (not yet in the file).
  std::size_t buffered_bytes() const;
  // Bytes of event and frame text moved to the temporary file so far.
  std::size_t spilled_bytes() const;
  // The whole trace as text; duration in seconds. Throws std::runtime_error
  // if the temporary file cannot be read back.
  std::string str(double duration) const;
  // Throws std::runtime_error naming the path if it cannot be written.
  void write(const std::string& path, double duration) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vh::io
