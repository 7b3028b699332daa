#include "vh/io/file_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace vh::io {
namespace {

constexpr std::size_t kGather = std::size_t{1} << 20;  // bytes gathered before a write(2)

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
  // Created here or not at all: O_EXCL refuses a file or link already at the
  // temporary name (a link planted there would otherwise redirect the bytes
  // anywhere), O_NOFOLLOW a link in its last component.
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    if (errno == EEXIST)
      throw std::runtime_error("cannot write " + path_ + ": " + tmp_ +
                               " is in the way (left by a run that was killed? remove it)");
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ < 0) return;
  ::close(fd_);
  std::remove(tmp_.c_str());
}

void AtomicFile::fail(int err) {
  ::close(fd_);
  fd_ = -1;
  std::remove(tmp_.c_str());
  throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(err));
}

void AtomicFile::write_at(std::uint64_t offset, const void* data, std::size_t n) {
  if (fd_ < 0) throw std::logic_error("AtomicFile: written after commit or failure");
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::pwrite(fd_, p, n, static_cast<off_t>(offset));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail(w < 0 ? errno : EIO);
    p += w;
    offset += static_cast<std::uint64_t>(w);
    n -= static_cast<std::size_t>(w);
  }
}

void AtomicFile::flush() {
  if (pending_.empty()) return;
  write_at(end_, pending_.data(), pending_.size());
  end_ += pending_.size();
  pending_.clear();
}

void AtomicFile::write(std::string_view bytes) {
  if (pending_.size() + bytes.size() > kGather) flush();
  if (bytes.size() >= kGather) {
    write_at(end_, bytes.data(), bytes.size());
    end_ += bytes.size();
    return;
  }
  pending_.append(bytes);
}

void AtomicFile::commit() {
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    std::remove(tmp_.c_str());
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(err));
  }
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::remove(tmp_.c_str());
    throw std::runtime_error("cannot write " + path_ + ": " + ec.message());
  }
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

void ensure_directory(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path))
    throw std::runtime_error("cannot create folder " + path + (ec ? ": " + ec.message() : ""));
}

}  // namespace vh::io
