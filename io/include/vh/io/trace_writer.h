#pragma once
// trace.json (docs/trace-format.md): a header (format, version, fps, seed,
// duration, agents), then events and frames, each on a line of its own so the
// file diffs and greps well. The runtime fills in the fields; this class owns
// the layout and the atomic write.
#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace vh::io {

inline constexpr const char* kTraceFormat = "vhuman-trace";
inline constexpr int kTraceVersion = 1;

class TraceWriter {
 public:
  TraceWriter(int fps, std::uint64_t seed);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void add_agent(const nlohmann::ordered_json& agent);
  // An event object with at least "t", "agent" and "type".
  void add_event(const nlohmann::ordered_json& event);
  void add_frame(const nlohmann::ordered_json& frame);

  std::size_t event_count() const;
  std::size_t frame_count() const;
  // The whole trace as text; duration in seconds.
  std::string str(double duration) const;
  void write(const std::string& path, double duration) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vh::io
