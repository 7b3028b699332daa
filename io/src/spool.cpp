#include "spool.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vh::io {

std::uint64_t Spool::append(const void* data, std::size_t n) {
  const std::uint64_t at = size();
  memory_.append(static_cast<const char*>(data), n);
  if (memory_.size() > auto_spill_) spill();
  return at;
}

void Spool::spill() {
  if (memory_.empty() || file_failed_) return;
  if (!file_) file_.reset(std::tmpfile());
  if (!file_) {
    file_failed_ = true;
    return;
  }
  // Written with pwrite at in_file_: a short write leaves bytes past in_file_
  // that are overwritten by the next spill or never read.
  const int fd = ::fileno(file_.get());
  const char* p = memory_.data();
  std::size_t left = memory_.size();
  std::uint64_t at = in_file_;
  while (left > 0) {
    const ssize_t w = ::pwrite(fd, p, left, static_cast<off_t>(at));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      file_failed_ = true;
      return;
    }
    p += w;
    at += static_cast<std::uint64_t>(w);
    left -= static_cast<std::size_t>(w);
  }
  in_file_ = at;
  memory_.clear();  // keeps its capacity: the next bytes reuse it
}

void Spool::read(std::uint64_t offset, void* out, std::size_t n) const {
  char* dst = static_cast<char*>(out);
  if (offset < in_file_) {
    const std::size_t from_file = static_cast<std::size_t>(std::min<std::uint64_t>(n, in_file_ - offset));
    const int fd = ::fileno(file_.get());
    std::size_t done = 0;
    while (done < from_file) {
      const ssize_t r = ::pread(fd, dst + done, from_file - done, static_cast<off_t>(offset + done));
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) throw std::runtime_error("cannot read back a temporary file of the run");
      done += static_cast<std::size_t>(r);
    }
    dst += from_file;
    offset += from_file;
    n -= from_file;
  }
  if (n > 0) std::memcpy(dst, memory_.data() + (offset - in_file_), n);
}

}  // namespace vh::io
