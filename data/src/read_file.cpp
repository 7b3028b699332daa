#include "vh/data/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace vh::data {

FileBytes read_regular_file(const std::string& path, std::size_t max_bytes) {
  FileBytes out;
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    out.problem = FileProblem::CannotOpen;
    out.error = errno;
    return out;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    out.problem = FileProblem::NotRegular;
    return out;
  }
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    ::close(fd);
    out.problem = FileProblem::TooLarge;
    return out;
  }
  out.bytes.resize(static_cast<std::size_t>(st.st_size) + 1);
  std::size_t got = 0;
  while (true) {
    if (got == out.bytes.size()) {
      if (got > max_bytes) break;  // grew past the limit while being read
      out.bytes.resize(std::min(2 * got, max_bytes + 1));
    }
    const ssize_t n = ::read(fd, out.bytes.data() + got, out.bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      out.problem = FileProblem::CannotRead;
      out.error = errno;
      break;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  out.bytes.resize(got);
  if (out.problem == FileProblem::None && got > max_bytes) out.problem = FileProblem::TooLarge;
  if (out.problem != FileProblem::None) out.bytes.clear();
  return out;
}

}  // namespace vh::data
