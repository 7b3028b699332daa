#include "broadcast.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace vh::app {
namespace {

std::shared_ptr<const std::string> sse(const char* event, const std::string& data) {
  return std::make_shared<const std::string>(std::string("event: ") + event + "\ndata: " + data + "\n\n");
}

}  // namespace

Broadcast::Broadcast(std::size_t log_capacity) : capacity_(log_capacity) {
  if (capacity_ < 1) throw std::invalid_argument("Broadcast: log capacity must be at least 1");
}

Broadcast::Cursor Broadcast::join(std::size_t backlog) const {
  std::lock_guard lock(mu_);
  Cursor c;
  c.log = log_seq_ - std::min<std::uint64_t>(log_seq_, std::min(backlog, log_.size()));
  return c;
}

void Broadcast::publish_frame(const std::string& data) {
  auto text = sse("frame", data);
  {
    std::lock_guard lock(mu_);
    frame_ = std::move(text);
    ++frame_seq_;
  }
  changed_.notify_all();
}

void Broadcast::publish_log(const std::string& data) {
  auto text = sse("log", data);
  {
    std::lock_guard lock(mu_);
    log_.push_back(std::move(text));
    if (log_.size() > capacity_) log_.pop_front();
    ++log_seq_;
  }
  changed_.notify_all();
}

void Broadcast::close() {
  {
    std::lock_guard lock(mu_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool Broadcast::closed() const {
  std::lock_guard lock(mu_);
  return closed_;
}

std::uint64_t Broadcast::frames_published() const {
  std::lock_guard lock(mu_);
  return frame_seq_;
}

bool Broadcast::next(Cursor& at, std::string& out, std::chrono::milliseconds timeout) const {
  // Taken under the lock as shared pointers; the text is copied out after.
  std::vector<std::shared_ptr<const std::string>> lines;
  std::shared_ptr<const std::string> frame;
  std::uint64_t missed = 0;
  {
    std::unique_lock lock(mu_);
    changed_.wait_for(lock, timeout,
                      [&] { return closed_ || frame_seq_ != at.frame || log_seq_ != at.log; });
    if (closed_) return false;
    const std::uint64_t oldest = log_seq_ - log_.size() + 1;  // sequence number of log_.front()
    if (at.log + 1 < oldest) {
      missed = oldest - at.log - 1;
      at.log = oldest - 1;
    }
    for (std::uint64_t s = at.log + 1; s <= log_seq_; ++s) lines.push_back(log_[s - oldest]);
    at.log = log_seq_;
    if (frame_seq_ != at.frame) {
      frame = frame_;
      at.frame = frame_seq_;
    }
  }
  if (missed > 0)
    out += "event: log\ndata: {\"kind\":\"system\",\"text\":\"(" + std::to_string(missed) +
           " log lines missed: this viewer fell behind)\"}\n\n";
  for (const auto& l : lines) out += *l;
  if (frame) out += *frame;
  return true;
}

}  // namespace vh::app
