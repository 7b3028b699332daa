#include "vh/io/trace_writer.h"

#include <cstdio>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "vh/io/file_output.h"

namespace vh::io {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// One list of the trace (events or frames) as the text between its brackets:
// "\n  line" for the first item, ",\n  line" for each next one. The oldest
// part may sit in an anonymous temporary file, the rest in `text`.
struct Spool {
  std::string text;
  std::unique_ptr<std::FILE, FileCloser> file;
  std::size_t in_file = 0;  // bytes of the list in the file, which come before `text`
  std::size_t count = 0;
  bool file_failed = false;  // no file could be made or written: keep everything in memory

  void add(const std::string& line) {
    text += count++ ? ",\n  " : "\n  ";
    text += line;
  }

  void spill() {
    if (text.empty() || file_failed) return;
    if (!file) file.reset(std::tmpfile());
    if (!file) {
      file_failed = true;
      return;
    }
    // A short write leaves bytes past in_file that are never read back.
    if (std::fwrite(text.data(), 1, text.size(), file.get()) != text.size() || std::fflush(file.get()) != 0) {
      file_failed = true;
      return;
    }
    in_file += text.size();
    text.clear();  // keeps its capacity: the next lines reuse it
  }

  // Appends the whole list, brackets included, to out.
  void append_to(std::string& out) const {
    out += "[";
    if (in_file > 0) {
      std::FILE* f = file.get();
      std::size_t at = out.size();
      out.resize(at + in_file);
      std::clearerr(f);
      bool ok = std::fseek(f, 0, SEEK_SET) == 0 && std::fread(out.data() + at, 1, in_file, f) == in_file;
      // Back to the end of what was written, where the next spill goes.
      ok = std::fseek(f, static_cast<long>(in_file), SEEK_SET) == 0 && ok;
      if (!ok) throw std::runtime_error("cannot read back the trace's temporary file");
    }
    out += text;
    out += count ? "\n]" : "]";
  }
};

}  // namespace

struct TraceWriter::Impl {
  int fps;
  std::uint64_t seed;
  std::size_t memory_bytes;
  nlohmann::ordered_json agents = nlohmann::ordered_json::array();
  Spool events, frames;

  void bound() {
    if (events.text.size() + frames.text.size() <= memory_bytes) return;
    events.spill();
    frames.spill();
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
std::size_t TraceWriter::buffered_bytes() const { return impl_->events.text.size() + impl_->frames.text.size(); }
std::size_t TraceWriter::spilled_bytes() const { return impl_->events.in_file + impl_->frames.in_file; }

std::string TraceWriter::str(double duration) const {
  std::string head = "{\"format\": \"" + std::string(kTraceFormat) + "\", \"version\": " +
                     std::to_string(kTraceVersion) + ", \"fps\": " + std::to_string(impl_->fps) +
                     ", \"seed\": " + std::to_string(impl_->seed) +
                     ", \"duration\": " + nlohmann::json(duration).dump() + ",\n\"agents\": " +
                     impl_->agents.dump() + ",\n\"events\": ";
  std::string out;
  out.reserve(head.size() + buffered_bytes() + spilled_bytes() + 32);
  out += head;
  impl_->events.append_to(out);
  out += ",\n\"frames\": ";
  impl_->frames.append_to(out);
  out += "}\n";
  return out;
}

void TraceWriter::write(const std::string& path, double duration) const {
  write_file_atomic(path, str(duration));
}

}  // namespace vh::io
