#pragma once
// Typed simulation records (sim_events.h) → trace.json (docs/trace-format.md):
// the one place that knows the trace's field names and rounding. The
// TraceWriter below it owns the file layout, the memory bound and the write.
#include <cstdint>
#include <string>

#include "vh/io/sim_events.h"
#include "vh/io/trace_writer.h"

namespace vh::io {

class TraceRecorder {
 public:
  TraceRecorder(int fps, std::uint64_t seed) : writer_(fps, seed) {}

  void add_agent(const AgentInfo& agent);
  // An event line; a NoticeEvent is not part of the trace and is skipped.
  void record(const SimEvent& event);
  void record(const FrameSample& frame);

  const TraceWriter& writer() const { return writer_; }

 private:
  TraceWriter writer_;
};

}  // namespace vh::io
