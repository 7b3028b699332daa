#include "vh/io/trace_writer.h"

#include <nlohmann/json.hpp>

#include "vh/io/file_output.h"

namespace vh::io {

struct TraceWriter::Impl {
  int fps;
  std::uint64_t seed;
  nlohmann::ordered_json agents = nlohmann::ordered_json::array();
  std::vector<std::string> events;  // each already serialised: one line
  std::vector<std::string> frames;
};

TraceWriter::TraceWriter(int fps, std::uint64_t seed) : impl_(new Impl{fps, seed, {}, {}, {}}) {}
TraceWriter::~TraceWriter() = default;

void TraceWriter::add_agent(const nlohmann::ordered_json& agent) { impl_->agents.push_back(agent); }
void TraceWriter::add_event(const nlohmann::ordered_json& event) {
  impl_->events.push_back(event.dump());
}
void TraceWriter::add_frame(const nlohmann::ordered_json& frame) {
  impl_->frames.push_back(frame.dump());
}
std::size_t TraceWriter::event_count() const { return impl_->events.size(); }
std::size_t TraceWriter::frame_count() const { return impl_->frames.size(); }

std::string TraceWriter::str(double duration) const {
  auto list = [](std::string& out, const std::vector<std::string>& items) {
    out += "[";
    for (std::size_t i = 0; i < items.size(); ++i) {
      out += i ? ",\n  " : "\n  ";
      out += items[i];
    }
    out += items.empty() ? "]" : "\n]";
  };
  std::string out = "{\"format\": \"" + std::string(kTraceFormat) + "\", \"version\": " +
                    std::to_string(kTraceVersion) + ", \"fps\": " + std::to_string(impl_->fps) +
                    ", \"seed\": " + std::to_string(impl_->seed) +
                    ", \"duration\": " + nlohmann::json(duration).dump() + ",\n\"agents\": " +
                    impl_->agents.dump() + ",\n\"events\": ";
  list(out, impl_->events);
  out += ",\n\"frames\": ";
  list(out, impl_->frames);
  out += "}\n";
  return out;
}

void TraceWriter::write(const std::string& path, double duration) const {
  write_file_atomic(path, str(duration));
}

}  // namespace vh::io
