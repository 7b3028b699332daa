#include "vh/io/trace_writer.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "vh/io/file_output.h"
#include "spool.h"

namespace vh::io {
namespace {

// One list of the trace (events or frames) as the text between its brackets:
// "\n  line" for the first item, ",\n  line" for each next one.
struct List {
  Spool text;
  std::size_t count = 0;

  void add(const std::string& line) {
    text.append(count++ ? std::string_view(",\n  ") : std::string_view("\n  "));
    text.append(line);
  }

  // Hands the whole list, brackets included, to out(std::string_view).
  template <class Out>
  void emit(Out& out) const {
    out("[");
    text.for_each_chunk(out);
    out(count ? "\n]" : "]");
  }
};

}  // namespace

struct TraceWriter::Impl {
  int fps;
  std::uint64_t seed;
  std::size_t memory_bytes;
  nlohmann::ordered_json agents = nlohmann::ordered_json::array();
  List events, frames;

  void bound() {
    if (events.text.in_memory() + frames.text.in_memory() <= memory_bytes) return;
    events.text.spill();
    frames.text.spill();
  }

  template <class Out>
  void emit(double duration, Out& out) const {
    out("{\"format\": \"");
    out(kTraceFormat);
    out("\", \"version\": " + std::to_string(kTraceVersion) + ", \"fps\": " + std::to_string(fps) +
        ", \"seed\": " + std::to_string(seed) + ", \"duration\": " + nlohmann::json(duration).dump() +
        ",\n\"agents\": " + agents.dump() + ",\n\"events\": ");
    events.emit(out);
    out(",\n\"frames\": ");
    frames.emit(out);
    out("}\n");
  }
};

TraceWriter::TraceWriter(int fps, std::uint64_t seed, std::size_t memory_bytes)
    : impl_(new Impl{fps, seed, memory_bytes, nlohmann::ordered_json::array(), {}, {}}) {}
TraceWriter::~TraceWriter() = default;

void TraceWriter::add_agent(const nlohmann::ordered_json& agent) { impl_->agents.push_back(agent); }
void TraceWriter::add_event(const nlohmann::ordered_json& event) {
  impl_->events.add(event.dump());
  impl_->bound();
}
void TraceWriter::add_frame(const nlohmann::ordered_json& frame) {
  impl_->frames.add(frame.dump());
  impl_->bound();
}
std::size_t TraceWriter::event_count() const { return impl_->events.count; }
std::size_t TraceWriter::frame_count() const { return impl_->frames.count; }
std::size_t TraceWriter::buffered_bytes() const {
  return impl_->events.text.in_memory() + impl_->frames.text.in_memory();
}
std::size_t TraceWriter::spilled_bytes() const {
  return static_cast<std::size_t>(impl_->events.text.in_file() + impl_->frames.text.in_file());
}

std::string TraceWriter::str(double duration) const {
  std::string text;
  text.reserve(buffered_bytes() + spilled_bytes() + 256);
  auto out = [&](std::string_view s) { text.append(s); };
  impl_->emit(duration, out);
  return text;
}

// Streamed from the lists to the file: the trace is never whole in memory.
void TraceWriter::write(const std::string& path, double duration) const {
  AtomicFile file(path);
  auto out = [&](std::string_view s) { file.write(s); };
  impl_->emit(duration, out);
  file.commit();
}

}  // namespace vh::io
