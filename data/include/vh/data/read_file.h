#pragma once
// Reading a file a user names (a scene, a story, a --data file). It must be a
// regular file: the open cannot block (O_NONBLOCK; a FIFO with no writer
// blocks open(2), one with a silent writer blocks read(2), forever) and fstat
// refuses anything else (a FIFO, a device such as /dev/zero, a folder) before
// a byte is read. At most max_bytes + 1 bytes are read, so a file that grows
// while it is read cannot take all of memory either.
#include <cstddef>
#include <string>

namespace vh::data {

enum class FileProblem {
  None,
  CannotOpen,  // missing, or no permission (errno in FileBytes::error)
  NotRegular,  // a folder, a FIFO, a device or a socket
  TooLarge,    // over max_bytes
  CannotRead,  // read(2) failed (errno in FileBytes::error)
};

struct FileBytes {
  FileProblem problem = FileProblem::None;
  int error = 0;
  std::string bytes;  // the whole file when problem is None
};

FileBytes read_regular_file(const std::string& path, std::size_t max_bytes);

}  // namespace vh::data
