#pragma once
// What `vhuman serve` streams to its viewers: the latest pose frame and a
// bounded log of narration lines, each as ready-to-send server-sent-event
// text. The simulation thread publishes without ever waiting for a viewer;
// each viewer's thread pulls what is new for it. A viewer that falls behind
// skips to the latest frame (frames are snapshots, not deltas) and, past the
// log's capacity, loses the oldest lines with a note saying how many.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

namespace vh::app {

class Broadcast {
 public:
  // log_capacity: log lines kept for viewers that are behind or just joined
  // [Limit: >= 1].
  explicit Broadcast(std::size_t log_capacity);

  // Where one viewer is: the last frame and log line it was sent.
  struct Cursor {
    std::uint64_t frame = 0;
    std::uint64_t log = 0;
  };
  // A new viewer's cursor: no frame yet, and the last `backlog` log lines to
  // come (the recent history of the session).
  Cursor join(std::size_t backlog) const;

  // data: one line of JSON, sent as an SSE event "frame" or "log".
  void publish_frame(const std::string& data);
  void publish_log(const std::string& data);
  // Wakes every viewer and makes next() return false from now on.
  void close();
  bool closed() const;

  // Waits until there is something newer than `at` or `timeout` passes, then
  // appends the SSE text to send (possibly nothing) to `out` and moves `at`.
  // Returns false once closed.
  bool next(Cursor& at, std::string& out, std::chrono::milliseconds timeout) const;

  std::uint64_t frames_published() const;

 private:
  mutable std::mutex mu_;
  mutable std::condition_variable changed_;
  std::size_t capacity_;
  std::shared_ptr<const std::string> frame_;  // SSE text of the latest frame
  std::uint64_t frame_seq_ = 0;
  std::deque<std::shared_ptr<const std::string>> log_;  // SSE text, oldest first
  std::uint64_t log_seq_ = 0;  // sequence number of log_.back()
  bool closed_ = false;
};

}  // namespace vh::app
